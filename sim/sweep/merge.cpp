#include "sim/sweep/merge.h"

#include <filesystem>
#include <map>

#include <fmt/format.h>

#include "sim/config/config.h"
#include "sim/sweep/results.h"
#include "sim/trace/folder_lock.h"

namespace gap8::sweep {

MergeSummary merge_sweeps(const std::vector<std::string>& dirs, const std::string& out) {
    if (dirs.empty()) throw config::ConfigError("sweep merge: no folder to merge");
    std::optional<nlohmann::json> first;
    std::string first_dir;
    std::map<int, std::pair<Row, std::string>> by_point; // the row and the folder it came from
    for (const std::string& dir : dirs) {
        const std::optional<nlohmann::json> m = read_manifest(dir);
        if (!m)
            throw config::ConfigError(fmt::format("{}: no sweep.json: not a gap8sim sweep's folder", dir));
        if (!first) {
            first = m;
            first_dir = dir;
        } else {
            if ((*m)["sweep_hash"] != (*first)["sweep_hash"])
                throw config::ConfigError(
                    fmt::format("{} and {} hold different sweeps (sweep hash {} and {}, from {} and {}): "
                                "refusing to mix them",
                                first_dir, dir, (*first)["sweep_hash"].get<std::string>(),
                                (*m)["sweep_hash"].get<std::string>(), (*first).value("sweep_file", "?"),
                                (*m).value("sweep_file", "?")));
            if ((*m)["gap8sim"] != (*first)["gap8sim"])
                throw config::ConfigError(fmt::format("{} and {} were written by different gap8sim builds "
                                                      "({} and {}): refusing to mix results of "
                                                      "two commits",
                                                      first_dir, dir, (*first)["gap8sim"].dump(),
                                                      (*m)["gap8sim"].dump()));
        }
        for (Row& row : read_rows(dir + "/results.jsonl")) {
            const int point = row["point"].get<int>();
            const auto it = by_point.find(point);
            if (it == by_point.end()) {
                by_point.emplace(point, std::pair{std::move(row), dir});
                continue;
            }
            const bool old_ok = it->second.first.value("status", "") == "ok",
                       new_ok = row.value("status", "") == "ok";
            if (old_ok && new_ok && it->second.first.dump() != row.dump())
                throw config::ConfigError(fmt::format("point {} has different results in {} and {}", point,
                                                      it->second.second, dir));
            if (!old_ok && new_ok) it->second = {std::move(row), dir};
        }
    }
    std::filesystem::create_directories(out);
    const trace::FolderLock lock(out);
    if (const auto existing = read_manifest(out))
        if ((*existing)["sweep_hash"] != (*first)["sweep_hash"] ||
            (*existing)["gap8sim"] != (*first)["gap8sim"])
            if (std::find(dirs.begin(), dirs.end(), out) == dirs.end())
                throw config::ConfigError(
                    fmt::format("{}/sweep.json: this folder holds another sweep's results", out));
    MergeSummary summary;
    summary.points = (*first)["points"].get<size_t>();
    std::vector<Row> rows;
    for (auto& [point, entry] : by_point) {
        if (entry.first.value("status", "") != "ok") ++summary.failed;
        rows.push_back(std::move(entry.first));
    }
    for (size_t i = 0; i < summary.points; ++i)
        if (!by_point.count(static_cast<int>(i))) summary.missing.push_back(static_cast<int>(i));
    summary.rows = rows.size();
    nlohmann::ordered_json manifest;
    for (const auto& [key, value] : first->items())
        manifest[key] = value;
    manifest["shard"] = nullptr;
    manifest["merged_from"] = dirs;
    const std::vector<std::string> params = (*first)["params"].get<std::vector<std::string>>();
    write_results(out, std::move(rows), params);
    write_manifest(out, manifest);
    return summary;
}

} // namespace gap8::sweep
