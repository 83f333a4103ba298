#include "sim/regress/run_files.h"

#include <filesystem>

#include <fmt/format.h>

#include "platform/gap8/opp_presets.h"
#include "sim/regress/file_digest.h"

namespace fs = std::filesystem;

namespace gap8::regress {

namespace {

fs::path baseline_dir(const std::string& baseline_path) {
    return fs::absolute(fs::path(baseline_path)).lexically_normal().parent_path();
}

} // namespace

std::string path_from_baseline(const std::string& path, const std::string& baseline_path) {
    const fs::path target = fs::absolute(fs::path(path)).lexically_normal();
    const fs::path rel = target.lexically_relative(baseline_dir(baseline_path));
    return rel.empty() ? target.string() : rel.generic_string();
}

std::string path_to_baseline_entry(const std::string& recorded, const std::string& baseline_path) {
    const fs::path p(recorded);
    if (p.is_absolute()) return recorded;
    const fs::path dir = fs::path(baseline_path).parent_path();
    return (dir / p).lexically_normal().string();
}

std::string run_name(const std::string& run_file) { return fs::path(run_file).stem().string(); }

std::vector<InputFile> run_inputs(const session::RunChoices& c, const std::string& baseline_path) {
    std::vector<InputFile> out;
    auto add = [&](const char* key, const std::string& path) {
        out.push_back({key, path_from_baseline(path, baseline_path), file_sha256(path)});
    };
    if (c.model) add("model", *c.model);
    if (c.input && *c.input != "synthetic") add("input", *c.input);
    if (c.opp && opp_is_file(*c.opp)) add("opp", *c.opp);
    return out;
}

std::string changed_since_record(const RunRecord& recorded, const std::string& run_file_sha256,
                                 const std::vector<InputFile>& inputs) {
    if (run_file_sha256 != recorded.sha256)
        return fmt::format("the run file {} changed since the baseline was recorded (SHA-256 {}, now {})",
                           recorded.run_file, recorded.sha256, run_file_sha256);
    for (const InputFile& was : recorded.inputs) {
        const InputFile* now = nullptr;
        for (const InputFile& f : inputs)
            if (f.key == was.key) now = &f;
        if (!now) return fmt::format("its {} {} is no longer named by the run file", was.key, was.path);
        if (now->sha256 != was.sha256)
            return fmt::format("its {} {} changed since the baseline was recorded (SHA-256 {}, now {})",
                               was.key, now->path, was.sha256, now->sha256);
    }
    for (const InputFile& f : inputs) {
        bool known = false;
        for (const InputFile& was : recorded.inputs)
            known = known || was.key == f.key;
        if (!known) return fmt::format("its {} {} was not in the baseline", f.key, f.path);
    }
    return "";
}

} // namespace gap8::regress
