#include "sim/profile/profile_report.h"

#include <algorithm>
#include <map>

#include <fmt/format.h>

namespace gap8::profile {

namespace {

void write_row(std::FILE* out, const std::string& scope, const std::string& core, const char* kind,
               const std::string& name, const Cost& c) {
    if (c.total_cycles() == 0 && c.instructions == 0) return;
    std::string row =
        fmt::format("{}\t{}\t{}\t{}\t{}\t{}", scope, core, kind, name, c.total_cycles(), c.instructions);
    for (uint64_t v : c.cycles)
        row += fmt::format("\t{}", v);
    fmt::print(out, "{}\n", row);
}

/// Function indices by cycles, most first (ties by name, for a stable file).
std::vector<uint32_t> by_cycles(const std::vector<Cost>& costs, const FunctionTable& fns) {
    std::vector<uint32_t> order(costs.size());
    for (uint32_t i = 0; i < order.size(); ++i)
        order[i] = i;
    std::stable_sort(order.begin(), order.end(), [&](uint32_t a, uint32_t b) {
        const uint64_t ca = costs[a].total_cycles(), cb = costs[b].total_cycles();
        return ca != cb ? ca > cb : fns.name(a) < fns.name(b);
    });
    return order;
}

} // namespace

std::string table_header() {
    std::string h = "scope\tcore\tkind\tname\tcycles\tinstructions";
    for (const char* c : kCauseNames)
        h += fmt::format("\t{}", c);
    return h;
}

void write_table(std::FILE* out, const Profile& p, TimePs end) {
    fmt::print(out, "{}\n", table_header());
    const FunctionTable& fns = p.functions();
    for (const auto& core : p.cores()) {
        const std::vector<Cost> costs = core->by_function(end);
        for (uint32_t f : by_cycles(costs, fns))
            write_row(out, "all", core->name(), "function", fns.name(f), costs[f]);
    }
    for (std::size_t k = 0; k < p.layer_names().size(); ++k) {
        const std::string scope = fmt::format("L{}:{}", k, p.layer_names()[k]);
        for (std::size_t c = 0; c < p.cores().size(); ++c) {
            const std::vector<Cost>& costs = p.layer(k)[c];
            for (uint32_t f : by_cycles(costs, fns))
                write_row(out, scope, p.cores()[c]->name(), "function", fns.name(f), costs[f]);
            std::vector<Cost> regions(p.region_names().size());
            for (uint32_t f = 0; f < costs.size(); ++f)
                regions[p.function_regions()[f]].add(costs[f]);
            for (std::size_t r = 0; r < regions.size(); ++r)
                write_row(out, scope, p.cores()[c]->name(), "region", p.region_names()[r], regions[r]);
        }
    }
}

void write_folded(std::FILE* out, const Profile& p, TimePs end) {
    const FunctionTable& fns = p.functions();
    for (const auto& core : p.cores()) {
        const std::vector<Cost> costs = core->by_stack(end);
        const std::vector<StackNode>& nodes = core->stacks();
        // Sorted by the stack's text, so that the file is the same from run to run.
        std::map<std::string, uint64_t> lines;
        for (std::size_t n = 1; n < nodes.size(); ++n) {
            const uint64_t cycles = costs[n].total_cycles();
            if (cycles == 0) continue;
            std::vector<uint32_t> chain;
            for (uint32_t i = uint32_t(n); i != 0; i = nodes[i].parent)
                chain.push_back(nodes[i].function);
            std::string text = core->name();
            for (auto it = chain.rbegin(); it != chain.rend(); ++it)
                text += ";" + fns.name(*it);
            lines[text] += cycles;
        }
        for (const auto& [text, cycles] : lines)
            fmt::print(out, "{} {}\n", text, cycles);
    }
}

std::vector<TopFunction> top_functions(const Profile& p, TimePs end, std::size_t n) {
    const FunctionTable& fns = p.functions();
    std::vector<Cost> sum(fns.size());
    for (const auto& core : p.cores()) {
        const std::vector<Cost> costs = core->by_function(end);
        for (std::size_t f = 0; f < costs.size(); ++f)
            sum[f].add(costs[f]);
    }
    std::vector<TopFunction> top;
    for (uint32_t f : by_cycles(sum, fns)) {
        if (top.size() == n || sum[f].total_cycles() == 0) break;
        const uint64_t sleep = sum[f].cycles[static_cast<std::size_t>(Cause::Sleep)];
        const uint64_t running = sum[f].cycles[static_cast<std::size_t>(Cause::Running)];
        top.push_back({fns.name(f), sum[f].total_cycles(), sum[f].instructions,
                       sum[f].total_cycles() - sleep - running, sleep});
    }
    return top;
}

} // namespace gap8::profile
