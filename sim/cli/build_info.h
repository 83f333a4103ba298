#pragma once
// What built this gap8sim: the project's version and the git commit of its source, for `--version` and
// every report (the "gap8sim" fields of the --json outputs). The definitions are generated at build time
// (cmake/BuildCommit.cmake), so that a new commit recompiles one small file and nothing else.
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

namespace gap8::cli {

/// The project's version, "0.1.0" (CMakeLists.txt's project()).
std::string_view build_version();
/// `git rev-parse --short=7 HEAD` at build time, "-dirty" appended when tracked files differed from it;
/// "unknown" when not built from a git checkout.
std::string_view build_commit();

/// "gap8sim 0.1.0 (commit abcdef0)": the line --version prints.
inline std::string version_line() {
    return "gap8sim " + std::string(build_version()) + " (commit " + std::string(build_commit()) + ")";
}

/// {"version": "0.1.0", "commit": "abcdef0"}: a report's "gap8sim" field.
inline nlohmann::ordered_json build_info_json() {
    return {{"version", build_version()}, {"commit", build_commit()}};
}

/// `report` with the "gap8sim" field first (then the report's fields in their order).
inline nlohmann::ordered_json with_build_info(const nlohmann::ordered_json& report) {
    nlohmann::ordered_json out = {{"gap8sim", build_info_json()}};
    for (const auto& [key, value] : report.items())
        out[key] = value;
    return out;
}

} // namespace gap8::cli
