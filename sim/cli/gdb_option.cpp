#include "sim/cli/gdb_option.h"

#include <iostream>
#include <stdexcept>

namespace gap8::cli {

std::unique_ptr<session::GdbSession> gdb_session(const boost::program_options::variables_map& vm,
                                                 const std::string& address) {
    if (!vm.count("gdb")) return nullptr;
    try {
        return std::make_unique<session::GdbSession>(address, &std::cerr);
    } catch (const std::invalid_argument& e) {
        throw boost::program_options::error(std::string("--gdb ") + e.what());
    } catch (const std::runtime_error& e) {
        throw boost::program_options::error(e.what());
    }
}

} // namespace gap8::cli
