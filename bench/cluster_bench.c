/* Cluster benchmark program: 8 cores run the int8 matmul kernel of examples/matmul
 * (pv.sdotusp.b, post-increment loads, hardware loops) on L1 data, ROUNDS team forks with
 * a barrier each, so that the cluster cores, their bank conflicts and the event unit carry the
 * load. The FC only starts the cluster and waits, asleep. */
#include <gap8/cluster.h>
#include <gap8/runtime.h>

#include <stdint.h>

#define K 64
#define N 64
#define ROWS 16
#define ROUNDS 200

void mm_2rows_usp(const uint8_t* a, const int8_t* bt, int32_t* c, uint32_t k, uint32_t n);

static uint8_t a[ROWS * K] __attribute__((section(".l1")));
static int8_t bt[N * K] __attribute__((section(".l1")));
static int32_t c[ROWS * N] __attribute__((section(".l1")));

static void work(void* arg) {
    (void)arg;
    const unsigned id = gap8_cl_core_id();
    mm_2rows_usp(a + 2 * id * K, bt, c + 2 * id * N, K, N);
    gap8_cl_team_barrier();
}

static void task(void* arg) {
    uint32_t* checksum = arg;
    for (unsigned i = 0; i < ROWS * K; ++i)
        a[i] = (uint8_t)(i * 7);
    for (unsigned i = 0; i < N * K; ++i)
        bt[i] = (int8_t)(i * 13);
    for (unsigned r = 0; r < ROUNDS; ++r)
        gap8_cl_team_fork(8, work, 0);
    uint32_t s = 0;
    for (unsigned i = 0; i < ROWS * N; ++i)
        s = s * 31 + (uint32_t)c[i];
    *checksum = s;
}

int main(void) {
    uint32_t checksum = 0;
    gap8_cluster_start(8);
    gap8_cluster_send_task(task, &checksum);
    printf("cluster_bench: %d rounds of %d x %d x %d on 8 cores, checksum 0x%08x\n", ROUNDS, ROWS, N, K,
           (unsigned)checksum);
    return 0;
}
