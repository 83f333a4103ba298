#include "sim/power/power_config.h"

#include <functional>
#include <string>
#include <vector>

#include <algorithm>

#include <fmt/format.h>

#include "sim/power/power_model.h"

namespace gap8::embedded {
extern const char* const power_default_yaml; // cmake/EmbedFile.cmake
} // namespace gap8::embedded

namespace gap8::power {

namespace {

using Field = std::function<double&(PowerParams&)>;

/// One key: every power key is a non-negative number.
struct Decl {
    std::string path, unit, meaning;
    double min = 0, max = 0;
    Field field;
};

constexpr double k_max_pJ = 1e6; // far beyond any per-event energy of a 55 nm SoC (nJ per event)
constexpr double k_max_uW = 1e6; // 1 W of leakage per component: far beyond GAP8's whole budget

class Decls {
  public:
    void pj(std::string path, Field f, std::string meaning) {
        add(std::move(path), "pJ", 0, k_max_pJ, std::move(f), std::move(meaning));
    }
    void uw(std::string path, Field f, std::string meaning) {
        add(std::move(path), "uW", 0, k_max_uW, std::move(f), std::move(meaning));
    }
    void add(std::string path, std::string unit, double min, double max, Field f, std::string meaning) {
        decls_.push_back({std::move(path), std::move(unit), std::move(meaning), min, max, std::move(f)});
    }
    std::vector<Decl> take() { return std::move(decls_); }

  private:
    std::vector<Decl> decls_;
};

void core_keys(Decls& d, const std::string& prefix, const std::function<CorePowerParams&(PowerParams&)>& core,
               const std::string& who) {
    for (std::size_t c = 0; c < kPowerClasses; ++c) {
        const char* name = power_class_name(static_cast<PowerClass>(c));
        d.pj(
            prefix + ".insn_pJ." + name, [core, c](PowerParams& p) -> double& { return core(p).insn_pJ[c]; },
            fmt::format("{}: energy of one {} instruction (icache fetch included)", who, name));
    }
    d.pj(
        prefix + ".clock_pJ_per_cycle.running",
        [core](PowerParams& p) -> double& { return core(p).running_pJ_per_cycle; },
        who + ": clock tree, per cycle issuing an instruction");
    d.pj(
        prefix + ".clock_pJ_per_cycle.stalled",
        [core](PowerParams& p) -> double& { return core(p).stalled_pJ_per_cycle; },
        who + ": clock tree, per stalled cycle");
    d.pj(
        prefix + ".clock_pJ_per_cycle.gated",
        [core](PowerParams& p) -> double& { return core(p).gated_pJ_per_cycle; },
        who + ": clock tree, per clock-gated cycle (asleep, not started)");
}

std::vector<Decl> make_decls() {
    Decls d;
    using P = PowerParams;
    d.add(
        "power.reference_vdd_v", "V", 0.5, 1.5, [](P& p) -> double& { return p.reference_vdd_v; },
        "supply at which the energies and leakages below are given");
    d.add(
        "power.calibration.dynamic_scale", "-", 1e-3, 1e3, [](P& p) -> double& { return p.dynamic_scale; },
        "the one fitted number: multiplies every dynamic energy (README)");
    d.add(
        "power.leakage.volts_per_decade", "V", 0.05, 10,
        [](P& p) -> double& { return p.leakage_volts_per_decade; },
        "leakage current rises tenfold per this rise of VDD");
    // SoC / FC domain.
    d.uw(
        "power.soc.leakage_uW.fc_core", [](P& p) -> double& { return p.soc.fc_core_leakage_uW; },
        "FC core leakage");
    d.uw(
        "power.soc.leakage_uW.fc_tcdm", [](P& p) -> double& { return p.soc.fc_tcdm_leakage_uW; },
        "FC TCDM leakage");
    d.uw(
        "power.soc.leakage_uW.l2", [](P& p) -> double& { return p.soc.l2_leakage_uW; }, "L2 leakage");
    d.uw(
        "power.soc.leakage_uW.rom", [](P& p) -> double& { return p.soc.rom_leakage_uW; }, "boot ROM leakage");
    d.uw(
        "power.soc.leakage_uW.udma", [](P& p) -> double& { return p.soc.udma_leakage_uW; },
        "uDMA and its HyperBus interface leakage");
    d.uw(
        "power.soc.leakage_uW.periph", [](P& p) -> double& { return p.soc.periph_leakage_uW; },
        "APB peripherals, FLLs, PMU leakage");
    core_keys(
        d, "power.soc.fc_core", [](P& p) -> CorePowerParams& { return p.soc.fc_core; }, "FC");
    d.pj(
        "power.soc.fc_tcdm.read_pJ", [](P& p) -> double& { return p.soc.fc_tcdm_read_pJ; },
        "FC TCDM, per 32-bit read");
    d.pj(
        "power.soc.fc_tcdm.write_pJ", [](P& p) -> double& { return p.soc.fc_tcdm_write_pJ; },
        "FC TCDM, per 32-bit write");
    d.pj(
        "power.soc.l2.read_pJ", [](P& p) -> double& { return p.soc.l2_read_pJ; },
        "L2, per 32-bit word read (cores, cluster DMA, uDMA, icache refills)");
    d.pj(
        "power.soc.l2.write_pJ", [](P& p) -> double& { return p.soc.l2_write_pJ; },
        "L2, per 32-bit word written");
    d.pj(
        "power.soc.fc_icache.refill_pJ", [](P& p) -> double& { return p.soc.fc_icache_refill_pJ; },
        "FC icache, per line refilled (the L2 reads counted apart)");
    d.pj(
        "power.soc.udma.byte_pJ", [](P& p) -> double& { return p.soc.udma_byte_pJ; },
        "uDMA + HyperBus interface and pads, per byte moved");
    d.pj(
        "power.soc.background_pJ_per_cycle", [](P& p) -> double& { return p.soc.background_pJ_per_cycle; },
        "SoC interconnect, clock tree and peripherals, per SoC cycle");
    // Cluster domain.
    d.uw(
        "power.cluster.leakage_uW.core", [](P& p) -> double& { return p.cluster.core_leakage_uW; },
        "leakage of each of the 8 cores");
    d.uw(
        "power.cluster.leakage_uW.tcdm_bank", [](P& p) -> double& { return p.cluster.tcdm_bank_leakage_uW; },
        "leakage of each TCDM bank");
    d.uw(
        "power.cluster.leakage_uW.icache", [](P& p) -> double& { return p.cluster.icache_leakage_uW; },
        "shared icache leakage");
    d.uw(
        "power.cluster.leakage_uW.dma", [](P& p) -> double& { return p.cluster.dma_leakage_uW; },
        "cluster DMA leakage");
    d.uw(
        "power.cluster.leakage_uW.event_unit",
        [](P& p) -> double& { return p.cluster.event_unit_leakage_uW; }, "event unit leakage");
    d.uw(
        "power.cluster.leakage_uW.interconnect",
        [](P& p) -> double& { return p.cluster.interconnect_leakage_uW; },
        "interconnect and peripherals leakage");
    core_keys(
        d, "power.cluster.core", [](P& p) -> CorePowerParams& { return p.cluster.core; }, "cluster core");
    d.pj(
        "power.cluster.tcdm.read_pJ", [](P& p) -> double& { return p.cluster.tcdm_read_pJ; },
        "TCDM, per bank read (cores and DMA)");
    d.pj(
        "power.cluster.tcdm.write_pJ", [](P& p) -> double& { return p.cluster.tcdm_write_pJ; },
        "TCDM, per bank write (cores and DMA)");
    d.pj(
        "power.cluster.icache.refill_pJ", [](P& p) -> double& { return p.cluster.icache_refill_pJ; },
        "shared icache, per line refilled (the L2 reads counted apart)");
    d.pj(
        "power.cluster.dma.byte_pJ", [](P& p) -> double& { return p.cluster.dma_byte_pJ; },
        "cluster DMA engine and its interconnect, per byte moved");
    d.pj(
        "power.cluster.event_unit.wakeup_pJ", [](P& p) -> double& { return p.cluster.event_unit_wakeup_pJ; },
        "event unit, per core wake-up");
    d.pj(
        "power.cluster.background_pJ_per_cycle",
        [](P& p) -> double& { return p.cluster.background_pJ_per_cycle; },
        "interconnect and shared clock tree, per cluster cycle while powered");
    return d.take();
}

const std::vector<Decl>& decls() {
    static const std::vector<Decl> all = make_decls();
    return all;
}

} // namespace

std::span<const config::Param> power_schema() {
    static const std::vector<config::Param> params = [] {
        static std::vector<std::string> docs;
        for (const Decl& d : decls())
            docs.push_back(fmt::format("{}, {}", d.meaning, d.unit));
        std::vector<config::Param> out;
        for (std::size_t i = 0; i < decls().size(); ++i)
            out.push_back({.path = decls()[i].path,
                           .type = config::Type::Double,
                           .min = decls()[i].min,
                           .max = decls()[i].max,
                           .doc = docs[i]});
        return out;
    }();
    return params;
}

config::Config default_power_config() {
    // Parsed once per process (the run command reads it for its options and for the model); callers get
    // copies.
    static const config::Config parsed =
        config::Config::parse(embedded::power_default_yaml, k_default_power_source, power_schema());
    return parsed;
}

PowerParams load_power_params(const config::Config& cfg) {
    PowerParams p;
    for (const Decl& d : decls())
        d.field(p) = cfg.get_double(d.path);
    return p;
}

const PowerParams& default_power_params() {
    static const PowerParams p = load_power_params(default_power_config());
    return p;
}

namespace {

/// The dearest instruction and the dearest clock state of one core, pJ per cycle.
double core_peak_pJ(const CorePowerParams& c) {
    return *std::max_element(c.insn_pJ.begin(), c.insn_pJ.end()) +
           std::max({c.running_pJ_per_cycle, c.stalled_pJ_per_cycle, c.gated_pJ_per_cycle});
}

} // namespace

PowerSum power_sum(const PowerParams& p, const PowerSumPoint& at) {
    const SocPowerParams& soc = p.soc;
    const ClusterPowerParams& cl = p.cluster;
    const double vref = p.reference_vdd_v, vpd = p.leakage_volts_per_decade;
    const double fc_pJ = core_peak_pJ(soc.fc_core) + std::max(soc.fc_tcdm_read_pJ, soc.fc_tcdm_write_pJ) +
                         std::max(soc.l2_read_pJ, soc.l2_write_pJ) + soc.fc_icache_refill_pJ +
                         soc.udma_byte_pJ + soc.background_pJ_per_cycle;
    const double cl_pJ = at.cluster_cores * (core_peak_pJ(cl.core) + cl.event_unit_wakeup_pJ) +
                         at.tcdm_banks * std::max(cl.tcdm_read_pJ, cl.tcdm_write_pJ) + cl.icache_refill_pJ +
                         cl.dma_byte_pJ + cl.background_pJ_per_cycle;
    // pJ per cycle x MHz = uW; x 1e-3 = mW.
    auto dynamic_mW = [&](double pJ, double mhz, double vdd) {
        return pJ * mhz * 1e-3 * p.dynamic_scale * (vdd / vref) * (vdd / vref);
    };
    PowerSum s;
    s.fc_leakage_mW = leakage_at(soc.leakage_uW() * 1e-6, at.fc_vdd_v, vref, vpd) * 1e3;
    s.cl_leakage_mW =
        leakage_at(cl.leakage_uW(at.cluster_cores, at.tcdm_banks) * 1e-6, at.cl_vdd_v, vref, vpd) * 1e3;
    s.fc_dynamic_mW = dynamic_mW(fc_pJ, at.fc_mhz, at.fc_vdd_v);
    s.cl_dynamic_mW = dynamic_mW(cl_pJ, at.cl_mhz, at.cl_vdd_v);
    return s;
}

std::vector<std::string> power_sum_warnings(const PowerParams& p, const PowerSumPoint& at) {
    const PowerSum s = power_sum(p, at);
    if (!(s.total_mW() > k_power_sum_warn_mW)) return {};
    return {fmt::format(
        "the power keys add up to {:.3g} mW at FC {} MHz {:.2f} V, cluster {} MHz {:.2f} V (leakage: FC/SoC "
        "{:.3g} mW, cluster {:.3g} mW; dynamic, every core's dearest instruction each cycle: FC/SoC {:.3g} "
        "mW, "
        "cluster {:.3g} mW), more than {:.0f} mW, 100 x GAP8's {:.0f} mW vendor peak: each key is in its "
        "range, "
        "but together they describe no GAP8 (check power.reference_vdd_v, power.leakage.volts_per_decade, "
        "power.calibration.dynamic_scale and the largest energies and leakages)",
        s.total_mW(), at.fc_mhz, at.fc_vdd_v, at.cl_mhz, at.cl_vdd_v, s.fc_leakage_mW, s.cl_leakage_mW,
        s.fc_dynamic_mW, s.cl_dynamic_mW, k_power_sum_warn_mW, k_vendor_peak_mW)};
}

} // namespace gap8::power
