#pragma once
// The RISC-V trap a core takes for an access the memory system refused: the bus knows
// nothing of the ISA, so the core maps its MemFault here, once, where it catches traps.
#include "sim/isa/trap.h"
#include "sim/mem/mem_fault.h"

namespace gap8 {

/// The trap for `fault`: load/store access fault or misaligned, tval = the address.
inline Trap trap_of(const MemFault& fault) {
    switch (fault.kind) {
    case MemFault::Kind::LoadAccess: return Trap{TrapCause::LoadAccessFault, fault.addr};
    case MemFault::Kind::LoadMisaligned: return Trap{TrapCause::LoadMisaligned, fault.addr};
    case MemFault::Kind::StoreAccess: return Trap{TrapCause::StoreAccessFault, fault.addr};
    case MemFault::Kind::StoreMisaligned: return Trap{TrapCause::StoreMisaligned, fault.addr};
    }
    return Trap{TrapCause::LoadAccessFault, fault.addr}; // unreachable: every kind is listed
}

} // namespace gap8
