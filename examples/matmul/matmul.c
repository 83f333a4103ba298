/* int8 matrix multiplication on the cluster, PULP-NN style: C = A x B with A unsigned 8-bit
 * activations (M x K), B signed 8-bit weights (stored transposed, N x K) and 32-bit results.
 * The inner kernel (matmul_kernel.S) computes 2 rows x 2 columns at a time with
 * pv.sdotusp.b on 4-byte words, post-increment loads and two nested hardware loops; a
 * signed variant (pv.sdotsp.b) runs once too. Cluster core 0 moves the data with
 * double-buffered DMA: B once, then A in tiles of TILE_M rows while the team computes the
 * previous tile, and C back to L2 while the next one is computed.
 * The FC checks every result against a plain C reference, and prints MAC/cycle for teams
 * of 1, 2, 4 and 8 cores and the per-core performance counters of the 8-core run. */
#include <gap8/cluster.h>
#include <gap8/perf.h>
#include <gap8/runtime.h>

#include <stdint.h>

#define M 64
#define N 64
#define K 64
#define TILE_M 16 /* rows per tile: 8 pairs of rows, one pair per core and kernel call */
#define TILES (M / TILE_M)

/* matmul_kernel.S: rows a[0..1][K] times columns bt[0..N-1][K], into c[0..1][N] (row stride N). */
void mm_2rows_usp(const uint8_t* a, const int8_t* bt, int32_t* c, uint32_t k, uint32_t n);
void mm_2rows_sp(const int8_t* a, const int8_t* bt, int32_t* c, uint32_t k, uint32_t n);

static uint8_t A[M][K];
static int8_t Bt[N][K];
static int32_t C[M][N];

struct core_counters {
    uint32_t cycles, instr, ld_stall, jr_stall, imiss, tcdm_cont, elw;
};

struct job {
    const uint8_t* a; /* TILE_M x K in L1 */
    const int8_t* bt; /* N x K in L1 */
    int32_t* c;       /* TILE_M x N in L1 */
    int is_signed;
    struct core_counters* counters; /* per core, accumulated over the tiles; 0: not counted */
};

static void compute(void* arg) {
    const struct job* j = arg;
    const unsigned id = gap8_cl_core_id(), n = gap8_cl_nb_cores();
    if (j->counters) {
        gap8_perf_reset();
        gap8_perf_enable((1u << GAP8_PERF_CYCLES) | (1u << GAP8_PERF_INSTR) | (1u << GAP8_PERF_LD_STALL) |
                         (1u << GAP8_PERF_JR_STALL) | (1u << GAP8_PERF_IMISS) | (1u << GAP8_PERF_TCDM_CONT) |
                         (1u << GAP8_PERF_ELW));
    }
    for (unsigned pair = id; pair < TILE_M / 2; pair += n) {
        if (j->is_signed)
            mm_2rows_sp((const int8_t*)j->a + 2 * pair * K, j->bt, j->c + 2 * pair * N, K, N);
        else
            mm_2rows_usp(j->a + 2 * pair * K, j->bt, j->c + 2 * pair * N, K, N);
    }
    if (j->counters) {
        gap8_perf_stop();
        struct core_counters* k = &j->counters[id];
        k->cycles += gap8_perf_read(GAP8_PERF_CYCLES);
        k->instr += gap8_perf_read(GAP8_PERF_INSTR);
        k->ld_stall += gap8_perf_read(GAP8_PERF_LD_STALL);
        k->jr_stall += gap8_perf_read(GAP8_PERF_JR_STALL);
        k->imiss += gap8_perf_read(GAP8_PERF_IMISS);
        k->tcdm_cont += gap8_perf_read(GAP8_PERF_TCDM_CONT);
        k->elw += gap8_perf_read(GAP8_PERF_ELW);
    }
}

struct run {
    unsigned cores;
    int is_signed;
    uint32_t cycles; /* core 0's cycles for the whole task: DMA, forks, compute */
    struct core_counters* counters;
};

static void task(void* arg) {
    struct run* r = arg;
    int8_t* bt = gap8_l1_malloc(N * K);
    uint8_t* a[2] = {gap8_l1_malloc(TILE_M * K), gap8_l1_malloc(TILE_M * K)};
    int32_t* c[2] = {gap8_l1_malloc(TILE_M * N * 4), gap8_l1_malloc(TILE_M * N * 4)};
    const uint32_t t0 = gap8_mcycle();
    gap8_dma_wait(gap8_dma_l2_to_l1(bt, Bt, N * K));
    uint32_t next_a = gap8_dma_l2_to_l1(a[0], A[0], TILE_M * K);
    int out_pending[2] = {0, 0};
    uint32_t out_id[2] = {0, 0};
    for (unsigned t = 0; t < TILES; ++t) {
        const unsigned buf = t % 2;
        gap8_dma_wait(next_a);
        if (t + 1 < TILES) next_a = gap8_dma_l2_to_l1(a[1 - buf], A[(t + 1) * TILE_M], TILE_M * K);
        if (out_pending[buf]) gap8_dma_wait(out_id[buf]); /* the results of tile t - 2 have left */
        struct job j = {a[buf], bt, c[buf], r->is_signed, r->counters};
        gap8_cl_team_fork(r->cores, compute, &j);
        out_id[buf] = gap8_dma_l1_to_l2(C[t * TILE_M], c[buf], TILE_M * N * 4);
        out_pending[buf] = 1;
    }
    for (unsigned b = 0; b < 2; ++b)
        if (out_pending[b]) gap8_dma_wait(out_id[b]);
    r->cycles = gap8_mcycle() - t0;
    gap8_l1_free_all();
}

/* FNV-1a over the 32-bit results, so that a host test can check them without the FC's reference. */
static uint32_t checksum(void) {
    uint32_t h = 2166136261u;
    for (int i = 0; i < M; ++i)
        for (int j = 0; j < N; ++j) {
            uint32_t v = (uint32_t)C[i][j];
            for (int b = 0; b < 4; ++b) {
                h ^= (v >> (8 * b)) & 0xFF;
                h *= 16777619u;
            }
        }
    return h;
}

static unsigned check(int is_signed) {
    unsigned bad = 0;
    for (int i = 0; i < M; ++i)
        for (int j = 0; j < N; ++j) {
            int32_t acc = 0;
            for (int k = 0; k < K; ++k)
                acc += (is_signed ? (int32_t)(int8_t)A[i][k] : (int32_t)A[i][k]) * (int32_t)Bt[j][k];
            if (acc != C[i][j]) ++bad;
        }
    return bad;
}

int main(void) {
    uint32_t seed = 12345;
    for (int i = 0; i < M; ++i)
        for (int k = 0; k < K; ++k) {
            seed = seed * 1103515245u + 12345u;
            A[i][k] = (uint8_t)(seed >> 16);
        }
    for (int j = 0; j < N; ++j)
        for (int k = 0; k < K; ++k) {
            seed = seed * 1103515245u + 12345u;
            Bt[j][k] = (int8_t)(seed >> 16);
        }
    gap8_cluster_start(8);
    const uint32_t macs = M * N * K;
    unsigned failed = 0;
    static struct core_counters counters[8];
    printf("int8 matmul %d x %d x %d (%u MACs), uint8 x int8 with pv.sdotusp.b\n", M, N, K, (unsigned)macs);
    for (unsigned cores = 1; cores <= 8; cores *= 2) {
        for (int i = 0; i < M; ++i)
            for (int j = 0; j < N; ++j)
                C[i][j] = 0;
        struct run r = {cores, 0, 0, cores == 8 ? counters : 0};
        gap8_cluster_send_task(task, &r);
        const unsigned bad = check(0);
        failed += bad;
        const uint32_t mpc100 = (uint32_t)((uint64_t)macs * 100 / r.cycles);
        printf("%u cores: %u cluster cycles, %u.%02u MAC/cycle, %u wrong results, checksum 0x%08x\n", cores,
               (unsigned)r.cycles, (unsigned)(mpc100 / 100), (unsigned)(mpc100 % 100), bad,
               (unsigned)checksum());
    }
    printf("8-core run, per core (compute only, summed over the %d tiles):\n", TILES);
    printf("core   cycles   instr  ld-stall  jr-stall  imiss  tcdm-cont  elw  other (branches, jumps)\n");
    for (unsigned i = 0; i < 8; ++i) {
        const struct core_counters* k = &counters[i];
        const uint32_t other =
            k->cycles - k->instr - k->ld_stall - k->jr_stall - k->imiss - k->tcdm_cont - k->elw;
        printf("%4u %8u %7u %9u %9u %6u %10u %4u %6u\n", i, (unsigned)k->cycles, (unsigned)k->instr,
               (unsigned)k->ld_stall, (unsigned)k->jr_stall, (unsigned)k->imiss, (unsigned)k->tcdm_cont,
               (unsigned)k->elw, (unsigned)other);
    }
    struct run rs = {8, 1, 0, 0};
    gap8_cluster_send_task(task, &rs);
    const unsigned bad = check(1);
    failed += bad;
    printf("int8 x int8 with pv.sdotsp.b, 8 cores: %u cluster cycles, %u wrong results, checksum 0x%08x\n",
           (unsigned)rs.cycles, bad, (unsigned)checksum());
    gap8_cluster_stop();
    puts(failed ? "FAIL" : "PASS");
    return failed != 0;
}
