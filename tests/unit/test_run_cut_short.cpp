// A network run stopped by max_fc_cycles keeps what it measured: the frames that finished, exactly as a run
// that went on gives them (layers, cycles, energy, outputs), the set-up and offload times, and nullopt for
// what it did not reach (it used to drop every frame and report 0 for both times).
#include <catch2/catch.hpp>

#include "kernels/run/network_run.h"
#include "platform/gap8/default_config.h"
#include "platform/gap8/load_params.h"

using namespace gap8;

namespace {

run::RunSpec spec_of(int frames, uint64_t max_fc_cycles) {
    run::RunSpec spec;
    spec.variant = {net::Block::ResBlock, 0.125, false};
    spec.platform = load_params(default_config());
    spec.frames = frames;
    spec.max_fc_cycles = max_fc_cycles;
    return spec;
}

} // namespace

TEST_CASE("run_network stopped by max_fc_cycles keeps the frames that finished", "[run][cut_short]") {
    const run::NetworkRunResult full = run::run_network(spec_of(3, 0));
    REQUIRE(full.network_ended);
    REQUIRE(full.frames.size() == 3);
    REQUIRE(full.setup_ps);
    REQUIRE(full.offload_ps);
    // Stopped in the middle of the third frame.
    const TimePs mid_ps = (full.frames[1].end_ps + full.frames[2].end_ps) / 2;
    const uint64_t fc_ps = 1000000 / uint64_t(full.fc_clock.frequency_mhz_at(0)); // 4000 ps at 250 MHz
    const run::NetworkRunResult cut = run::run_network(spec_of(3, uint64_t(mid_ps) / fc_ps));
    CHECK(cut.sim.end == RunResult::End::Limit);
    CHECK_FALSE(cut.network_ended);
    CHECK(cut.frames_requested == 3);
    REQUIRE(cut.frames.size() == 2);
    CHECK(cut.setup_ps == full.setup_ps);
    CHECK(cut.offload_ps == full.offload_ps);
    for (size_t f = 0; f < 2; ++f) {
        INFO("frame " << f);
        const run::FrameResult &a = cut.frames[f], &b = full.frames[f];
        CHECK(a.start_ps == b.start_ps);
        CHECK(a.end_ps == b.end_ps);
        CHECK(a.cluster_cycles == b.cluster_cycles);
        CHECK(a.energy.total_J() == b.energy.total_J());
        CHECK(a.output_values == b.output_values);
        CHECK(a.outputs[0] == b.outputs[0]);
        REQUIRE(a.layers.size() == b.layers.size());
        for (size_t i = 0; i < a.layers.size(); ++i) {
            CHECK(a.layers[i].cluster_cycles == b.layers[i].cluster_cycles);
            CHECK(a.layers[i].l3_bytes == b.layers[i].l3_bytes);
        }
    }
    // Stopped during the boot: nothing finished, and neither time is known.
    const run::NetworkRunResult boot = run::run_network(spec_of(3, 100));
    CHECK(boot.sim.end == RunResult::End::Limit);
    CHECK(boot.frames.empty());
    CHECK_FALSE(boot.setup_ps);
    CHECK_FALSE(boot.offload_ps);
    // Stopped after the first offload but before the first layer's marker: the set-up is known.
    const uint64_t offload_cycle = uint64_t(*full.setup_ps + *full.offload_ps / 2) / fc_ps;
    const run::NetworkRunResult offload = run::run_network(spec_of(3, offload_cycle));
    CHECK(offload.setup_ps == full.setup_ps);
    CHECK_FALSE(offload.offload_ps);
    CHECK(offload.frames.empty());
}
