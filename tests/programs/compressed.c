/* The C extension: an asm kernel that uses every RV32C instruction form a
 * program can execute (c.lwsp c.swsp c.lw c.sw c.addi4spn c.addi16sp c.li c.lui
 * c.addi c.srli c.srai c.slli c.andi c.sub c.xor c.or c.and c.add c.mv c.beqz
 * c.bnez c.j c.jal c.jr c.jalr c.nop) and writes what it computes to an array;
 * then C code of the kind clang compresses heavily (small immediates, stack
 * spills, short branches). c.ebreak is in traps.c. */
#include <gap8/runtime.h>

#include <stdint.h>

#define RVC_RESULTS 20

/* rvc_kernel(out, x): out[i] as commented; returns nothing. */
void rvc_kernel(uint32_t* out, uint32_t x);
__asm__(".section .text.rvc_kernel, \"ax\", @progbits\n"
        ".option push\n"
        ".option rvc\n"
        ".globl rvc_kernel\n"
        ".p2align 1\n"
        "rvc_kernel:\n"
        "  c.addi16sp sp, -32\n"
        "  c.swsp ra, 28(sp)\n"
        "  c.swsp s0, 24(sp)\n"
        "  c.swsp s1, 20(sp)\n"
        "  c.mv s0, a0\n" /* s0 = out */
        "  c.mv s1, a1\n" /* s1 = x */
        "  c.li a2, -5\n"
        "  c.sw a2, 0(s0)\n" /* [0] -5 */
        "  c.lui a3, 0x12\n"
        "  c.addi a3, 7\n"
        "  c.sw a3, 4(s0)\n" /* [1] 0x12007 */
        "  c.lui a4, 0xfffff\n"
        "  c.sw a4, 8(s0)\n" /* [2] 0xfffff000 */
        "  c.mv a2, s1\n"
        "  c.srli a2, 4\n"
        "  c.sw a2, 12(s0)\n" /* [3] x >> 4 (logical) */
        "  c.mv a2, s1\n"
        "  c.srai a2, 4\n"
        "  c.sw a2, 16(s0)\n" /* [4] x >> 4 (arithmetic) */
        "  c.mv a2, s1\n"
        "  c.slli a2, 3\n"
        "  c.sw a2, 20(s0)\n" /* [5] x << 3 */
        "  c.mv a2, s1\n"
        "  c.andi a2, -16\n"
        "  c.sw a2, 24(s0)\n" /* [6] x & ~15 */
        "  c.mv a2, s1\n"
        "  c.li a3, 31\n"
        "  c.sub a2, a3\n"
        "  c.sw a2, 28(s0)\n" /* [7] x - 31 */
        "  c.mv a2, s1\n"
        "  c.li a3, -1\n"
        "  c.xor a2, a3\n"
        "  c.sw a2, 32(s0)\n" /* [8] ~x */
        "  c.mv a2, s1\n"
        "  c.li a3, 9\n"
        "  c.or a2, a3\n"
        "  c.sw a2, 36(s0)\n" /* [9] x | 9 */
        "  c.mv a2, s1\n"
        "  c.li a3, 12\n"
        "  c.and a2, a3\n"
        "  c.sw a2, 40(s0)\n" /* [10] x & 12 */
        "  c.mv a2, s1\n"
        "  c.add a2, s1\n"
        "  c.sw a2, 44(s0)\n" /* [11] 2x */
        "  c.addi4spn a2, sp, 8\n"
        "  c.li a3, 21\n"
        "  c.swsp a3, 8(sp)\n"
        "  c.lw a4, 0(a2)\n"
        "  c.lwsp a5, 8(sp)\n"
        "  c.add a4, a5\n"
        "  c.sw a4, 48(s0)\n" /* [12] 42: c.lw through c.addi4spn's pointer + c.lwsp */
        "  c.li a2, 10\n"
        "  c.li a3, 0\n"
        "1:\n"
        "  c.add a3, a2\n"
        "  c.addi a2, -1\n"
        "  c.bnez a2, 1b\n"
        "  c.sw a3, 52(s0)\n" /* [13] 55 = 10 + 9 + ... + 1 */
        "  c.li a2, 0\n"
        "  c.li a3, 3\n"
        "  c.beqz a2, 2f\n" /* taken */
        "  c.li a3, 1\n"
        "2:\n"
        "  c.sw a3, 56(s0)\n" /* [14] 3 */
        "  c.li a2, 1\n"
        "  c.li a3, 4\n"
        "  c.beqz a2, 3f\n" /* not taken */
        "  c.addi a3, 1\n"
        "3:\n"
        "  c.sw a3, 60(s0)\n" /* [15] 5 */
        "  c.li a3, 6\n"
        "  c.j 4f\n"
        "  c.li a3, 0\n"
        "4:\n"
        "  c.sw a3, 64(s0)\n" /* [16] 6 */
        "  c.li a0, 7\n"
        "  c.jal rvc_leaf\n"
        "  c.sw a0, 68(s0)\n" /* [17] 14 */
        "  la a5, rvc_leaf\n"
        "  c.li a0, 11\n"
        "  c.jalr a5\n"
        "  c.sw a0, 72(s0)\n" /* [18] 22 */
        "  c.nop\n"
        "  sub a2, a2, a2\n"
        "  c.addi4spn a3, sp, 1020\n"
        "  sub a3, a3, sp\n"
        "  c.sw a3, 76(s0)\n" /* [19] 1020 */
        "  c.lwsp ra, 28(sp)\n"
        "  c.lwsp s0, 24(sp)\n"
        "  c.lwsp s1, 20(sp)\n"
        "  c.addi16sp sp, 32\n"
        "  c.jr ra\n"
        "rvc_leaf:\n" /* a0 *= 2 */
        "  c.slli a0, 1\n"
        "  c.jr ra\n"
        ".option pop\n");

/* Ordinary C that clang turns mostly into compressed instructions. */
struct point {
    int16_t x, y;
    uint8_t tag;
};

__attribute__((noinline)) static int32_t walk(struct point* pts, int n) {
    int32_t acc = 0;
    for (int i = 0; i < n; i++) {
        pts[i].x += (int16_t)(i & 3);
        pts[i].y -= (int16_t)(i >> 1);
        pts[i].tag ^= (uint8_t)i;
        acc += pts[i].x * 3 - pts[i].y + (pts[i].tag & 7);
        if (acc > 1000)
            acc -= 1000;
        else if (acc < -1000)
            acc += 1000;
    }
    return acc;
}

__attribute__((noinline)) static uint32_t small_ops(uint32_t a, uint32_t b) {
    uint32_t r = a;
    for (int i = 0; i < 16; i++) {
        r = (r << 1) | (r >> 31);
        r += b & 15;
        r ^= (uint32_t)i;
        b = (b >> 2) | 1;
    }
    return r;
}

int main(void) {
    uint32_t out[RVC_RESULTS];
    static const uint32_t inputs[] = {0x80000010u, 0x12345678u, 5};
    for (unsigned k = 0; k < sizeof inputs / sizeof inputs[0]; k++) {
        for (int i = 0; i < RVC_RESULTS; i++)
            out[i] = 0xDEADDEADu;
        rvc_kernel(out, inputs[k]);
        printf("rvc_kernel(0x%08x):", inputs[k]);
        for (int i = 0; i < RVC_RESULTS; i++)
            printf(" %x", out[i]);
        printf("\n");
    }

    struct point pts[40];
    for (int i = 0; i < 40; i++) {
        pts[i].x = (int16_t)(i * 7 - 100);
        pts[i].y = (int16_t)(50 - i * 3);
        pts[i].tag = (uint8_t)(i * 13);
    }
    int32_t acc1 = walk(pts, 40), acc2 = walk(pts, 40);
    printf("walk: %d %d, pts[39] = (%d, %d, %u)\n", acc1, acc2, pts[39].x, pts[39].y, pts[39].tag);
    printf("small_ops: %08x %08x\n", small_ops(1, 0xFFFF), small_ops(0xDEADBEEF, 12345));
    return 0;
}
