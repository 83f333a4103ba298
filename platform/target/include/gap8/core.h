/* Which core is running: RI5CY encodes the cluster and core ids in mhartid
 * (CSR 0xF14): bits [10:5] cluster id, bits [3:0] core id. The FC is cluster 32, core 0. */
#ifndef GAP8_CORE_H
#define GAP8_CORE_H

#include <stdint.h>

static inline uint32_t gap8_mhartid(void) {
    uint32_t v;
    __asm__ volatile("csrr %0, mhartid" : "=r"(v));
    return v;
}

static inline uint32_t gap8_cluster_id(void) { return (gap8_mhartid() >> 5) & 0x3f; }
static inline uint32_t gap8_core_id(void) { return gap8_mhartid() & 0xf; }

#endif
