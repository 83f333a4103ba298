#pragma once
// Synchronous exceptions raised by instruction semantics or the memory system;
// caught in one place, the core's step loop.
#include <cstdint>

namespace gap8 {

enum class TrapCause : uint32_t {
    InstructionMisaligned = 0,
    InstructionAccessFault = 1,
    IllegalInstruction = 2,
    Breakpoint = 3,
    LoadMisaligned = 4,
    LoadAccessFault = 5,
    StoreMisaligned = 6,
    StoreAccessFault = 7,
    EcallM = 11,
};

struct Trap {
    TrapCause cause;
    uint32_t tval; ///< faulting address, or the instruction bits for an illegal instruction
};

const char* trap_cause_name(TrapCause cause);

} // namespace gap8
