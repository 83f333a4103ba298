#include "sim/isa/trap.h"

namespace gap8 {

const char* trap_cause_name(TrapCause cause) {
    switch (cause) {
    case TrapCause::InstructionMisaligned: return "instruction address misaligned";
    case TrapCause::InstructionAccessFault: return "instruction access fault";
    case TrapCause::IllegalInstruction: return "illegal instruction";
    case TrapCause::Breakpoint: return "breakpoint (ebreak)";
    case TrapCause::LoadMisaligned: return "load address misaligned";
    case TrapCause::LoadAccessFault: return "load access fault";
    case TrapCause::StoreMisaligned: return "store address misaligned";
    case TrapCause::StoreAccessFault: return "store access fault";
    case TrapCause::EcallM: return "environment call (ecall) from M-mode";
    }
    return "unknown trap";
}

} // namespace gap8
