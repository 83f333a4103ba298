#include "sim/cli/diagnostics.h"

#include <iostream>

namespace gap8::cli {

namespace {
bool g_quiet = false;
} // namespace

void warn(std::string_view msg) {
    if (!g_quiet) std::cerr << "gap8sim: warning: " << msg << "\n";
}

void set_quiet(bool q) { g_quiet = q; }
bool quiet() { return g_quiet; }

} // namespace gap8::cli
