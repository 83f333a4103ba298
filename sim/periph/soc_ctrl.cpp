#include "sim/periph/soc_ctrl.h"

#include <gap8/regs.h>

namespace gap8 {

bool SocCtrl::access(MemRequest& r) {
    if (r.offset != GAP8_SOC_CTRL_CORESTATUS_OFFSET) {
        // Other registers (pad configuration, JTAG, ...) are not modelled: reads give 0, writes are kept
        // nowhere.
        if (!r.is_write) r.data = 0;
        return true;
    }
    if (!r.is_write) {
        r.data = corestatus_;
        return true;
    }
    corestatus_ = r.data;
    if (r.data & GAP8_SOC_CTRL_CORESTATUS_EOC_BIT) {
        // The low 31 bits are the status; sign-extend them so that exit(-1) reads back as -1.
        int32_t code = static_cast<int32_t>(r.data << 1) >> 1;
        run_.halt(code, "soc_ctrl CORESTATUS");
    }
    return true;
}

} // namespace gap8
