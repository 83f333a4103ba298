#pragma once
// Warnings of the command line: one place prints them, so that `--quiet` silences every one. Errors are
// never silenced (they go through the commands' own messages and exit codes).
#include <string_view>

namespace gap8::cli {

/// Prints "gap8sim: warning: MSG" on stderr, unless warnings are silenced.
void warn(std::string_view msg);

/// `--quiet`: silence warn() for the rest of the process.
void set_quiet(bool quiet);
bool quiet();

} // namespace gap8::cli
