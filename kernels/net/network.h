#pragma once
// A network: its layers in DORY's execution order, and the totals the planner and the tests use.
#include <string>
#include <vector>

#include "kernels/net/layer.h"

namespace gap8::net {

/// The block of the three residual stages (workload.md A.2).
enum class Block { ResBlock, Depthwise };

/// One member of a family: block type, width multiplier gamma, with or without the 1x1 by-pass branches.
struct Variant {
    Block block = Block::ResBlock;
    double gamma = 1.0;
    bool bypass = true;
};

struct Network {
    std::string id; ///< "resblock-g1.0-bypass"
    Variant variant;
    bool family = true; ///< a member of the built-in family (variant is meaningful); false: read from a file
    Shape input;
    /// L2 bytes of the input buffer: the family's is the app's 80,000-B camera buffer (the 324x244 frame is
    /// captured into it and cropped in place, workload.md A.5); 0: the input's own size.
    int64_t input_buffer_bytes = 0;
    std::vector<Layer> layers;

    int64_t total_macs() const;
    int64_t total_weights_bytes() const;   ///< int8 weights only
    int64_t total_constants_bytes() const; ///< int64 k and lambda
    int64_t bn_channels() const;           ///< output channels of all Conv layers (each has a BN)
};

const char* block_name(Block b); ///< "resblock", "depthwise"
/// "resblock" or "depthwise"; anything else throws std::invalid_argument listing the known names (the name
/// shown with control bytes, NULs and other non-ASCII bytes as \xNN).
Block parse_block(const std::string& name);
/// Rejects a gamma that is not one of 0.125, 0.25, 0.5, 1.0 (std::invalid_argument).
void check_gamma(double gamma);
/// The variant a command line names: block "resblock"/"depthwise", a valid gamma, and --bypass/--no-bypass
/// (neither: by-pass for resblock, none for depthwise; both: std::invalid_argument).
Variant make_variant(const std::string& block, double gamma, bool bypass, bool no_bypass);
/// "1.0", "0.5", "0.125"
std::string gamma_text(double gamma);
/// "resblock-g1.0-bypass"
std::string variant_id(const Variant& v);

} // namespace gap8::net
