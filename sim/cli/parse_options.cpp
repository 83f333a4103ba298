#include "sim/cli/parse_options.h"

#include <iostream>

namespace po = boost::program_options;

namespace gap8::cli {

bool parse_command_line(int argc, char** argv, po::options_description& desc,
                        const std::vector<std::string>& positional, po::variables_map& vm,
                        const char* usage) {
    po::options_description hidden, all;
    po::positional_options_description pos;
    for (const std::string& p : positional) {
        hidden.add_options()(p.c_str(), po::value<std::string>());
        pos.add(p.c_str(), 1);
    }
    desc.add_options()("help,h", "show this help");
    all.add(desc).add(hidden);
    try {
        po::store(po::command_line_parser(argc, argv).options(all).positional(pos).run(), vm);
        po::notify(vm);
    } catch (const po::error& e) {
        throw po::error(std::string(e.what()) + "\n" + usage);
    }
    if (vm.count("help")) {
        std::cout << usage << "\n" << desc;
        return false;
    }
    return true;
}

void require_positional(const po::variables_map& vm, const std::vector<std::string>& required,
                        const char* usage) {
    for (const std::string& p : required)
        if (!vm.count(p)) throw po::error("missing argument " + p + "\n" + usage);
}

} // namespace gap8::cli
