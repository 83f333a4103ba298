// gap8sim trace: inspect, convert and plot power traces (RocketLogger .rld, tidy CSV, logger CSV).
#include <ctime>
#include <iostream>
#include <optional>

#include <boost/program_options.hpp>
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "sim/cli/build_info.h"
#include "sim/cli/commands.h"
#include "sim/cli/exit_codes.h"
#include "sim/cli/numeric_option.h"
#include "sim/cli/parse_options.h"
#include "sim/trace/atomic_file.h"
#include "sim/trace/power_plot.h"
#include "sim/trace/rld_format.h"
#include "sim/trace/rld_reader.h"
#include "sim/trace/rld_writer.h"
#include "sim/trace/synthetic_trace.h"
#include "sim/trace/trace_file.h"
#include "sim/trace/trace_stats.h"

namespace po = boost::program_options;
using nlohmann::ordered_json;

namespace gap8::cli {

namespace {

/// Most samples `trace synth` writes: it builds the trace in memory (112 bytes a sample with the
/// simulation's 14 channels) and a tidy CSV takes about 120 bytes a sample, so this bounds memory and disk
/// to about 120 MB; 10^6 samples are 1003.52 s at 1 kSps.
constexpr uint64_t kMaxSynthSamples = 1000000;
/// Largest plot side in px: beyond an 8K screen there is nothing to gain, and the SVG grows with the width
/// (one envelope point per pixel column and series).
constexpr int kMaxPlotSide_px = 8192;

/// Fails now, with the reason, if OUT cannot be written: OUT.partial is opened and removed again.
void check_writable_path(const std::string& out) { trace::AtomicFile probe(out); }

constexpr const char* kUsage =
    "Usage: gap8sim trace <subcommand> ...\n"
    "Power traces: RocketLogger .rld (versions 2-4 read, 3-4 written), the logger's CSV (written),\n"
    "a tidy CSV for scripts (read and written). Columns and units: traces/README.md, \"Power traces\".\n"
    "\n"
    "  trace info FILE [--json]                  header, channels, duration, min/mean/max per channel,\n"
    "                                            merged current, power and energy per domain, layers\n"
    "  trace convert IN OUT [--to FORMAT] [--json] IN: .rld or tidy .csv; FORMAT rld, tidy-csv, logger-csv\n"
    "        [--file-version 3|4] [--tail pad|drop]   (default from OUT's extension: .rld, .csv = tidy)\n"
    "  trace plot IN [--overlay OTHER | --side-by-side OTHER] -o OUT.svg [--title T]\n"
    "        [--width PX] [--height PX]          OTHER dashed on IN's axes, or in a second panel\n"
    "        (PX: width 300-8192, height 200-8192)\n"
    "  trace synth OUT [--samples N] [--rate SPS] [--layers a,b,c] [--file-version 3|4]\n"
    "                                            a synthetic trace with marked layers (tests, demos);\n"
    "                                            N 1-1000000 (memory and disk ~120 MB at most), SPS 1-64000\n"
    "  trace compare MEASURED SIMULATED [--json] [-o OVERLAY.svg] [--title T]\n"
    "                                            align (DI1 edges, else cross-correlation of the power),\n"
    "                                            offset, gain, missing edges, per-layer duration and energy\n"
    "                                            of each and the differences in %; an overlay plot\n"
    "\n"
    "Every number 'info' prints is in its --json output. A file that is not what it claims is an error\n"
    "(exit code 2) naming the file, the byte offset and the rule broken.\n";

std::string mac_text(const std::array<uint8_t, 6>& m) {
    return fmt::format("{:02x}:{:02x}:{:02x}:{:02x}:{:02x}:{:02x}", m[0], m[1], m[2], m[3], m[4], m[5]);
}

/// "6", or "6 (7)" when the file stores it 1-based (version 2).
std::string link_text(uint16_t link, uint16_t stored) {
    if (link == trace::kNoLink) return "-";
    return link == stored ? std::to_string(link) : fmt::format("{} ({})", link, stored);
}

std::string utc_text(int64_t sec, int64_t nsec) {
    std::time_t t = (std::time_t)sec;
    std::tm tm{};
    gmtime_r(&t, &tm);
    char buf[32];
    std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%S", &tm);
    return fmt::format("{}.{:09}Z", buf, nsec);
}

/// Parses a subcommand's options; its positional arguments are all required.
bool parse(int argc, char** argv, po::options_description& desc, const std::vector<std::string>& positional,
           po::variables_map& vm, const char* usage) {
    if (!parse_command_line(argc, argv, desc, positional, vm, usage)) return false;
    require_positional(vm, positional, usage);
    return true;
}

ordered_json series_json(const trace::SeriesStats& s) {
    return {{"name", s.name}, {"unit", s.unit}, {"min", s.min}, {"mean", s.mean()}, {"max", s.max}};
}

int info_command(int argc, char** argv) {
    constexpr const char* usage = "Usage: gap8sim trace info FILE [--json]\n";
    po::options_description desc("Options");
    bool json = false;
    desc.add_options()("json", po::bool_switch(&json), "print everything as one JSON object");
    po::variables_map vm;
    if (!parse(argc, argv, desc, {"file"}, vm, usage)) return 0;
    std::string path = vm["file"].as<std::string>();
    std::unique_ptr<trace::RowSource> source = trace::open_trace(path);
    const trace::TraceInfo& info = source->info();
    auto* rld = trace::looks_like_rld(path) ? static_cast<trace::RldReader*>(source.get()) : nullptr;

    ordered_json j;
    j["gap8sim"] = build_info_json();
    j["file"] = path;
    j["format"] = rld ? "rld" : "tidy-csv";
    if (rld) j["file_version"] = info.file_version;
    j["comment"] = info.comment;
    if (rld) {
        j["start_time"] = utc_text(info.start_sec, info.start_nsec);
        j["start_time_s"] = info.start_sec;
        j["start_time_ns"] = info.start_nsec;
        j["mac_address"] = mac_text(info.mac);
        j["header_length_bytes"] = rld->counts().header_length;
        j["comment_length_bytes"] = rld->counts().comment_length;
        j["data_block_size"] = info.block_size;
        j["data_block_count"] = rld->counts().block_count;
        j["sample_count"] = rld->counts().sample_count;
    }
    j["sample_rate_Sps"] = info.sample_rate_Hz;
    j["sample_period_s"] = info.sample_period_s();
    j["binary_channels"] = info.binary_count();
    j["analog_channels"] = info.channels.size() - info.binary_count();
    trace::TraceStats stats = trace::compute_stats(*source);
    if (rld && stats.samples) {
        const trace::BlockTime &first = rld->first_block_time(), &last = rld->block_time();
        j["first_block_time"] = utc_text(first.realtime_sec, first.realtime_nsec);
        uint64_t blocks = rld->counts().block_count;
        auto seconds = [](int64_t s, int64_t ns) { return (double)s + (double)ns * 1e-9; };
        if (blocks > 1) {
            j["block_spacing_realtime_s"] = (seconds(last.realtime_sec, last.realtime_nsec) -
                                             seconds(first.realtime_sec, first.realtime_nsec)) /
                                            double(blocks - 1);
            j["block_spacing_monotonic_s"] = (seconds(last.monotonic_sec, last.monotonic_nsec) -
                                              seconds(first.monotonic_sec, first.monotonic_nsec)) /
                                             double(blocks - 1);
        }
    }
    j["samples"] = stats.samples;
    j["duration_s"] = stats.duration_s;
    ordered_json channels = ordered_json::array();
    for (size_t k = 0; k < info.channels.size(); ++k) {
        const trace::Channel& ch = info.channels[k];
        ordered_json c = series_json(stats.channels[k]);
        c["index"] = k;
        c["unit_code"] = (uint32_t)ch.unit;
        c["unit_description"] = trace::unit_description(ch.unit);
        c["scale"] = ch.scale;
        c["valid_link"] = ch.link == trace::kNoLink ? ordered_json(nullptr) : ordered_json(ch.link);
        if (rld) c["valid_link_stored"] = rld->counts().raw_links[k];
        channels.push_back(c);
    }
    j["channels"] = channels;
    ordered_json derived = ordered_json::array();
    for (const auto& s : stats.derived)
        derived.push_back(series_json(s));
    j["derived"] = derived;
    ordered_json energy = ordered_json::object();
    for (size_t i = 0; i < stats.energy_J.size(); ++i)
        energy[stats.energy_names[i] + "_J"] = stats.energy_J[i];
    j["energy"] = energy;
    ordered_json markers = ordered_json::array();
    double dt = info.sample_period_s();
    for (const auto& m : stats.markers)
        markers.push_back({{"name", m.name},
                           {"first_sample", m.first_sample},
                           {"end_sample", m.end_sample},
                           {"start_s", m.first_sample * dt},
                           {"duration_s", (m.end_sample - m.first_sample) * dt}});
    j["markers"] = markers;
    j["warnings"] = rld ? rld->warnings() : std::vector<std::string>{};

    if (json) {
        std::cout << j.dump(2) << "\n";
        return 0;
    }
    std::cout << fmt::format("{}: {}{}\n", path, j["format"].get<std::string>(),
                             rld ? fmt::format(", file version {}", info.file_version) : "");
    std::cout << fmt::format("  comment       \"{}\"\n", info.comment);
    if (rld) {
        std::cout << fmt::format("  start time    {}\n", j["start_time"].get<std::string>());
        if (j.contains("first_block_time"))
            std::cout << fmt::format("  first block   {}\n", j["first_block_time"].get<std::string>());
        if (j.contains("block_spacing_realtime_s"))
            std::cout << fmt::format("  block spacing {:.7g} s realtime, {:.7g} s monotonic (mean)\n",
                                     j["block_spacing_realtime_s"].get<double>(),
                                     j["block_spacing_monotonic_s"].get<double>());
        std::cout << fmt::format("  MAC address   {}\n", mac_text(info.mac));
        std::cout << fmt::format("  header        {} bytes (comment field {} bytes)\n",
                                 rld->counts().header_length, rld->counts().comment_length);
        std::cout << fmt::format("  blocks        {} x {} samples = {} samples\n", rld->counts().block_count,
                                 info.block_size, rld->counts().sample_count);
    }
    std::cout << fmt::format("  sample rate   {} Sps nominal, spacing {:.6g} ms (real ADC rate)\n",
                             info.sample_rate_Hz, dt * 1e3);
    std::cout << fmt::format("  duration      {:.6g} s ({} samples)\n", stats.duration_s, stats.samples);
    std::cout << fmt::format("  channels      {} binary + {} analog\n", info.binary_count(),
                             info.channels.size() - info.binary_count());
    std::cout << fmt::format("  {:>3} {:<10} {:<20} {:>5} {:>7} {:>14} {:>14} {:>14}\n", "#", "name", "unit",
                             "scale", "link", "min", "mean", "max");
    for (size_t k = 0; k < info.channels.size(); ++k) {
        const trace::Channel& ch = info.channels[k];
        const auto& s = stats.channels[k];
        std::string unit = trace::unit_description(ch.unit);
        std::cout << fmt::format(
            "  {:>3} {:<10} {:<20} {:>5} {:>7} {:>14.7g} {:>14.7g} {:>14.7g}\n", k, ch.name, unit, ch.scale,
            link_text(ch.link, rld ? rld->counts().raw_links[k] : ch.link), s.min, s.mean(), s.max);
    }
    if (!stats.derived.empty())
        std::cout << "  derived (I = IL where its valid flag is set, else IH; P = V x I):\n";
    for (const auto& s : stats.derived)
        std::cout << fmt::format("      {:<15} {:<6} {:>14.7g} {:>14.7g} {:>14.7g}\n", s.name, s.unit, s.min,
                                 s.mean(), s.max);
    for (size_t i = 0; i < stats.energy_J.size(); ++i)
        std::cout << fmt::format("  energy {:<6} {:.7g} J\n", stats.energy_names[i], stats.energy_J[i]);
    for (const auto& m : stats.markers)
        std::cout << fmt::format("  layer {:<10} samples {}..{}  {:.6g} s + {:.6g} s\n", m.name,
                                 m.first_sample, m.end_sample, m.first_sample * dt,
                                 (m.end_sample - m.first_sample) * dt);
    for (const auto& w : j["warnings"])
        std::cout << "  warning: " << w.get<std::string>() << "\n";
    return 0;
}

int convert_command(int argc, char** argv) {
    constexpr const char* usage = "Usage: gap8sim trace convert IN OUT [--to rld|tidy-csv|logger-csv]\n";
    std::string to, tail = "pad";
    int version = 0;
    bool json = false;
    po::options_description desc("Options");
    desc.add_options()("json", po::bool_switch(&json), "print the summary line as a JSON object on stdout") //
        ("to", po::value(&to)->value_name("FORMAT"),
         "rld, tidy-csv or logger-csv (default: from OUT's extension, .csv = tidy-csv)") //
        ("file-version", integer_option(&version, "file-version", 3, 4)->value_name("3|4"),
         "RLD/CSV file version to write, 3 or 4 (default: IN's if it is 3 or 4, else 4)") //
        ("tail", po::value(&tail)->value_name("pad|drop"),
         "RLD: a last partial block is padded with the last sample (pad, default) or dropped");
    po::variables_map vm;
    if (!parse(argc, argv, desc, {"in", "out"}, vm, usage)) return 0;
    std::string in = vm["in"].as<std::string>(), out = vm["out"].as<std::string>();
    if (tail != "pad" && tail != "drop") throw po::error("--tail: pad or drop, not " + tail);
    trace::FileFormat format = trace::output_format(out, to);
    check_writable_path(out); // before reading IN, which may take long
    std::unique_ptr<trace::RowSource> source = trace::open_trace(in);
    trace::TraceInfo info = source->info();
    // A tidy CSV has no header fields: its layer names (known after the last row) go into the comment,
    // so such an input is read into memory first; an .rld input streams.
    std::optional<trace::Trace> loaded;
    if (!trace::looks_like_rld(in)) {
        loaded = trace::read_all(*source);
        std::string names;
        for (const auto& m : source->file_markers())
            names.append(names.empty() ? "" : ",").append(m.name);
        info.comment = "converted from " + in.substr(in.find_last_of('/') + 1);
        if (!names.empty()) info.comment += "; layers=" + names;
        for (char& c : info.comment)
            if (c < 0x20 || c > 0x7E) c = '_';
    }
    if (version)
        info.file_version = (uint16_t)version;
    else if (info.file_version < 3)
        info.file_version = 4;
    std::unique_ptr<trace::RowSink> sink;
    trace::RldWriter* rld = nullptr;
    if (format == trace::FileFormat::Rld) {
        auto w = std::make_unique<trace::RldWriter>(
            out, info, tail == "drop" ? trace::TailPolicy::Drop : trace::TailPolicy::PadWithLast);
        rld = w.get();
        sink = std::move(w);
    } else {
        sink = trace::create_trace(out, format, info);
    }
    std::vector<int64_t> row;
    uint64_t rows = 0;
    if (loaded)
        for (; rows < loaded->rows(); ++rows)
            sink->add_row(loaded->row(rows));
    else
        while (source->next_row(row))
            sink->add_row(row), ++rows;
    sink->finish();
    uint64_t tail_samples = rld ? rld->tail_samples() : 0;
    if (json) {
        ordered_json j{{"in", in},
                       {"out", out},
                       {"format", trace::format_name(format)},
                       {"file_version", info.file_version},
                       {"samples_read", rows},
                       {"samples_written", rld ? rld->samples_written() : rows},
                       {"tail_policy", tail},
                       {"tail_samples", tail_samples}};
        std::cout << j.dump(2) << "\n";
        return 0;
    }
    std::cerr << fmt::format("gap8sim trace convert: {} samples from {} to {} ({})", rows, in, out,
                             trace::format_name(format));
    if (tail_samples)
        std::cerr << fmt::format("; last block {} by {} samples", tail == "drop" ? "dropped" : "padded",
                                 tail_samples);
    std::cerr << "\n";
    return 0;
}

int plot_command(int argc, char** argv) {
    constexpr const char* usage =
        "Usage: gap8sim trace plot IN [--overlay OTHER | --side-by-side OTHER] -o OUT.svg\n";
    std::string overlay, side, output;
    trace::PlotOptions o;
    po::options_description desc("Options");
    desc.add_options()("output,o", po::value(&output)->value_name("OUT.svg"),
                       "the SVG to write (required)") //
        ("overlay", po::value(&overlay)->value_name("OTHER"),
         "a second trace drawn dashed on the same axes") //
        ("side-by-side", po::value(&side)->value_name("OTHER"),
         "a second trace in a panel right of IN's, on the same power axis") //
        ("title", po::value(&o.title),
         "title above the plot (default: the file name; none above two panels)") //
        ("width", integer_option(&o.width_px, "width", 300, kMaxPlotSide_px)->default_value("960"),
         "width in px, 300 to 8192 (default 960, 1440 side by side)") //
        ("height", integer_option(&o.height_px, "height", 200, kMaxPlotSide_px)->default_value("540"),
         "height in px, 200 to 8192");
    po::variables_map vm;
    if (!parse(argc, argv, desc, {"in"}, vm, usage)) return 0;
    std::string in = vm["in"].as<std::string>();
    if (output.empty()) throw po::error("-o OUT.svg is required\n" + std::string(usage));
    if (!overlay.empty() && !side.empty()) throw po::error("--overlay and --side-by-side: give one of them");
    // Opened before the inputs are read: an unwritable -o fails at once, with the reason.
    trace::AtomicFile svg_file(output);
    trace::Trace main = trace::load_trace(in), other;
    // A file's name in titles and legends: its last two path components, so that two runs' power.rld
    // (DIR/power.rld) are told apart.
    auto base = [](const std::string& p) {
        size_t slash = p.find_last_of('/');
        if (slash == std::string::npos || slash == 0) return p;
        size_t before = p.find_last_of('/', slash - 1);
        return before == std::string::npos ? p : p.substr(before + 1);
    };
    o.main_name = base(in);
    if (!side.empty()) {
        other = trace::load_trace(side);
        if (vm["width"].defaulted()) o.width_px = 1440;
        svg_file.write(trace::plot_side_by_side_svg(main, trace::panel_title(main, base(in)), other,
                                                    trace::panel_title(other, base(side)), o));
        svg_file.commit();
        return 0;
    }
    if (!overlay.empty()) other = trace::load_trace(overlay), o.overlay_name = base(overlay);
    if (o.title.empty()) {
        o.title = overlay.empty() ? o.main_name : o.main_name + " vs " + o.overlay_name;
        if (overlay.empty()) o.subtitle = trace::panel_title(main, o.main_name).subtitle;
    }
    svg_file.write(trace::plot_svg(main, overlay.empty() ? nullptr : &other, o));
    svg_file.commit();
    return 0;
}

int synth_command(int argc, char** argv) {
    constexpr const char* usage =
        "Usage: gap8sim trace synth OUT [--samples N] [--rate SPS] [--layers a,b,c]\n";
    trace::SyntheticSpec spec;
    std::string layers = "conv1,dw2,fc3";
    po::options_description desc("Options");
    desc.add_options()(
        "samples",
        integer_option(&spec.samples, "samples", uint64_t{1}, kMaxSynthSamples)->default_value("3000"),
        "number of samples, 1 to 1000000: the trace is built in memory (112 bytes a sample) and a tidy CSV "
        "takes about 120 bytes a sample, so memory and disk stay near 120 MB at most") //
        ("rate",
         integer_option(&spec.sample_rate_Hz, "rate", uint32_t{1}, uint32_t{64000})->default_value("1000"),
         "nominal sample rate (Sps), 1 to 64000 as the logger; block = 1 s")                  //
        ("layers", po::value(&layers)->default_value(layers), "layer names, comma separated") //
        ("file-version",
         integer_option(&spec.file_version, "file-version", uint16_t{3}, uint16_t{4})->default_value("4"),
         "RLD version to write (3 or 4)");
    po::variables_map vm;
    if (!parse(argc, argv, desc, {"out"}, vm, usage)) return 0;
    std::string out = vm["out"].as<std::string>();
    trace::FileFormat format = trace::output_format(out, "");
    check_writable_path(out);
    spec.block_size = spec.sample_rate_Hz;
    spec.layers = trace::marker_names("layers=" + layers);
    trace::Trace t = trace::synthetic_trace(spec);
    std::unique_ptr<trace::RowSink> sink = trace::create_trace(out, format, t.info);
    for (size_t r = 0; r < t.rows(); ++r)
        sink->add_row(t.row(r));
    sink->finish();
    return 0;
}

} // namespace

int trace_command(int argc, char** argv) {
    if (argc < 2 || std::string(argv[1]) == "--help" || std::string(argv[1]) == "-h") {
        std::cout << kUsage;
        return argc < 2 ? kExitUsage : 0;
    }
    std::string sub = argv[1];
    if (sub == "info") return info_command(argc - 1, argv + 1);
    if (sub == "convert") return convert_command(argc - 1, argv + 1);
    if (sub == "plot") return plot_command(argc - 1, argv + 1);
    if (sub == "synth") return synth_command(argc - 1, argv + 1);
    if (sub == "compare") return trace_compare_command(argc - 1, argv + 1);
    std::cerr << "gap8sim trace: unknown subcommand '" << sub << "'\n" << kUsage;
    return kExitUsage;
}

} // namespace gap8::cli
