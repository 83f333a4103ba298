// The cluster's order of its running cores (sim/cluster/core_order.h) against a plain scan of every core,
// on random core states; and the TCDM's inline booking against the calendar's step-by-step rule.
#include <catch2/catch.hpp>

#include <algorithm>
#include <optional>
#include <random>
#include <vector>

#include "sim/cluster/core_order.h"
#include "sim/engine/engine.h"
#include "sim/mem/cycle_calendar.h"
#include "sim/mem/tcdm.h"

using namespace gap8;

namespace {

/// The reference: each core's key if it runs, found by looking at every core.
struct Scan {
    std::vector<std::optional<CoreOrder::Key>> keys;

    static bool before(const CoreOrder::Key& a, uint32_t ca, const CoreOrder::Key& b, uint32_t cb) {
        if (a.cycle != b.cycle) return a.cycle < b.cycle;
        return a.rank != b.rank ? a.rank < b.rank : ca < cb;
    }
    /// Every running core, earliest first.
    std::vector<int> sorted() const {
        std::vector<int> cores;
        for (uint32_t i = 0; i < keys.size(); ++i)
            if (keys[i]) cores.push_back(static_cast<int>(i));
        std::sort(cores.begin(), cores.end(), [&](int a, int b) {
            return before(*keys[a], static_cast<uint32_t>(a), *keys[b], static_cast<uint32_t>(b));
        });
        return cores;
    }
    /// The earliest running core other than `except`, as Cluster::earliest_by_scan finds it.
    int earliest(int except) const {
        int best = -1;
        for (uint32_t i = 0; i < keys.size(); ++i) {
            if (!keys[i] || static_cast<int>(i) == except) continue;
            if (best < 0 || before(*keys[i], i, *keys[best], static_cast<uint32_t>(best)))
                best = static_cast<int>(i);
        }
        return best;
    }
};

std::vector<int> walk(const CoreOrder& order) {
    std::vector<int> cores;
    for (int c = order.first(); c >= 0; c = order.after(static_cast<uint32_t>(c)))
        cores.push_back(c);
    return cores;
}

void check_same(const CoreOrder& order, const Scan& scan) {
    const std::vector<int> expected = scan.sorted();
    REQUIRE(walk(order) == expected);
    REQUIRE(order.size() == expected.size());
    REQUIRE(order.empty() == expected.empty());
    const int first = scan.earliest(-1);
    REQUIRE(order.first() == first);
    REQUIRE(order.second() == (first < 0 ? -1 : scan.earliest(first)));
    for (uint32_t i = 0; i < scan.keys.size(); ++i)
        REQUIRE(order.contains(i) == scan.keys[i].has_value());
}

} // namespace

TEST_CASE("core order: random places and erases give the order of a plain scan", "[cluster][core_order]") {
    const uint32_t cores = GENERATE(1u, 2u, 3u, 5u, 8u, 32u);
    std::mt19937_64 rng(1234 + cores);
    CoreOrder order(cores);
    Scan scan{std::vector<std::optional<CoreOrder::Key>>(cores)};
    check_same(order, scan);
    // Few cycles and ranks, so that equal cycles and equal keys (the core index decides) are common.
    std::uniform_int_distribution<uint64_t> cycle(0, 12);
    std::uniform_int_distribution<uint32_t> rank(0, 3), core(0, cores - 1), op(0, 9);
    for (int step = 0; step < 4000; ++step) {
        const uint32_t c = core(rng);
        if (op(rng) < 3) {
            order.erase(c);
            scan.keys[c].reset();
        } else {
            const CoreOrder::Key k{cycle(rng), rank(rng)};
            order.place(c, k);
            scan.keys[c] = k;
            REQUIRE(order.key(c).cycle == k.cycle);
            REQUIRE(order.key(c).rank == k.rank);
        }
        check_same(order, scan);
    }
}

TEST_CASE("core order: the cluster's use, the earliest runs on and goes back, cores sleep and wake",
          "[cluster][core_order]") {
    // As Cluster::run_cores uses it: ranks rotate with the cycle (rank = (core - cycle) mod n), the earliest
    // core advances by a few cycles and is placed again, now and then one sleeps or one wakes later on.
    const uint32_t cores = GENERATE(2u, 4u, 7u, 8u);
    std::mt19937_64 rng(99 + cores);
    auto rank_at = [&](uint32_t c, uint64_t cycle) {
        return static_cast<uint32_t>((c + cores - cycle % cores) % cores);
    };
    CoreOrder order(cores);
    Scan scan{std::vector<std::optional<CoreOrder::Key>>(cores)};
    std::vector<uint64_t> cycles(cores, 0);
    for (uint32_t c = 0; c < cores; ++c) {
        order.place(c, {0, rank_at(c, 0)});
        scan.keys[c] = CoreOrder::Key{0, rank_at(c, 0)};
    }
    std::uniform_int_distribution<uint64_t> advance(0, 40);
    std::uniform_int_distribution<uint32_t> event(0, 19), core(0, cores - 1);
    for (int step = 0; step < 4000; ++step) {
        check_same(order, scan);
        const int first = order.first();
        if (first < 0 || event(rng) == 0) { // a sleeping core wakes at or after the earliest running one
            const uint32_t c = core(rng);
            if (order.contains(c)) continue;
            cycles[c] =
                std::max(cycles[c], first < 0 ? cycles[c] : order.key(static_cast<uint32_t>(first)).cycle) +
                advance(rng);
            order.place(c, {cycles[c], rank_at(c, cycles[c])});
            scan.keys[c] = CoreOrder::Key{cycles[c], rank_at(c, cycles[c])};
            continue;
        }
        const uint32_t c = static_cast<uint32_t>(first);
        if (event(rng) == 1) { // it goes to sleep
            order.erase(c);
            scan.keys[c].reset();
            continue;
        }
        cycles[c] += advance(rng);
        order.place(c, {cycles[c], rank_at(c, cycles[c])});
        scan.keys[c] = CoreOrder::Key{cycles[c], rank_at(c, cycles[c])};
    }
}

TEST_CASE("core order: more cores than it holds is refused", "[cluster][core_order]") {
    CHECK_THROWS_WITH(CoreOrder(CoreOrder::kMaxCores + 1), "a cluster has at most 32 cores, not 33");
}

TEST_CASE("TCDM: the inline booking serves every request as the calendar's step-by-step rule does",
          "[cluster][tcdm][mem]") {
    // The reference books as Tcdm::access did before its inline path: forgotten -> served as wanted,
    // else the first cycle from the wanted one that is not taken (sliding the window on the way).
    constexpr uint32_t kBanks = 16;
    Ram ram("l1", 64 * 1024);
    Tcdm tcdm(ram, kBanks);
    std::vector<CycleCalendar<Tcdm::kWindowCycles>> reference(kBanks);
    std::vector<uint64_t> ref_conflicts(kBanks), ref_conflict_cycles(kBanks), ref_accesses(kBanks);
    std::mt19937_64 rng(7);
    std::uniform_int_distribution<uint32_t> offset(0, 64 * 1024 - 4), jitter(0, 40), jump(0, 99);
    uint64_t now = 1000;
    for (int i = 0; i < 200000; ++i) {
        // Mostly close to `now` (conflicts), sometimes far ahead (the window slides) or far back (forgotten).
        const uint32_t j = jump(rng);
        if (j == 0) now += 5000;
        uint64_t want = now + jitter(rng);
        if (j == 1) want = now > 3000 ? now - 3000 : 0;
        if (j < 30) ++now;
        const uint32_t off = offset(rng) & ~3u;
        const uint32_t bank = tcdm.bank_of(off);
        auto& cal = reference[bank];
        uint64_t served = want;
        if (!cal.forgotten(want)) {
            for (;;) {
                cal.reach(served);
                if (!cal.taken(served)) break;
                ++served;
            }
            cal.take(served);
        }
        ++ref_accesses[bank];
        if (served != want) ++ref_conflicts[bank], ref_conflict_cycles[bank] += served - want;
        REQUIRE(tcdm.access(off, want) == served);
    }
    for (uint32_t b = 0; b < kBanks; ++b) {
        CHECK(tcdm.bank_stats(b).accesses == ref_accesses[b]);
        CHECK(tcdm.bank_stats(b).conflicts == ref_conflicts[b]);
        CHECK(tcdm.bank_stats(b).conflict_cycles == ref_conflict_cycles[b]);
        CHECK(ref_conflicts[b] > 0);
    }
}

namespace {
struct Counter {
    int fired = 0;
    void fire() { ++fired; }
};
} // namespace

TEST_CASE("engine: schedules() counts schedule_at calls, not cancels or runs", "[engine]") {
    Counter counter;
    Engine engine;
    Event a = Event::bind<Counter, &Counter::fire>(&counter);
    Event b = Event::bind<Counter, &Counter::fire>(&counter);
    CHECK(engine.schedules() == 0);
    engine.schedule_at(a, 10);
    engine.schedule_at(a, 20); // a reschedule is a schedule
    engine.schedule_at(b, 30);
    CHECK(engine.schedules() == 3);
    engine.cancel(b);
    engine.run();
    CHECK(counter.fired == 1);
    CHECK(engine.schedules() == 3);
}
