/* qemu backend (qemu-riscv32, Linux user mode): console output through the
 * write syscall, line buffered, and exit through the exit syscall. It lets the
 * same program run on a reference RISC-V implementation for differential tests. */
#include <gap8/runtime.h>

#define SYS_WRITE 64
#define SYS_EXIT 93
#define STDOUT_FD 1

static long syscall3(long number, long a0, long a1, long a2) {
    register long a0_reg __asm__("a0") = a0;
    register long a1_reg __asm__("a1") = a1;
    register long a2_reg __asm__("a2") = a2;
    register long a7_reg __asm__("a7") = number;
    __asm__ volatile("ecall" : "+r"(a0_reg) : "r"(a1_reg), "r"(a2_reg), "r"(a7_reg) : "memory");
    return a0_reg;
}

static char out_buf[256];
static unsigned out_len;

static void flush(void) {
    unsigned done = 0;
    while (done < out_len) {
        long n = syscall3(SYS_WRITE, STDOUT_FD, (long)(out_buf + done), (long)(out_len - done));
        if (n <= 0) break;
        done += (unsigned)n;
    }
    out_len = 0;
}

int putchar(int c) {
    out_buf[out_len++] = (char)c;
    if (c == '\n' || out_len == sizeof out_buf) flush();
    return (unsigned char)c;
}

void exit(int code) {
    flush();
    for (;;)
        syscall3(SYS_EXIT, code, 0, 0);
}
