#pragma once
// --profile, --vcd, --vcd-signals and --timeline, shared by `exec` and `run` (sim/session/observers.h).
#include <string>

#include <boost/program_options.hpp>

#include "sim/session/observers.h"

namespace gap8::cli {

struct ObserverOptions {
    std::string profile, vcd, vcd_signals = "all", timeline;

    void add_to(boost::program_options::options_description& desc);
    /// The request; a po::error for an unknown --vcd-signals group, or --vcd-signals without --vcd.
    session::ObserverRequest request() const;
};

/// The top functions of a profile, as exec prints them on stderr after the summary.
std::string top_functions_text(const std::vector<profile::TopFunction>& top);

} // namespace gap8::cli
