/* Fork, barrier and mutex stress on the cluster: every core of a team of N (1..8) adds to
 * shared counters, some under the hardware mutex and some through a test-and-set lock in
 * L1, with a team barrier between the rounds; core 0 checks each round's totals after the
 * barrier. Ends with exit code 0 when every check held. */
#include <gap8/cluster.h>
#include <gap8/memory_map.h>
#include <gap8/perf.h>
#include <gap8/runtime.h>

#include <stdint.h>

#define ROUNDS 6
#define ADDS_PER_ROUND 5

struct shared {
    volatile uint32_t mutex_count;
    volatile uint32_t tas_count;
    volatile uint32_t tas_lock; /* 0 = free; a test-and-set read returns the old value and writes -1 */
    volatile uint32_t arrived[8];
    volatile uint32_t errors;
};
static struct shared sh __attribute__((section(".l1")));

/* The same word seen through the test-and-set alias (gap8.md A2). */
static inline volatile uint32_t* tas_alias(volatile uint32_t* p) {
    return (volatile uint32_t*)((uintptr_t)p + GAP8_L1_TAS_OFFSET);
}

static void tas_lock(void) {
    while (*tas_alias(&sh.tas_lock) != 0) {
    }
}
static void tas_unlock(void) { sh.tas_lock = 0; }

static void stress(void* arg) {
    (void)arg;
    const unsigned id = gap8_cl_core_id(), n = gap8_cl_nb_cores();
    for (unsigned round = 1; round <= ROUNDS; ++round) {
        for (unsigned k = 0; k < ADDS_PER_ROUND; ++k) {
            gap8_cl_mutex_lock();
            uint32_t v = sh.mutex_count; /* a read-modify-write that only the mutex makes safe */
            sh.mutex_count = v + 1;
            gap8_cl_mutex_unlock();
            tas_lock();
            v = sh.tas_count;
            sh.tas_count = v + id + 1;
            tas_unlock();
        }
        sh.arrived[id] = round;
        gap8_cl_team_barrier();
        if (id == 0) {
            const uint32_t want_mutex = round * ADDS_PER_ROUND * n;
            const uint32_t want_tas = round * ADDS_PER_ROUND * (n * (n + 1) / 2);
            for (unsigned c = 0; c < n; ++c)
                if (sh.arrived[c] != round) ++sh.errors;
            if (sh.mutex_count != want_mutex || sh.tas_count != want_tas) ++sh.errors;
        }
        gap8_cl_team_barrier(); /* nobody starts the next round before core 0 has checked */
    }
}

/* Every core prints: each has its own stdout register, so the lines stay whole. */
static void report(void* arg) {
    (void)arg;
    printf("core %u of %u: %u rounds done, last count %u\n", gap8_cl_core_id(), gap8_cl_nb_cores(), ROUNDS,
           (unsigned)sh.mutex_count);
}

struct run {
    unsigned cores;
    uint32_t cycles;
};

static void task(void* arg) {
    struct run* r = arg;
    sh.mutex_count = sh.tas_count = sh.tas_lock = sh.errors = 0;
    for (unsigned c = 0; c < 8; ++c)
        sh.arrived[c] = 0;
    gap8_perf_reset();
    gap8_perf_enable(1u << GAP8_PERF_CYCLES);
    gap8_cl_team_fork(r->cores, stress, 0);
    r->cycles = gap8_perf_read(GAP8_PERF_CYCLES);
    if (r->cores == 8) gap8_cl_team_fork(8, report, 0);
}

int main(void) {
    gap8_cluster_start(8);
    int failed = 0;
    for (unsigned cores = 1; cores <= 8; cores *= 2) {
        struct run r = {cores, 0};
        gap8_cluster_send_task(task, &r);
        const unsigned n = cores;
        printf("%u cores: mutex count %u (want %u), tas count %u (want %u), errors %u, %u cluster cycles\n",
               n, (unsigned)sh.mutex_count, ROUNDS * ADDS_PER_ROUND * n, (unsigned)sh.tas_count,
               ROUNDS * ADDS_PER_ROUND * (n * (n + 1) / 2), (unsigned)sh.errors, (unsigned)r.cycles);
        if (sh.errors || sh.mutex_count != ROUNDS * ADDS_PER_ROUND * n) failed = 1;
    }
    gap8_cluster_stop();
    puts(failed ? "FAIL" : "PASS");
    return failed;
}
