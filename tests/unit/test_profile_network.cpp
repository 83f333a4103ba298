// `run --profile` on the smallest Tiny-PULP-Dronet: per layer and function, every cluster core's cycles add
// up to the layer's (the per-layer table's busy + stall + sleep of that core), and the runner's four code
// regions are a view of the profile (each layer's im2col, matmul, dma_wait and l3_wait cycles are the sums
// of their functions' cycles).
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "kernels/run/network_run.h"
#include "platform/gap8/default_config.h"
#include "platform/gap8/load_params.h"
#include "sim/session/network_observers.h"

using namespace gap8;

TEST_CASE("run --profile: the first convolution's cycles by function add up to its cluster cycles, and the "
          "four regions are a view of the profile",
          "[profile][run]") {
    const std::filesystem::path dir = std::filesystem::temp_directory_path() / "gap8sim_test_profile_net";
    std::filesystem::create_directories(dir);
    run::RunSpec spec;
    spec.variant = {net::Block::ResBlock, 0.125, false};
    spec.platform = load_params(default_config());
    session::ObserverRequest req;
    req.profile = (dir / "p.tsv").string();
    req.version = "test";
    const std::shared_ptr<session::RunObservers> observers = session::network_observers(spec, req);
    const run::NetworkRunResult r = run::run_network(spec);
    REQUIRE(r.network_ended);
    REQUIRE(observers->error().empty());
    const profile::Profile& p = *observers->profile();
    REQUIRE(p.layer_names().size() == r.net.layers.size());
    CHECK(p.layer_names()[0] == "first_conv");
    const std::vector<std::string>& regions = p.region_names();
    REQUIRE(regions == std::vector<std::string>{"other", "im2col", "matmul", "dma_wait", "l3_wait"});
    const run::FrameResult& frame = r.frames.at(0);
    for (std::size_t k = 0; k < frame.layers.size(); ++k) {
        const run::LayerStats& l = frame.layers[k];
        INFO("layer " << k << " " << l.name);
        std::vector<uint64_t> view(regions.size(), 0);
        for (std::size_t c = 0; c < l.cores.size(); ++c) {
            INFO("core " << c);
            const std::vector<profile::Cost>& costs = p.layer(k)[c + 1]; // the FC is core 0 of the profile
            profile::Cost sum;
            for (std::size_t f = 0; f < costs.size(); ++f) {
                sum.add(costs[f]);
                const uint64_t cycles = costs[f].total_cycles();
                view[p.function_regions()[f]] += cycles;
            }
            const run::CoreCycles& want = l.cores[c];
            CHECK(sum.total_cycles() == want.busy + want.stall + want.sleep);
            // Core 0 toggles the layer pad: its cycles between the two edges are the layer's. (Each other
            // core is read where it is in the cluster's round at the edge, as the per-layer table reads it.)
            if (c == 0) CHECK(sum.total_cycles() == l.cluster_cycles);
            CHECK(sum.cycles[std::size_t(profile::Cause::Sleep)] == want.sleep);
            CHECK(sum.cycles[std::size_t(profile::Cause::Running)] == want.busy);
            if (c == 0) {
                uint64_t l3 = 0;
                for (std::size_t f = 0; f < costs.size(); ++f)
                    if (p.function_regions()[f] == 4) l3 += costs[f].total_cycles();
                CHECK(l3 == l.l3_wait_cycles);
            }
        }
        CHECK(view[1] == l.im2col_cycles);
        CHECK(view[2] == l.matmul_cycles);
        CHECK(view[3] == l.dma_wait_cycles); // l3_wait is core 0's alone (above)
    }
    // The first convolution's cycles go mostly to its kernel and the matmul inside it.
    const std::vector<profile::Cost>& first = p.layer(0)[1];
    uint64_t conv = 0, matmul = 0, total = 0;
    for (uint32_t f = 0; f < first.size(); ++f) {
        total += first[f].total_cycles();
        if (p.functions().name(f) == "pulp_nn_conv_Ho_parallel") conv = first[f].total_cycles();
        if (p.functions().name(f) == "pulp_nn_matmul") matmul = first[f].total_cycles();
    }
    CHECK(conv + matmul > total / 2);

    // The file: the whole run, then every layer by function and by region.
    std::ifstream in(req.profile);
    std::stringstream text;
    text << in.rdbuf();
    CHECK(text.str().find("\nL0:first_conv\tcl0\tfunction\tpulp_nn_conv_Ho_parallel\t") != std::string::npos);
    CHECK(text.str().find("\nL0:first_conv\tcl0\tregion\tmatmul\t") != std::string::npos);
    CHECK(std::filesystem::exists(req.profile + ".folded"));
    std::filesystem::remove_all(dir);
}
