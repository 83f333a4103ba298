// gap8sim plan: per-layer work, bytes, L2 peaks and L1 tiling of a network of the PULP-Dronet family.
#include <iostream>

#include <boost/program_options.hpp>
#include <fmt/format.h>

#include "kernels/net/family.h"
#include "kernels/plan/plan_report.h"
#include "platform/gap8/load_params.h"
#include "sim/cli/build_info.h"
#include "sim/cli/commands.h"
#include "sim/cli/config_options.h"
#include "sim/cli/exit_codes.h"
#include "sim/cli/numeric_option.h"
#include "sim/cli/parse_options.h"
#include "sim/session/model_source.h"

namespace po = boost::program_options;

namespace gap8::cli {

namespace {

constexpr const char* kUsage =
    "Usage: gap8sim plan --network resblock --gamma G [--bypass|--no-bypass] [--json]\n"
    "       gap8sim plan --all [--json]\n"
    "       gap8sim plan --model FILE.onnx|FILE.yaml [--bn-bits 32|64] [--json]\n"
    "Prints, per layer, the MACs, the int8 weight and k/lambda bytes, the input and output activation "
    "bytes,\n"
    "the L2 live while the layer runs (dynamic allocator and the DORY-prefetch model) and the L1 tiling "
    "chosen\n"
    "with DORY's rules; then the totals and the L2 peaks under the incremental, dynamic and DORY-prefetch\n"
    "allocators (workload.md C, D). For PULP-Dronet v3 (resblock, gamma 1.0, by-pass) and Tiny-PULP-Dronet "
    "v3\n"
    "(depthwise, gamma 0.125, no by-pass) the tiles are compared with DORY's generated ones.\n"
    "--all prints one row per ResBlock variant (4 gammas x with/without by-pass).\n"
    "--model plans a network read from a file: a NEMO-integerized ONNX graph (kernels/onnx/README.md; "
    "--bn-bits:\n"
    "the width of its k and lambda, DORY's --Bn_Relu_Bits, default 32) or a network file\n"
    "(kernels/netfile/README.md).\n"
    "L2, L1 and cores: memory.l2.size_bytes, cluster.tcdm.size_bytes, cluster.cores of the configuration;\n"
    "DORY's stacks and tiler constant: kernels/plan/planner_limits.cpp.\n"
    "A layer or an L2 peak that does not fit is marked DOES NOT FIT (in L1 / in L2) and \"fits\" false in\n"
    "the JSON; the plan is still printed and the exit status is 0.\n"
    "JSON fields: kernels/PLAN_FIELDS.md.\n";

} // namespace

int plan_command(int argc, char** argv) {
    std::string network = "resblock";
    double gamma = 1.0;
    bool bypass = false, no_bypass = false, all = false, json = false;
    int64_t l1_budget = 0;
    std::string objective = "current";
    std::string model;
    int bn_bits = 32;
    ConfigOptions config_options;
    po::options_description desc("Options");
    desc.add_options() //
        ("network", po::value(&network)->value_name("NAME"),
         "resblock (the PULP-Dronet family) or depthwise (Tiny-PULP-Dronet v3 blocks); default resblock") //
        ("gamma", real_option(&gamma, "gamma", 0.0, 1.0, true)->value_name("G"),
         "channel multiplier: 0.125, 0.25, 0.5 or 1.0 (default 1.0)")                                      //
        ("bypass", po::bool_switch(&bypass), "with the three 1x1 by-pass branches (default for resblock)") //
        ("no-bypass", po::bool_switch(&no_bypass), "without them (default for depthwise)")                 //
        ("all", po::bool_switch(&all), "one row per variant of the ResBlock family")                       //
        ("model", po::value(&model)->value_name("FILE"),
         "an ONNX graph or a network file instead of the family") //
        ("bn-bits", integer_option<int>(&bn_bits, "bn-bits", 32, 64)->value_name("32|64"),
         "an ONNX --model's k/lambda width (default 32)") //
        ("l1-budget-bytes", integer_option<int64_t>(&l1_budget, "l1-budget-bytes", 1)->value_name("B"),
         "L1 bytes for tiles instead of L1 minus the cores' stacks (e.g. 38000, the app's L1 buffer); from 1 "
         "to the L1 size (cluster.tcdm.size_bytes)") //
        ("tiler-objective", po::value(&objective)->value_name("current|legacy"),
         "DORY objective weighting: current (workload.md C.2, default) or legacy (DORY's older tiling.py)") //
        ("json", po::bool_switch(&json), "print one JSON object on stdout");
    config_options.add_to(desc);
    po::variables_map vm;
    if (!parse_command_line(argc, argv, desc, {}, vm, kUsage)) return 0;
    config::Config cfg = config_options.resolve();
    if (config_options.print_config) {
        std::cout << cfg.dump_yaml();
        return 0;
    }
    plan::PlannerLimits limits = plan::planner_limits(load_params(cfg));
    if (l1_budget > limits.l1_bytes)
        throw po::error(fmt::format("--l1-budget-bytes: {} is more than the L1 of the configuration "
                                    "(cluster.tcdm.size_bytes = {})",
                                    l1_budget, limits.l1_bytes));
    limits.l1_budget_override_bytes = l1_budget;
    if (objective != "current" && objective != "legacy")
        throw po::error("--tiler-objective: '" + objective + "' is neither current nor legacy");
    if (objective == "legacy") limits.objective = plan::TilerObjective::Legacy;

    if (all) {
        if (vm.count("network") || vm.count("gamma") || bypass || no_bypass)
            throw po::error("--all takes no --network, --gamma, --bypass or --no-bypass");
        std::vector<plan::NetworkPlan> plans;
        for (const net::Variant& v : net::resblock_family())
            plans.push_back(plan::plan_network(net::build_network(v), limits));
        std::cout << (json ? with_build_info(plan::family_json(plans)).dump(2) + "\n"
                           : plan::family_text(plans));
        return 0;
    }
    if (vm.count("model")) {
        if (vm.count("network") || vm.count("gamma") || bypass || no_bypass)
            throw po::error("--model takes no --network, --gamma, --bypass or --no-bypass");
        if (bn_bits != 32 && bn_bits != 64) throw po::error(fmt::format("--bn-bits {}: 32 or 64", bn_bits));
        if (vm.count("bn-bits") && !session::is_onnx(model))
            throw po::error(
                "--bn-bits is the width of an ONNX --model's constants; a network file gives its own "
                "(network.bn_bits)");
        // A model's L1 budget is DORY's L1 buffer unless --l1-budget-bytes (as gap8sim run plans it).
        const std::shared_ptr<const run::ModelNetwork> m = session::load_model(model, bn_bits);
        if (!l1_budget && !m->net.family) limits.l1_budget_override_bytes = plan::kDoryL1BufferBytes;
        const plan::NetworkPlan p = plan::plan_network(m->net, limits);
        std::cout << (json ? with_build_info(plan::plan_json(p)).dump(2) + "\n" : plan::plan_text(p));
        return 0;
    }
    if (vm.count("bn-bits")) throw po::error("--bn-bits is the width of an ONNX --model's constants");
    plan::NetworkPlan p =
        plan::plan_network(net::build_network(net::make_variant(network, gamma, bypass, no_bypass)), limits);
    std::cout << (json ? with_build_info(plan::plan_json(p)).dump(2) + "\n" : plan::plan_text(p));
    return 0;
}

} // namespace gap8::cli
