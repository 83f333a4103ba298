#pragma once
// An access the memory system refuses. The bus throws it; the core that made the access
// turns it into its ISA's trap (sim/core/mem_fault_trap.h), so that memory needs nothing
// of the ISA. Off the hot path: only the bus's slow path throws.
#include <cstdint>
#include <string>

namespace gap8 {

struct MemFault {
    enum class Kind : uint8_t {
        LoadAccess,      ///< nothing mapped there, or the device refused the read
        LoadMisaligned,  ///< a device takes aligned accesses only
        StoreAccess,     ///< nothing mapped there, a ROM, or the device refused the write
        StoreMisaligned, ///< a device takes aligned accesses only
    };
    Kind kind;
    uint32_t addr; ///< the address of the access
    /// What is there, when something is ("is in rom, which is read-only"), to follow the address in a
    /// message; empty when nothing is mapped there.
    std::string reason = {};
};

} // namespace gap8
