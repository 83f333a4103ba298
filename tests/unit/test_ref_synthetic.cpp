// Synthetic weights: deterministic from the seed, and activations alive through every layer of every variant.
#include <catch2/catch.hpp>

#include "kernels/net/family.h"
#include "kernels/ref/image.h"
#include "kernels/ref/infer.h"
#include "kernels/weights/synthetic.h"

using namespace gap8;

TEST_CASE("synthetic weights keep every layer of every variant alive on the synthetic image",
          "[ref][synthetic]") {
    const ref::Tensor image = ref::synthetic_image();
    std::vector<net::Variant> variants = net::resblock_family();
    variants.push_back({net::Block::Depthwise, 0.125, false});
    for (const net::Variant& v : variants) {
        const net::Network n = net::build_network(v);
        const net::NetParams p = weights::synthetic_params(n, 1);
        const ref::InferResult r = ref::infer(n, p, image);
        for (size_t i = 0; i + 1 < n.layers.size(); ++i) {
            INFO(n.id << " layer " << i << " " << n.layers[i].name);
            CHECK(r.layers[i].stats.zero_share < 0.05);
            CHECK(r.layers[i].stats.saturated_share < 0.05);
            // and not collapsed onto a few values: at least 64 distinct bytes
            std::vector<bool> seen(256);
            for (uint8_t b : r.layers[i].out.data)
                seen[b] = true;
            CHECK(std::count(seen.begin(), seen.end(), true) >= 64);
        }
        CHECK(r.outputs.size() == 2);
    }
}

TEST_CASE("synthetic weights are a function of the seed", "[ref][synthetic]") {
    const net::Network n = net::build_network({net::Block::ResBlock, 0.125, false});
    const net::NetParams a = weights::synthetic_params(n, 7), b = weights::synthetic_params(n, 7),
                         c = weights::synthetic_params(n, 8);
    for (size_t i = 0; i < n.layers.size(); ++i) {
        CHECK(a.layers[i].weights == b.layers[i].weights);
        CHECK(a.layers[i].k == b.layers[i].k);
        CHECK(a.layers[i].lambda == b.layers[i].lambda);
        ref::check_params(n.layers[i], a.layers[i]);
    }
    CHECK(a.layers[0].weights != c.layers[0].weights);
    for (int8_t w : a.layers[2].weights)
        CHECK((w >= -63 && w <= 63));
    // the shifts land where the deployed ones are (workload.md A.3: 21-23) within a few bits
    for (size_t i : {0u, 2u, 5u, 7u})
        CHECK((a.layers[i].shift >= 10 && a.layers[i].shift <= 30));
}

TEST_CASE("a parameter set that does not fit the layer is an error naming it", "[ref]") {
    const net::Network n = net::build_network({net::Block::ResBlock, 0.125, false});
    net::NetParams p = weights::synthetic_params(n, 1);
    p.layers[3].weights.pop_back();
    CHECK_THROWS_WITH(ref::infer(n, p, ref::synthetic_image()),
                      Catch::Contains("layer B1.conv2 (ConvBNRelu3): 143 weight bytes given, 144 expected"));
}
