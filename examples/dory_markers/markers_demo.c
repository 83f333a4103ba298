/* The markers of dory_markers.h around a network.c-shaped loop of three "layers" (busy loops of different
 * lengths) on the FC, two inferences; it checks the pads' levels itself and prints PASS. Built twice
 * (examples/CMakeLists.txt): markers_toggle.elf and markers_level.elf. */
#include <stdint.h>

#ifdef GAP8SIM
#include <gap8/runtime.h> /* printf */
#else
#include <stdio.h>
#endif

#include "dory_markers.h"

#define N_LAYERS 3
#define N_FRAMES 2

static const uint32_t layer_work[N_LAYERS] = {3000, 1200, 5000};
static volatile uint32_t sink;

static void layer(int i) {
    for (uint32_t k = 0; k < layer_work[i]; ++k)
        sink += k;
}

int main(void) {
    int errors = 0, edges = 0;
    marker_pads_init();
    for (int f = 0; f < N_FRAMES; ++f) {
        marker_frame(1);
        for (int i = 0; i < N_LAYERS; i++) {
            int before = marker_pad_level(MARKER_LAYER_PAD);
            marker_layer_start(i);
            edges += marker_pad_level(MARKER_LAYER_PAD) != before;
#ifdef MARKERS_LEVEL
            errors += marker_pad_level(MARKER_LAYER_PAD) != 1; /* high during the layer */
#endif
            layer(i);
            before = marker_pad_level(MARKER_LAYER_PAD);
            marker_layer_end(i);
            edges += marker_pad_level(MARKER_LAYER_PAD) != before;
        }
        marker_frame(0);
    }
#ifdef MARKERS_LEVEL
    const int expected = 2 * N_LAYERS * N_FRAMES; /* a rise and a fall per layer */
#else
    const int expected = (N_LAYERS + 1) * N_FRAMES; /* N + 1 edges per inference */
#endif
    errors += edges != expected;
    printf("%s markers: %d edges of the layer pad in %d frames (expected %d): %s\n",
#ifdef MARKERS_LEVEL
           "level",
#else
           "toggle",
#endif
           edges, N_FRAMES, expected, errors ? "FAIL" : "PASS");
    return errors != 0;
}
