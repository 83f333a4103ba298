/* Register-register instructions wrapped as functions, so that the compiler cannot
 * fold their results: DEFINE_RR_OP(mulh) defines uint32_t op_mulh(a, b). */
#ifndef TESTS_PROGRAMS_ASM_OPS_H
#define TESTS_PROGRAMS_ASM_OPS_H
#include <stdint.h>

#define DEFINE_RR_OP(name)                                                                                   \
    __attribute__((noinline)) static uint32_t op_##name(uint32_t a, uint32_t b) {                            \
        uint32_t r;                                                                                          \
        __asm__ volatile(#name " %0, %1, %2" : "=r"(r) : "r"(a), "r"(b));                                    \
        return r;                                                                                            \
    }

#endif
