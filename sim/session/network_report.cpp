#include "sim/session/network_report.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "sim/session/run_config.h"
#include "sim/session/run_end.h"

namespace gap8::session {

namespace {

using json = nlohmann::ordered_json;

/// Columns as wide as their widest cell, one space apart; text columns left-aligned, numbers right-aligned.
class Table {
  public:
    struct Column {
        std::string header;
        bool left = false;
    };
    explicit Table(std::vector<Column> columns) : columns_(std::move(columns)) {}
    void row(std::vector<std::string> cells) { rows_.push_back(std::move(cells)); }

    std::string render() const {
        std::vector<size_t> width(columns_.size());
        for (size_t i = 0; i < columns_.size(); ++i)
            width[i] = columns_[i].header.size();
        for (const auto& r : rows_)
            for (size_t i = 0; i < r.size(); ++i)
                width[i] = std::max(width[i], r[i].size());
        std::string out;
        auto line = [&](auto cell) {
            std::string l;
            for (size_t i = 0; i < columns_.size(); ++i) {
                if (i) l += ' ';
                const std::string text = cell(i);
                l += columns_[i].left ? fmt::format("{:<{}}", text, width[i])
                                      : fmt::format("{:>{}}", text, width[i]);
            }
            out += l.substr(0, l.find_last_not_of(' ') + 1) + "\n";
        };
        line([&](size_t i) { return columns_[i].header; });
        for (const auto& r : rows_)
            line([&](size_t i) { return i < r.size() ? r[i] : std::string(); });
        return out;
    }

  private:
    std::vector<Column> columns_;
    std::vector<std::vector<std::string>> rows_;
};

double ratio(double a, double b) { return b == 0 ? 0.0 : a / b; }
double percent(double a, double b) { return 100.0 * ratio(a, b); }
double us(TimePs ps) { return static_cast<double>(ps) / 1e6; }
double ms(TimePs ps) { return static_cast<double>(ps) / 1e9; }
TimePs span(TimePs start, TimePs end) { return end > start ? end - start : 0; }
std::string mhz(double f) { return fmt::format("{} MHz", f); }

/// Average power over `ps` of an energy, mW (0 over no time).
double mw(double joules, TimePs ps) { return ps ? joules / (static_cast<double>(ps) * 1e-12) * 1e3 : 0.0; }
std::string mw_cell(double joules, TimePs ps) { return fmt::format("{:.2f}", mw(joules, ps)); }
std::string uj_cell(double joules) { return fmt::format("{:.3f}", joules * 1e6); }

/// Energy and average power of each domain and of both, as JSON.
json power_json(const power::DomainEnergy& e, TimePs ps) {
    return {{"fc_energy_J", e.fc_J},         {"cl_energy_J", e.cl_J},
            {"energy_J", e.total_J()},       {"fc_power_mW", mw(e.fc_J, ps)},
            {"cl_power_mW", mw(e.cl_J, ps)}, {"power_mW", mw(e.total_J(), ps)}};
}

/// "conv_Ho_parallel" for "pulp_nn_conv_Ho_parallel": the table's kernel column says pulp_nn_ once.
std::string short_kernel(const std::string& k) { return k.rfind("pulp_nn_", 0) == 0 ? k.substr(8) : k; }

/// The layer's im2col and matmul columns are only for layers that ran either code.
bool runs_matmul(const run::LayerStats& l) { return l.im2col_cycles || l.matmul_cycles; }

/// Sums of one frame's layers (the table's "all layers" row).
struct LayerSums {
    int64_t macs = 0;
    uint64_t cycles = 0, im2col = 0, matmul = 0, dma_in = 0, dma_out = 0, dma_wait = 0, l3 = 0, l3_wait = 0;
    uint64_t fc_awake = 0, fc_cycles = 0, soc_busy = 0;
    TimePs ps = 0;
    power::DomainEnergy energy;
    std::vector<run::CoreCycles> cores;
};

LayerSums sum_layers(const run::FrameResult& f) {
    LayerSums s;
    for (const run::LayerStats& l : f.layers) {
        s.macs += l.macs;
        s.cycles += l.cluster_cycles;
        s.ps += span(l.start_ps, l.end_ps);
        s.im2col += l.im2col_cycles;
        s.matmul += l.matmul_cycles;
        s.dma_in += l.dma_in_bytes;
        s.dma_out += l.dma_out_bytes;
        s.dma_wait += l.dma_wait_cycles;
        s.l3 += l.l3_bytes;
        s.l3_wait += l.l3_wait_cycles;
        s.fc_awake += l.fc_awake_cycles;
        s.fc_cycles += l.fc_cycles;
        s.soc_busy += l.soc_busy_cycles;
        s.energy += l.energy;
        if (s.cores.size() < l.cores.size()) s.cores.resize(l.cores.size());
        for (size_t c = 0; c < l.cores.size(); ++c) {
            s.cores[c].busy += l.cores[c].busy;
            s.cores[c].stall += l.cores[c].stall;
            s.cores[c].sleep += l.cores[c].sleep;
        }
    }
    return s;
}

std::string share(uint64_t part, uint64_t cycles, int cores) {
    return fmt::format("{:.1f}", percent(static_cast<double>(part), static_cast<double>(cycles) * cores));
}

std::string mac_per_cycle(int64_t macs, uint64_t cycles) {
    return macs ? fmt::format("{:.2f}", ratio(static_cast<double>(macs), static_cast<double>(cycles))) : "-";
}

std::string core_cell(const run::CoreCycles& c, uint64_t cycles) {
    const double n = static_cast<double>(cycles);
    return fmt::format("{:.0f}/{:.0f}/{:.0f}", percent(c.busy, n), percent(c.stall, n), percent(c.sleep, n));
}

int frame_cores(const run::NetworkRunResult& r) { return std::max(r.cores, 1); }

std::string outputs_text(const run::FrameResult& f) {
    return fmt::format(
        "steering {} raw x {} = {:.4f}; collision {} raw, probability sigmoid({} x {}) = {:.4f}",
        f.outputs[0], kNemoQuantum, steering(f.outputs[0]), f.outputs[1], f.outputs[1], kNemoQuantum,
        collision_probability(f.outputs[1]));
}

std::string frame_text(const run::NetworkRunResult& r, const run::FrameResult& f, bool synthetic) {
    const TimePs ps = span(f.start_ps, f.end_ps);
    const LayerSums s = sum_layers(f);
    const int peak = kPeakMacsPerCoreCycle * frame_cores(r);
    const double mpc = ratio(static_cast<double>(s.macs), static_cast<double>(f.cluster_cycles));
    std::string out = fmt::format("inference: {} cluster cycles, {:.4f} ms at {}, {:.1f} fps (the first "
                                  "layer's start marker to the last "
                                  "layer's end; FC {} cycles)\n",
                                  f.cluster_cycles, ms(ps), mhz(r.cl_clock.frequency_mhz_at(f.start_ps)),
                                  ratio(1e12, static_cast<double>(ps)), f.fc_cycles);
    out +=
        fmt::format("  {} MACs, {:.2f} MAC/cycle: {:.1f} % of the {} MAC/cycle peak ({} cores x {}-way int8 "
                    "dot products)\n",
                    s.macs, mpc, percent(mpc, peak), peak, frame_cores(r), kPeakMacsPerCoreCycle);
    out += fmt::format("  in the layers {} cycles, between them (bookkeeping, barriers) {}\n", s.cycles,
                       f.cluster_cycles > s.cycles ? f.cluster_cycles - s.cycles : 0);
    out += fmt::format(
        "  power: FC/SoC {:.2f} mW + cluster {:.2f} mW = {:.2f} mW average; energy {:.3f} uJ per "
        "inference (FC/SoC {:.3f} + cluster {:.3f}) at FC {} {:.2f} V, cluster {} {:.2f} V\n",
        mw(f.energy.fc_J, ps), mw(f.energy.cl_J, ps), mw(f.energy.total_J(), ps), f.energy.total_J() * 1e6,
        f.energy.fc_J * 1e6, f.energy.cl_J * 1e6, mhz(r.fc_clock.frequency_mhz_at(f.start_ps)), r.fc_vdd_v,
        mhz(r.cl_clock.frequency_mhz_at(f.start_ps)), r.cl_vdd_v);
    if (!f.energy_parts.empty()) {
        std::string parts;
        for (const auto& [what, e] : f.energy_parts)
            parts += fmt::format("{}{} {:.1f}", parts.empty() ? "" : ", ", what,
                                 percent(e.total_J(), f.energy.total_J()));
        out += "  energy by part, % of the inference's: " + parts + "\n";
    }
    if (r.net.family) {
        out += "outputs: " + outputs_text(f) + "\n";
    } else {
        const size_t shown = std::min<size_t>(f.output_values.size(), 16);
        out += fmt::format("outputs: the last layer's {} values{}: {}{}\n", f.output_values.size(),
                           r.net.layers.back().out_int32 && r.net.layers.back().op == net::Op::Linear
                               ? " (int32, before any host-side Sigmoid/LogSoftmax)"
                               : " (uint8)",
                           fmt::join(f.output_values.begin(), f.output_values.begin() + long(shown), " "),
                           shown < f.output_values.size() ? " ..." : "");
    }
    if (synthetic) out += "  (synthetic weights: the outputs have no meaning)\n";
    return out;
}

std::string frames_table(const run::NetworkRunResult& r) {
    // The family's two outputs as steering and collision; any other network's first output values.
    const bool family = r.net.family;
    std::vector<Table::Column> columns{{"frame", true}, {"cycles"}, {"time_ms"}, {"fps"}, {"MAC/cyc"}};
    if (family)
        columns.insert(columns.end(),
                       {{"steering_raw"}, {"collision_raw"}, {"steering"}, {"collision_prob"}});
    else
        columns.push_back({"outputs", true});
    columns.insert(columns.end(), {{"fc_mW"}, {"cl_mW"}, {"energy_uJ"}});
    Table t(columns);
    TimePs total_ps = 0;
    power::DomainEnergy total_energy;
    uint64_t total_cycles = 0;
    int64_t total_macs = 0;
    for (size_t i = 0; i < r.frames.size(); ++i) {
        const run::FrameResult& f = r.frames[i];
        const TimePs ps = span(f.start_ps, f.end_ps);
        const int64_t macs = sum_layers(f).macs;
        total_ps += ps;
        total_cycles += f.cluster_cycles;
        total_macs += macs;
        total_energy += f.energy;
        std::vector<std::string> row{fmt::format("{}", i + 1), fmt::format("{}", f.cluster_cycles),
                                     fmt::format("{:.4f}", ms(ps)),
                                     fmt::format("{:.1f}", ratio(1e12, static_cast<double>(ps))),
                                     mac_per_cycle(macs, f.cluster_cycles)};
        if (family) {
            row.insert(row.end(), {fmt::format("{}", f.outputs[0]), fmt::format("{}", f.outputs[1]),
                                   fmt::format("{:.4f}", steering(f.outputs[0])),
                                   fmt::format("{:.4f}", collision_probability(f.outputs[1]))});
        } else {
            const size_t shown = std::min<size_t>(f.output_values.size(), 4);
            row.push_back(fmt::format(
                "{}{}", fmt::join(f.output_values.begin(), f.output_values.begin() + long(shown), " "),
                shown < f.output_values.size() ? " ..." : ""));
        }
        row.insert(row.end(),
                   {mw_cell(f.energy.fc_J, ps), mw_cell(f.energy.cl_J, ps), uj_cell(f.energy.total_J())});
        t.row(row);
    }
    const double n = static_cast<double>(r.frames.size());
    std::vector<std::string> average{"average", fmt::format("{:.1f}", total_cycles / n),
                                     fmt::format("{:.4f}", ms(total_ps) / n),
                                     fmt::format("{:.1f}", ratio(1e12 * n, static_cast<double>(total_ps))),
                                     mac_per_cycle(total_macs, total_cycles)};
    average.insert(average.end(), family ? 4 : 1, "");
    average.insert(average.end(), {mw_cell(total_energy.fc_J, total_ps), mw_cell(total_energy.cl_J, total_ps),
                                   uj_cell(total_energy.total_J() / n)});
    t.row(average);
    return t.render();
}

/// The inference's energy by part: [{part, fc_energy_J, cl_energy_J}].
json parts_json(const run::FrameResult& f) {
    json out = json::array();
    for (const auto& [what, e] : f.energy_parts)
        out.push_back({{"part", what}, {"fc_energy_J", e.fc_J}, {"cl_energy_J", e.cl_J}});
    return out;
}

json mismatch_json(const run::Mismatch& m) {
    return {{"layer", m.layer},         {"name", m.name},        {"h", m.h}, {"w", m.w}, {"c", m.c},
            {"simulated", m.simulated}, {"expected", m.expected}};
}

json layer_json(const run::NetworkRunResult& r, const run::LayerStats& l) {
    const int cores = frame_cores(r);
    json cj = json::array();
    for (const run::CoreCycles& c : l.cores)
        cj.push_back({{"busy", c.busy}, {"stall", c.stall}, {"sleep", c.sleep}});
    const double core_cycles = static_cast<double>(l.cluster_cycles) * cores;
    return {{"index", l.index},
            {"name", l.name},
            {"dory_name", l.dory_name},
            {"kernel", l.kernel},
            {"tiles", l.tiles},
            {"macs", l.macs},
            {"start_ps", l.start_ps},
            {"end_ps", l.end_ps},
            {"time_us", us(span(l.start_ps, l.end_ps))},
            {"cluster_cycles", l.cluster_cycles},
            {"fc_cycles", l.fc_cycles},
            {"fc_awake_cycles", l.fc_awake_cycles},
            {"mac_per_cycle", ratio(static_cast<double>(l.macs), static_cast<double>(l.cluster_cycles))},
            {"im2col_cycles", l.im2col_cycles},
            {"matmul_cycles", l.matmul_cycles},
            {"im2col_share", ratio(static_cast<double>(l.im2col_cycles), core_cycles)},
            {"matmul_share", ratio(static_cast<double>(l.matmul_cycles), core_cycles)},
            {"dma_in_bytes", l.dma_in_bytes},
            {"dma_out_bytes", l.dma_out_bytes},
            {"dma_wait_cycles", l.dma_wait_cycles},
            {"l3_bytes", l.l3_bytes},
            {"l3_wait_cycles", l.l3_wait_cycles},
            {"soc_busy_cycles", l.soc_busy_cycles},
            {"dma_queue_wait_cycles", l.dma_queue_wait_cycles},
            {"power", power_json(l.energy, span(l.start_ps, l.end_ps))},
            {"cores", cj}};
}

/// What a deployment style does, for the header line.
const char* deploy_style_summary(deploy::DeployStyle style) {
    return style == deploy::DeployStyle::DoryGap8
               ? "upstream DORY for GAP8 boards: cluster opened per inference, fork and L1 per layer, "
                 "blocking L3 reads and DMA"
               : "the PULP-Dronet v3 fork: one fork per inference, L3 and tile prefetch";
}

} // namespace

double steering(int32_t raw) { return raw * kNemoQuantum; }

double collision_probability(int32_t raw) { return 1.0 / (1.0 + std::exp(-raw * kNemoQuantum)); }

std::string layer_tables_text(const run::NetworkRunResult& r, const run::FrameResult& f) {
    const int cores = frame_cores(r);
    Table t({{"#"},        {"layer", true}, {"dory", true}, {"kernel", true}, {"tiles"},
             {"MACs"},     {"cycles"},      {"time_us"},    {"MAC/cyc"},      {"im2col%"},
             {"matmul%"},  {"dma_in"},      {"dma_out"},    {"dma_wait"},     {"soc%"},
             {"l3_bytes"}, {"l3_wait"},     {"fc_mW"},      {"cl_mW"},        {"energy_uJ"}});
    for (const run::LayerStats& l : f.layers) {
        const TimePs ps = span(l.start_ps, l.end_ps);
        const bool mm = runs_matmul(l);
        t.row({fmt::format("{}", l.index),
               l.name,
               l.dory_name,
               short_kernel(l.kernel),
               fmt::format("{}", l.tiles),
               fmt::format("{}", l.macs),
               fmt::format("{}", l.cluster_cycles),
               fmt::format("{:.2f}", us(span(l.start_ps, l.end_ps))),
               mac_per_cycle(l.macs, l.cluster_cycles),
               mm ? share(l.im2col_cycles, l.cluster_cycles, cores) : "-",
               mm ? share(l.matmul_cycles, l.cluster_cycles, cores) : "-",
               fmt::format("{}", l.dma_in_bytes),
               fmt::format("{}", l.dma_out_bytes),
               fmt::format("{}", l.dma_wait_cycles),
               share(l.soc_busy_cycles, l.fc_cycles, 1),
               fmt::format("{}", l.l3_bytes),
               fmt::format("{}", l.l3_wait_cycles),
               mw_cell(l.energy.fc_J, ps),
               mw_cell(l.energy.cl_J, ps),
               uj_cell(l.energy.total_J())});
    }
    const LayerSums s = sum_layers(f);
    t.row({"",
           "all layers",
           "",
           "",
           "",
           fmt::format("{}", s.macs),
           fmt::format("{}", s.cycles),
           fmt::format("{:.2f}", us(s.ps)),
           mac_per_cycle(s.macs, s.cycles),
           share(s.im2col, s.cycles, cores),
           share(s.matmul, s.cycles, cores),
           fmt::format("{}", s.dma_in),
           fmt::format("{}", s.dma_out),
           fmt::format("{}", s.dma_wait),
           share(s.soc_busy, s.fc_cycles, 1),
           fmt::format("{}", s.l3),
           fmt::format("{}", s.l3_wait),
           mw_cell(s.energy.fc_J, s.ps),
           mw_cell(s.energy.cl_J, s.ps),
           uj_cell(s.energy.total_J())});

    std::vector<Table::Column> core_columns = {{"#"}, {"layer", true}, {"fc_awake"}};
    for (int c = 0; c < cores; ++c)
        core_columns.push_back({fmt::format("core{}", c)});
    Table ct(core_columns);
    auto core_row = [&](std::vector<std::string> cells, const std::vector<run::CoreCycles>& cc,
                        uint64_t cycles) {
        for (int c = 0; c < cores; ++c)
            cells.push_back(c < static_cast<int>(cc.size()) ? core_cell(cc[c], cycles) : "-");
        ct.row(std::move(cells));
    };
    for (const run::LayerStats& l : f.layers)
        core_row({fmt::format("{}", l.index), l.name, fmt::format("{}", l.fc_awake_cycles)}, l.cores,
                 l.cluster_cycles);
    core_row({"", "all layers", fmt::format("{}", s.fc_awake)}, s.cores, s.cycles);

    return fmt::format(
               "per layer (columns: gap8sim run --help): cycles and time_us between the layer's two "
               "markers;\n"
               "im2col% and matmul% of cycles x {} cores; dma_wait in core-cycles of all cores; soc%: SoC "
               "cycles "
               "the\ncluster's SoC bridge was busy, of the layer's FC cycles; l3_wait in core 0's cycles;\n"
               "fc_mW, cl_mW: average power of the FC/SoC and the cluster domain; energy_uJ: both domains\n",
               cores) +
           t.render() +
           "\nper core: busy/stall/sleep, % of the layer's cycles; fc_awake = FC cycles not asleep (serving "
           "L3 "
           "requests)\n" +
           ct.render();
}

std::string check_line(const run::NetworkRunResult& r, run::Check check, const std::string& expected_dir) {
    if (check == run::Check::None) return {};
    const std::string what = fmt::format("check {}: ", check_name(check));
    const bool dory = check == run::Check::Expected;
    if (r.mismatch) {
        const run::Mismatch& m = *r.mismatch;
        const std::string where = m.layer < 0 ? fmt::format("the outputs ({})", m.name)
                                              : fmt::format("layer {} {}", m.layer, m.name);
        return what +
               fmt::format("MISMATCH in {}: first differing element (h {}, w {}, c {}) is {} on the "
                           "simulated GAP8, {} gives {}",
                           where, m.h, m.w, m.c, m.simulated,
                           dory ? fmt::format("{}/out_layer{}.txt", expected_dir, m.layer) : "ref::infer",
                           m.expected);
    }
    if (!r.checked) return what + "not done (the run ended early)";
    if (dory) return what + "every layer matches " + expected_dir;
    return what + (check == run::Check::Outputs ? "the two outputs match ref::infer"
                                                : "every layer's output matches ref::infer");
}

std::string network_report_text(const run::NetworkRunResult& r, const ReportOptions& o) {
    std::string out =
        fmt::format("network  {}: {} layers, {} MACs\n", r.net.id, r.net.layers.size(), r.net.total_macs());
    out += fmt::format("params   {}\n", r.params_source);
    out += fmt::format("input    {}\n", r.input_name);
    out += fmt::format("tiles    {}, L1 budget {}\n", tiles_name(r.tiles),
                       r.l1_budget_bytes ? fmt::format("{} B", r.l1_budget_bytes) : "L1 minus the stacks");
    out += fmt::format("deploy   {} ({}{})\n", deploy::deploy_style_name(r.deploy),
                       deploy_style_summary(r.deploy), r.deploy_defaulted ? "; the network's default" : "");
    out += fmt::format("clocks   FC {}, cluster {}; {} cluster cores\n", mhz(r.fc_clock.frequency_mhz_at(0)),
                       mhz(r.cl_clock.frequency_mhz_at(0)), r.cores);
    out += fmt::format("supply   FC {:.2f} V, cluster {:.2f} V\n", r.fc_vdd_v, r.cl_vdd_v);
    if (!r.frames.empty()) {
        const bool several = r.frames.size() > 1;
        out += "\n";
        if (several)
            out += fmt::format("frame 1 of {} (every frame's layers are in --json)\n", r.frames.size());
        out += layer_tables_text(r, r.frames.front());
        out += "\n";
        if (several) out += frames_table(r) + fmt::format("frame 1 in detail:\n");
        out += frame_text(r, r.frames.front(), o.synthetic_params);
    }
    out += fmt::format("outside the inference: set-up (boot, network set-up) {:.3f} us, offload (the first "
                       "offload to the first layer's start marker) {:.3f} us\n",
                       us(r.setup_ps), us(r.offload_ps));
    out += fmt::format("whole run: {:.4f} ms, {} FC cycles, {} instructions, ended: {}\n", ms(r.end_ps),
                       r.fc_cycles_total, r.instructions, end_name(r.sim.end));
    out += fmt::format("whole run power: FC/SoC {:.2f} mW + cluster {:.2f} mW = {:.2f} mW average, {:.3f} uJ "
                       "(leakage: FC/SoC {:.3f} mW, cluster {:.3f} mW while powered)\n",
                       mw(r.energy.fc_J, r.end_ps), mw(r.energy.cl_J, r.end_ps),
                       mw(r.energy.total_J(), r.end_ps), r.energy.total_J() * 1e6, r.fc_leakage_W * 1e3,
                       r.cl_leakage_W * 1e3);
    if (const std::string c = check_line(r, o.check, o.expected_dir); !c.empty()) out += c + "\n";
    return out;
}

json network_report_json(const run::NetworkRunResult& r, const ReportOptions& o) {
    json j;
    const bool model = !r.model_file.empty();
    const bool family = r.net.family;
    j["network"] = {{"id", r.net.id},
                    {"model", model ? json(r.model_file) : json(nullptr)},
                    {"block", family ? json(net::block_name(r.net.variant.block)) : json(nullptr)},
                    {"gamma", family ? json(r.net.variant.gamma) : json(nullptr)},
                    {"bypass", family ? json(r.net.variant.bypass) : json(nullptr)},
                    {"layers", r.net.layers.size()},
                    {"macs", r.net.total_macs()}};
    j["params"] = r.params_source;
    j["synthetic_params"] = o.synthetic_params;
    j["input"] = r.input_name;
    j["tiles"] = tiles_name(r.tiles);
    j["deploy"] = {{"style", deploy::deploy_style_name(r.deploy)}, {"default", r.deploy_defaulted}};
    j["l1_budget_bytes"] = r.l1_budget_bytes;
    j["cores"] = r.cores;
    // The clocks the run started at (the domains'; a frame's text names the clocks it started at).
    j["fc_mhz"] = r.fc_clock.frequency_mhz_at(0);
    j["cl_mhz"] = r.cl_clock.frequency_mhz_at(0);
    j["vdd_v"] = {{"fc", r.fc_vdd_v}, {"cluster", r.cl_vdd_v}};
    j["quantum"] = kNemoQuantum;
    j["peak_mac_per_cycle"] = kPeakMacsPerCoreCycle * frame_cores(r);
    j["setup_ps"] = r.setup_ps;
    j["offload_ps"] = r.offload_ps;
    j["end_ps"] = r.end_ps;
    j["fc_cycles_total"] = r.fc_cycles_total;
    j["instructions"] = r.instructions;
    j["end"] = end_name(r.sim.end);
    j["status"] = o.status;
    json frames = json::array();
    TimePs total_ps = 0;
    uint64_t total_cycles = 0;
    for (const run::FrameResult& f : r.frames) {
        const TimePs ps = span(f.start_ps, f.end_ps);
        const LayerSums s = sum_layers(f);
        total_ps += ps;
        total_cycles += f.cluster_cycles;
        json layers = json::array();
        for (const run::LayerStats& l : f.layers)
            layers.push_back(layer_json(r, l));
        frames.push_back(
            {{"start_ps", f.start_ps},
             {"end_ps", f.end_ps},
             {"time_ms", ms(ps)},
             {"fps", ratio(1e12, static_cast<double>(ps))},
             {"cluster_cycles", f.cluster_cycles},
             {"fc_cycles", f.fc_cycles},
             {"layer_cycles", s.cycles},
             {"macs", s.macs},
             {"mac_per_cycle", ratio(static_cast<double>(s.macs), static_cast<double>(f.cluster_cycles))},
             {"power", power_json(f.energy, ps)},
             {"energy_parts", parts_json(f)},
             {"outputs", !family ? json{{"values", f.output_values}}
                                 : json{{"steering_raw", f.outputs[0]},
                                        {"collision_raw", f.outputs[1]},
                                        {"steering", steering(f.outputs[0])},
                                        {"collision_probability", collision_probability(f.outputs[1])},
                                        {"values", f.output_values}}},
             {"layers", layers}});
    }
    j["frames"] = frames;
    if (!r.frames.empty()) {
        const double n = static_cast<double>(r.frames.size());
        power::DomainEnergy e;
        for (const run::FrameResult& f : r.frames)
            e += f.energy;
        json p = power_json(e, total_ps);
        for (const char* k : {"fc_energy_J", "cl_energy_J", "energy_J"})
            p[k] = p[k].get<double>() / n; // per inference
        j["average"] = {{"cluster_cycles", total_cycles / n},
                        {"time_ms", ms(total_ps) / n},
                        {"fps", ratio(1e12 * n, static_cast<double>(total_ps))},
                        {"power", p}};
    } else {
        j["average"] = nullptr;
    }
    json check = {{"kind", check_name(o.check)}};
    check["result"] = o.check == run::Check::None ? "none"
                      : r.mismatch                ? "mismatch"
                      : r.checked                 ? "match"
                                                  : "not_done";
    check["mismatch"] = r.mismatch ? mismatch_json(*r.mismatch) : json(nullptr);
    j["check"] = check;
    json whole = power_json(r.energy, r.end_ps);
    whole["fc_leakage_mW"] = r.fc_leakage_W * 1e3;
    whole["cl_leakage_mW"] = r.cl_leakage_W * 1e3;
    j["power"] = whole;
    return j;
}

} // namespace gap8::session
