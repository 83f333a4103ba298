// gap8sim infer: the exact int8 host reference of a PULP-Dronet variant on one or more images.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>

#include <boost/program_options.hpp>
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "kernels/net/family.h"
#include "kernels/ref/image.h"
#include "kernels/ref/infer.h"
#include "kernels/weights/dory_blob.h"
#include "kernels/weights/synthetic.h"
#include "sim/cli/build_info.h"
#include "sim/cli/commands.h"
#include "sim/cli/exit_codes.h"
#include "sim/cli/numeric_option.h"
#include "sim/cli/parse_options.h"
#include "sim/trace/atomic_file.h"

namespace po = boost::program_options;

namespace gap8::cli {

namespace {

constexpr const char* kUsage =
    "Usage: gap8sim infer --network resblock --gamma G [--bypass|--no-bypass] [--weights DIR]\n"
    "                     [--input FILE.pgm ...] [--crop] [--dump-layers DIR] [--json]\n"
    "Runs the exact integer reference of the deployed DORY/PULP-NN arithmetic (uint8 activations, int8\n"
    "weights, int32 accumulators, 64-bit requantisation) and prints, per input, the two raw int32 outputs,\n"
    "the steering value (out[0] * quantum) and the collision probability (sigmoid(out[1] * quantum)).\n"
    "Weights: DORY blobs from --weights DIR (PULP-Dronet v3 = resblock gamma 1.0 with by-pass, e.g.\n"
    "data/pulp-dronet/dory-v3/pulp-dronet-v3), else deterministic synthetic ones (--seed).\n"
    "Input: 8-bit binary PGM files, 200x200 (other sizes need --crop), else a built-in synthetic image.\n"
    "JSON fields: kernels/PLAN_FIELDS.md.\n";

/// Writes a layer dump into `dir` (created), each file whole or absent (trace::AtomicFile).
void write_dump(const std::vector<ref::DumpFile>& files, const std::string& dir) {
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    if (ec)
        throw std::runtime_error(
            fmt::format("--dump-layers {}: cannot create the folder: {}", dir, ec.message()));
    for (const ref::DumpFile& f : files) {
        trace::AtomicFile out(dir + "/" + f.name);
        out.write(f.bytes);
        out.commit();
    }
}

double sigmoid(double x) { return 1.0 / (1.0 + std::exp(-x)); }

} // namespace

int infer_command(int argc, char** argv) {
    std::string network = "resblock", weights_dir, dump_dir;
    std::vector<std::string> inputs;
    double gamma = 1.0, quantum = 0.0006;
    uint64_t seed = 1;
    bool bypass = false, no_bypass = false, crop = false, json = false, layer_stats = false;
    po::options_description desc("Options");
    desc.add_options()                                                                          //
        ("network", po::value(&network)->value_name("NAME"), "resblock (default) or depthwise") //
        ("gamma", real_option(&gamma, "gamma", 0.0, 1.0, true)->value_name("G"),
         "0.125, 0.25, 0.5 or 1.0 (default 1.0)")                                                //
        ("bypass", po::bool_switch(&bypass), "with the by-pass branches (default for resblock)") //
        ("no-bypass", po::bool_switch(&no_bypass), "without them (default for depthwise)")       //
        ("weights", po::value(&weights_dir)->value_name("DIR"),
         "folder of DORY blobs <DoryName>_weights.hex (default: synthetic weights)") //
        ("seed", integer_option<uint64_t>(&seed, "seed", 0)->value_name("N"),
         "seed of the synthetic weights, 0 to 2^64-1 (default 1)") //
        ("input", po::value(&inputs)->composing()->value_name("FILE.pgm"),
         "input image, repeatable (default: the built-in synthetic image)") //
        ("crop", po::bool_switch(&crop),
         "crop an image larger than 200x200 to its bottom-centre 200x200 window, as the deployed app does") //
        ("quantum", positive_real_option(&quantum, "quantum")->value_name("Q"),
         "scale of the int32 outputs (default 0.0006, NEMO_QUANTUM of the Crazyflie app)") //
        ("dump-layers", po::value(&dump_dir)->value_name("DIR"),
         "write every layer's output to DIR (DIR/<image name>/ with several inputs); format in "
         "ref/infer.h")                                                                                    //
        ("layer-stats", po::bool_switch(&layer_stats), "print each layer's share of 0 and of 255 outputs") //
        ("json", po::bool_switch(&json), "print one JSON object on stdout");
    po::variables_map vm;
    if (!parse_command_line(argc, argv, desc, {}, vm, kUsage)) return 0;
    const net::Network net = net::build_network(net::make_variant(network, gamma, bypass, no_bypass));
    const net::NetParams params = weights_dir.empty() ? weights::synthetic_params(net, seed)
                                                      : weights::load_dory_params(net, weights_dir);

    struct Frame {
        std::string name;
        ref::InferResult result;
    };
    std::vector<Frame> frames;
    if (inputs.empty()) frames.push_back({"synthetic", ref::infer(net, params, ref::synthetic_image())});
    for (const std::string& path : inputs)
        frames.push_back({path, ref::infer(net, params, ref::load_input_image(path, crop))});
    if (!dump_dir.empty())
        for (const Frame& f : frames)
            write_dump(
                ref::layer_dump(net, f.result),
                frames.size() == 1
                    ? dump_dir
                    : (std::filesystem::path(dump_dir) / std::filesystem::path(f.name).stem()).string());

    if (json) {
        nlohmann::ordered_json j;
        j["gap8sim"] = build_info_json();
        j["network"] = net.id;
        j["weights"] = params.source;
        j["quantum"] = quantum;
        nlohmann::ordered_json fj = nlohmann::ordered_json::array();
        for (const Frame& f : frames) {
            const auto& o = f.result.outputs;
            nlohmann::ordered_json layers = nlohmann::ordered_json::array();
            for (size_t i = 0; i < net.layers.size(); ++i) {
                const ref::ActivationStats& s = f.result.layers[i].stats;
                layers.push_back({{"index", i},
                                  {"name", net.layers[i].name},
                                  {"zero_share", s.zero_share},
                                  {"saturated_share", s.saturated_share}});
            }
            fj.push_back({{"input", f.name},
                          {"steering_raw", o[0]},
                          {"collision_raw", o[1]},
                          {"steering", o[0] * quantum},
                          {"collision_probability", sigmoid(o[1] * quantum)},
                          {"layers", layers}});
        }
        j["frames"] = fj;
        std::cout << j.dump(2) << "\n";
        return 0;
    }
    std::cout << fmt::format("network {}, weights: {}, quantum {}\n", net.id, params.source, quantum);
    size_t width = 9;
    for (const Frame& f : frames)
        width = std::max(width, f.name.size());
    std::cout << fmt::format("{:<{}} {:>12} {:>13} {:>10} {:>21}\n", "input", width, "steering_raw",
                             "collision_raw", "steering", "collision_probability");
    for (const Frame& f : frames) {
        const auto& o = f.result.outputs;
        std::cout << fmt::format("{:<{}} {:>12} {:>13} {:>10.4f} {:>21.4f}\n", f.name, width, o[0], o[1],
                                 o[0] * quantum, sigmoid(o[1] * quantum));
    }
    if (layer_stats)
        for (const Frame& f : frames) {
            std::cout << fmt::format("\n{}: share of outputs at 0 / at 255 per layer\n", f.name);
            for (size_t i = 0; i + 1 < net.layers.size(); ++i) {
                const ref::ActivationStats& s = f.result.layers[i].stats;
                std::cout << fmt::format("  {:>2} {:<11} {:>6.1f} % {:>6.1f} %\n", i, net.layers[i].name,
                                         100 * s.zero_share, 100 * s.saturated_share);
            }
        }
    return 0;
}

} // namespace gap8::cli
