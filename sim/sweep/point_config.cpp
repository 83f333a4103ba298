#include "sim/sweep/point_config.h"

#include <filesystem>
#include <map>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "kernels/deploy/image.h"
#include "platform/gap8/default_config.h"
#include "platform/gap8/opp_presets.h"
#include "sim/power/power_config.h"

namespace gap8::sweep {

namespace {

namespace fs = std::filesystem;

/// A YAML double-quoted scalar (a JSON string is one).
std::string quoted(const std::string& s) { return nlohmann::json(s).dump(); }

/// The last value of each key, in the order of their last settings (a later setting wins, as applied).
std::vector<session::PlatformSetting> last_of_each(const std::vector<session::PlatformSetting>& settings) {
    std::vector<session::PlatformSetting> out;
    for (const session::PlatformSetting& s : settings) {
        std::erase_if(out, [&](const session::PlatformSetting& o) { return o.path == s.path; });
        out.push_back(s);
    }
    return out;
}

} // namespace

std::string run_file_text(const session::RunChoices& c, bool absolute, const std::string& base_dir) {
    auto path = [&](const std::string& p) {
        const fs::path abs = fs::absolute(p).lexically_normal();
        return quoted(absolute ? abs.string()
                               : abs.lexically_relative(fs::absolute(base_dir).lexically_normal()).string());
    };
    std::string out;
    auto line = [&](const std::string& key, const std::string& value) { out += key + ": " + value + "\n"; };
    if (c.network || c.gamma || c.bypass) {
        std::vector<std::string> parts;
        if (c.network) parts.push_back("block: " + quoted(*c.network));
        if (c.gamma) parts.push_back(fmt::format("gamma: {}", *c.gamma));
        if (c.bypass) parts.push_back(fmt::format("bypass: {}", *c.bypass));
        line("network", fmt::format("{{{}}}", fmt::join(parts, ", ")));
    }
    if (c.model) line("model", path(*c.model));
    if (c.bn_bits) line("bn_bits", fmt::format("{}", *c.bn_bits));
    if (c.input) line("input", *c.input == "synthetic" ? quoted("synthetic") : path(*c.input));
    if (c.crop) line("crop", fmt::format("{}", *c.crop));
    if (c.weights) line("weights", path(*c.weights));
    if (c.expected) line("expected", path(*c.expected));
    if (c.seed) line("seed", fmt::format("{}", *c.seed));
    if (c.opp) line("opp", opp_is_file(*c.opp) ? path(*c.opp) : quoted(*c.opp));
    if (c.tiles) line("tiles", quoted(session::tiles_name(*c.tiles)));
    if (c.deploy) line("deploy", quoted(deploy::deploy_style_name(*c.deploy)));
    if (c.l1_budget_bytes) line("l1_budget_bytes", fmt::format("{}", *c.l1_budget_bytes));
    if (c.l2_budget_bytes) line("l2_budget_bytes", fmt::format("{}", *c.l2_budget_bytes));
    if (c.frames) line("frames", fmt::format("{}", *c.frames));
    if (c.check) line("check", quoted(session::check_name(*c.check)));
    for (const auto& [root, settings] : {std::pair{"platform", &c.platform}, std::pair{"power", &c.power}}) {
        if (settings->empty()) continue;
        out += std::string(root) + ":\n";
        for (const session::PlatformSetting& s : last_of_each(*settings)) {
            // The power model's keys are stored as power.*; under power: they are written without it.
            const std::string key = std::string(root) == "power" ? s.path.substr(6) : s.path;
            out += fmt::format("  {}: {}\n", quoted(key), s.value);
        }
    }
    return out;
}

std::string hash_hex(const std::string& text) {
    uint64_t h = 1469598103934665603ull;
    for (const unsigned char ch : text) {
        h ^= ch;
        h *= 1099511628211ull;
    }
    return fmt::format("{:016x}", h);
}

ResolvedPoint resolve_point(const Point& p, const std::string& sweep_file) {
    ResolvedPoint r{default_config(), power::default_power_config(), {}, {}, {}};
    if (p.choices.opp) apply_opp(r.platform, *p.choices.opp, "opp");
    session::apply_platform(r.platform, p.choices.platform);
    session::apply_platform(r.power, p.choices.power);
    const std::string base_dir = fs::path(sweep_file).parent_path().string();
    r.run_file = run_file_text(p.choices, true, base_dir.empty() ? "." : base_dir);
    r.hash = hash_hex(run_file_text(p.choices, false, base_dir.empty() ? "." : base_dir) + "---\n" +
                      r.platform.dump_yaml() + "---\n" + r.power.dump_yaml());
    r.op_point = fmt::format("{:g}/{:g} MHz {:g}/{:g} V", r.platform.get_double("clocks.fc_mhz"),
                             r.platform.get_double("clocks.cl_mhz"), r.platform.get_double("clocks.fc_vdd_v"),
                             r.platform.get_double("clocks.cl_vdd_v"));
    return r;
}

} // namespace gap8::sweep
