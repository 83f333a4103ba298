/* FC timer (timer unit v2, low 32-bit counter): counts FC clock cycles while enabled. */
#ifndef GAP8_TIMER_H
#define GAP8_TIMER_H

#include <stdint.h>

#include <gap8/memory_map.h>
#include <gap8/regs.h>

#define GAP8_FC_TIMER_REG(offset) (*(volatile uint32_t*)(GAP8_FC_TIMER_BASE + (offset)))

/// Resets the counter to 0 and starts it.
static inline void gap8_timer_start(void) {
    GAP8_FC_TIMER_REG(GAP8_TIMER_CFG_LO_OFFSET) = GAP8_TIMER_CFG_ENABLE_BIT | GAP8_TIMER_CFG_RESET_BIT;
}

/// Stops the counter (it keeps its value).
static inline void gap8_timer_stop(void) { GAP8_FC_TIMER_REG(GAP8_TIMER_CFG_LO_OFFSET) = 0; }

/// Current count, in FC cycles.
static inline uint32_t gap8_timer_read(void) { return GAP8_FC_TIMER_REG(GAP8_TIMER_CNT_LO_OFFSET); }

#endif
