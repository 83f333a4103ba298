// gap8sim trace compare MEASURED SIMULATED: a measured power trace against a simulated one (traces/README.md,
// "trace compare"): offset, gain, missing DI1 edges, per-layer durations and energies, an overlay plot.
#include <cmath>
#include <iostream>

#include <boost/program_options.hpp>
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "sim/cli/commands.h"
#include "sim/cli/diagnostics.h"
#include "sim/cli/figure_options.h"
#include "sim/cli/parse_options.h"
#include "sim/trace/atomic_file.h"
#include "sim/trace/compare_plot.h"
#include "sim/trace/trace_compare.h"
#include "sim/trace/trace_file.h"

namespace po = boost::program_options;
using nlohmann::ordered_json;

namespace gap8::cli {

namespace {

ordered_json number(std::optional<double> v) {
    return v && std::isfinite(*v) ? ordered_json(*v) : ordered_json(nullptr);
}

ordered_json layer_json(const trace::LayerComparison& row, const std::vector<std::string>& domains) {
    ordered_json j;
    if (row.name != "total") j["name"] = row.name, j["sim_layers"] = row.sim_layers;
    if (row.name != "total") j["sim_start_s"] = row.sim_start_s, j["meas_start_s"] = row.meas_start_s;
    j["sim_duration_s"] = row.sim_duration_s;
    j["meas_duration_s"] = number(row.meas_duration_s);
    j["duration_diff_pct"] = number(
        row.meas_duration_s ? trace::diff_pct(row.sim_duration_s, *row.meas_duration_s) : std::nullopt);
    j["sim_energy_J"] = row.sim_energy_J;
    j["meas_energy_J"] = row.meas_energy_J;
    j["energy_diff_pct"] = number(trace::diff_pct(row.sim_energy_J, row.meas_energy_J));
    ordered_json per = ordered_json::object();
    for (size_t d = 0; d < domains.size(); ++d)
        per[domains[d]] = {
            {"sim_energy_J", row.sim_domain_J[d]},
            {"meas_energy_J", row.meas_domain_J[d]},
            {"energy_diff_pct", number(trace::diff_pct(row.sim_domain_J[d], row.meas_domain_J[d]))}};
    j["domains"] = per;
    if (row.meas_energy_sd_J) {
        j["meas_duration_sd_s"] = number(row.meas_duration_sd_s);
        j["meas_energy_sd_J"] = *row.meas_energy_sd_J;
        ordered_json frames = ordered_json::array();
        for (const auto& f : row.frames)
            frames.push_back(
                {{"frame", f.frame},
                 {"meas_start_s", f.meas_start_s},
                 {"meas_duration_s", row.meas_duration_s ? ordered_json(f.meas_duration_s) : nullptr},
                 {"meas_energy_J", f.meas_energy_J}});
        j["frames"] = frames;
    }
    return j;
}

ordered_json result_json(const trace::CompareResult& r, const std::string& meas, const std::string& sim) {
    ordered_json j;
    j["measured"] = meas;
    j["simulated"] = sim;
    j["method"] = r.method;
    j["quantity"] = r.power ? "power" : "current";
    j["energy_unit"] = r.power ? "J" : "C";
    j["domains"] = r.domains;
    j["markers"] = {{"simulated", r.sim_markers}, {"measured", r.meas_markers}};
    j["frames"] = {{"simulated", r.sim_frames}, {"measured", r.meas_frames}};
    ordered_json comparisons = ordered_json::array();
    for (const auto& f : r.comparisons)
        comparisons.push_back({{"frame", f.frame},
                               {"offset_s", f.offset_s},
                               {"gain", number(f.gain)},
                               {"meas_span_start_s", f.meas_span_start_s},
                               {"meas_span_end_s", f.meas_span_end_s},
                               {"paired_edges", f.paired_edges},
                               {"missing_edges", f.missing_edges}});
    j["comparisons"] = comparisons;
    j["offset_s"] = r.offset_s;
    j["offset_estimate"] = r.offset_estimate;
    j["gain"] = number(r.gain);
    j["power_ratio"] = number(r.power_ratio);
    ordered_json gains = ordered_json::object();
    for (size_t d = 0; d < r.domains.size(); ++d)
        gains[r.domains[d]] = number(r.domain_gain[d]);
    j["gain_by_domain"] = gains;
    j["span"] = {{"sim_start_s", r.sim_span_start_s},   {"sim_end_s", r.sim_span_end_s},
                 {"meas_start_s", r.meas_span_start_s}, {"meas_end_s", r.meas_span_end_s},
                 {"sim_energy_J", r.sim_span_J},        {"meas_energy_J", r.meas_span_J}};
    j["edges"] = {{"simulated", r.sim_edges},
                  {"measured", r.meas_edges},
                  {"paired", r.matched_edges},
                  {"extra", r.extra_edges}};
    ordered_json missing = ordered_json::array();
    auto name_or_null = [](int i, const std::string& n) {
        return i >= 0 ? ordered_json(n) : ordered_json(nullptr);
    };
    auto index_or_null = [](int i) { return i >= 0 ? ordered_json(i) : ordered_json(nullptr); };
    for (const auto& e : r.missing_edges)
        missing.push_back({{"edge", e.edge},
                           {"comparison", e.frame},
                           {"sim_time_s", e.sim_time_s},
                           {"expected_meas_time_s", e.expected_meas_time_s},
                           {"end_of", name_or_null(e.ends, e.ends_name)},
                           {"end_of_layer", index_or_null(e.ends)},
                           {"start_of", name_or_null(e.starts, e.starts_name)},
                           {"start_of_layer", index_or_null(e.starts)}});
    j["missing_edges"] = missing;
    ordered_json unresolved = ordered_json::array();
    for (const auto& u : r.unresolved)
        unresolved.push_back({{"layer", u.layer}, {"name", u.name}, {"reason", u.reason}});
    j["unresolved_layers"] = unresolved;
    ordered_json layers = ordered_json::array();
    for (const auto& row : r.layers)
        layers.push_back(layer_json(row, r.domains));
    j["layers"] = layers;
    j["totals"] = layer_json(r.totals, r.domains);
    j["notes"] = r.notes;
    j["warnings"] = r.warnings;
    if (r.xcorr)
        j["xcorr"] = {{"correlation", r.xcorr->correlation},   {"coarse_step_s", r.xcorr->coarse_step_s},
                      {"final_step_s", r.xcorr->final_step_s}, {"stages", r.xcorr->stages},
                      {"evaluations", r.xcorr->evaluations},   {"sample_pairs", r.xcorr->sample_pairs}};
    return j;
}

std::string pct_text(std::optional<double> v) { return v ? fmt::format("{:+.2f}", *v) : "-"; }

void print_text(const trace::CompareResult& r, const std::string& meas, const std::string& sim) {
    const char* unit = r.power ? "uJ" : "uC";
    std::string domains;
    for (const auto& d : r.domains)
        domains += (domains.empty() ? "" : ", ") + d;
    std::cout << fmt::format("gap8sim trace compare: {} (measured) vs {} (simulated)\n", meas, sim);
    std::cout << fmt::format("  domains      {}: {}\n", domains,
                             r.power ? "power (V x I), energies in uJ" : "current only, charges in uC");
    if (r.method == "di1")
        std::cout << fmt::format("  aligned on   DI1 edges: {} simulated, {} measured, {} paired, {} extra "
                                 "(markers: simulated {}, measured {})\n",
                                 r.sim_edges, r.meas_edges, r.matched_edges, r.extra_edges, r.sim_markers,
                                 r.meas_markers);
    if (r.comparisons.size() > 1)
        std::cout << fmt::format(
            "  frames       {} comparisons: {}'s {} frame(s) against each group of as many of "
            "{}'s {} frames; measured values are their means (sd: standard deviation)\n",
            r.comparisons.size(), sim, std::max<size_t>(1, r.sim_frames), meas, r.meas_frames);
    if (r.method != "di1")
        std::cout << fmt::format(
            "  aligned by   cross-correlation of the total power: correlation {:.4f}, {} "
            "offsets ({} sample pairs), steps {:.4g} ms to {:.4g} ms\n",
            r.xcorr->correlation, r.xcorr->evaluations, r.xcorr->sample_pairs, r.xcorr->coarse_step_s * 1e3,
            r.xcorr->final_step_s * 1e3);
    std::cout << fmt::format("  offset       {:.6f} ms (measured time of simulated time 0; {})\n",
                             r.offset_s * 1e3, r.offset_estimate);
    std::string gains;
    for (size_t d = 0; d < r.domains.size(); ++d)
        gains += fmt::format("; {} {:.4f}", r.domains[d], r.domain_gain[d]);
    std::cout << fmt::format(
        "  gain         {:.4f} (measured / simulated over simulated {:.4f} .. {:.4f} ms = "
        "measured {:.4f} .. {:.4f} ms){}\n",
        r.gain, r.sim_span_start_s * 1e3, r.sim_span_end_s * 1e3, r.meas_span_start_s * 1e3,
        r.meas_span_end_s * 1e3, gains);
    for (const auto& e : r.missing_edges) {
        std::string where;
        if (e.ends >= 0) where = fmt::format("the end of {} (layer {})", e.ends_name, e.ends);
        if (e.starts >= 0)
            where += fmt::format("{}the start of {} (layer {})", where.empty() ? "" : " and ", e.starts_name,
                                 e.starts);
        std::cout << fmt::format("  missing edge {} at {:.4f} ms in {} (expected at {:.4f} ms in {}{}): {}\n",
                                 e.edge, e.sim_time_s * 1e3, sim, e.expected_meas_time_s * 1e3, meas,
                                 r.comparisons.size() > 1 ? fmt::format(", comparison {}", e.frame) : "",
                                 where);
    }
    for (const auto& n : r.notes)
        std::cout << "  note         " << n << "\n";
    const bool sd = r.comparisons.size() > 1;
    std::cout << fmt::format("  {:<20} {:>10} {:>10} {:>8} {:>12} {:>12} {:>9}{}\n", "layer", "sim ms",
                             "meas ms", "time %", std::string("sim ") + unit, std::string("meas ") + unit,
                             "energy %",
                             sd ? fmt::format(" {:>9} {:>10}", "sd ms", std::string("sd ") + unit) : "");
    auto row = [&](const trace::LayerComparison& l) {
        std::optional<double> dd =
            l.meas_duration_s ? trace::diff_pct(l.sim_duration_s, *l.meas_duration_s) : std::nullopt;
        std::string spread;
        if (sd && l.meas_energy_sd_J)
            spread =
                fmt::format(" {:>9} {:>10.4g}",
                            l.meas_duration_sd_s ? fmt::format("{:.4f}", *l.meas_duration_sd_s * 1e3) : "-",
                            *l.meas_energy_sd_J * 1e6);
        std::cout << fmt::format("  {:<20} {:>10.4f} {:>10} {:>8} {:>12.6g} {:>12.6g} {:>9}{}\n", l.name,
                                 l.sim_duration_s * 1e3,
                                 l.meas_duration_s ? fmt::format("{:.4f}", *l.meas_duration_s * 1e3) : "-",
                                 pct_text(dd), l.sim_energy_J * 1e6, l.meas_energy_J * 1e6,
                                 pct_text(trace::diff_pct(l.sim_energy_J, l.meas_energy_J)), spread);
    };
    for (const auto& l : r.layers)
        row(l);
    row(r.totals);
}

/// The overlay plot: titled by what was compared (the runs' labels, else the files' last two path
/// components; both when the labels are the same), the offset and gain under it.
void write_overlay(trace::AtomicFile& file, trace::FigureFormat format, const FigureArgs& figure,
                   trace::PlotOptions o, const trace::Trace& measured, const std::string& meas,
                   const trace::Trace& simulated, const std::string& sim, const trace::CompareResult& r) {
    std::string m = trace::trace_label(measured, meas), s = trace::trace_label(simulated, sim);
    if (m == s && m != trace::file_label(meas)) // two runs of one label: which files
        m += " (" + trace::file_label(meas) + ")", s += " (" + trace::file_label(sim) + ")";
    o.main_name = "simulated";
    o.overlay_name = "measured";
    if (!figure.title) {
        o.title = fmt::format("{} (measured) vs {} (simulated)", m, s);
        o.subtitle = fmt::format("offset {:.3f} ms, gain {:.3f}", r.offset_s * 1e3, r.gain);
    }
    file.write(figure_bytes(trace::compare_overlay_svg(measured, simulated, r, o), format));
}

} // namespace

int trace_compare_command(int argc, char** argv) {
    constexpr const char* usage =
        "Usage: gap8sim trace compare MEASURED SIMULATED [--json] [-o OVERLAY.svg|OVERLAY.pdf] "
        "[--markers toggle|level]\n"
        "MEASURED and SIMULATED: .rld, tidy or logger .csv, any sample rates. SIMULATED defines the layers "
        "(DI1; a "
        "run's\n"
        "traces: markers=toggle). Aligned on the DI1 edges (missing ones are flagged and their layers "
        "merged), or\n"
        "by cross-correlation of the total power when MEASURED has no DI1 edges. Prints offset, gain and "
        "per\n"
        "layer the duration and energy of each and their differences in %. No domain in common, or layers "
        "that\n"
        "do not match, is an error (exit 2). Columns and JSON fields: traces/README.md, \"Compare\".\n";
    bool json = false;
    std::string output, markers;
    FigureArgs figure;
    po::options_description desc("Options");
    desc.add_options()("json", po::bool_switch(&json), "print the comparison as one JSON object") //
        ("output,o", po::value(&output)->value_name("OVERLAY.svg|.pdf"),
         "also write an overlay plot: simulated, and measured shifted by the offset (dashed); PDF for a name "
         "ending in .pdf") //
        ("markers", po::value(&markers)->value_name("toggle|level"),
         "how DI1 marks the layers of a file whose comment does not say (markers=): toggle (every edge a "
         "boundary, as gap8sim run writes) or level (high during each layer, as trace synth writes); "
         "default: MEASURED follows SIMULATED");
    add_figure_options(desc, figure, "what was compared: the runs' labels, else the files' names");
    po::variables_map vm;
    if (!parse_command_line(argc, argv, desc, {"measured", "simulated"}, vm, usage)) return 0;
    require_positional(vm, {"measured", "simulated"}, usage);
    std::string meas = vm["measured"].as<std::string>(), sim = vm["simulated"].as<std::string>();
    trace::PlotOptions o;
    apply_figure_options(figure, 960, 1, o);
    trace::FigureFormat format = figure_format_of(figure, output);
    std::optional<trace::AtomicFile> plot; // opened first: an unwritable -o fails before the work
    if (!output.empty()) plot.emplace(output);
    trace::Trace measured = trace::load_trace(meas), simulated = trace::load_trace(sim);
    trace::CompareOptions options;
    if (!markers.empty()) {
        if (markers != "toggle" && markers != "level")
            throw po::error("--markers: toggle or level, not '" + markers + "'");
        options.markers = trace::parse_convention(markers);
    }
    trace::CompareResult r = trace::compare_traces(measured, simulated, meas, sim, options);
    for (const auto& w : r.warnings)
        warn(w);
    if (plot) {
        write_overlay(*plot, format, figure, o, measured, meas, simulated, sim, r);
        plot->commit();
    }
    if (json)
        std::cout << result_json(r, meas, sim).dump(2) << "\n";
    else
        print_text(r, meas, sim);
    return 0;
}

} // namespace gap8::cli
