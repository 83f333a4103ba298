/* A 2D DMA transfer: cluster core 0 copies a 24 x 20 tile out of a 64 x 48 byte image in
 * L2 into L1 (lines of 24 bytes, 64 bytes apart in L2, packed in L1), then writes the
 * tile back to another place in L2 with a 2D transfer the other way, and a 1D copy of
 * the whole tile too. The FC checks every byte. Exit code 0 when all match. */
#include <gap8/cluster.h>
#include <gap8/perf.h>
#include <gap8/runtime.h>

#include <stdint.h>

#define W 64
#define H 48
#define TILE_X 8
#define TILE_Y 10
#define TILE_W 24
#define TILE_H 20

static uint8_t image[H][W];
static uint8_t back[H][W]; /* the 2D write-back lands at the same place as the tile */
static uint8_t flat[TILE_W * TILE_H];

struct result {
    uint32_t in_cycles, out_cycles, flat_cycles;
};

static void task(void* arg) {
    struct result* r = arg;
    uint8_t* tile = gap8_l1_malloc(TILE_W * TILE_H);
    uint32_t t0 = gap8_mcycle();
    uint32_t id = gap8_dma_l2_to_l1_2d(tile, &image[TILE_Y][TILE_X], TILE_W * TILE_H, W, TILE_W);
    gap8_dma_wait(id);
    uint32_t t1 = gap8_mcycle();
    id = gap8_dma_l1_to_l2_2d(&back[TILE_Y][TILE_X], tile, TILE_W * TILE_H, W, TILE_W);
    gap8_dma_wait(id);
    uint32_t t2 = gap8_mcycle();
    id = gap8_dma_l1_to_l2(flat, tile, TILE_W * TILE_H);
    gap8_dma_wait(id);
    uint32_t t3 = gap8_mcycle();
    r->in_cycles = t1 - t0;
    r->out_cycles = t2 - t1;
    r->flat_cycles = t3 - t2;
    gap8_l1_free_all();
}

int main(void) {
    for (int y = 0; y < H; ++y)
        for (int x = 0; x < W; ++x)
            image[y][x] = (uint8_t)(y * 7 + x * 3 + (x ^ y));
    gap8_cluster_start(1);
    struct result r;
    gap8_cluster_send_task(task, &r);
    gap8_cluster_stop();

    int bad = 0;
    for (int y = 0; y < H; ++y)
        for (int x = 0; x < W; ++x) {
            const int inside = y >= TILE_Y && y < TILE_Y + TILE_H && x >= TILE_X && x < TILE_X + TILE_W;
            if (back[y][x] != (inside ? image[y][x] : 0)) ++bad;
        }
    for (int y = 0; y < TILE_H; ++y)
        for (int x = 0; x < TILE_W; ++x)
            if (flat[y * TILE_W + x] != image[TILE_Y + y][TILE_X + x]) ++bad;
    printf("2D L2->L1 %d x %d tile (stride %d): %u cycles; 2D L1->L2: %u cycles; 1D L1->L2 %d bytes: %u cycles\n",
           TILE_W, TILE_H, W, (unsigned)r.in_cycles, (unsigned)r.out_cycles, TILE_W * TILE_H,
           (unsigned)r.flat_cycles);
    printf("%d wrong bytes\n", bad);
    puts(bad ? "FAIL" : "PASS");
    return bad != 0;
}
