#include "sim/regress/baseline.h"

#include <fstream>
#include <set>
#include <sstream>

#include <fmt/format.h>

namespace gap8::regress {

namespace {

using json = nlohmann::json;

/// Reads one document's fields, each error naming the file and the JSON path.
class Reader {
  public:
    explicit Reader(std::string file) : file_(std::move(file)) {}

    [[noreturn]] void fail(const std::string& path, const std::string& what) const {
        throw BaselineError(fmt::format("{}: {}{}{}", file_, path, path.empty() ? "" : ": ", what));
    }

    /// `value` is an object whose keys are all in `allowed`.
    void object(const json& value, const std::string& path, const std::set<std::string>& allowed) const {
        if (!value.is_object()) fail(path, fmt::format("expected an object, got {}", value.dump()));
        for (const auto& [key, v] : value.items())
            if (!allowed.count(key)) fail(join(path, key), "unknown field");
    }
    const json& field(const json& object, const std::string& path, const char* key) const {
        const auto it = object.find(key);
        if (it == object.end()) fail(join(path, key), "missing");
        return *it;
    }
    std::string string(const json& object, const std::string& path, const char* key) const {
        const json& v = field(object, path, key);
        if (!v.is_string() || v.get<std::string>().empty())
            fail(join(path, key), fmt::format("expected a non-empty string, got {}", v.dump()));
        return v.get<std::string>();
    }
    const json& array(const json& object, const std::string& path, const char* key) const {
        const json& v = field(object, path, key);
        if (!v.is_array()) fail(join(path, key), fmt::format("expected an array, got {}", v.dump()));
        return v;
    }
    double number(const json& object, const std::string& path, const char* key, bool integer) const {
        const json& v = field(object, path, key);
        if (integer ? !v.is_number_unsigned() : !(v.is_number() && v.get<double>() >= 0))
            fail(join(path, key),
                 fmt::format("expected {}, got {}",
                             integer ? "a non-negative integer" : "a non-negative number", v.dump()));
        return integer ? static_cast<double>(v.get<uint64_t>()) : v.get<double>();
    }
    static std::string join(const std::string& path, const std::string& key) {
        return path.empty() ? key : path + "." + key;
    }

  private:
    std::string file_;
};

LayerRecord parse_layer(const Reader& r, const json& j, const std::string& path,
                        const std::vector<std::size_t>& metrics) {
    std::set<std::string> allowed = {"frame", "layer"};
    for (const std::size_t m : metrics)
        allowed.insert(kMetrics[m].name);
    if (j.is_object())
        for (const auto& [key, v] : j.items())
            if (!allowed.count(key) && find_metric(key))
                r.fail(Reader::join(path, key), "a metric the baseline's \"metrics\" does not list");
    r.object(j, path, allowed);
    LayerRecord l;
    const double frame = r.number(j, path, "frame", true);
    if (frame < 1) r.fail(Reader::join(path, "frame"), "frames count from 1");
    l.frame = static_cast<int>(frame);
    l.layer = r.string(j, path, "layer");
    for (const std::size_t m : metrics)
        l.values[m] = r.number(j, path, kMetrics[m].name, kMetrics[m].integer);
    return l;
}

RunRecord parse_run(const Reader& r, const json& j, const std::string& path,
                    const std::vector<std::size_t>& metrics) {
    r.object(j, path, {"name", "run_file", "sha256", "inputs", "network", "layers"});
    RunRecord run;
    run.name = r.string(j, path, "name");
    run.run_file = r.string(j, path, "run_file");
    run.sha256 = r.string(j, path, "sha256");
    run.network = r.string(j, path, "network");
    const json& inputs = r.array(j, path, "inputs");
    for (std::size_t i = 0; i < inputs.size(); ++i) {
        const std::string p = fmt::format("{}.inputs[{}]", path, i);
        r.object(inputs[i], p, {"key", "path", "sha256"});
        run.inputs.push_back({r.string(inputs[i], p, "key"), r.string(inputs[i], p, "path"),
                              r.string(inputs[i], p, "sha256")});
    }
    const json& layers = r.array(j, path, "layers");
    if (layers.empty())
        r.fail(Reader::join(path, "layers"),
               "no layers: a run that compares nothing would pass vacuously (re-record the baseline)");
    std::set<std::string> seen;
    for (std::size_t i = 0; i < layers.size(); ++i) {
        const std::string p = fmt::format("{}.layers[{}]", path, i);
        LayerRecord l = parse_layer(r, layers[i], p, metrics);
        if (!seen.insert(layer_label(l)).second) r.fail(p, fmt::format("layer {} twice", layer_label(l)));
        run.layers.push_back(std::move(l));
    }
    return run;
}

} // namespace

std::string layer_label(const LayerRecord& layer) {
    return layer.frame == 1 ? layer.layer : fmt::format("frame {} {}", layer.frame, layer.layer);
}

nlohmann::ordered_json baseline_json(const Baseline& b) {
    nlohmann::ordered_json metrics = nlohmann::ordered_json::array();
    for (const std::size_t m : b.metrics)
        metrics.push_back(kMetrics[m].name);
    nlohmann::ordered_json runs = nlohmann::ordered_json::array();
    for (const RunRecord& run : b.runs) {
        nlohmann::ordered_json inputs = nlohmann::ordered_json::array();
        for (const InputFile& f : run.inputs)
            inputs.push_back({{"key", f.key}, {"path", f.path}, {"sha256", f.sha256}});
        nlohmann::ordered_json layers = nlohmann::ordered_json::array();
        for (const LayerRecord& l : run.layers) {
            nlohmann::ordered_json layer = {{"frame", l.frame}, {"layer", l.layer}};
            for (const std::size_t m : b.metrics) {
                if (kMetrics[m].integer)
                    layer[kMetrics[m].name] = static_cast<uint64_t>(*l.values[m]);
                else
                    layer[kMetrics[m].name] = *l.values[m];
            }
            layers.push_back(std::move(layer));
        }
        runs.push_back({{"name", run.name},
                        {"run_file", run.run_file},
                        {"sha256", run.sha256},
                        {"inputs", std::move(inputs)},
                        {"network", run.network},
                        {"layers", std::move(layers)}});
    }
    return {{"format", kBaselineFormat},
            {"version", kBaselineVersion},
            {"gap8sim", {{"version", b.gap8sim_version}, {"commit", b.gap8sim_commit}}},
            {"metrics", std::move(metrics)},
            {"runs", std::move(runs)}};
}

Baseline parse_baseline(const json& doc, const std::string& file) {
    const Reader r(file);
    if (!doc.is_object() || doc.value("format", json()) != kBaselineFormat)
        r.fail("",
               fmt::format("not a gap8sim regress baseline (no \"format\": \"{}\"; gap8sim regress record "
                           "writes one)",
                           kBaselineFormat));
    r.object(doc, "", {"format", "version", "gap8sim", "metrics", "runs"});
    const json& version = r.field(doc, "", "version");
    if (version != kBaselineVersion)
        r.fail("version",
               fmt::format("{}: this gap8sim reads version {} baselines (re-record it with gap8sim "
                           "regress record)",
                           version.dump(), kBaselineVersion));
    Baseline b;
    const json& build = r.field(doc, "", "gap8sim");
    r.object(build, "gap8sim", {"version", "commit"});
    b.gap8sim_version = r.string(build, "gap8sim", "version");
    b.gap8sim_commit = r.string(build, "gap8sim", "commit");
    const json& metrics = r.array(doc, "", "metrics");
    if (metrics.empty()) r.fail("metrics", "no metrics: a check would compare nothing");
    std::set<std::size_t> chosen;
    for (std::size_t i = 0; i < metrics.size(); ++i) {
        const std::string p = fmt::format("metrics[{}]", i);
        if (!metrics[i].is_string())
            r.fail(p, fmt::format("expected a metric name, got {}", metrics[i].dump()));
        try {
            if (!chosen.insert(metric_index(metrics[i].get<std::string>(), p)).second)
                r.fail(p, metrics[i].get<std::string>() + " twice");
        } catch (const std::invalid_argument& e) {
            throw BaselineError(file + ": " + e.what());
        }
    }
    b.metrics.assign(chosen.begin(), chosen.end());
    const json& runs = r.array(doc, "", "runs");
    if (runs.empty()) r.fail("runs", "no runs: a check would compare nothing (record at least one run file)");
    std::set<std::string> names;
    for (std::size_t i = 0; i < runs.size(); ++i) {
        RunRecord run = parse_run(r, runs[i], fmt::format("runs[{}]", i), b.metrics);
        if (!names.insert(run.name).second)
            r.fail(fmt::format("runs[{}].name", i), fmt::format("run {} twice", run.name));
        b.runs.push_back(std::move(run));
    }
    return b;
}

Baseline read_baseline(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw BaselineError(path + ": cannot open the baseline");
    std::stringstream text;
    text << in.rdbuf();
    json doc;
    try {
        doc = json::parse(text.str());
    } catch (const json::parse_error& e) {
        throw BaselineError(fmt::format("{}: not JSON ({})", path, e.what()));
    }
    return parse_baseline(doc, path);
}

} // namespace gap8::regress
