#pragma once
// Command-line parsing shared by the subcommands: options, named positional
// arguments, --help and the usage line in errors.
#include <string>
#include <vector>

#include <boost/program_options.hpp>

namespace gap8::cli {

/// Parses argv (argv[0] = the command's name) against `desc` (to which it adds
/// --help) and binds the positional arguments, in order, to the names in
/// `positional`; a last name written "files..." takes every remaining argument (a std::vector<std::string>
/// under "files"). Returns false after printing `usage` and the options for --help.
/// Bad input throws boost::program_options::error whose message ends with `usage`.
bool parse_command_line(int argc, char** argv, boost::program_options::options_description& desc,
                        const std::vector<std::string>& positional, boost::program_options::variables_map& vm,
                        const char* usage);

/// Throws boost::program_options::error (with `usage`) unless every name in `required` was given.
void require_positional(const boost::program_options::variables_map& vm,
                        const std::vector<std::string>& required, const char* usage);

} // namespace gap8::cli
