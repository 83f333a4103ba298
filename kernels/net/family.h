#pragma once
// The PULP-Dronet family (workload.md section 0 and A.2), built from a table of layer rows.
#include <vector>

#include "kernels/net/network.h"

namespace gap8::net {

/// The network of one variant: stem (5x5 s2 conv, 2x2 max-pool), three blocks, FC with 2 int32 outputs;
/// per block DORY's order conv1, conv2, by-pass, add (ResBlock) or dw1, pw1, dw2, pw2, by-pass, add.
/// Input 200x200x1. Throws std::invalid_argument for a gamma outside {0.125, 0.25, 0.5, 1.0}.
Network build_network(const Variant& v);

/// The eight ResBlock variants: gamma 1.0, 0.5, 0.25, 0.125, each with and without by-pass.
std::vector<Variant> resblock_family();

} // namespace gap8::net
