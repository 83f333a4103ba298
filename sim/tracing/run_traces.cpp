// PowerSeries -> Trace -> the run's five files.
#include "sim/tracing/run_traces.h"

#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>

#include <fmt/format.h>

#include "sim/trace/atomic_file.h"
#include "sim/trace/logger_csv_writer.h"
#include "sim/trace/power_channels.h"
#include "sim/trace/power_plot.h"
#include "sim/trace/rld_format.h"
#include "sim/trace/rld_writer.h"
#include "sim/trace/synthetic_trace.h"
#include "sim/trace/tidy_csv.h"

namespace gap8::trace {

namespace {

/// Largest |current| the high range stores: 1 nA steps in an int32.
constexpr double kHighRangeLimit_A = INT32_MAX * 1e-9;

/// Raw 10 nV value of a supply; the current is computed from this stored value, so that V x I read back
/// gives the window's energy to within the current's rounding alone.
int64_t raw_supply(double vdd_V, const char* domain) {
    if (!std::isfinite(vdd_V) || vdd_V <= 0 || vdd_V * 1e8 > INT32_MAX)
        throw TraceError(fmt::format("power series: {} supply {} V is not a voltage the logger stores (0 ... "
                                     "21.47 V)",
                                     domain, vdd_V));
    return std::llround(vdd_V * 1e8);
}

} // namespace

uint32_t run_block_size(uint32_t sample_rate_Hz, uint64_t samples) {
    uint32_t block = sample_rate_Hz; // 1 Hz update: any rate
    for (uint32_t update_Hz : {2u, 5u, 10u})
        if (sample_rate_Hz % update_Hz == 0) block = sample_rate_Hz / update_Hz;
    // A run shorter than one block is one block of its own samples: no padding to dilute its power.
    return samples > 0 && samples < block ? static_cast<uint32_t>(samples) : block;
}

std::string operating_point_text(const PowerSeries& s) {
    return fmt::format("FC {:g} MHz {:.2f} V, cluster {:g} MHz {:.2f} V", s.fc_mhz, s.fc_vdd_V, s.cl_mhz,
                       s.cl_vdd_V);
}

std::string comment_text(const std::string& s, bool in_list) {
    std::string out;
    for (size_t i = 0; i < s.size(); ++i) {
        unsigned char c = (unsigned char)s[i];
        if (s.compare(i, 2, "\u03b3") == 0) { // γ, as the network labels write the width multiplier
            out += "gamma";
            ++i;
        } else if (c >= 0x80) {
            out += '?';
            while (i + 1 < s.size() && ((unsigned char)s[i + 1] & 0xC0) == 0x80) // rest of a UTF-8 sequence
                ++i;
        } else if (c < 0x20 || c == 0x7F || c == ';' || (in_list && c == ',')) {
            out += '_';
        } else {
            out += (char)c;
        }
    }
    return out;
}

Trace power_series_trace(const PowerSeries& s) {
    size_t n = s.samples();
    if (n == 0) throw TraceError("power series: no samples");
    if (s.cl_J.size() != n)
        throw TraceError(fmt::format("power series: {} FC windows but {} cluster windows", n, s.cl_J.size()));
    for (auto [v, name] : {std::pair{&s.di1, "DI1"}, std::pair{&s.di2, "DI2"}})
        if (!v->empty() && v->size() != n)
            throw TraceError(fmt::format("power series: {} levels of {} for {} windows", v->size(), name, n));
    for (const Marker& m : s.layers)
        if (m.first_sample > m.end_sample || m.end_sample > n)
            throw TraceError(fmt::format("power series: layer '{}' spans samples {}..{} of {}", m.name,
                                         m.first_sample, m.end_sample, n));

    Trace t;
    t.info.sample_rate_Hz = s.sample_rate_Hz;
    uint64_t period_ps = t.info.sample_period_ps();
    if (s.run_end_ps && (s.run_end_ps <= (n - 1) * period_ps || s.run_end_ps > n * period_ps))
        throw TraceError(
            fmt::format("power series: the run's end {} ps is not in the last of {} windows of {} ps",
                        s.run_end_ps, n, period_ps));
    t.info.file_version = 4;
    t.info.sample_rate_Hz = s.sample_rate_Hz;
    t.info.block_size = run_block_size(s.sample_rate_Hz, s.samples());
    t.info.channels = sim_channels(4);
    t.info.mac = {0x02, 0x00, 0x00, 0x00, 0x8a, 0x08}; // as synthetic_trace: locally administered
    t.info.start_sec = 1767225600;                     // 2026-01-01T00:00:00Z, fixed for determinism
    std::string names;
    for (const std::string& name : s.layer_names)
        names.append(names.empty() ? "" : ",").append(comment_text(name, true));
    // run_end_ps: where the last window ends, so that a plot shows its power over its true length.
    // markers=toggle, then the samples that hold several layer-pad edges (a layer shorter than a sample).
    std::string end = s.run_end_ps ? fmt::format(" run_end_ps={};", s.run_end_ps) : "";
    std::string groups = edge_groups_field(s.layers, s.layer_names.size());
    t.info.comment = fmt::format("gap8sim run; {}; {}; run_samples={};{} layers={};markers=toggle{}",
                                 s.label.empty() ? "run" : comment_text(s.label), operating_point_text(s), n,
                                 end, names, groups.empty() ? "" : "," + groups);
    check_writable(t.info, "power series");
    t.markers = s.layers;

    const TraceInfo& info = t.info;
    int v1 = info.find("V1"), v2 = info.find("V2"), di1 = info.find("DI1"), di2 = info.find("DI2");
    int i1l = info.find("I1L"), i1h = info.find("I1H"), i2l = info.find("I2L"), i2h = info.find("I2H");
    int ok1 = info.find("I1L_valid"), ok2 = info.find("I2L_valid");
    int64_t fc_raw = raw_supply(s.fc_vdd_V, "FC"), cl_raw = raw_supply(s.cl_vdd_V, "cluster");
    double dt = info.sample_period_s();
    double fc_V = (double)fc_raw * 1e-8, cl_V = (double)cl_raw * 1e-8;
    auto current = [&](double energy_J, double vdd_V, const char* domain, size_t k) {
        double i_A = energy_J / (vdd_V * dt);
        if (!std::isfinite(energy_J) || std::fabs(i_A) >= kHighRangeLimit_A)
            throw TraceError(
                fmt::format("power series: window {}: {} energy {} J is {} A, beyond the logger's "
                            "high range (|I| < {:.4g} A)",
                            k, domain, energy_J, i_A, kHighRangeLimit_A));
        return i_A;
    };
    size_t width = info.channels.size();
    t.values.assign(n * width, 0);
    for (size_t k = 0; k < n; ++k) {
        int64_t* row = t.values.data() + k * width;
        row[v1] = fc_raw;
        row[v2] = cl_raw;
        row[di1] = s.di1.empty() ? 0 : s.di1[k] != 0;
        row[di2] = s.di2.empty() ? 0 : s.di2[k] != 0;
        encode_current(current(s.fc_J[k], fc_V, "FC", k), row[i1l], row[i1h], row[ok1]);
        encode_current(current(s.cl_J[k], cl_V, "cluster", k), row[i2l], row[i2h], row[ok2]);
    }
    return t;
}

void pad_to_full_blocks(Trace& t) {
    size_t rows = t.rows(), block = t.info.block_size, width = t.info.channels.size();
    if (rows == 0 || block == 0 || rows % block == 0) return;
    std::vector<int64_t> last(t.values.end() - (long)width, t.values.end());
    for (const char* ch : {"I1L", "I1H", "I2L", "I2H"})
        if (int k = t.info.find(ch); k >= 0) last[k] = 0;
    for (const char* ch : {"I1L_valid", "I2L_valid"})
        if (int k = t.info.find(ch); k >= 0) last[k] = 1; // 0 A is in the low range
    for (size_t r = rows % block; r < block; ++r)
        t.values.insert(t.values.end(), last.begin(), last.end());
}

StagedFiles stage_run_traces(const std::string& dir, const PowerSeries& series,
                             const std::string& report_json, const std::string& title) {
    namespace fs = std::filesystem;
    std::error_code ec;
    fs::create_directories(dir, ec);
    if (ec) throw TraceError(dir + ": cannot create the trace directory: " + ec.message());
    if (!fs::is_directory(dir, ec)) throw TraceError(dir + ": cannot write the trace files: not a directory");

    Trace files = power_series_trace(series);
    PlotOptions plot;
    plot.title = title.empty() ? series.label : title;
    plot.subtitle = operating_point_text(series) + fmt::format(", {} kSps", series.sample_rate_Hz / 1e3);
    plot.main_name = "simulated";
    // The figure shows the series' samples only, so it is drawn before the padding: one Trace in memory.
    const std::string svg = plot_svg(files, nullptr, plot);
    pad_to_full_blocks(files);

    std::string base = dir.empty() || dir.back() == '/' ? dir : dir + "/";
    StagedFiles set; // a failure below removes what was staged; an older set in DIR stays as it was
    auto write_rows = [&](RowSink&& sink) {
        for (size_t r = 0; r < files.rows(); ++r)
            sink.add_row(files.row(r));
        sink.finish();
    };
    auto write_text = [&](const std::string& name, const std::string& text) {
        AtomicFile f(set.stage(base + name));
        f.write(text);
        f.commit();
    };
    write_rows(RldWriter(set.stage(base + "power.rld"), files.info));
    write_rows(LoggerCsvWriter(set.stage(base + "power.csv"), files.info));
    write_rows(TidyCsvWriter(set.stage(base + "power_tidy.csv"), files.info));
    write_text("power.svg", svg);
    write_text("report.json", report_json);
    return set;
}

void write_run_traces(const std::string& dir, const PowerSeries& series, const std::string& report_json,
                      const std::string& title) {
    stage_run_traces(dir, series, report_json, title).publish();
}

} // namespace gap8::trace
