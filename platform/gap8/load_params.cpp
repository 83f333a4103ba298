#include "platform/gap8/load_params.h"

#include <string>
#include <vector>

#include <fmt/format.h>

#include "platform/gap8/param_decls.h"

namespace gap8 {
namespace {

using config::Config;

/// The key's value into the field its declaration names.
void fill(const Config& cfg, const ParamDecl& d, Gap8Params& p) {
    if (const auto* f = std::get_if<Field<uint32_t>>(&d.field))
        (*f)(p) = static_cast<uint32_t>(cfg.get_uint(d.path)); // the declarations bound UInt keys to 32 bits
    else if (const auto* f = std::get_if<Field<double>>(&d.field))
        (*f)(p) = cfg.get_double(d.path);
    else
        std::get<Field<bool>>(d.field)(p) = cfg.get_bool(d.path);
}

/// An icache must hold at least one set: ways x line_bytes <= size_bytes (all three are powers of two,
/// so the number of sets is then a whole power of two). The error is reported at the key an overlay or
/// -p changed, since the defaults hold; it names all three keys.
void check_icache(const Config& cfg, const std::string& g, const IcacheParams& ic) {
    const uint64_t set_bytes = uint64_t{ic.ways} * ic.line_bytes;
    if (set_bytes <= ic.size_bytes) return;
    const std::string size = g + ".size_bytes", ways = g + ".ways", line = g + ".line_bytes";
    // A changed size is blamed first (it is what must hold the set), then the line, then the ways.
    std::string blame = size;
    for (const std::string& key : {size, line, ways})
        if (!cfg.from_base(key)) {
            blame = key;
            break;
        }
    std::vector<std::string> others;
    for (const std::string& key : {size, ways, line})
        if (key != blame) others.push_back(fmt::format("{} at {}", key, cfg.origin(key)));
    throw cfg.error(blame, fmt::format("one set, {} x {} = {} x {} = {} bytes, does not fit in {} = {} ({})",
                                       ways, line, ic.ways, ic.line_bytes, set_bytes, size, ic.size_bytes,
                                       fmt::join(others, ", ")));
}

/// The runtime's cluster stacks are word multiples and fit in L1 (the link fails if .l1 does not
/// fit below them).
void check_stacks(const Config& cfg, const ClusterParams& c) {
    for (const char* key : {"cluster.stack_core0_bytes", "cluster.stack_other_bytes"})
        if (cfg.get_uint(key) % 4 != 0)
            throw cfg.error(key, fmt::format("{} is not a multiple of 4", cfg.get_uint(key)));
    const uint64_t total = c.stack_core0_bytes + uint64_t{c.cores - 1} * c.stack_other_bytes;
    if (total > c.tcdm.size_bytes) {
        // Blame core 0's only if it alone was changed: the others' count 7 times.
        const bool core0 =
            !cfg.from_base("cluster.stack_core0_bytes") && cfg.from_base("cluster.stack_other_bytes");
        const char* key = core0 ? "cluster.stack_core0_bytes" : "cluster.stack_other_bytes";
        throw cfg.error(key, fmt::format("the {} cluster stacks take {} bytes, more than L1's {}", c.cores,
                                         total, c.tcdm.size_bytes));
    }
}

/// One address window to check, with the keys that place it.
struct Window {
    std::string name;      ///< group, e.g. "memory.l2" ("memory.fc_tcdm alias" for an alias_base)
    std::string base_path; ///< the key its base comes from
    std::string size_path; ///< the key its size comes from
    uint32_t base;
    uint32_t size_bytes;

    uint64_t end() const { return uint64_t{base} + size_bytes; }
    bool user_set(const Config& cfg) const { return !cfg.from_base(base_path) || !cfg.from_base(size_path); }
    /// The key to blame: the one an overlay or -p changed, else the base.
    const std::string& key(const Config& cfg) const {
        return cfg.from_base(base_path) && !cfg.from_base(size_path) ? size_path : base_path;
    }
    std::string range() const { return fmt::format("[0x{:X}, 0x{:X})", base, end()); }
};

/// The windows that the declarations mark (window_base), in declaration order.
std::vector<Window> windows(const Config& cfg) {
    std::vector<Window> out;
    for (const ParamDecl& d : param_decls()) {
        if (!d.window_base) continue;
        const std::string::size_type dot = d.path.rfind('.');
        const std::string group = d.path.substr(0, dot);
        const std::string leaf = d.path.substr(dot + 1);
        const std::string size_path = group + ".size_bytes";
        out.push_back({.name = leaf == "base" ? group : group + " " + leaf.substr(0, leaf.size() - 5),
                       .base_path = d.path,
                       .size_path = size_path,
                       .base = static_cast<uint32_t>(cfg.get_uint(d.path)),
                       .size_bytes = static_cast<uint32_t>(cfg.get_uint(size_path))});
    }
    return out;
}

/// Reports two overlapping windows, blaming the one the user changed rather than the base file's.
[[noreturn]] void overlap(const Config& cfg, const Window& a, const Window& b) {
    const bool blame_b = !a.user_set(cfg) && b.user_set(cfg);
    const Window& moved = blame_b ? b : a;
    const Window& other = blame_b ? a : b;
    throw cfg.error(moved.key(cfg), fmt::format("{} {} overlaps {} {} set at {}", moved.name, moved.range(),
                                                other.name, other.range(), cfg.origin(other.key(cfg))));
}

void check_address_map(const Config& cfg) {
    const std::vector<Window> all = windows(cfg);
    for (std::size_t i = 0; i < all.size(); ++i) {
        const Window& a = all[i];
        if (a.end() > (uint64_t{1} << 32))
            throw cfg.error(a.key(cfg),
                            fmt::format("{} {} ends beyond the 32-bit address space", a.name, a.range()));
        for (std::size_t j = 0; j < i; ++j) {
            const Window& b = all[j];
            if (a.base < b.end() && b.base < a.end()) overlap(cfg, a, b);
        }
    }
}

} // namespace

Gap8Params load_params(const Config& cfg) {
    Gap8Params p;
    for (const ParamDecl& d : param_decls())
        fill(cfg, d, p);
    check_icache(cfg, "cluster.icache", p.cluster.icache);
    check_icache(cfg, "fc.icache", p.fc.icache);
    check_address_map(cfg);
    check_stacks(cfg, p.cluster);
    return p;
}

} // namespace gap8
