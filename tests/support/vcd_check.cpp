#include "tests/support/vcd_check.h"

#include <regex>
#include <set>
#include <sstream>

#include <fmt/format.h>

namespace gap8::test {

const VcdVar* VcdDump::var(const std::string& path) const {
    for (const VcdVar& v : vars)
        if (v.path == path) return &v;
    return nullptr;
}

const std::vector<VcdChange>& VcdDump::of(const std::string& path) const { return changes.at(path); }

uint64_t vcd_number(const std::string& value) {
    if (value.find_first_of("xXzZ") != std::string::npos) throw std::invalid_argument("x or z: " + value);
    return std::stoull(value, nullptr, 2);
}

namespace {

bool is_bits(const std::string& s) {
    return !s.empty() && s.find_first_not_of("01xXzZ") == std::string::npos;
}

} // namespace

VcdDump read_vcd_strict(std::istream& in) {
    VcdDump d;
    std::map<std::string, std::size_t> by_id; // id -> vars index
    std::vector<std::string> scope;
    bool defined = false, in_dumpvars = false, time_seen = false;
    uint64_t line_no = 0;
    std::string line;
    auto fail = [&](const std::string& why) { throw VcdError(fmt::format("line {}: {}", line_no, why)); };
    std::string pending_keyword;
    while (std::getline(in, line)) {
        ++line_no;
        if (line.empty()) continue;
        std::istringstream words(line);
        std::vector<std::string> w;
        for (std::string t; words >> t;)
            w.push_back(t);
        if (w.empty()) continue;
        if (!defined) {
            const std::string& k = w[0];
            if (w.back() != "$end") fail("a header command must end on its line with $end: " + line);
            if (k == "$version" || k == "$date" || k == "$comment") continue;
            if (k == "$timescale") {
                if (w.size() != 3) fail("$timescale needs one value");
                static const std::regex ts("(1|10|100)(s|ms|us|ns|ps|fs)");
                if (!std::regex_match(w[1], ts)) fail("bad timescale " + w[1]);
                if (!d.timescale.empty()) fail("a second $timescale");
                d.timescale = w[1];
            } else if (k == "$scope") {
                if (w.size() != 4 || w[1] != "module") fail("expected $scope module NAME $end");
                scope.push_back(w[2]);
                std::string path;
                for (const std::string& s : scope)
                    path += (path.empty() ? "" : ".") + s;
                d.scopes.push_back(path);
            } else if (k == "$upscope") {
                if (scope.empty()) fail("$upscope without a $scope");
                scope.pop_back();
            } else if (k == "$var") {
                if (w.size() != 6) fail("expected $var TYPE WIDTH ID NAME $end");
                if (scope.empty()) fail("a $var outside every scope");
                VcdVar v;
                v.type = w[1];
                if (v.type != "wire" && v.type != "reg" && v.type != "integer" && v.type != "real")
                    fail("unknown var type " + v.type);
                v.width = uint32_t(std::stoul(w[2]));
                if (v.width == 0 || v.width > 64) fail("bad width " + w[2]);
                if (v.type == "real" && v.width != 64) fail("a real is 64 bits wide");
                v.id = w[3];
                for (char c : v.id)
                    if (c < 33 || c > 126) fail("identifier of a non-printable character");
                if (by_id.count(v.id)) fail("identifier " + v.id + " declared twice");
                for (const std::string& s : scope)
                    v.path += s + ".";
                v.path += w[4];
                if (d.var(v.path)) fail("variable " + v.path + " declared twice");
                by_id[v.id] = d.vars.size();
                d.changes[v.path];
                d.vars.push_back(v);
            } else if (k == "$enddefinitions") {
                if (!scope.empty()) fail("$enddefinitions inside a scope");
                if (d.timescale.empty()) fail("no $timescale");
                if (d.vars.empty()) fail("no variables");
                defined = true;
            } else {
                fail("unknown header command " + k);
            }
            continue;
        }
        const std::string& t = w[0];
        if (t[0] == '#') {
            if (w.size() != 1) fail("a time line holds the time alone");
            const uint64_t time = std::stoull(t.substr(1));
            if (time_seen && time <= d.last_time)
                fail(fmt::format("time #{} after #{}: time must increase", time, d.last_time));
            d.last_time = time;
            time_seen = true;
            continue;
        }
        if (t == "$dumpvars") {
            if (in_dumpvars) fail("$dumpvars inside $dumpvars");
            in_dumpvars = true;
            continue;
        }
        if (t == "$end") {
            if (!in_dumpvars) fail("$end without $dumpvars");
            in_dumpvars = false;
            continue;
        }
        if (!time_seen) fail("a value change before the first time");
        std::string value, id;
        if (t[0] == 'b' || t[0] == 'B' || t[0] == 'r' || t[0] == 'R') {
            if (w.size() != 2) fail("expected a vector or real value and an identifier");
            value = t.substr(1);
            id = w[1];
        } else {
            if (w.size() != 1 || t.size() < 2) fail("expected a scalar value and its identifier");
            value = t.substr(0, 1);
            id = t.substr(1);
            if (!is_bits(value)) fail("bad scalar value " + value);
        }
        auto it = by_id.find(id);
        if (it == by_id.end()) fail("identifier " + id + " used before it is declared");
        const VcdVar& v = d.vars[it->second];
        const char kind = char(std::tolower(t[0]));
        if (v.type == "real") {
            if (kind != 'r') fail("a non-real value for real " + v.path);
            std::size_t used = 0;
            std::stod(value, &used);
            if (used != value.size()) fail("bad real " + value);
        } else {
            if (kind == 'r') fail("a real value for " + v.path);
            if (kind != 'b' && v.width != 1)
                fail("a scalar value for the " + std::to_string(v.width) + "-bit " + v.path);
            if (!is_bits(value)) fail("bad bits " + value);
            if (value.size() > v.width)
                fail(fmt::format("{} bits for the {}-bit {}", value.size(), v.width, v.path));
        }
        d.changes[v.path].push_back({d.last_time, value});
        ++d.value_changes;
    }
    if (!defined) throw VcdError("no $enddefinitions");
    if (in_dumpvars) throw VcdError("$dumpvars without its $end");
    return d;
}

} // namespace gap8::test
