#include "sim/session/run_config.h"

#include <algorithm>
#include <filesystem>
#include <limits>
#include <set>
#include <stdexcept>
#include <sys/stat.h>

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include "kernels/net/network.h"
#include "platform/gap8/opp_presets.h"
#include "platform/gap8/schema.h"
#include "sim/config/located_error.h"
#include "sim/config/schema_lookup.h"
#include "sim/config/yaml_reader.h"
#include "sim/power/power_config.h"
#include "sim/trace/logger_rates.h"

namespace gap8::session {

namespace {

using config::located_error;
using config::Param;
using config::Type;

/// The range the platform schema gives `path` (cluster.cores, clocks.*): one source for both files.
const Param& platform_param(std::string_view path) {
    const auto schema = gap8::schema();
    const auto index = config::find_leaf(schema, path);
    if (!index) throw std::logic_error(fmt::format("run file: {} is not a platform key", path));
    return schema[*index];
}

int line_of(const YAML::Node& node) { return node.Mark().is_null() ? 0 : node.Mark().line + 1; }

/// Reads a run file's tree: the run keys as settings, `platform` as a flat list of configuration keys.
class RunFileReader {
  public:
    explicit RunFileReader(const std::string& file) : file_(file) {}

    void read_root(const YAML::Node& root) {
        if (root.IsNull()) return; // an empty file: every choice is the command line's or the default
        read_group(root, "", line_of(root));
    }

    std::vector<config::Setting> settings;
    std::vector<PlatformSetting> platform;
    std::vector<PlatformSetting> power;

  private:
    void read_group(const YAML::Node& map, const std::string& group, int line) {
        const auto schema = run_schema();
        if (!map.IsMap()) {
            std::vector<std::string_view> names = config::child_names(schema, group);
            if (group.empty()) names.insert(names.end(), {"platform", "power"});
            throw located_error(file_, line, group,
                                fmt::format("expected a map with keys {}", fmt::join(names, ", ")));
        }
        for (const auto& entry : map) {
            const int key_line = line_of(entry.first);
            if (!entry.first.IsScalar()) throw located_error(file_, key_line, group, "a key must be a name");
            const std::string path =
                group.empty() ? entry.first.Scalar() : group + "." + entry.first.Scalar();
            if (!seen_.insert(path).second) throw located_error(file_, key_line, path, "duplicate key");
            if (path == "platform")
                read_map(entry.second, "platform", "", key_line, platform);
            else if (path == "power")
                read_map(entry.second, "power", "", key_line, power);
            else if (const auto index = config::find_leaf(schema, path))
                settings.push_back(config::read_leaf(entry.second, schema, *index, file_, key_line));
            else if (config::is_group(schema, path))
                read_group(entry.second, path, key_line);
            else {
                std::string near = config::suggestion(schema, path);
                if (near.empty()) near = belongs_under(path);
                throw located_error(file_, key_line, path,
                                    "unknown key" + (near.empty() ? known_keys(group) : near));
            }
        }
    }

    static std::string known_keys(const std::string& group) {
        std::vector<std::string_view> names = config::child_names(run_schema(), group);
        if (group.empty()) names.insert(names.end(), {"platform", "power"});
        return fmt::format(" (a run file has {})", fmt::join(names, ", "));
    }

    /// " (a platform key: under platform:, as platform.cluster.tcdm)" when `path` is a key (or group) of
    /// the platform's or the power model's configuration written where run keys go; else "".
    static std::string belongs_under(const std::string& path) {
        const auto platform_schema = gap8::schema();
        if (config::find_leaf(platform_schema, path) || config::is_group(platform_schema, path))
            return fmt::format(" (a platform key: write it under platform:, as platform.{})", path);
        const std::string power_path = path.rfind("power.", 0) == 0 ? path : "power." + path;
        const auto power_schema = power::power_schema();
        if (config::find_leaf(power_schema, power_path) || config::is_group(power_schema, power_path))
            return fmt::format(" (a power model key: write it under power:, as {})", power_path);
        return {};
    }

    /// `platform:` holds configuration keys, nested (`cluster: {tcdm: {banks: 16}}`) or dotted
    /// (`cluster.tcdm.banks: 16`); `power:` the power model's (configs/power/gap8.yaml, below its
    /// `power:`). Each leaf is checked when it is applied (apply_platform).
    void read_map(const YAML::Node& node, const std::string& root, const std::string& prefix, int line,
                  std::vector<PlatformSetting>& out) {
        const std::string yaml_path = prefix.empty() ? root : root + "." + prefix;
        if (!node.IsMap())
            throw located_error(
                file_, line, yaml_path,
                root == "platform"
                    ? "expected a map of configuration keys, e.g. platform: {cluster.tcdm.banks: 16}"
                    : "expected a map of power model keys, e.g. power: {calibration.dynamic_scale: 1.1}");
        for (const auto& entry : node) {
            const int key_line = line_of(entry.first);
            if (!entry.first.IsScalar() || entry.first.Scalar().empty() ||
                entry.first.Scalar().find_first_of("= \t") != std::string::npos)
                throw located_error(file_, key_line, yaml_path, "a key must be a configuration path");
            const std::string path =
                prefix.empty() ? entry.first.Scalar() : prefix + "." + entry.first.Scalar();
            const std::string at = root + "." + path;
            if (!seen_.insert(at).second) throw located_error(file_, key_line, at, "duplicate key");
            // The platform's keys are the configuration's paths; the power model's are all under power.
            const std::string key = root == "platform" ? path : at;
            if (entry.second.IsMap())
                read_map(entry.second, root, path, key_line, out);
            else if (entry.second.IsScalar())
                out.push_back({key, YAML::Dump(entry.second), config::location(file_, key_line), at});
            else
                throw located_error(file_, key_line, at, "expected a value or a map of keys");
        }
    }

    const std::string& file_;
    std::set<std::string> seen_;
};

/// A path in a run file: relative to the file's folder (normalised: configs/runs/../../data is data).
std::string relative_to(const std::string& file, const std::string& value) {
    const std::filesystem::path p(value);
    if (p.is_absolute()) return value;
    return (std::filesystem::path(file).parent_path() / p).lexically_normal().string();
}

} // namespace

/// The keys of a run file but `platform` (a free map of configuration keys, read apart).
std::span<const config::Param> run_schema() {
    static const std::vector<Param> schema = [] {
        const Param& cores = platform_param("cluster.cores");
        const Param& fc = platform_param("clocks.fc_mhz");
        const Param& cl = platform_param("clocks.cl_mhz");
        const Param& fc_vdd = platform_param("clocks.fc_vdd_v");
        const Param& cl_vdd = platform_param("clocks.cl_vdd_v");
        std::vector<Param> s = {
            {"network.block", Type::String, 0, 0, "resblock or depthwise"},
            {"network.gamma", Type::Double, 0, 1, "0.125, 0.25, 0.5 or 1.0"},
            {"network.bypass", Type::Bool, 0, 0, "with the by-pass branches"},
            {"input", Type::String, 0, 0, "synthetic or a PGM file"},
            {"crop", Type::Bool, 0, 0, "bottom-centre 200x200 window of a larger image"},
            {"weights", Type::String, 0, 0, "folder of DORY blobs"},
            {"seed", Type::UInt, 0, static_cast<double>(std::numeric_limits<uint64_t>::max()),
             "synthetic params"},
            {"opp", Type::String, 0, 0, "operating point: a preset name or a YAML file"},
            {"cores", Type::UInt, cores.min, cores.max, "cluster.cores"},
            {"clocks.fc_mhz", Type::Double, fc.min, fc.max, "clocks.fc_mhz"},
            {"clocks.cl_mhz", Type::Double, cl.min, cl.max, "clocks.cl_mhz"},
            {"clocks.vdd_v", Type::Double, std::max(fc_vdd.min, cl_vdd.min), std::min(fc_vdd.max, cl_vdd.max),
             "both supplies"},
            {"clocks.fc_vdd_v", Type::Double, fc_vdd.min, fc_vdd.max, "clocks.fc_vdd_v"},
            {"clocks.cl_vdd_v", Type::Double, cl_vdd.min, cl_vdd.max, "clocks.cl_vdd_v"},
            {"tiles", Type::String, 0, 0, "planner or dory"},
            {"deploy", Type::String, 0, 0, "v3 or dory-gap8"},
            {"l1_budget_bytes", Type::UInt, 1, static_cast<double>(std::numeric_limits<uint32_t>::max()),
             "L1"},
            {"l2_budget_bytes", Type::UInt, 1, static_cast<double>(std::numeric_limits<uint32_t>::max()),
             "L2 bytes for the network's buffers"},
            {"frames", Type::UInt, 1, static_cast<double>(kMaxFrames), "inferences"},
            {"check", Type::String, 0, 0, "none, outputs or layers"},
            {"model", Type::String, 0, 0, "an ONNX graph or a network file"},
            {"bn_bits", Type::UInt, 32, 64, "32 or 64"},
            {"expected", Type::String, 0, 0, "folder of DORY's out_layerN.txt"},
            {"trace.dir", Type::String, 0, 0, "folder of the power trace"},
            {"trace.sample_rate", Type::UInt, 1, 64000, "Sps, a RocketLogger rate"},
        };
        config::check_schema(s);
        return s;
    }();
    return schema;
}

void RunChoices::merge(const RunChoices& over) {
    auto take = [](auto& mine, const auto& theirs) {
        if (theirs) mine = theirs;
    };
    take(network, over.network);
    take(gamma, over.gamma);
    take(bypass, over.bypass);
    take(input, over.input);
    take(crop, over.crop);
    take(weights, over.weights);
    take(seed, over.seed);
    take(opp, over.opp);
    take(tiles, over.tiles);
    take(deploy, over.deploy);
    if (over.l1_budget_bytes) l1_budget_origin = over.l1_budget_origin;
    take(l1_budget_bytes, over.l1_budget_bytes);
    take(l2_budget_bytes, over.l2_budget_bytes);
    take(frames, over.frames);
    take(check, over.check);
    take(model, over.model);
    take(bn_bits, over.bn_bits);
    take(expected, over.expected);
    take(trace_dir, over.trace_dir);
    if (over.sample_rate_Hz) sample_rate_origin = over.sample_rate_origin;
    take(sample_rate_Hz, over.sample_rate_Hz);
    platform.insert(platform.end(), over.platform.begin(), over.platform.end());
    power.insert(power.end(), over.power.begin(), over.power.end());
}

RunChoices read_run_file(const std::string& file) {
    // A FIFO (or a device) would read as whatever happens to come, often nothing: an empty run file.
    struct stat st {};
    if (::stat(file.c_str(), &st) == 0 && !S_ISREG(st.st_mode) && !S_ISDIR(st.st_mode))
        throw config::ConfigError(fmt::format("{}: {}, not a regular file: a run file is a YAML file", file,
                                              S_ISFIFO(st.st_mode)  ? "a FIFO (named pipe)"
                                              : S_ISCHR(st.st_mode) ? "a character device"
                                              : S_ISBLK(st.st_mode) ? "a block device"
                                                                    : "a socket"));
    return read_run_tree(config::load_yaml(config::read_text_file(file), file), file);
}

RunChoices read_run_tree(const YAML::Node& root, const std::string& file) {
    RunFileReader reader(file);
    reader.read_root(root);
    RunChoices c;
    c.platform = std::move(reader.platform);
    c.power = std::move(reader.power);
    // clocks.vdd_v sets both supplies, under clocks.fc_vdd_v and clocks.cl_vdd_v wherever they are written.
    std::vector<PlatformSetting> both_supplies;
    const auto schema = run_schema();
    for (const config::Setting& s : reader.settings) {
        const std::string_view key = schema[s.index].path;
        auto fail = [&](const std::string& what) { return located_error(file, s.line, key, what); };
        auto text = [&] { return std::get<std::string>(s.value); };
        auto platform_key = [&](std::string_view path, const std::string& value) {
            c.platform.push_back(
                {std::string(path), value, config::location(file, s.line), std::string(key)});
        };
        try {
            if (key == "network.block") {
                net::parse_block(text());
                c.network = text();
            } else if (key == "network.gamma") {
                net::check_gamma(std::get<double>(s.value));
                c.gamma = std::get<double>(s.value);
            } else if (key == "network.bypass") {
                c.bypass = std::get<bool>(s.value);
            } else if (key == "input" || key == "weights") {
                if (text().empty()) throw fail("an empty path");
                (key == "input" ? c.input : c.weights) =
                    key == "input" && text() == "synthetic" ? text() : relative_to(file, text());
            } else if (key == "crop") {
                c.crop = std::get<bool>(s.value);
            } else if (key == "seed") {
                c.seed = std::get<uint64_t>(s.value);
            } else if (key == "opp") {
                if (text().empty()) throw fail("an empty operating point");
                if (!opp_is_file(text()) && !find_opp_preset(text()))
                    throw fail(fmt::format("unknown operating point '{}' (known: {}; or a .yaml file)",
                                           config::printable(text()), opp_preset_names()));
                c.opp = opp_is_file(text()) ? relative_to(file, text()) : text();
            } else if (key == "cores") {
                platform_key("cluster.cores", fmt::format("{}", std::get<uint64_t>(s.value)));
            } else if (key == "clocks.fc_mhz" || key == "clocks.cl_mhz" || key == "clocks.fc_vdd_v" ||
                       key == "clocks.cl_vdd_v") {
                platform_key(key, fmt::format("{}", std::get<double>(s.value)));
            } else if (key == "clocks.vdd_v") {
                for (const char* path : {"clocks.fc_vdd_v", "clocks.cl_vdd_v"})
                    both_supplies.push_back({path, fmt::format("{}", std::get<double>(s.value)),
                                             config::location(file, s.line), std::string(key)});
            } else if (key == "trace.dir") {
                if (text().empty()) throw fail("an empty path");
                c.trace_dir = relative_to(file, text());
            } else if (key == "trace.sample_rate") {
                if (!trace::is_logger_rate(std::get<uint64_t>(s.value)))
                    throw fail(fmt::format("{} is not a RocketLogger rate ({} Sps)",
                                           std::get<uint64_t>(s.value), trace::logger_rates_text()));
                c.sample_rate_Hz = static_cast<uint32_t>(std::get<uint64_t>(s.value));
                c.sample_rate_origin = fmt::format("{}: trace.sample_rate", config::location(file, s.line));
            } else if (key == "tiles") {
                c.tiles = parse_tiles(text());
            } else if (key == "deploy") {
                c.deploy = parse_deploy(text());
            } else if (key == "l1_budget_bytes") {
                c.l1_budget_bytes = static_cast<int64_t>(std::get<uint64_t>(s.value));
                c.l1_budget_origin = fmt::format("{}: l1_budget_bytes", config::location(file, s.line));
            } else if (key == "l2_budget_bytes") {
                c.l2_budget_bytes = static_cast<int64_t>(std::get<uint64_t>(s.value));
            } else if (key == "frames") {
                c.frames = std::get<uint64_t>(s.value);
            } else if (key == "check") {
                c.check = parse_check(text());
            } else if (key == "model" || key == "expected") {
                if (text().empty()) throw fail("an empty path");
                (key == "model" ? c.model : c.expected) = relative_to(file, text());
            } else if (key == "bn_bits") {
                if (std::get<uint64_t>(s.value) != 32 && std::get<uint64_t>(s.value) != 64)
                    throw fail(fmt::format("{}: 32 or 64", std::get<uint64_t>(s.value)));
                c.bn_bits = int(std::get<uint64_t>(s.value));
            }
        } catch (const std::invalid_argument& e) {
            throw fail(e.what());
        }
    }
    // After the `platform:` map (its keys first, as ever), before the clock keys that refine them.
    const auto first_clock = std::find_if(c.platform.begin(), c.platform.end(), [](const PlatformSetting& s) {
        return s.yaml_path.rfind("clocks.", 0) == 0;
    });
    c.platform.insert(first_clock, both_supplies.begin(), both_supplies.end());
    return c;
}

void apply_platform(config::Config& cfg, std::span<const PlatformSetting> settings) {
    for (const PlatformSetting& s : settings) {
        try {
            cfg.apply_override(s.path + "=" + s.value, s.source);
        } catch (const config::ConfigError& e) {
            // The configuration names its own key; the run file's reader wants the key as written there.
            const std::string ours = fmt::format("{}: {}: ", s.source, config::printable(s.path));
            const std::string what = e.what();
            if (what.rfind(ours, 0) != 0) throw;
            throw config::ConfigError(fmt::format("{}: {}: {}", s.source, config::printable(s.yaml_path),
                                                  what.substr(ours.size())));
        }
    }
}

run::Tiles parse_tiles(const std::string& text) {
    if (text == "planner") return run::Tiles::Planner;
    if (text == "dory") return run::Tiles::Dory;
    throw std::invalid_argument(fmt::format("'{}' is neither planner nor dory", config::printable(text)));
}

deploy::DeployStyle parse_deploy(const std::string& text) {
    if (const std::optional<deploy::DeployStyle> s = deploy::parse_deploy_style(text)) return *s;
    throw std::invalid_argument(fmt::format("'{}' is neither v3 (the PULP-Dronet v3 fork) nor dory-gap8 "
                                            "(upstream DORY for GAP8 boards)",
                                            config::printable(text)));
}

run::Check parse_check(const std::string& text) {
    if (text == "outputs") return run::Check::Outputs;
    if (text == "layers") return run::Check::Layers;
    if (text == "none") return run::Check::None;
    throw std::invalid_argument(fmt::format("'{}' is not outputs, layers or none", config::printable(text)));
}

const char* tiles_name(run::Tiles tiles) { return tiles == run::Tiles::Dory ? "dory" : "planner"; }

const char* check_name(run::Check check) {
    switch (check) {
    case run::Check::None: return "none";
    case run::Check::Outputs: return "outputs";
    case run::Check::Layers: return "layers";
    case run::Check::Expected: return "expected";
    }
    return "none";
}

} // namespace gap8::session
