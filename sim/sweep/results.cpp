#include "sim/sweep/results.h"

#include <algorithm>
#include <cstring>
#include <fstream>
#include <sstream>

#include <fmt/format.h>

#include "sim/config/config.h"
#include "sim/trace/atomic_file.h"

namespace gap8::sweep {

const std::vector<Column> kResultColumns = {
    {"network", "what ran: the family's variant (resblock-g0.25-bypass) or the model's id"},
    {"opp", "the point's operating point preset or file (empty: none)"},
    {"op_point", "the resolved clocks and supplies, \"FC/cluster MHz FC/cluster V\""},
    {"fc_mhz", "FC clock, MHz"},
    {"cl_mhz", "cluster clock, MHz"},
    {"fc_vdd_v", "FC/SoC supply, V"},
    {"cl_vdd_v", "cluster supply, V"},
    {"cores", "cluster cores that ran the layers"},
    {"deploy", "deployment style that ran (v3, dory-gap8)"},
    {"frames", "inferences run"},
    {"cluster_cycles", "cluster cycles of one inference (first layer marker to last), mean over the frames"},
    {"fc_cycles", "FC cycles of the same interval, mean over the frames"},
    {"latency_ms", "time of one inference, ms"},
    {"fps", "inferences per second, 1000 / latency_ms"},
    {"fc_power_mW", "average power of the FC/SoC domain during an inference, mW"},
    {"cl_power_mW", "average power of the cluster domain, mW"},
    {"power_mW", "both domains, mW"},
    {"fc_energy_uJ", "energy per inference of the FC/SoC domain, uJ"},
    {"cl_energy_uJ", "energy per inference of the cluster domain, uJ"},
    {"energy_uJ", "energy per inference, both domains, uJ"},
    {"l2_peak_bytes",
     "L2 peak of the plan under DORY's prefetching allocator (the deployment's layout), bytes"},
    {"l2_peak_dynamic_bytes", "L2 peak under the dynamic allocator, bytes"},
    {"l2_peak_incremental_bytes", "L2 peak under the incremental allocator, bytes"},
    {"l1_peak_bytes", "largest L1 footprint of a layer's tiles, bytes"},
    {"l2_fits", "the DORY-prefetch L2 peak fits in L2 (true/false)"},
    {"check", "the run's check result (none, passed, mismatch)"},
    {"gap8sim_version", "the simulator's version"},
    {"gap8sim_commit", "the commit it was built from"},
};

namespace {

/// A mean of a frames' field: an integer when it is one.
nlohmann::json mean_of(const nlohmann::json& frames, const char* field) {
    if (!frames.is_array() || frames.empty()) return nullptr;
    double sum = 0;
    for (const auto& f : frames)
        sum += f.value(field, 0.0);
    const double mean = sum / static_cast<double>(frames.size());
    if (mean == static_cast<double>(static_cast<uint64_t>(mean))) return static_cast<uint64_t>(mean);
    return mean;
}

nlohmann::json at(const nlohmann::json& j, std::initializer_list<const char*> path) {
    const nlohmann::json* n = &j;
    for (const char* key : path) {
        if (!n->is_object() || !n->contains(key)) return nullptr;
        n = &(*n)[key];
    }
    return *n;
}

nlohmann::json scaled(const nlohmann::json& v, double factor) {
    return v.is_number() ? nlohmann::json(v.get<double>() * factor) : nlohmann::json(nullptr);
}

/// A parameter's value as the YAML scalar reads: a bool, an integer, a real or the text.
nlohmann::json param_value(const YAML::Node& v) {
    if (!v.IsDefined() || !v.IsScalar()) return nullptr;
    const std::string& s = v.Scalar();
    if (v.Tag() != "!") { // a quoted scalar stays text
        if (s == "true" || s == "false") return s == "true";
        try {
            size_t used = 0;
            const long long i = std::stoll(s, &used);
            if (used == s.size()) return i;
        } catch (const std::exception&) {
        }
        try {
            size_t used = 0;
            const double d = std::stod(s, &used);
            if (used == s.size()) return d;
        } catch (const std::exception&) {
        }
    }
    return s;
}

std::vector<std::string> lines_of(const std::string& text) {
    std::vector<std::string> out;
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);) {
        while (!line.empty() && (line.back() == '\r' || line.back() == ' '))
            line.pop_back();
        // The run's progress line (a terminal's) is not an error.
        if (const size_t cr = line.rfind('\r'); cr != std::string::npos) line = line.substr(cr + 1);
        if (!line.empty()) out.push_back(line);
    }
    return out;
}

std::string csv_field(const nlohmann::json& v) {
    if (v.is_null()) return "";
    std::string s = v.is_string() ? v.get<std::string>() : v.dump();
    if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
    std::string q = "\"";
    for (const char c : s)
        q += c == '"' ? std::string("\"\"") : std::string(1, c);
    return q + "\"";
}

} // namespace

Row make_row(const Point& p, const ResolvedPoint& r, const PlanSummary& plan, const ChildOutcome& child,
             std::string_view version, std::string_view commit) {
    nlohmann::json report;
    if (!child.out.empty()) {
        report = nlohmann::json::parse(child.out, nullptr, false);
        if (!report.is_object() || !report.contains("network")) report = nullptr;
    }
    const bool ran = child.signal == 0 && child.exit_status == 0 && !report.is_null();
    Row row;
    row["point"] = p.index;
    row["status"] = ran ? "ok" : "failed";
    row["config_hash"] = r.hash;
    nlohmann::ordered_json params = nlohmann::ordered_json::object();
    for (const auto& [name, value] : p.params)
        params[name] = param_value(value);
    row["params"] = params;
    const nlohmann::json& avg = at(report, {"average"});
    row["network"] = at(report, {"network", "id"});
    row["opp"] = p.choices.opp ? nlohmann::json(*p.choices.opp) : nlohmann::json(nullptr);
    row["op_point"] = r.op_point;
    row["fc_mhz"] = at(report, {"fc_mhz"});
    row["cl_mhz"] = at(report, {"cl_mhz"});
    row["fc_vdd_v"] = at(report, {"vdd_v", "fc"});
    row["cl_vdd_v"] = at(report, {"vdd_v", "cluster"});
    row["cores"] = at(report, {"cores"});
    row["deploy"] = at(report, {"deploy", "style"});
    row["frames"] = at(report, {"frames_requested"});
    row["cluster_cycles"] = mean_of(at(report, {"frames"}), "cluster_cycles");
    row["fc_cycles"] = mean_of(at(report, {"frames"}), "fc_cycles");
    row["latency_ms"] = at(avg, {"time_ms"});
    row["fps"] = at(avg, {"fps"});
    row["fc_power_mW"] = at(avg, {"power", "fc_power_mW"});
    row["cl_power_mW"] = at(avg, {"power", "cl_power_mW"});
    row["power_mW"] = at(avg, {"power", "power_mW"});
    row["fc_energy_uJ"] = scaled(at(avg, {"power", "fc_energy_J"}), 1e6);
    row["cl_energy_uJ"] = scaled(at(avg, {"power", "cl_energy_J"}), 1e6);
    row["energy_uJ"] = scaled(at(avg, {"power", "energy_J"}), 1e6);
    row["l2_peak_bytes"] = at(plan.totals, {"l2_peak_dory_prefetch_bytes"});
    row["l2_peak_dynamic_bytes"] = at(plan.totals, {"l2_peak_dynamic_bytes"});
    row["l2_peak_incremental_bytes"] = at(plan.totals, {"l2_peak_incremental_bytes"});
    row["l1_peak_bytes"] = at(plan.totals, {"l1_peak_footprint_bytes"});
    row["l2_fits"] = at(plan.totals, {"l2_fits_dory_prefetch"});
    row["check"] = at(report, {"check", "result"});
    const nlohmann::json v = at(report, {"gap8sim", "version"}), c = at(report, {"gap8sim", "commit"});
    row["gap8sim_version"] = v.is_null() ? nlohmann::json(std::string(version)) : v;
    row["gap8sim_commit"] = c.is_null() ? nlohmann::json(std::string(commit)) : c;

    const std::vector<std::string> err = lines_of(child.err);
    std::string error;
    if (child.signal)
        error = fmt::format("killed by signal {} ({})", child.signal, strsignal(child.signal));
    else if (child.exit_status != 0)
        error = fmt::format("exit status {}{}{}", child.exit_status, err.empty() ? "" : ": ",
                            fmt::join(err, " | "));
    else if (report.is_null())
        error = "the run printed no report";
    if (!plan.error.empty()) error += (error.empty() ? "plan: " : " | plan: ") + plan.error;
    if (error.size() > 2000) error = error.substr(0, 2000) + " ...";
    row["error"] = error.empty() ? nlohmann::json(nullptr) : nlohmann::json(error);
    row["warnings"] = ran ? nlohmann::json(err) : nlohmann::json::array();
    return row;
}

std::string csv_header(const std::vector<std::string>& param_names) {
    std::vector<std::string> cols = {"point", "status", "config_hash"};
    for (const std::string& n : param_names)
        cols.push_back(csv_field("param." + n));
    for (const Column& c : kResultColumns)
        cols.push_back(c.name);
    cols.push_back("error");
    return fmt::format("{}\n", fmt::join(cols, ","));
}

std::string csv_line(const Row& row, const std::vector<std::string>& param_names) {
    std::vector<std::string> cols = {csv_field(row.value("point", nlohmann::json())),
                                     csv_field(row.value("status", nlohmann::json())),
                                     csv_field(row.value("config_hash", nlohmann::json()))};
    const nlohmann::json params = row.value("params", nlohmann::json::object());
    for (const std::string& n : param_names)
        cols.push_back(csv_field(params.value(n, nlohmann::json())));
    for (const Column& c : kResultColumns)
        cols.push_back(csv_field(row.value(c.name, nlohmann::json())));
    cols.push_back(csv_field(row.value("error", nlohmann::json())));
    return fmt::format("{}\n", fmt::join(cols, ","));
}

std::vector<Row> read_rows(const std::string& jsonl_path, int* bad_lines) {
    std::vector<Row> rows;
    std::ifstream in(jsonl_path);
    int bad = 0;
    for (std::string line; std::getline(in, line);) {
        if (line.empty()) continue;
        Row row = Row::parse(line, nullptr, false);
        if (row.is_object() && row.contains("point") && row["point"].is_number_integer() &&
            row.contains("config_hash"))
            rows.push_back(std::move(row));
        else
            ++bad;
    }
    if (bad_lines) *bad_lines = bad;
    return rows;
}

void write_results(const std::string& dir, std::vector<Row> rows,
                   const std::vector<std::string>& param_names) {
    std::stable_sort(rows.begin(), rows.end(), [](const Row& a, const Row& b) {
        return a["point"].get<int>() < b["point"].get<int>();
    });
    trace::AtomicFile jsonl(dir + "/results.jsonl"), csv(dir + "/results.csv");
    csv.write(csv_header(param_names));
    for (const Row& row : rows) {
        jsonl.write(row.dump() + "\n");
        csv.write(csv_line(row, param_names));
    }
    jsonl.commit();
    csv.commit();
}

nlohmann::ordered_json manifest_json(const std::string& sweep_file, const std::string& hash, size_t points,
                                     const std::vector<std::string>& param_names,
                                     const std::optional<std::string>& shard, std::string_view version,
                                     std::string_view commit) {
    return {{"gap8sim", {{"version", version}, {"commit", commit}}},
            {"sweep_file", sweep_file},
            {"sweep_hash", hash},
            {"points", points},
            {"params", param_names},
            {"shard", shard ? nlohmann::json(*shard) : nlohmann::json(nullptr)}};
}

std::string sweep_hash(const std::vector<std::string>& point_hashes) {
    return hash_hex(fmt::format("{}", fmt::join(point_hashes, "\n")));
}

std::optional<nlohmann::json> read_manifest(const std::string& dir) {
    const std::string path = dir + "/sweep.json";
    std::ifstream in(path);
    if (!in) return std::nullopt;
    std::stringstream text;
    text << in.rdbuf();
    nlohmann::json j = nlohmann::json::parse(text.str(), nullptr, false);
    if (!j.is_object() || !j.contains("sweep_hash") || !j.contains("gap8sim") || !j.contains("params") ||
        !j.contains("points"))
        throw config::ConfigError(
            fmt::format("{}: not a sweep's manifest (sweep.json as gap8sim sweep writes it)", path));
    return j;
}

void write_manifest(const std::string& dir, const nlohmann::ordered_json& manifest) {
    trace::AtomicFile f(dir + "/sweep.json");
    f.write(manifest.dump(2) + "\n");
    f.commit();
}

} // namespace gap8::sweep
