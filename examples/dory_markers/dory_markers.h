/* Layer and frame markers for a DORY network.c, as gap8sim's traces and `gap8sim trace compare` read them
 * (traces/README.md, "Markers from a DORY network.c"): wire the layer pad to the RocketLogger's DI1 and the
 * frame pad to DI2.
 *
 *   MARKERS_TOGGLE (the default, what `gap8sim run` does): the layer pad toggles at every layer boundary, so
 *   N layers give N + 1 edges and a layer as short as one sample still shows; DI2 is high while an
 *   inference runs. Compare with `--markers toggle` (or nothing: a run's trace says toggle).
 *   MARKERS_LEVEL: the layer pad is high during each layer and low between (what most set-ups wire, and
 *   what `gap8sim trace synth` writes); the low time between two layers is a few instructions, far shorter
 *   than a sample, so set MARKER_LOW_LOOPS (iterations of a busy loop, a few cycles each) to hold it low for
 *   at least two logger samples (at 64 kSps 31 us: about 2 000 iterations at 200 MHz), or the layers run
 *   together into one high interval. Compare with `--markers level`.
 *
 * On a board (PMSIS, gap_sdk): the pads are GPIOs set to their GPIO function and configured as outputs
 * once, on the FC, before the cluster starts (marker_pads_init); the cluster's core 0 writes them through the
 * SoC's GPIO registers like the FC does. Under gap8sim (-DGAP8SIM) the same calls drive its GPIO model.
 *
 * In network.c (DORY's Hardware_targets/PULP/GAP8/Templates/network.c.t, network_run_cluster), around the
 * layer loop:
 *
 *     marker_frame(1);                    // FC, before pi_cluster_send_task_to_cl (or at its start)
 *     for (int i = 0; i < N_LAYERS; i++) {
 *         marker_layer_start(i);          // before the L3 weight read of layer i
 *         ... cl_ram_read / execute_layer_fork(...) ...
 *         marker_layer_end(i);
 *     }
 *     marker_frame(0);                    // after the last layer's end marker
 */
#ifndef DORY_MARKERS_H
#define DORY_MARKERS_H

#include <stdint.h>

#ifndef MARKER_LAYER_PAD
#define MARKER_LAYER_PAD 0 /* GPIO of DI1 */
#endif
#ifndef MARKER_FRAME_PAD
#define MARKER_FRAME_PAD 1 /* GPIO of DI2 */
#endif
#ifndef MARKER_LOW_LOOPS
#define MARKER_LOW_LOOPS 0 /* MARKERS_LEVEL: busy-loop iterations the layer pad stays low after a layer */
#endif

#ifdef GAP8SIM
#include <gap8/gpio.h>
static inline void marker_pad_init(int pad) { gap8_gpio_set_dir(pad, 1), gap8_gpio_write(pad, 0); }
static inline void marker_pad_write(int pad, int level) { gap8_gpio_write(pad, level); }
static inline int marker_pad_level(int pad) { return (int)((gap8_gpio_out_mask() >> pad) & 1u); }
#else
#include "pmsis.h"
static inline void marker_pad_init(int pad) {
    pi_pad_set_function((pi_pad_e)pad, PI_PAD_FUNC1); /* the pad as a GPIO (check your board's pad map) */
    pi_gpio_pin_configure(NULL, (pi_gpio_e)pad, PI_GPIO_OUTPUT);
    pi_gpio_pin_write(NULL, (pi_gpio_e)pad, 0);
}
static inline void marker_pad_write(int pad, int level) { pi_gpio_pin_write(NULL, (pi_gpio_e)pad, level); }
static inline int marker_pad_level(int pad) {
    uint32_t v = 0;
    pi_gpio_pin_read(NULL, (pi_gpio_e)pad, &v);
    return (int)v;
}
#endif

/* On the FC, once, before the first inference: both pads outputs, low. */
static inline void marker_pads_init(void) {
    marker_pad_init(MARKER_LAYER_PAD);
    marker_pad_init(MARKER_FRAME_PAD);
}

static inline void marker_frame(int running) { marker_pad_write(MARKER_FRAME_PAD, running); }

#ifdef MARKERS_LEVEL
static inline void marker_delay(uint32_t cycles) {
    for (volatile uint32_t i = 0; i < cycles; ++i) {
    }
}
static inline void marker_layer_start(int layer) {
    (void)layer;
    marker_pad_write(MARKER_LAYER_PAD, 1);
}
static inline void marker_layer_end(int layer) {
    (void)layer;
    marker_pad_write(MARKER_LAYER_PAD, 0);
    marker_delay(MARKER_LOW_LOOPS);
}
#else
/* Toggle: one edge per boundary. The start of layer i is the end of layer i - 1, so only the first layer's
 * start and every layer's end toggle. */
static inline void marker_toggle(void) {
    marker_pad_write(MARKER_LAYER_PAD, !marker_pad_level(MARKER_LAYER_PAD));
}
static inline void marker_layer_start(int layer) {
    if (layer == 0) marker_toggle();
}
static inline void marker_layer_end(int layer) {
    (void)layer;
    marker_toggle();
}
#endif

#endif
