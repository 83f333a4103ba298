// The power model's laws on a synthetic activity (counters set by hand in a registry of their own): the
// (V/Vref)^2 law of every dynamic energy, the frequency law (per-cycle energies make power follow f),
// the leakage curve, a clock-gated cluster drawing only leakage, background and gated clocks, a
// power-gated cluster drawing nothing, and the energies of consecutive windows adding up to the whole.
#include <cmath>
#include <deque>
#include <map>
#include <string>

#include <catch2/catch.hpp>

#include "sim/power/power_config.h"
#include "sim/power/power_model.h"
#include "sim/power/power_sampler.h"

using namespace gap8;
using namespace gap8::power;

namespace {

/// A hand-driven activity: one cluster core, the FC, L2, TCDM, DMA and the cluster's powered cycles.
struct Activity {
    uint64_t cl_alu = 0, cl_dot = 0, cl_running = 0, cl_stalled = 0, cl_sleeps = 0;
    uint64_t fc_alu = 0, fc_running = 0, fc_stalled = 0;
    uint64_t l2_loads = 0, l1_stores = 0, dma_to_l1 = 0, powered = 0;
    uint64_t none = 0; ///< the counters the model binds that this activity leaves at 0
    ActivityRegistry reg;
    Activity() {
        using U = ActivityUnit;
        reg.add("cluster/core0/insn/alu/alu/rv32", U::Count, &cl_alu);
        reg.add("cluster/core0/insn/simd/simd_dot/rv32", U::Count, &cl_dot);
        reg.add("cluster/core0/state/running", U::Cycles, &cl_running);
        reg.add("cluster/core0/state/stalled", U::Cycles, &cl_stalled);
        reg.add("cluster/core0/events/sleeps", U::Count, &cl_sleeps);
        reg.add("fc/insn/alu/alu/rvc", U::Count, &fc_alu);
        reg.add("fc/state/running", U::Cycles, &fc_running);
        reg.add("fc/state/stalled", U::Cycles, &fc_stalled);
        reg.add("mem/l2/fc/loads", U::Count, &l2_loads);
        reg.add("mem/l1/cluster/core0/stores", U::Count, &l1_stores);
        reg.add("cluster/dma/bytes_to_l1", U::Bytes, &dma_to_l1);
        reg.add("cluster/powered_cycles", U::Cycles, &powered);
        reg.add("fc/icache/misses", U::Count, &none);
        reg.add("cluster/dma/bytes_from_l1", U::Bytes, &none);
        reg.add("cluster/icache/misses", U::Count, &none);
        reg.add("udma/hyper/rx_bytes", U::Bytes, &none);
        reg.add("udma/hyper/tx_bytes", U::Bytes, &none);
    }
};

/// Round numbers, so that every expected energy is easy arithmetic.
PowerParams simple_params() {
    PowerParams p;
    p.reference_vdd_v = 1.2;
    p.dynamic_scale = 1.0;
    p.leakage_volts_per_decade = 0.5;
    p.cluster.core.insn_pJ[size_t(PowerClass::Alu)] = 10;
    p.cluster.core.insn_pJ[size_t(PowerClass::SimdDot)] = 30;
    p.cluster.core.running_pJ_per_cycle = 5;
    p.cluster.core.stalled_pJ_per_cycle = 3;
    p.cluster.core.gated_pJ_per_cycle = 0.5;
    p.cluster.event_unit_wakeup_pJ = 7;
    p.cluster.tcdm_write_pJ = 4;
    p.cluster.dma_byte_pJ = 2;
    p.cluster.background_pJ_per_cycle = 20;
    p.soc.fc_core.insn_pJ[size_t(PowerClass::Alu)] = 12;
    p.soc.fc_core.running_pJ_per_cycle = 6;
    p.soc.fc_core.stalled_pJ_per_cycle = 4;
    p.soc.fc_core.gated_pJ_per_cycle = 1;
    p.soc.l2_read_pJ = 40;
    p.soc.background_pJ_per_cycle = 10;
    return p;
}

PowerParams without_leakage(PowerParams p) {
    p.soc = {.fc_core = p.soc.fc_core,
             .l2_read_pJ = p.soc.l2_read_pJ,
             .l2_write_pJ = p.soc.l2_write_pJ,
             .background_pJ_per_cycle = p.soc.background_pJ_per_cycle};
    p.cluster.core_leakage_uW = p.cluster.tcdm_bank_leakage_uW = p.cluster.icache_leakage_uW = 0;
    p.cluster.dma_leakage_uW = p.cluster.event_unit_leakage_uW = p.cluster.interconnect_leakage_uW = 0;
    return p;
}

/// A clock domain that lives as long as the test program (the model keeps a pointer to it).
const ClockDomain* clock(const char* name, double mhz) {
    static std::deque<ClockDomain> clocks;
    return &clocks.emplace_back(name, static_cast<uint64_t>(mhz * 1e6 + 0.5));
}

PowerPoint point(double fc_mhz, double cl_mhz, double vdd) {
    return {.fc_clock = clock("soc", fc_mhz),
            .cl_clock = clock("cluster", cl_mhz),
            .fc_vdd_v = vdd,
            .cl_vdd_v = vdd};
}

/// 1000 cluster cycles of work: 600 issue cycles (500 alu, 100 dot products), 300 stalled, 100 asleep;
/// 200 L1 stores, 256 DMA bytes in; the FC: 100 alu instructions in 100 running cycles, 20 L2 loads.
void work(Activity& a) {
    a.cl_alu += 500;
    a.cl_dot += 100;
    a.cl_running += 600;
    a.cl_stalled += 300;
    a.cl_sleeps += 1;
    a.l1_stores += 200;
    a.dma_to_l1 += 256;
    a.powered += 1000;
    a.fc_alu += 100;
    a.fc_running += 100;
    a.l2_loads += 20;
}

/// The expected dynamic energy of work() at Vref, pJ, over `ps` of time at FC clock `fc_mhz`.
struct Expected {
    double cl_pJ, fc_pJ;
};
Expected expected_dynamic(double ps, double fc_mhz) {
    // Cluster: instructions, clocks (8 cores gated all 1000 cycles, core 0's running/stalled above gated),
    // the wake-up, the TCDM writes of the cores and of the DMA (4 B per access), the DMA bytes, background.
    const double cl = 500 * 10 + 100 * 30 + 600 * (5 - 0.5) + 300 * (3 - 0.5) + 8 * 1000 * 0.5 + 7 + 200 * 4 +
                      256 * (2 + 4 / 4.0) + 1000 * 20;
    // FC/SoC: instructions, clock (every FC cycle gated but the running ones), L2 reads of the FC and of
    // the DMA (a word per 4 bytes), background per SoC cycle.
    const double fc_cycles = ps * fc_mhz * 1e-6;
    const double fc = 100 * 12 + 100 * (6 - 1) + fc_cycles * 1 + 20 * 40 + 256 * 40 / 4.0 + fc_cycles * 10;
    return {cl, fc};
}

constexpr double kPs = 10e6; // 10 us: 1000 cycles at 100 MHz

} // namespace

TEST_CASE("power model: the energy of a synthetic activity is the sum of its events' and cycles' energies",
          "[power]") {
    Activity a;
    const PowerModel m(without_leakage(simple_params()), point(50, 100, 1.2), a.reg);
    const PowerSnapshot s0 = m.snapshot(0);
    work(a);
    const DomainEnergy e = m.energy(s0, m.snapshot(TimePs(kPs)));
    const Expected x = expected_dynamic(kPs, 50);
    CHECK(e.cl_J == Approx(x.cl_pJ * 1e-12).epsilon(1e-12));
    CHECK(e.fc_J == Approx(x.fc_pJ * 1e-12).epsilon(1e-12));
}

TEST_CASE("power model: the breakdown by part adds up to the energy and puts each event where it belongs",
          "[power]") {
    Activity a;
    PowerParams p = simple_params();
    p.soc.l2_leakage_uW = 500;
    p.cluster.core_leakage_uW = 30;
    const PowerModel m(p, point(50, 100, 1.2), a.reg);
    const PowerSnapshot s0 = m.snapshot(0);
    work(a);
    const PowerSnapshot s1 = m.snapshot(TimePs(kPs));
    const DomainEnergy e = m.energy(s0, s1);
    DomainEnergy sum;
    std::map<std::string, DomainEnergy> parts;
    for (const auto& [what, part] : m.breakdown(s0, s1)) {
        sum += part;
        parts[what] = part;
    }
    CHECK(sum.fc_J == Approx(e.fc_J).epsilon(1e-12));
    CHECK(sum.cl_J == Approx(e.cl_J).epsilon(1e-12));
    CHECK(parts["instructions"].cl_J == Approx((500 * 10 + 100 * 30) * 1e-12).epsilon(1e-12));
    CHECK(parts["instructions"].fc_J == Approx(100 * 12 * 1e-12).epsilon(1e-12));
    CHECK(parts["cluster background"].cl_J == Approx(1000 * 20 * 1e-12).epsilon(1e-12));
    CHECK(parts["SoC background"].fc_J == Approx(500 * 10 * 1e-12).epsilon(1e-12)); // 500 SoC cycles in 10 us
    CHECK(parts["SoC leakage"].fc_J == Approx(500e-6 * 10e-6).epsilon(1e-12));
    CHECK(parts["cluster leakage"].cl_J == Approx(8 * 30e-6 * 10e-6).epsilon(1e-12));
    CHECK(parts["L2"].fc_J == Approx(20 * 40 * 1e-12).epsilon(1e-12));
}

TEST_CASE("power model: every dynamic energy scales as (V/Vref)^2 and with the calibration factor",
          "[power]") {
    for (const double v : {0.8, 1.0, 1.1}) {
        Activity a;
        PowerParams p = without_leakage(simple_params());
        p.dynamic_scale = 1.7;
        const PowerModel m(p, point(50, 100, v), a.reg);
        const PowerSnapshot s0 = m.snapshot(0);
        work(a);
        const DomainEnergy e = m.energy(s0, m.snapshot(TimePs(kPs)));
        const Expected x = expected_dynamic(kPs, 50);
        const double law = 1.7 * (v / 1.2) * (v / 1.2);
        CHECK(e.cl_J == Approx(x.cl_pJ * 1e-12 * law).epsilon(1e-12));
        CHECK(e.fc_J == Approx(x.fc_pJ * 1e-12 * law).epsilon(1e-12));
    }
}

TEST_CASE("power model: per-cycle energies make power follow the clock, event energies do not depend on it",
          "[power]") {
    // The same cluster work at 100 and at 200 MHz takes half the time: the same cluster energy, twice the
    // power.
    Activity a, b;
    const PowerParams p = without_leakage(simple_params());
    const PowerModel slow(p, point(50, 100, 1.2), a.reg), fast(p, point(100, 200, 1.2), b.reg);
    const PowerSnapshot a0 = slow.snapshot(0), b0 = fast.snapshot(0);
    work(a);
    work(b);
    const DomainEnergy ea = slow.energy(a0, slow.snapshot(TimePs(kPs)));
    const DomainEnergy eb = fast.energy(b0, fast.snapshot(TimePs(kPs / 2)));
    CHECK(eb.cl_J == Approx(ea.cl_J).epsilon(1e-12));
    CHECK(eb.cl_J / (kPs / 2) == Approx(2 * ea.cl_J / kPs).epsilon(1e-12));
    // The SoC's per-cycle part (background, gated FC clock) is per SoC cycle: the same cycles in half the
    // time.
    CHECK(eb.fc_J == Approx(ea.fc_J).epsilon(1e-12));
    // An idle SoC (no events) draws background power proportional to its clock.
    Activity c, d;
    const PowerModel at50(p, point(50, 100, 1.2), c.reg), at250(p, point(250, 100, 1.2), d.reg);
    const double idle50 = at50.energy(at50.snapshot(0), at50.snapshot(TimePs(kPs))).fc_J;
    const double idle250 = at250.energy(at250.snapshot(0), at250.snapshot(TimePs(kPs))).fc_J;
    CHECK(idle250 == Approx(5 * idle50).epsilon(1e-12));
    CHECK(idle50 == Approx(kPs * 50e-6 * (10 + 1) * 1e-12).epsilon(1e-12));
}

TEST_CASE("power model: leakage follows P(Vref) x (V/Vref) x 10^((V - Vref) / volts_per_decade)", "[power]") {
    PowerParams p = simple_params();
    p.soc.l2_leakage_uW = 500;
    p.soc.periph_leakage_uW = 100;
    p.cluster.core_leakage_uW = 30;
    p.cluster.tcdm_bank_leakage_uW = 10;
    p.cluster.interconnect_leakage_uW = 40;
    const double soc_W = 600e-6, cl_W = (8 * 30 + 16 * 10 + 40) * 1e-6;
    double last = 0;
    for (const double v : {0.8, 0.9, 1.0, 1.1, 1.2}) {
        Activity a;
        const PowerModel m(p, point(50, 100, v), a.reg);
        const double law = (v / 1.2) * std::pow(10.0, (v - 1.2) / 0.5);
        CHECK(m.fc_leakage_W() == Approx(soc_W * law).epsilon(1e-12));
        CHECK(m.cl_leakage_W() == Approx(cl_W * law).epsilon(1e-12));
        CHECK(m.fc_leakage_W() > last); // rises with the supply
        last = m.fc_leakage_W();
    }
    CHECK(leakage_at(1.0, 1.2, 1.2, 0.5) == 1.0);
    CHECK(leakage_at(1.0, 0.7, 1.2, 0.5) == Approx(0.7 / 1.2 * 0.1).epsilon(1e-12)); // one decade down
}

TEST_CASE("power model: a clock-gated cluster draws only leakage, background and gated clocks, a "
          "power-gated one nothing",
          "[power]") {
    PowerParams p = simple_params();
    p.cluster.core_leakage_uW = 30;
    p.cluster.tcdm_bank_leakage_uW = 10;
    Activity a;
    const PowerModel m(p, point(50, 100, 1.2), a.reg);
    const PowerSnapshot s0 = m.snapshot(0);
    // Not powered yet (the FC has not started it): no cluster energy at all, whatever the time.
    const PowerSnapshot s1 = m.snapshot(TimePs(kPs));
    CHECK(m.energy(s0, s1).cl_J == 0);
    // Powered, every core asleep: 1000 cycles of leakage, background and 8 gated clocks.
    a.powered += 1000;
    const PowerSnapshot s2 = m.snapshot(TimePs(2 * kPs));
    const double leak_J = (8 * 30 + 16 * 10) * 1e-6 * 10e-6;
    CHECK(m.energy(s1, s2).cl_J == Approx(leak_J + 1000 * (20 + 8 * 0.5) * 1e-12).epsilon(1e-12));
}

TEST_CASE("power sampler: windows of the period, each the energy in it, adding up to the whole", "[power]") {
    Activity a;
    const PowerModel m(simple_params(), point(50, 100, 1.0), a.reg);
    PowerSampler s(m, 1'000'000); // 1 us windows
    const PowerSnapshot start = m.snapshot(0);
    for (int k = 0; k < 7; ++k) {
        work(a);
        s.fire(TimePs(k + 1) * 1'000'000 + 500); // the scheduler calls it at or after the boundary
    }
    work(a);
    s.finish(7'400'000); // a last, partial window
    REQUIRE(s.fc_J().size() == 8);
    const DomainEnergy whole = m.energy(start, m.snapshot(7'400'000));
    double fc = 0, cl = 0;
    for (size_t k = 0; k < s.fc_J().size(); ++k) {
        fc += s.fc_J()[k];
        cl += s.cl_J()[k];
    }
    CHECK(fc == Approx(whole.fc_J).epsilon(1e-12));
    CHECK(cl == Approx(whole.cl_J).epsilon(1e-12));
    // Each full window holds one work() (the same energy); the last holds one work() in 0.4 us, so it has
    // less of the per-time part.
    for (size_t k = 1; k < 7; ++k)
        CHECK(s.cl_J()[k] == Approx(s.cl_J()[0]).epsilon(1e-12));
    CHECK(s.fc_J()[7] < s.fc_J()[0]);
    // A window whose end passed twice over is closed once per boundary; finish() is final.
    s.finish(9'000'000);
    CHECK(s.fc_J().size() == 8);
}

TEST_CASE("power sampler: beyond its limit of windows it stops the run with SampleLimitReached", "[power]") {
    Activity a;
    const PowerModel m(simple_params(), point(50, 100, 1.0), a.reg);
    PowerSampler s(m, 1'000'000);
    s.set_max_windows(3);
    s.fire(3'000'000); // three windows: at the limit
    CHECK(s.fc_J().size() == 3);
    CHECK_THROWS_AS(s.fire(4'000'000), SampleLimitReached);
    CHECK(s.fc_J().size() == 3); // memory stops growing
    CHECK_THROWS_WITH(s.fire(4'000'000),
                      Catch::StartsWith("the power trace reached 3 samples (3e-06 s simulated)"));
}

TEST_CASE("power config: the built-in configs/power/gap8.yaml loads and every key is used", "[power]") {
    const config::Config cfg = default_power_config();
    const PowerParams p = load_power_params(cfg);
    CHECK(p.reference_vdd_v == 1.2);
    CHECK(p.dynamic_scale > 0);
    CHECK(p.cluster.core.insn_pJ[size_t(PowerClass::SimdDot)] > 0);
    CHECK(power_schema().size() == cfg.schema().size());
    config::Config c = cfg;
    CHECK_THROWS_WITH(c.apply_override("power.soc.l2.read_pJ=-1"), Catch::Contains("power.soc.l2.read_pJ"));
    CHECK_THROWS_WITH(c.apply_override("power.soc.l2.reed_pJ=1"), Catch::Contains("unknown key"));
}
