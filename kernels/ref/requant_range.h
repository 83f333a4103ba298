#pragma once
// The k and lambda for which ref::requant_bn and the kernels' BN_QUANT_U8 (kernels/target/pulp_nn/
// pulp_nn_asm.h) compute the same byte, derived from their arithmetic. For output channel c with int8
// weights w_i and uint8 inputs x_i in [0, 255]:
//
//   acc = sum_i x_i w_i  lies in  [A_lo, A_hi] = [255 sum_{w_i<0} w_i, 255 sum_{w_i>0} w_i],
//   and an input reaches each end (x_i = 255 where w_i has the sign, 0 elsewhere; padding adds 0).
//
// 1. The accumulator: the cores' p.mac / pv.sdotusp.b and ref::conv_acc add in an int32, exact iff
//    -2^31 <= A_lo and A_hi < 2^31 (else the cores wrap and ref's int32 sum overflows, undefined).
// 2. bn_bits 64: BN_QUANT_U8 forms x = k acc + lambda modulo 2^64 (mul, mulhu, add with carry), keeps the low
//    32 bits of x >> d (srl/sll/or for d < 32, sra of the high word for d >= 32) and p.clipur clamps those
//    32 bits as an int32 to [0, 255]. ref::requant_bn forms x in int64 (undefined behaviour on overflow)
//    and clamps the whole int64. Both are clip_u8(floor((k acc + lambda) / 2^d)) when, for every acc in
//    [A_lo, A_hi], (a) k acc + lambda fits int64 and (b) (k acc + lambda) >> d fits int32. x is linear in acc
//    and >> d is monotone, so the two ends decide: checked there in 128 bits.
//    The deployed blobs are far inside: their widest |(k acc + lambda) >> d| at either end of any channel's
//    range is 11,236 (PULP-Dronet v3) and 2,100 (Tiny-PULP-Dronet v3), against 2^31 (tests/unit/
//    test_requant_range.cpp).
// 3. bn_bits 32: k and lambda are int32 (the importers refuse others); the product and the sum wrap modulo
//    2^32 on the cores, and ref::requant_bn wraps them the same way on purpose (the 32bit/ library's
//    arithmetic), so only the accumulator (1) can make them differ.
#include <cstdint>
#include <span>
#include <string>

#include "kernels/net/layer.h"
#include "kernels/net/layer_params.h"

namespace gap8::ref {

/// The accumulator's range over every uint8 input: [255 x the negative weights' sum, 255 x the positive's].
struct AccRange {
    int64_t lo = 0, hi = 0;
};
AccRange acc_range(std::span<const int8_t> channel_weights);

/// Why requant_bn of an accumulator in `acc` with k, lambda and shift is not exact (rules 1, 2 above), or
/// empty: e.g. "(k x acc + lambda) >> 22 reaches 4294967296 at acc = 37335040, beyond the int32 whose low 32
/// bits the kernels clip".
std::string requant_bn_problem(AccRange acc, int64_t k, int64_t lambda, int shift, int bn_bits);

/// The first output channel of a Conv or requantised Linear `l` whose k, lambda (and weights) are outside
/// the exact range, as "channel C: k K, lambda L: <requant_bn_problem>"; empty if every channel is inside or
/// the layer has no k and lambda. `p` holds weights [Cout][...] and Cout k and lambda.
std::string requant_layer_problem(const net::Layer& l, const net::LayerParams& p);

/// The end of the importers' messages: why such constants are refused.
inline constexpr const char* kRequantRangeHint =
    "the simulated kernels and ref::requant_bn would disagree (kernels/ref/requant_range.h)";

} // namespace gap8::ref
