// The two deployment styles (kernels/target/runner/README.md) on whole simulated inferences: both compute
// every layer bit-exact (the family at two gammas against ref::infer, DORY's residual example against its
// expected outputs), and upstream DORY's GAP8 style costs what it must: a layer's weights arrive during the
// layer itself and are waited for (no L3 prefetch), and a layer of several tiles, whose next tile's DMA the
// v3 fork overlaps with the kernel, waits longer for its DMA or takes longer.
#include <catch2/catch.hpp>

#include <string>

#include "kernels/run/network_run.h"
#include "platform/gap8/default_config.h"
#include "platform/gap8/load_params.h"
#include "sim/session/model_source.h"

using namespace gap8;

namespace {

run::RunSpec family_spec(net::Variant v, std::optional<deploy::DeployStyle> style) {
    run::RunSpec spec;
    spec.variant = v;
    spec.platform = load_params(default_config());
    spec.check = run::Check::Layers;
    spec.deploy = style;
    return spec;
}

void require_bit_exact(const run::NetworkRunResult& r) {
    INFO(r.net.id << " " << deploy::deploy_style_name(r.deploy));
    REQUIRE(r.sim.end == RunResult::End::Exited);
    if (r.mismatch) INFO("first mismatch in layer " << r.mismatch->layer << " " << r.mismatch->name);
    CHECK(!r.mismatch);
    CHECK(r.checked);
}

/// Each layer's parameter blob in L3, bytes (0: none).
std::vector<int64_t> blob_bytes(const run::RunSpec& spec) {
    std::vector<int64_t> out;
    for (const deploy::L2Buffer& b : run::deploy_network(spec).img.placement.blobs)
        out.push_back(b.bytes);
    return out;
}

/// The costs the upstream style must add to v3's, layer by layer (`blobs`: blob_bytes of the network).
void check_upstream_costs(const run::NetworkRunResult& v3, const run::NetworkRunResult& up,
                          const std::vector<int64_t>& blobs) {
    const std::vector<run::LayerStats>& a = v3.frames.at(0).layers;
    const std::vector<run::LayerStats>& b = up.frames.at(0).layers;
    REQUIRE(a.size() == b.size());
    uint64_t v3_cycles = 0, up_cycles = 0;
    for (size_t i = 0; i < a.size(); ++i) {
        INFO(v3.net.id << " layer " << i << " " << a[i].dory_name);
        v3_cycles += a[i].cluster_cycles;
        up_cycles += b[i].cluster_cycles;
        // No prefetch: layer i's own weights, and only they, arrive during layer i (v3 reads them during
        // layer i - 1, layer 0's before the first marker), and the layer waits for all of them: longer than
        // v3's core 0 waits for what its prefetch did not hide.
        CHECK(int64_t(b[i].l3_bytes) == blobs.at(i));
        if (blobs[i] > 0) CHECK(b[i].l3_wait_cycles > a[i].l3_wait_cycles);
        if (blobs[i] == 0) CHECK(b[i].l3_wait_cycles == 0);
        // Every transfer waited for: where v3 overlaps the next tile's DMA with the kernel, the upstream
        // style waits longer for its DMA or takes longer (its coalesced copies can make it the faster on a
        // single-tile layer: kernels/target/runner/README.md).
        if (a[i].tiles > 1)
            CHECK(
                (b[i].dma_wait_cycles >= a[i].dma_wait_cycles || b[i].cluster_cycles >= a[i].cluster_cycles));
        // Every transfer waited for before the next is pushed: at most one per core in flight, so the
        // 16-entry MCHAN queue never fills and no core sleeps on it.
        CHECK(b[i].dma_queue_wait_cycles == 0);
    }
    // v3's first layer: 8 cores push one output command per pixel faster than the DMA moves them, and sleep
    // on the full queue (sim/dma/mchan.h).
    CHECK(a.at(0).dma_queue_wait_cycles > 0);
    // The whole inference is slower upstream where the L3 waits and the lost overlap outweigh that: not at
    // gamma 0.125 without by-pass, whose first layer (three quarters of the inference) is faster upstream,
    // as its few large output copies never fill the queue (kernels/target/runner/README.md).
    if (v3.net.id == "resblock-g0.125-nobypass") {
        CHECK(b.at(0).cluster_cycles < a.at(0).cluster_cycles);
        CHECK(up_cycles - b.at(0).cluster_cycles > v3_cycles - a.at(0).cluster_cycles);
    } else {
        CHECK(up_cycles > v3_cycles);
    }
}

} // namespace

TEST_CASE("deploy styles: the family bit-exact under both, at two gammas, dory-gap8 pays what it must",
          "[network][deploy]") {
    for (const net::Variant v :
         {net::Variant{net::Block::ResBlock, 0.125, false}, net::Variant{net::Block::ResBlock, 0.5, true}}) {
        const run::NetworkRunResult v3 = run::run_network(family_spec(v, deploy::DeployStyle::V3));
        const run::NetworkRunResult up = run::run_network(family_spec(v, deploy::DeployStyle::DoryGap8));
        require_bit_exact(v3);
        require_bit_exact(up);
        CHECK(v3.deploy == deploy::DeployStyle::V3);
        CHECK(up.deploy == deploy::DeployStyle::DoryGap8);
        CHECK(!up.deploy_defaulted);
        check_upstream_costs(v3, up, blob_bytes(family_spec(v, deploy::DeployStyle::DoryGap8)));
        // Both styles compute the same outputs (and the same as ref::infer, above).
        CHECK(v3.frames[0].output_values == up.frames[0].output_values);
    }
}

TEST_CASE("deploy styles: the default is v3 for the family, dory-gap8 for any other network",
          "[network][deploy]") {
    const run::NetworkRunResult family =
        run::run_network(family_spec({net::Block::ResBlock, 0.125, false}, std::nullopt));
    CHECK(family.deploy == deploy::DeployStyle::V3);
    CHECK(family.deploy_defaulted);
    const std::string dir = GAP8SIM_SOURCE_DIR "/data/dory-examples/Residual_connection_test_1";
    run::RunSpec spec;
    spec.platform = load_params(default_config());
    spec.model = session::load_model(dir + "/model_int.onnx", 32);
    spec.input = "input.txt";
    spec.input_tensor = session::load_model_input(dir + "/input.txt", spec.model->net.input, 1);
    spec.check = run::Check::Expected;
    spec.expected_dir = dir;
    spec.expected = session::load_expected(dir, spec.model->net);
    const run::NetworkRunResult model = run::run_network(spec);
    CHECK(model.deploy == deploy::DeployStyle::DoryGap8);
    CHECK(model.deploy_defaulted);
    require_bit_exact(model);
    // DORY's example under the v3 fork: the same expected outputs.
    spec.deploy = deploy::DeployStyle::V3;
    const run::NetworkRunResult v3 = run::run_network(spec);
    CHECK(v3.deploy == deploy::DeployStyle::V3);
    require_bit_exact(v3);
    check_upstream_costs(v3, model, blob_bytes(spec));
}
