// The k and lambda range in which ref::requant_bn and the kernels' BN_QUANT_U8 agree
// (kernels/ref/requant_range.h), at its boundaries, and the importers refusing constants outside it before
// anything runs, naming the blob, the layer and the channel.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "kernels/net/family.h"
#include "kernels/ref/ops.h"
#include "kernels/ref/requant_range.h"
#include "kernels/weights/dory_blob.h"

using namespace gap8;
using Catch::Matchers::Contains;
using Catch::Matchers::Equals;

namespace {

/// BN_QUANT_U8 of pulp_nn_asm.h (bn_bits 64) step by step: the product and the sum modulo 2^64, the shift
/// of the 64-bit value, its low 32 bits clamped as an int32.
uint8_t kernel_bn_quant_u8(int32_t acc, int64_t k, int64_t lambda, int d) {
    const uint64_t x = uint64_t(k) * uint64_t(int64_t(acc)) + uint64_t(lambda);
    const auto y = int32_t(uint32_t(uint64_t(int64_t(x) >> d)));
    return uint8_t(std::clamp<int32_t>(y, 0, 255));
}

} // namespace

TEST_CASE("acc_range: 255 times the negative and the positive weights' sums", "[ref][requant]") {
    const int8_t w[] = {3, -4, 0, 127, -128};
    const ref::AccRange r = ref::acc_range(w);
    CHECK(r.lo == -255 * 132);
    CHECK(r.hi == 255 * 130);
}

TEST_CASE("requant_bn_problem: exact up to the int32 of the shifted value, and the kernel agrees there",
          "[ref][requant]") {
    const ref::AccRange acc{-1000, 809625};
    const int d = 22;
    // (k x 809625) >> 22 <= 2^31 - 1  <=>  k x 809625 < 2^53.
    const int64_t k_max = ((int64_t(1) << 53) - 1) / 809625;
    CHECK(ref::requant_bn_problem(acc, k_max, 0, d, 64).empty());
    CHECK(ref::requant_bn(809625, k_max, 0, d) == kernel_bn_quant_u8(809625, k_max, 0, d));
    CHECK_THAT(
        ref::requant_bn_problem(acc, k_max + 1, 0, d, 64),
        Equals("(k x acc + lambda) >> 22 reaches 2147483648 at acc = 809625, beyond the int32 whose low "
               "32 bits the kernels clip (ref clips the whole value)"));
    // There the two disagree: ref clips 2^31 to 255, the kernel clips the int32 -2^31 to 0.
    CHECK(ref::requant_bn(809625, k_max + 1, 0, d) == 255);
    CHECK(kernel_bn_quant_u8(809625, k_max + 1, 0, d) == 0);
    // The low end, through lambda: (-1000 k + lambda) >> 22 >= -2^31.
    CHECK(ref::requant_bn_problem(acc, 0, -(int64_t(1) << 53), d, 64).empty());
    CHECK_THAT(ref::requant_bn_problem(acc, 0, -(int64_t(1) << 53) - 1, d, 64),
               Contains("reaches -2147483649 at acc = -1000"));
    // k x acc beyond int64: ref's int64 arithmetic would be undefined behaviour.
    CHECK_THAT(
        ref::requant_bn_problem(acc, int64_t(1) << 62, 0, d, 64),
        Equals("k x acc + lambda reaches -4.612e+21 at acc = -1000, beyond the int64 the kernels and ref "
               "compute it in"));
    CHECK_THAT(
        ref::requant_bn_problem({0, 809625}, int64_t(1) << 62, 0, d, 64),
        Equals("k x acc + lambda reaches 3.734e+24 at acc = 809625, beyond the int64 the kernels and ref "
               "compute it in"));
    CHECK_THAT(ref::requant_bn_problem(acc, INT64_MAX, INT64_MAX, 63, 64), Contains("beyond the int64"));
}

TEST_CASE("requant_bn_problem: the int32 accumulator and the 32-bit constants", "[ref][requant]") {
    // 255 x 127 x 66,307 > 2^31 - 1: the cores' accumulator would wrap, ref's int32 sum overflow.
    CHECK_THAT(ref::requant_bn_problem({0, 255LL * 127 * 66312}, 1, 0, 0, 64),
               Equals("the accumulator reaches 2147514120 for an input of 255s and 0s, beyond the int32 the "
                      "kernels and ref add in"));
    CHECK(ref::requant_bn_problem({0, 255LL * 127 * 66311}, 1, 0, 0, 64).empty());
    // bn_bits 32: the cores and ref wrap k x acc + lambda alike; only the accumulator matters.
    CHECK(ref::requant_bn_problem({-100000, 100000}, INT32_MAX, INT32_MAX, 0, 32).empty());
}

TEST_CASE("DORY blobs with k outside the exact range are refused, naming the blob, layer and channel",
          "[ref][requant][dory]") {
    const net::Network n = net::build_network({net::Block::ResBlock, 1.0, true});
    const auto dir = std::filesystem::temp_directory_path() / "gap8sim_test_requant_range";
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    for (const net::Layer& l : n.layers)
        if (weights::dory_blob_bytes(l) > 0)
            std::ofstream(dir / (l.dory_name + "_weights.hex"), std::ios::binary)
                << std::string(size_t(weights::dory_blob_bytes(l)), '\0');
    REQUIRE(weights::load_dory_params(n, dir.string()).layers.size() == 15);
    // ConvBNRelu0: 32 channels of 5x5x1 weights (800 bytes), then k[32], lambda[32]; shift 22. Channel 2's
    // weights all 127: acc up to 255 x 127 x 25 = 809625.
    const std::string blob = (dir / "ConvBNRelu0_weights.hex").string();
    auto write_k = [&](int64_t k) {
        std::fstream f(blob, std::ios::in | std::ios::out | std::ios::binary);
        f.seekp(2 * 25);
        f.write(std::string(25, char(127)).data(), 25);
        f.seekp(800 + 2 * 8);
        f.write(reinterpret_cast<const char*>(&k), 8); // little-endian host
    };
    write_k(int64_t(1) << 30); // x >> 22 = 2^8 x 809625: inside
    CHECK_NOTHROW(weights::load_dory_params(n, dir.string()));
    write_k(int64_t(1) << 40);
    CHECK_THROWS_WITH(weights::load_dory_params(n, dir.string()),
                      Equals(blob +
                             ": layer first_conv (ConvBNRelu0): channel 2: k 1099511627776, lambda 0: (k x "
                             "acc + lambda) >> 22 reaches 212238336000 at acc = 809625, beyond the int32 "
                             "whose low 32 bits the kernels clip (ref clips the whole value); the simulated "
                             "kernels and ref::requant_bn would disagree (kernels/ref/requant_range.h)"));
    write_k(int64_t(1) << 62);
    CHECK_THROWS_WITH(
        weights::load_dory_params(n, dir.string()),
        Contains("channel 2: k 4611686018427387904, lambda 0: k x acc + lambda reaches 3.734e+24"));
    std::filesystem::remove_all(dir);
}

TEST_CASE("The deployed DORY blobs are inside the exact range with a wide margin", "[ref][requant][dory]") {
    const std::filesystem::path data = std::filesystem::path(GAP8SIM_SOURCE_DIR) / "data/pulp-dronet/dory-v3";
    for (const auto& [variant, folder] :
         {std::pair{net::Variant{net::Block::ResBlock, 1.0, true}, "pulp-dronet-v3"},
          std::pair{net::Variant{net::Block::Depthwise, 0.125, false}, "tiny-pulp-dronet-v3"}}) {
        const net::Network n = net::build_network(variant);
        const net::NetParams p = weights::load_dory_params(n, (data / folder).string());
        int64_t widest = 0; // the largest |(k x acc + lambda) >> d| at either end of any channel's range
        for (size_t i = 0; i < n.layers.size(); ++i) {
            const net::Layer& l = n.layers[i];
            if (!l.has_constants()) continue;
            CHECK(ref::requant_layer_problem(l, p.layers[i]).empty());
            const size_t per = p.layers[i].weights.size() / size_t(l.out.c);
            for (size_t c = 0; c < size_t(l.out.c); ++c) {
                const ref::AccRange a = ref::acc_range({p.layers[i].weights.data() + c * per, per});
                for (int64_t acc : {a.lo, a.hi}) {
                    const __int128 y =
                        (__int128(p.layers[i].k[c]) * acc + p.layers[i].lambda[c]) >> p.layers[i].shift;
                    widest = std::max<int64_t>(widest, int64_t(y < 0 ? -y : y));
                }
            }
        }
        INFO(folder << ": widest |x >> d| " << widest);
        CHECK(widest < (int64_t(1) << 15)); // 11,236 and 2,100: 2^16 below the int32 limit
    }
}
