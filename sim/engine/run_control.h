#pragma once
// How a run ends: the program wrote its exit code (end-of-computation register
// or tohost), or the simulator stopped it. Shared by the devices, the scheduler and the CLI.
#include <cstdint>
#include <string>

namespace gap8 {

struct RunControl {
    bool halted = false;
    int32_t exit_code = 0;
    std::string how; ///< "soc_ctrl CORESTATUS", "tohost", ...

    void halt(int32_t code, std::string reason) {
        if (halted) return;
        halted = true;
        exit_code = code;
        how = std::move(reason);
    }
};

} // namespace gap8
