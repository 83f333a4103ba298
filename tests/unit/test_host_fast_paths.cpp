// The host side made cheaper (issue 23), checked against the plain algorithms it replaced: the convolution's
// patch gather against the direct window loop, the synthetic weights' one-convolution calibration against
// conv_acc + run_layer, the planner's pruned search against the exhaustive one, the YAML reading against
// YAML::Load (and inputs that once hung it), and the per-process copies of the built-in configurations and
// the synthetic image against a fresh parse or drawing (a caller changing its copy changes nobody else's).
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

#include <yaml-cpp/yaml.h>

#include "kernels/net/family.h"
#include "kernels/plan/l1_tiling.h"
#include "kernels/ref/image.h"
#include "kernels/ref/infer.h"
#include "kernels/ref/ops.h"
#include "kernels/weights/synthetic.h"
#include "platform/gap8/default_config.h"
#include "sim/config/yaml_reader.h"
#include "sim/power/power_config.h"
#include "tests/support/test_machine.h"

using namespace gap8;

namespace {

/// conv_acc as it was written before the patch gather: window taps outermost, channels innermost.
std::vector<int32_t> direct_conv_acc(const ref::Tensor& in, const std::vector<int8_t>& weights,
                                     const ref::ConvGeom& g, net::Shape& os) {
    const net::Shape s = in.shape;
    const int cin_g = s.c / g.groups, cout_g = g.out_c / g.groups;
    const net::Window& wn = g.win;
    const size_t w_row = size_t(wn.kh) * wn.kw * cin_g;
    os = {net::window_out(s.h, wn.kh, wn.sh, wn.pt, wn.pb), net::window_out(s.w, wn.kw, wn.sw, wn.pl, wn.pr),
          g.out_c};
    std::vector<int32_t> acc(size_t(os.elements()), 0);
    for (int oy = 0; oy < os.h; ++oy)
        for (int ox = 0; ox < os.w; ++ox)
            for (int ky = 0; ky < wn.kh; ++ky)
                for (int kx = 0; kx < wn.kw; ++kx) {
                    const int iy = oy * wn.sh - wn.pt + ky, ix = ox * wn.sw - wn.pl + kx;
                    if (iy < 0 || iy >= s.h || ix < 0 || ix >= s.w) continue;
                    for (int oc = 0; oc < g.out_c; ++oc)
                        for (int ic = 0; ic < cin_g; ++ic)
                            acc[(size_t(oy) * os.w + ox) * g.out_c + oc] +=
                                int32_t(in.data[(size_t(iy) * s.w + ix) * s.c + (oc / cout_g) * cin_g + ic]) *
                                weights[oc * w_row + (size_t(ky) * wn.kw + kx) * cin_g + ic];
                }
    return acc;
}

/// A fixed pseudo-random byte sequence (xorshift32).
struct Bytes {
    uint32_t state;
    uint8_t next() {
        state ^= state << 13, state ^= state >> 17, state ^= state << 5;
        return uint8_t(state >> 24);
    }
};

/// tile_layer as it was before the pruning: every tile visited.
plan::L1Tiling exhaustive_tile_layer(const net::Layer& l, const plan::PlannerLimits& limits) {
    plan::L1Tiling whole = plan::evaluate_tiling(l, limits, l.out.c, l.out.h, l.out.w);
    if (whole.fits || l.op == net::Op::Linear) return whole;
    plan::L1Tiling best = plan::evaluate_tiling(l, limits, 1, 1, 1);
    bool found = false;
    for (int n = l.out.c; n >= 1; --n)
        for (int h = l.out.h; h >= 1; --h)
            for (int w = l.out.w; w >= 1; --w) {
                if (n == l.out.c && h == l.out.h && w == l.out.w) continue;
                plan::L1Tiling t = plan::evaluate_tiling(l, limits, n, h, w);
                if (t.fits && (!found || t.objective > best.objective)) best = t, found = true;
            }
    return best;
}

bool same_tiling(const plan::L1Tiling& a, const plan::L1Tiling& b) {
    const auto dims = [](const plan::TileDims& t) {
        return std::array{t.n_in, t.h_in, t.w_in, t.n_out, t.h_out, t.w_out};
    };
    return a.single_tile == b.single_tile && a.fits == b.fits && dims(a.tile) == dims(b.tile) &&
           dims(a.last) == dims(b.last) && a.tiles_n == b.tiles_n && a.tiles_h == b.tiles_h &&
           a.tiles_w == b.tiles_w && a.footprint_bytes == b.footprint_bytes && a.objective == b.objective &&
           a.im2col_bytes == b.im2col_bytes;
}

std::vector<net::Variant> all_variants() {
    std::vector<net::Variant> v = net::resblock_family();
    v.push_back({net::Block::Depthwise, 0.125, false});
    v.push_back({net::Block::Depthwise, 1.0, true});
    return v;
}

} // namespace

TEST_CASE("conv_acc's patch gather gives the direct window loop's sums", "[ref][host]") {
    Bytes rng{0x1234567u};
    struct Case {
        int h, w, c, out_c, groups, k, s, pt, pl;
    };
    // The family's geometries (stem 5x5/2, 3x3/1 and /2, 1x1/2, depthwise) and odd ones: non-square pads,
    // groups of 2, a window larger than the padded input's border.
    for (const Case cs : {Case{11, 9, 1, 4, 1, 5, 2, 2, 2}, Case{7, 8, 6, 5, 1, 3, 1, 1, 1},
                          Case{9, 7, 8, 8, 8, 3, 2, 1, 1}, Case{6, 6, 4, 6, 2, 3, 1, 0, 2},
                          Case{5, 9, 3, 7, 1, 1, 2, 0, 0}, Case{4, 4, 2, 2, 1, 5, 1, 3, 0}}) {
        ref::Tensor in({cs.h, cs.w, cs.c});
        for (uint8_t& b : in.data)
            b = rng.next();
        ref::ConvGeom g{net::Window::square(cs.k, cs.s, 0), cs.groups, cs.out_c};
        g.win.pt = g.win.pb = cs.pt;
        g.win.pl = g.win.pr = cs.pl;
        std::vector<int8_t> w(size_t(cs.out_c) * cs.k * cs.k * (cs.c / cs.groups));
        for (int8_t& x : w)
            x = int8_t(rng.next());
        net::Shape got_shape, want_shape;
        const std::vector<int32_t> got = ref::conv_acc(in, w, g, got_shape);
        const std::vector<int32_t> want = direct_conv_acc(in, w, g, want_shape);
        INFO(cs.h << "x" << cs.w << "x" << cs.c << " -> " << cs.out_c << ", k" << cs.k << " s" << cs.s);
        CHECK(got_shape == want_shape);
        CHECK(got == want);
    }
}

TEST_CASE("synthetic weights with one convolution per layer are those of conv_acc + run_layer",
          "[ref][synthetic][host]") {
    // The calibration before: conv_acc for k and lambda, then ref::run_layer (a second convolution) for the
    // layer's output. Its k, lambda and shift are those of synthetic_params (they read the same
    // accumulators); the outputs that feed the next layer must then be the same, layer after layer.
    for (const net::Variant& v :
         {net::Variant{net::Block::ResBlock, 0.125, false}, net::Variant{net::Block::ResBlock, 0.25, true},
          net::Variant{net::Block::Depthwise, 0.125, false}}) {
        const net::Network n = net::build_network(v);
        const net::NetParams p = weights::synthetic_params(n, 3);
        const ref::InferResult r = ref::infer(n, p, ref::synthetic_image());
        std::vector<ref::Tensor> outs;
        for (size_t i = 0; i < n.layers.size(); ++i) {
            const net::Layer& l = n.layers[i];
            const auto tensor_of = [&](int j) -> const ref::Tensor& {
                static const ref::Tensor image = ref::synthetic_image();
                return j == net::kNetworkInput ? image : outs[size_t(j)];
            };
            const ref::Tensor* b = l.op == net::Op::Add ? &tensor_of(l.input2) : nullptr;
            outs.push_back(ref::run_layer(l, p.layers[i], tensor_of(l.input), b).out);
            INFO(n.id << " layer " << i);
            CHECK(outs.back().data == r.layers[i].out.data);
        }
        // and the parameters are a function of the seed and the network alone
        const net::NetParams again = weights::synthetic_params(n, 3);
        for (size_t i = 0; i < n.layers.size(); ++i) {
            CHECK(again.layers[i].k == p.layers[i].k);
            CHECK(again.layers[i].lambda == p.layers[i].lambda);
            CHECK(again.layers[i].shift == p.layers[i].shift);
        }
    }
}

TEST_CASE("the planner's pruned search picks the exhaustive search's tile", "[plan][host]") {
    const plan::PlannerLimits base = plan::planner_limits(test::default_params());
    for (const net::Variant& v : all_variants()) {
        const net::Network n = net::build_network(v);
        // the default budget, DORY's 36,700 bytes, a tight one and a loose one; 8 and 1 cores (im2col)
        for (const int64_t budget : {int64_t{0}, int64_t{36700}, int64_t{12000}, int64_t{60000}})
            for (const int cores : {8, 1}) {
                plan::PlannerLimits limits = base;
                limits.l1_budget_override_bytes = budget;
                limits.cores = cores;
                for (const net::Layer& l : n.layers) {
                    INFO(n.id << " " << l.name << " budget " << budget << " cores " << cores);
                    CHECK(same_tiling(plan::tile_layer(l, limits), exhaustive_tile_layer(l, limits)));
                }
            }
    }
}

TEST_CASE("YAML reading gives YAML::Load's document, and ends on what once hung YAML::LoadAll",
          "[config][host]") {
    for (const char* text : {"a: 1\nb:\n  c: [1, 2]\n  d: 'x # y'\n", "", "# only a comment\n", "a: 1\n...\n",
                             "--- \nx: 2\n", "k: !!str 5\n"}) {
        const config::YamlResult r = config::parse_yaml(text);
        INFO(text);
        REQUIRE(r.error.empty());
        const YAML::Node want = YAML::Load(text);
        CHECK(r.root.Type() == want.Type());
        CHECK(YAML::Dump(r.root) == YAML::Dump(want));
        if (want.IsMap())
            for (const auto& entry : want)
                CHECK(r.root[entry.first.Scalar()].Mark().line == want[entry.first.Scalar()].Mark().line);
    }
    // an error in a second document still reports the second document, not the error
    CHECK(config::parse_yaml("a: 1\n---\nb: [\n").line == 2);
    // Inputs on which yaml-cpp 0.7's YAML::LoadAll never returned (found by fuzz.config_override and
    // fuzz.config_overlay when parse_yaml tried it first): parse_yaml reads them with YAML::Load and ends.
    (void)config::parse_yaml("c,ocks.");
    (void)config::parse_yaml("# c%ommclust {alq_lq_cys::4}\n{alq_lq_cys::4}\n,fc");
}

TEST_CASE("the built-in configurations, parsed once, are handed out as independent copies",
          "[config][host]") {
    config::Config changed = default_config();
    changed.apply_override("clocks.fc_mhz=100");
    const config::Config fresh = default_config();
    CHECK(fresh.get_double("clocks.fc_mhz") == 250.0);
    CHECK(fresh.from_base("clocks.fc_mhz"));
    const config::Config parsed =
        config::Config::load_file(GAP8SIM_SOURCE_DIR "/configs/gap8.yaml", schema());
    for (const config::Param& p : schema())
        if (p.type == config::Type::Double) CHECK(fresh.get_double(p.path) == parsed.get_double(p.path));

    config::Config power_changed = power::default_power_config();
    const std::string key(power::power_schema().front().path);
    const double before = power_changed.get_double(key);
    power_changed.apply_override(key + "=0.9");
    CHECK(power::default_power_config().get_double(key) == before);
    CHECK(power::default_power_config().from_base(key));
}

TEST_CASE("the synthetic image, drawn once, is handed out as independent copies", "[ref][host]") {
    ref::Tensor a = ref::synthetic_image();
    const std::vector<uint8_t> first = a.data;
    std::fill(a.data.begin(), a.data.end(), uint8_t{7});
    CHECK(ref::synthetic_image().data == first);
    // the image's first pixel, row 0 of the textured wall: 150 + 40 sin(0) cos(0) + noise
    CHECK(std::abs(int(first[0]) - 150) <= 16);
}
