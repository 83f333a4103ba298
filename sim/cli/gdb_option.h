#pragma once
// --gdb [HOST:]PORT, the same on `exec` and `run`: its help and the server it starts.
#include <memory>
#include <string>

#include <boost/program_options.hpp>

#include "sim/session/gdb_session.h"

namespace gap8::cli {

inline constexpr const char* kGdbHelp =
    "serve GDB (gdb-multiarch: target remote :PORT) on PORT, on 127.0.0.1 unless HOST is named (0.0.0.0: "
    "every interface); port 0 lets the system choose (printed). The SoC waits for a client before its "
    "first instruction, and for the next one after a client leaves, until the program ends; every core is "
    "a thread (sim/debug/README.md)";

/// The GDB server of --gdb, listening, or nullptr without the option; a bad address is a po::error.
std::unique_ptr<session::GdbSession> gdb_session(const boost::program_options::variables_map& vm,
                                                 const std::string& address);

} // namespace gap8::cli
