#pragma once
// A point resolved as `gap8sim run POINT.yaml` resolves a run file: the platform and the power
// configuration, the run file the point runs as, and the hash that identifies it.
#include <cstdint>
#include <string>

#include "sim/config/config.h"
#include "sim/sweep/points.h"

namespace gap8::sweep {

struct ResolvedPoint {
    config::Config platform; ///< the built-in configuration, the point's opp, its platform keys
    config::Config power;    ///< the built-in power model with the point's power keys
    std::string run_file;    ///< the point as a run file, its paths absolute (DIR/points/N.yaml)
    std::string hash;        ///< 16 hex digits: config_hash() of what the point resolves to
    std::string op_point;    ///< "250/175 MHz 1.2/1.2 V": the clocks and supplies, for the plot's shapes
};

/// The point's resolved configuration. The hash covers the run file with its paths relative to the sweep
/// file's folder (so that two checkouts agree), the resolved platform and the resolved power model.
ResolvedPoint resolve_point(const Point& p, const std::string& sweep_file);

/// The choices as a run file (configs/runs/README.md's keys); paths made absolute (`absolute`) or
/// relative to `base_dir`.
std::string run_file_text(const session::RunChoices& c, bool absolute, const std::string& base_dir);

/// FNV-1a, 64 bits, as 16 hex digits: an identity of a text, not a signature.
std::string hash_hex(const std::string& text);

} // namespace gap8::sweep
