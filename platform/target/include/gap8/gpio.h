/* GPIO pads (one bit per pad): direction, output level, input level. */
#ifndef GAP8_GPIO_H
#define GAP8_GPIO_H

#include <stdint.h>

#include <gap8/memory_map.h>
#include <gap8/regs.h>

#define GAP8_GPIO_REG(offset) (*(volatile uint32_t*)(GAP8_GPIO_BASE + (offset)))

/// Makes `pin` an output (1) or an input (0).
static inline void gap8_gpio_set_dir(int pin, int output) {
    uint32_t dir = GAP8_GPIO_REG(GAP8_GPIO_PADDIR_OFFSET);
    dir = output ? dir | (1u << pin) : dir & ~(1u << pin);
    GAP8_GPIO_REG(GAP8_GPIO_PADDIR_OFFSET) = dir;
}

/// Drives output `pin` high (1) or low (0).
static inline void gap8_gpio_write(int pin, int level) {
    uint32_t out = GAP8_GPIO_REG(GAP8_GPIO_PADOUT_OFFSET);
    out = level ? out | (1u << pin) : out & ~(1u << pin);
    GAP8_GPIO_REG(GAP8_GPIO_PADOUT_OFFSET) = out;
}

/// Reads the level of `pin` (PADIN).
static inline int gap8_gpio_read(int pin) { return (GAP8_GPIO_REG(GAP8_GPIO_PADIN_OFFSET) >> pin) & 1; }

static inline uint32_t gap8_gpio_dir_mask(void) { return GAP8_GPIO_REG(GAP8_GPIO_PADDIR_OFFSET); }
static inline uint32_t gap8_gpio_out_mask(void) { return GAP8_GPIO_REG(GAP8_GPIO_PADOUT_OFFSET); }
static inline uint32_t gap8_gpio_in_mask(void) { return GAP8_GPIO_REG(GAP8_GPIO_PADIN_OFFSET); }

#endif
