#include "sim/cli/parse_options.h"

#include <iostream>

#include <fmt/format.h>

#include "sim/cli/diagnostics.h"
#include "sim/config/closest_name.h"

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
            const po::option_description* d = all.find_nothrow(name, false); // no abbreviations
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

/// "gap8sim trace info": the words of `usage` after "Usage: " up to the first argument or option.
std::string command_of(const char* usage) {
    std::string text = usage;
    if (text.rfind("Usage: ", 0) == 0) text = text.substr(7);
    std::string command;
    size_t at = 0;
    while (at < text.size()) {
        const size_t end = text.find_first_of(" \n", at);
        const std::string word = text.substr(at, end - at);
        if (word.empty() ||
            word.find_first_not_of("abcdefghijklmnopqrstuvwxyz0123456789-") != std::string::npos ||
            word[0] == '-')
            break;
        command += (command.empty() ? "" : " ") + word;
        if (end == std::string::npos || text[end] == '\n') break;
        at = end + 1;
    }
    return command.empty() ? "gap8sim" : command;
}

/// One line for an option the command does not take: the nearest it does, and where the list is.
std::string unknown_option_message(const std::string& option, const po::options_description& desc,
                                   const char* usage) {
    std::vector<std::string> names;
    for (const auto& d : desc.options())
        if (!d->long_name().empty()) names.push_back(d->long_name());
    std::string near;
    if (option.rfind("--", 0) == 0) {
        const std::string typed = option.substr(2, option.find('=') - 2);
        if (const std::string n = config::closest_name(typed, names); !n.empty())
            near = " (did you mean --" + n + "?)";
    }
    return fmt::format("unrecognised option '{}'{}; '{} --help' lists the options", option, near,
                       command_of(usage));
}

} // namespace

bool parse_command_line(int argc, char** argv, po::options_description& desc,
                        const std::vector<std::string>& positional, po::variables_map& vm,
                        const char* usage) {
    po::options_description hidden, all;
    po::positional_options_description pos;
    for (const std::string& p : positional) {
        if (p.size() > 3 && p.ends_with("...")) { // the last one takes every argument left
            const std::string name = p.substr(0, p.size() - 3);
            hidden.add_options()(name.c_str(), po::value<std::vector<std::string>>());
            pos.add(name.c_str(), -1);
            continue;
        }
        hidden.add_options()(p.c_str(), po::value<std::string>());
        pos.add(p.c_str(), 1);
    }
    desc.add_options()("help,h", "show this help") //
        ("quiet,q", "print no warnings (errors are still printed)");
    all.add(desc).add(hidden);
    // Boost's default style takes an unambiguous prefix for the whole name ("--trace" as "--trace-dir"):
    // an option is given in full or it is unknown.
    const int style = po::command_line_style::default_style & ~po::command_line_style::allow_guessing;
    try {
        po::store(po::command_line_parser(argc, argv).options(all).positional(pos).style(style).run(), vm);
        set_quiet(vm.count("quiet") > 0); // before notify: the options' own checks may warn
        po::notify(vm);
    } catch (const po::unknown_option& e) {
        throw po::error(unknown_option_message(e.get_option_name(), desc, usage));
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
