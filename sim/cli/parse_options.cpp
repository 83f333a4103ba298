#include "sim/cli/parse_options.h"

#include <iostream>

namespace po = boost::program_options;

namespace gap8::cli {

namespace {

/// Why Boost found "too many positional options": the first argument past the `count` positionals, and a
/// switch (an option that takes no value) just before it, which is what `plan --bypass yes` means.
std::string extra_positional_message(int argc, char** argv, const po::options_description& all,
                                     size_t count) {
    size_t seen = 0;
    std::string after_switch;
    bool only_positionals = false;
    for (int i = 1; i < argc; ++i) {
        const std::string tok = argv[i];
        if (!only_positionals && tok == "--") {
            only_positionals = true;
            continue;
        }
        if (!only_positionals && tok.size() > 1 && tok[0] == '-') {
            const bool is_long = tok[1] == '-';
            const std::string name = is_long ? tok.substr(2, tok.find('=') - 2) : tok.substr(0, 2);
            const bool value_attached = is_long ? tok.find('=') != std::string::npos : tok.size() > 2;
            const po::option_description* d = nullptr;
            try {
                d = all.find_nothrow(name, is_long);
            } catch (const po::error&) { // ambiguous abbreviation: Boost reports it itself
            }
            const bool is_switch = d && d->semantic()->max_tokens() == 0;
            if (d && !is_switch && !value_attached) ++i; // the option's value
            after_switch = is_switch ? tok : "";
            continue;
        }
        if (++seen > count) {
            if (!after_switch.empty())
                return after_switch + " takes no value, found '" + tok + "' after it (write " + after_switch +
                       " alone)";
            if (count == 0)
                return "unexpected argument '" + tok + "': this command takes no positional arguments";
            return "unexpected argument '" + tok + "': this command takes " + std::to_string(count) +
                   " positional argument" + (count == 1 ? "" : "s");
        }
        after_switch.clear();
    }
    return "too many positional arguments";
}

} // namespace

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
    } catch (const po::too_many_positional_options_error&) {
        throw po::error(extra_positional_message(argc, argv, all, positional.size()) + "\n" + usage);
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
