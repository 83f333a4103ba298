#include "sim/core/code_regions.h"

#include <algorithm>

#include <fmt/format.h>

namespace gap8 {

namespace {

std::string_view trim(std::string_view s) {
    while (!s.empty() && s.front() == ' ')
        s.remove_prefix(1);
    while (!s.empty() && s.back() == ' ')
        s.remove_suffix(1);
    return s;
}

std::vector<std::string_view> split(std::string_view s, char sep) {
    std::vector<std::string_view> parts;
    for (;;) {
        const std::size_t at = s.find(sep);
        parts.push_back(trim(s.substr(0, at)));
        if (at == std::string_view::npos) return parts;
        s.remove_prefix(at + 1);
    }
}

} // namespace

CodeRegions::CodeRegions(std::vector<std::string> names, std::vector<Range> ranges) {
    if (names.size() + 1 > kMaxRegions)
        throw CodeRegionError(
            fmt::format("{} code regions: at most {} (besides \"other\")", names.size(), kMaxRegions - 1));
    names_.push_back("other");
    for (std::string& n : names) {
        if (n.empty()) throw CodeRegionError("a code region without a name");
        if (n.find('/') != std::string::npos)
            throw CodeRegionError(fmt::format("code region \"{}\": a name may not contain '/'", n));
        if (std::find(names_.begin(), names_.end(), n) != names_.end())
            throw CodeRegionError(
                fmt::format("code region \"{}\" {}", n,
                            n == "other" ? "is the name of what no region holds" : "is named twice"));
        names_.push_back(std::move(n));
    }
    std::sort(ranges.begin(), ranges.end(), [](const Range& a, const Range& b) { return a.lo < b.lo; });
    for (const Range& r : ranges) {
        if (r.region == kOther || r.region >= names_.size())
            throw CodeRegionError(fmt::format("range 0x{:08x}-0x{:08x}: no region {}", r.lo, r.hi, r.region));
        if (r.hi <= r.lo) throw CodeRegionError(fmt::format("range 0x{:08x}-0x{:08x} is empty", r.lo, r.hi));
        if (!ranges_.empty() && r.lo <= ranges_.back().hi) {
            Range& last = ranges_.back();
            if (last.region == r.region) {
                last.hi = std::max(last.hi, r.hi);
                continue;
            }
            if (r.lo < last.hi)
                throw CodeRegionError(fmt::format("code regions \"{}\" (0x{:08x}-0x{:08x}) and \"{}\" "
                                                  "(0x{:08x}-0x{:08x}) overlap",
                                                  names_[last.region], last.lo, last.hi, names_[r.region],
                                                  r.lo, r.hi));
        }
        ranges_.push_back(r);
    }
}

CodeRegions CodeRegions::from_functions(std::span<const CodeRegionSpec> specs,
                                        std::span<const CodeFunction> functions) {
    std::vector<std::string> names;
    for (const CodeRegionSpec& s : specs)
        names.push_back(s.name);
    // A prefix names one region: in two, which one a function belongs to would be an accident of order.
    for (std::size_t i = 0; i < specs.size(); ++i)
        for (const std::string& p : specs[i].prefixes) {
            if (p.empty())
                throw CodeRegionError(fmt::format("code region \"{}\": an empty prefix", specs[i].name));
            for (std::size_t j = 0; j < i; ++j)
                if (std::find(specs[j].prefixes.begin(), specs[j].prefixes.end(), p) !=
                    specs[j].prefixes.end())
                    throw CodeRegionError(fmt::format("prefix \"{}\" is in code regions \"{}\" and \"{}\"", p,
                                                      specs[j].name, specs[i].name));
        }
    // A prefix that no function begins would count nothing, silently: a misspelt name, or a program
    // without that code.
    for (const CodeRegionSpec& s : specs)
        for (const std::string& p : s.prefixes)
            if (std::none_of(functions.begin(), functions.end(),
                             [&](const CodeFunction& f) { return f.name.starts_with(p); }))
                throw CodeRegionError(fmt::format(
                    "code region \"{}\": prefix \"{}\" matches no function of the program", s.name, p));
    struct Match {
        Range range;
        const CodeFunction* function;
    };
    std::vector<Match> matches;
    for (const CodeFunction& f : functions) {
        std::size_t best_len = 0;
        int best = -1;
        for (std::size_t i = 0; i < specs.size(); ++i)
            for (const std::string& p : specs[i].prefixes)
                if (p.size() > best_len && f.name.starts_with(p))
                    best_len = p.size(), best = static_cast<int>(i);
        if (best < 0 || f.hi <= f.lo) continue;
        matches.push_back({{f.lo, f.hi, static_cast<uint8_t>(best + 1)}, &f});
    }
    // Overlaps between regions are refused here, where the functions have names.
    std::sort(matches.begin(), matches.end(),
              [](const Match& a, const Match& b) { return a.range.lo < b.range.lo; });
    // Sorted by start, an overlap of two regions always shows against the range reaching furthest so far.
    const Match* furthest = nullptr;
    for (const Match& b : matches) {
        if (furthest && b.range.lo < furthest->range.hi && b.range.region != furthest->range.region) {
            const Match& a = *furthest;
            throw CodeRegionError(fmt::format(
                "{} (0x{:08x}-0x{:08x}, region \"{}\") and {} (0x{:08x}-0x{:08x}, region \"{}\") overlap",
                a.function->name, a.range.lo, a.range.hi, names[a.range.region - 1], b.function->name,
                b.range.lo, b.range.hi, names[b.range.region - 1]));
        }
        if (!furthest || b.range.hi > furthest->range.hi) furthest = &b;
    }
    std::vector<Range> ranges;
    for (const Match& m : matches)
        ranges.push_back(m.range);
    return CodeRegions(std::move(names), std::move(ranges));
}

CodeRegions::Slice CodeRegions::slice_at(uint32_t pc) const {
    // The first range that ends after pc: pc is in it, or in the gap before it.
    auto it = std::upper_bound(ranges_.begin(), ranges_.end(), pc,
                               [](uint32_t a, const Range& r) { return a < r.hi; });
    if (it != ranges_.end() && it->lo <= pc) return {it->lo, it->hi - 1 - it->lo, it->region};
    const uint32_t lo = it == ranges_.begin() ? 0 : std::prev(it)->hi;
    const uint32_t last = it == ranges_.end() ? ~0u : it->lo - 1;
    return {lo, last - lo, kOther};
}

std::vector<CodeRegionSpec> parse_code_region_specs(std::string_view text) {
    std::vector<CodeRegionSpec> specs;
    for (std::string_view part : split(text, ';')) {
        if (part.empty()) continue; // a trailing ';'
        const std::size_t eq = part.find('=');
        if (eq == std::string_view::npos)
            throw CodeRegionError(
                fmt::format("code region \"{}\": expected NAME=PREFIX[,PREFIX...]", std::string(part)));
        CodeRegionSpec s{std::string(trim(part.substr(0, eq))), {}};
        for (std::string_view p : split(part.substr(eq + 1), ','))
            if (!p.empty()) s.prefixes.emplace_back(p);
        if (s.prefixes.empty())
            throw CodeRegionError(fmt::format("code region \"{}\": no function-name prefix", s.name));
        specs.push_back(std::move(s));
    }
    return specs;
}

} // namespace gap8
