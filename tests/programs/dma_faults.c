/* Bad DMA commands from cluster core 0, chosen by `which` (1 when run as built; the unit test pokes the
 * others before the run): 1 = an L1 range past the end of the TCDM; 2 = a 2D transfer with lines of
 * 0 bytes; 3 = an external address in FC TCDM (only L2 is external memory); 4 = an L2 range past the
 * end of L2. Each is a guest fault: the run stops with the core, the pc of the store that completed the
 * command and what was wrong. */
#include <gap8/cluster.h>
#include <gap8/memory_map.h>
#include <gap8/runtime.h>

#include <stdint.h>

volatile uint32_t which = 1;

static uint8_t src[64];

static void bad_dma(void* arg) {
    (void)arg;
    uint8_t* l1 = gap8_l1_malloc(64);
    switch (which) {
    case 1: gap8_dma_l2_to_l1((void*)(GAP8_L1_BASE + GAP8_L1_SIZE - 8), src, 16); break;
    case 2: gap8_dma_l2_to_l1_2d(l1, src, 64, 16, 0); break;
    case 3: gap8_dma_l1_to_l2((void*)(GAP8_FC_TCDM_BASE + 0x100), l1, 16); break;
    default: gap8_dma_l1_to_l2((void*)(GAP8_L2_BASE + GAP8_L2_SIZE - 8), l1, 16); break;
    }
    puts("not reached: the DMA accepted a bad command");
}

int main(void) {
    printf("cluster core 0 sends bad DMA command %u\n", (unsigned)which);
    gap8_cluster_start(1);
    gap8_cluster_send_task(bad_dma, 0);
    puts("not reached");
    return 1;
}
