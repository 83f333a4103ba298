// The golden per-layer cycle regression: every network of the family (the eight ResBlock variants and the
// depthwise Tiny-PULP-Dronet v3) at two clock settings, on the synthetic image with synthetic parameters
// (seed 1), planner tiles, 8 cores; and the three networks of DORY's example suite (data/dory-examples: their
// ONNX graphs with DORY's --Bn_Relu_Bits, on their input.txt), planner tiles, 8 cores. Each line of the
// golden file is one layer of one run: cluster cycles, FC cycles, cluster DMA bytes (both directions) and L3
// bytes.
//
//   golden_cycles FILE [--network ID]...   compare (exit 1 and print every differing layer on a change)
//   golden_cycles FILE --network-files DIR  the same, the family read from DIR/<id>.yaml (configs/networks)
//   golden_cycles FILE --update            rewrite FILE from the simulator (review the diff, say why in the
//   commit)
#include <algorithm>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "kernels/net/family.h"

#include "kernels/run/network_run.h"
#include "platform/gap8/default_config.h"
#include "platform/gap8/load_params.h"
#include "sim/session/model_source.h"

using namespace gap8;

namespace {

struct ClockSetting {
    const char* name;
    const char* fc_mhz;
    const char* cl_mhz;
};
constexpr ClockSetting kClocks[] = {{"fc50-cl100", "50", "100"}, {"fc250-cl175", "250", "175"}};

std::vector<net::Variant> networks() {
    std::vector<net::Variant> v = net::resblock_family();
    v.push_back({net::Block::Depthwise, 0.125, false});
    return v;
}

/// A network of DORY's example suite: its folder in data/dory-examples and DORY's --Bn_Relu_Bits.
struct DoryExample {
    const char* id;
    int bn_bits;
};
constexpr DoryExample kDoryExamples[] = {
    {"PenguiNet_32", 32}, {"Residual_connection_test_1", 32}, {"dscnn_test", 64}};

/// One network to simulate: a family variant, or (model set) a DORY example on its input; in the network's
/// default deployment style (deploy unset, id the network's), or in the other one (id "<network>@<style>").
struct Subject {
    std::string id;
    net::Variant variant;
    std::shared_ptr<const run::ModelNetwork> model;
    std::optional<ref::Tensor> input;
    std::optional<deploy::DeployStyle> deploy;
};

/// Every subject twice: in its network's default deployment style, then in the other one.
std::vector<Subject> with_both_styles(std::vector<Subject> in) {
    std::vector<Subject> out;
    for (Subject& s : in) {
        const net::Network n = s.model ? s.model->net : net::build_network(s.variant);
        const deploy::DeployStyle other = deploy::default_deploy_style(n) == deploy::DeployStyle::V3
                                              ? deploy::DeployStyle::DoryGap8
                                              : deploy::DeployStyle::V3;
        Subject o = s;
        o.id += std::string("@") + deploy::deploy_style_name(other);
        o.deploy = other;
        out.push_back(std::move(s));
        out.push_back(std::move(o));
    }
    return out;
}

/// The family's variants (from their network files in `network_files` when it is set: the same image, so the
/// same golden lines), then DORY's examples.
std::vector<Subject> subjects(const std::string& network_files) {
    std::vector<Subject> out;
    for (const net::Variant& v : networks()) {
        const std::string id = net::variant_id(v);
        if (network_files.empty()) {
            out.push_back({id, v, nullptr, std::nullopt, std::nullopt});
            continue;
        }
        out.push_back(
            {id, v, session::load_model(network_files + "/" + id + ".yaml", 64), std::nullopt, std::nullopt});
    }
    for (const DoryExample& e : kDoryExamples) {
        const std::string dir = std::string(GAP8SIM_SOURCE_DIR "/data/dory-examples/") + e.id;
        const std::shared_ptr<const run::ModelNetwork> m =
            session::load_model(dir + "/model_int.onnx", e.bn_bits);
        ref::Tensor input = session::load_model_input(dir + "/input.txt", m->net.input, 1);
        out.push_back({e.id, {}, m, std::move(input), std::nullopt});
    }
    return with_both_styles(std::move(out));
}

/// "network clocks layer" -> "cluster_cycles fc_cycles dma_bytes l3_bytes"
using Lines = std::map<std::string, std::string>;

Lines simulate(const Subject& subject, const ClockSetting& c) {
    config::Config cfg = default_config();
    cfg.apply_override(std::string("clocks.fc_mhz=") + c.fc_mhz);
    cfg.apply_override(std::string("clocks.cl_mhz=") + c.cl_mhz);
    run::RunSpec spec;
    spec.variant = subject.variant;
    spec.model = subject.model;
    spec.input_tensor = subject.input;
    if (subject.input) spec.input = "input.txt";
    spec.deploy = subject.deploy;
    spec.platform = load_params(cfg);
    const run::NetworkRunResult r = run::run_network(spec);
    if (r.frames.empty())
        throw std::runtime_error(
            fmt::format("{} at {}: the run ended before the network did", r.net.id, c.name));
    Lines out;
    for (const run::LayerStats& l : r.frames[0].layers)
        out[fmt::format("{} {} {:02}_{}", subject.id, c.name, l.index, l.dory_name)] = fmt::format(
            "{} {} {} {}", l.cluster_cycles, l.fc_cycles, l.dma_in_bytes + l.dma_out_bytes, l.l3_bytes);
    return out;
}

Lines read_file(const std::string& path) {
    std::ifstream in(path);
    if (!in) throw std::runtime_error(path + ": cannot open");
    Lines out;
    std::string line;
    while (std::getline(in, line)) {
        if (line.empty() || line[0] == '#') continue;
        std::istringstream s(line);
        std::string net, clocks, layer, rest;
        s >> net >> clocks >> layer;
        std::getline(s >> std::ws, rest);
        out[net + " " + clocks + " " + layer] = rest;
    }
    return out;
}

} // namespace

int main(int argc, char** argv) {
    if (argc < 2) {
        std::cerr << "usage: golden_cycles FILE [--update] [--network ID]...\n";
        return 2;
    }
    const std::string path = argv[1];
    bool update = false;
    std::string network_files; // the family from its network files (configs/networks) instead of the variants
    std::vector<std::string> only;
    for (int i = 2; i < argc; ++i) {
        const std::string a = argv[i];
        if (a == "--update")
            update = true;
        else if (a == "--network" && i + 1 < argc)
            only.push_back(argv[++i]);
        else if (a == "--network-files" && i + 1 < argc)
            network_files = argv[++i];
        else {
            std::cerr << "golden_cycles: unknown argument " << a << "\n";
            return 2;
        }
    }
    try {
        Lines now;
        for (const Subject& s : subjects(network_files)) {
            if (!only.empty() && std::find(only.begin(), only.end(), s.id) == only.end()) continue;
            for (const ClockSetting& c : kClocks) {
                const Lines l = simulate(s, c);
                now.insert(l.begin(), l.end());
            }
        }
        if (update) {
            std::ofstream out(path);
            out << "# Golden per-layer costs of one inference (tests/golden/README.md): the family on the "
                   "synthetic image\n"
                   "# with synthetic parameters (seed 1), DORY's three examples on their input.txt; planner "
                   "tiles, 8 cores;\n"
                   "# each in its default deployment style (the family v3, DORY's dory-gap8) and, as "
                   "<network>@<style>, in the other.\n"
                   "# Refresh: build/tests/golden/golden_cycles tests/golden/network_cycles.txt --update\n"
                   "# network clocks layer cluster_cycles fc_cycles dma_bytes l3_bytes\n";
            for (const auto& [key, value] : now)
                out << key << " " << value << "\n";
            std::cout << "wrote " << now.size() << " layers to " << path << "\n";
            return 0;
        }
        const Lines golden = read_file(path);
        int differences = 0;
        for (const auto& [key, value] : now) {
            const auto it = golden.find(key);
            if (it == golden.end()) {
                std::cout << "NEW   " << key << ": " << value << "\n";
                ++differences;
            } else if (it->second != value) {
                std::cout << "DIFF  " << key << ": golden " << it->second << ", now " << value << "\n";
                ++differences;
            }
        }
        std::cout << now.size() << " layers compared, " << differences << " differ"
                  << (differences ? " (columns: cluster_cycles fc_cycles dma_bytes l3_bytes)" : "") << "\n";
        return differences ? 1 : 0;
    } catch (const std::exception& e) {
        std::cerr << "golden_cycles: " << e.what() << "\n";
        return 2;
    }
}
