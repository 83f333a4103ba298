#pragma once
// A run of `gap8sim run` described in YAML (configs/runs/*.yaml, "simulate a config") and the choices of the
// command line: both fill RunChoices, and the command line's are merged over the file's.
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "kernels/run/network_run.h"
#include "sim/config/config.h"

namespace gap8::session {

/// The most inferences one run may chain (--frames, `frames:`).
inline constexpr uint64_t kMaxFrames = 1000;

/// One platform key a run file sets (`platform:`, `cores:`, `clocks:`), applied to the configuration as -p
/// would apply it.
struct PlatformSetting {
    std::string path;      ///< configuration key, "cluster.tcdm.banks"
    std::string value;     ///< YAML text of the value
    std::string source;    ///< "configs/runs/x.yaml:12"
    std::string yaml_path; ///< where it is in the run file, "platform.cluster.tcdm.banks", "cores"
};

/// What a run file or the command line chose; unset fields leave the choice to the next source.
struct RunChoices {
    std::optional<std::string> network; ///< "resblock", "depthwise"
    std::optional<double> gamma;
    std::optional<bool> bypass;
    std::optional<std::string>
        input; ///< "synthetic" or a PGM path (a run file's: made relative to its folder)
    std::optional<bool> crop;
    std::optional<std::string> weights;
    std::optional<uint64_t> seed;
    std::optional<std::string> opp; ///< a run file's `opp:` (a preset name, or a path made relative to it)
    std::optional<run::Tiles> tiles;
    std::optional<deploy::DeployStyle> deploy; ///< --deploy / `deploy:`
    std::optional<int64_t> l1_budget_bytes;
    std::string l1_budget_origin; ///< "--l1-budget-bytes" or "FILE:LINE: l1_budget_bytes", for the L1 check
    std::optional<int64_t> l2_budget_bytes; ///< --l2-budget-bytes / `l2_budget_bytes`
    std::optional<uint64_t> frames;
    std::optional<run::Check> check;
    std::optional<std::string> model;    ///< --model / `model:` (a run file's: made relative to it)
    std::optional<int> bn_bits;          ///< --bn-bits / `bn_bits:`
    std::optional<std::string> expected; ///< --expected / `expected:` (a run file's: made relative to it)
    std::vector<PlatformSetting>
        platform; ///< a run file's, in file order (`cores`, `clocks` after `platform`; `clocks.vdd_v`
                  ///< before `clocks.fc_vdd_v`, `clocks.cl_vdd_v`)
    std::vector<PlatformSetting> power;     ///< a run file's `power:` keys (power.*), in file order
    std::optional<std::string> trace_dir;   ///< `trace.dir` (made relative to the run file)
    std::optional<uint32_t> sample_rate_Hz; ///< `trace.sample_rate`, a RocketLogger rate
    std::string sample_rate_origin;         ///< "FILE:LINE: trace.sample_rate", for an error

    /// Takes every field `over` sets (platform settings are appended).
    void merge(const RunChoices& over);
};

/// The keys of a run file but `platform:` and `power:` (free maps of configuration keys), with their
/// types and ranges: configs/runs/README.md's table.
std::span<const config::Param> run_schema();

/// Reads and checks a run file: unknown or duplicate keys, wrong types, values out of range, a network,
/// gamma, tiles or check not known are config::ConfigErrors naming the file, the line and the YAML path.
/// Relative `input` and `weights` paths are made relative to the file's folder.
RunChoices read_run_file(const std::string& path);

/// The same of a tree already read (a sweep's point, whose nodes keep the lines of the sweep file): errors
/// name `file` and each node's line; relative paths are relative to `file`'s folder.
RunChoices read_run_tree(const YAML::Node& root, const std::string& file);

/// Applies a run file's platform settings (or its power settings, to the power configuration) to `cfg`; an
/// error names the run file, its line and the YAML path (`platform.fc.icache.ways`, `cores`).
void apply_platform(config::Config& cfg, std::span<const PlatformSetting> settings);

/// "planner" or "dory"; anything else throws std::invalid_argument naming both.
run::Tiles parse_tiles(const std::string& text);
/// "v3" or "dory-gap8"; anything else throws std::invalid_argument naming both.
deploy::DeployStyle parse_deploy(const std::string& text);
/// "outputs", "layers" or "none"; anything else throws std::invalid_argument naming them.
run::Check parse_check(const std::string& text);
const char* tiles_name(run::Tiles tiles); ///< "planner", "dory"
const char* check_name(run::Check check); ///< "none", "outputs", "layers", "expected" (--expected)

} // namespace gap8::session
