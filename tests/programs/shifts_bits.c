/* RV32I bit-level details: shifts by register use only the low 5 bits of the
 * amount (0, 31, 32, 33, ...), immediate shifts, slt/sltu/slti/sltiu on the
 * signed/unsigned boundaries, sign extension of lb/lh vs zero extension of
 * lbu/lhu, and sb/sh merging into a word. Inline asm keeps the compiler from
 * folding. */
#include <gap8/runtime.h>

#include <stdint.h>

#include "asm_ops.h"

DEFINE_RR_OP(sll)
DEFINE_RR_OP(srl)
DEFINE_RR_OP(sra)
DEFINE_RR_OP(slt)
DEFINE_RR_OP(sltu)

#define RI_OP(name, a, imm)                                                                                  \
    __extension__({                                                                                          \
        uint32_t r_;                                                                                         \
        __asm__ volatile(#name " %0, %1, " #imm : "=r"(r_) : "r"(a));                                        \
        r_;                                                                                                  \
    })

static void shifts(void) {
    static const uint32_t values[] = {0x80000001u, 0x12345678u, 0xFFFFFFFFu, 1};
    static const uint32_t amounts[] = {0, 1, 4, 31, 32, 33, 63, 0xFFFFFFE1u, 0x80000000u};
    for (unsigned i = 0; i < sizeof values / sizeof values[0]; i++) {
        for (unsigned j = 0; j < sizeof amounts / sizeof amounts[0]; j++) {
            uint32_t v = values[i], s = amounts[j];
            printf("%08x by %08x: sll %08x srl %08x sra %08x\n", v, s, op_sll(v, s), op_srl(v, s),
                   op_sra(v, s));
        }
    }
    uint32_t v = 0x80000001u;
    printf("slli 0 %08x, slli 31 %08x, srli 0 %08x, srli 31 %08x, srai 0 %08x, srai 31 %08x, srai 1 %08x\n",
           RI_OP(slli, v, 0), RI_OP(slli, v, 31), RI_OP(srli, v, 0), RI_OP(srli, v, 31), RI_OP(srai, v, 0),
           RI_OP(srai, v, 31), RI_OP(srai, v, 1));
}

static void comparisons(void) {
    static const uint32_t values[] = {0, 1, 0x7FFFFFFFu, 0x80000000u, 0xFFFFFFFFu};
    for (unsigned i = 0; i < 5; i++) {
        printf("%08x:", values[i]);
        for (unsigned j = 0; j < 5; j++)
            printf(" slt %u sltu %u", op_slt(values[i], values[j]), op_sltu(values[i], values[j]));
        printf("\n");
    }
    for (unsigned i = 0; i < 5; i++) {
        uint32_t x = values[i];
        printf("%08x: slti -1 %u, slti 0 %u, slti 2047 %u, sltiu -1 %u, sltiu 1 (seqz) %u, sltiu -2048 %u\n",
               x, RI_OP(slti, x, -1), RI_OP(slti, x, 0), RI_OP(slti, x, 2047), RI_OP(sltiu, x, -1),
               RI_OP(sltiu, x, 1), RI_OP(sltiu, x, -2048));
    }
}

static void logic_immediates(void) {
    uint32_t x = 0x0F0F1234u;
    printf("xori -1 %08x, andi -16 %08x, ori -2048 %08x, andi 2047 %08x, xori 0x555 %08x\n",
           RI_OP(xori, x, -1), RI_OP(andi, x, -16), RI_OP(ori, x, -2048), RI_OP(andi, x, 2047),
           RI_OP(xori, x, 0x555));
    uint32_t hi, pc_rel;
    __asm__ volatile("lui %0, 0xFFFFF" : "=r"(hi));
    __asm__ volatile("auipc %0, 0\n\tauipc %1, 0" : "=&r"(pc_rel), "=r"(x));
    printf("lui 0xFFFFF = %08x, auipc delta = %u\n", hi, x - pc_rel);
}

static void loads(void) {
    static volatile uint8_t bytes[8]
        __attribute__((aligned(4))) = {0x80, 0x7F, 0xFF, 0x00, 0x01, 0x80, 0xFF, 0xFF};
    for (int i = 0; i < 8; i++) {
        int32_t lb;
        uint32_t lbu;
        __asm__ volatile("lb %0, 0(%1)" : "=r"(lb) : "r"(&bytes[i]));
        __asm__ volatile("lbu %0, 0(%1)" : "=r"(lbu) : "r"(&bytes[i]));
        printf("byte %d: lb %08x lbu %08x\n", i, (uint32_t)lb, lbu);
    }
    for (int i = 0; i < 8; i += 2) {
        int32_t lh;
        uint32_t lhu;
        __asm__ volatile("lh %0, 0(%1)" : "=r"(lh) : "r"(&bytes[i]));
        __asm__ volatile("lhu %0, 0(%1)" : "=r"(lhu) : "r"(&bytes[i]));
        printf("half %d: lh %08x lhu %08x\n", i, (uint32_t)lh, lhu);
    }
    uint32_t w0, w1;
    __asm__ volatile("lw %0, 0(%1)" : "=r"(w0) : "r"(bytes));
    __asm__ volatile("lw %0, 4(%1)" : "=r"(w1) : "r"(bytes));
    printf("words: %08x %08x\n", w0, w1);
}

static void stores(void) {
    static volatile uint32_t word __attribute__((aligned(4)));
    for (int i = 0; i < 4; i++) {
        word = 0x11223344u;
        __asm__ volatile("sb %0, 0(%1)" ::"r"(0xABCDEFAAu), "r"((volatile uint8_t*)&word + i) : "memory");
        printf("sb at +%d: %08x\n", i, word);
    }
    for (int i = 0; i < 4; i += 2) {
        word = 0x11223344u;
        __asm__ volatile("sh %0, 0(%1)" ::"r"(0xABCDBEEFu), "r"((volatile uint8_t*)&word + i) : "memory");
        printf("sh at +%d: %08x\n", i, word);
    }
    /* Negative offsets in the store and load encodings. */
    uint32_t back;
    __asm__ volatile("sw %1, -4(%2)\n\tlw %0, -4(%2)"
                     : "=r"(back)
                     : "r"(0xCAFEF00Du), "r"((volatile uint8_t*)&word + 4)
                     : "memory");
    printf("sw/lw at -4: %08x, word %08x\n", back, word);
}

int main(void) {
    shifts();
    comparisons();
    logic_immediates();
    loads();
    stores();
    return 0;
}
