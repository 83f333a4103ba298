// gap8sim print-config: the fully resolved configuration, as YAML that --config accepts.
#include <iostream>

#include <boost/program_options.hpp>

#include "platform/gap8/load_params.h"
#include "platform/gap8/param_decls.h"
#include "sim/cli/commands.h"
#include "sim/cli/config_options.h"
#include "sim/cli/parse_options.h"

namespace po = boost::program_options;

namespace gap8::cli {

int print_config_command(int argc, char** argv) {
    constexpr const char* kUsage =
        "Usage: gap8sim print-config [options]\n"
        "Prints the built-in configuration with the overrides applied, as YAML; with --markdown, the\n"
        "reference table of every key (configs/README.md's, which a test keeps equal to it).\n";
    ConfigOptions config_options;
    bool markdown = false;
    po::options_description desc("Options");
    config_options.add_to(desc);
    desc.add_options()("markdown", po::bool_switch(&markdown),
                       "print the table of keys (unit, value, range, meaning, source) as Markdown");
    po::variables_map vm;
    if (!parse_command_line(argc, argv, desc, {}, vm, kUsage)) return 0;
    config::Config cfg = config_options.resolve();
    load_params(cfg); // the cross-key checks too
    std::cout << (markdown ? keys_markdown(cfg) : cfg.dump_yaml());
    return 0;
}

} // namespace gap8::cli
