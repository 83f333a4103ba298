#pragma once
// Shared pieces of the instruction semantics. Each semantic function executes one
// instruction and returns the next pc; timing is not their business.
#include <cstdint>

#include "sim/isa/decoded.h"
#include "sim/isa/hart.h"
#include "sim/isa/trap.h"

#define GAP8_EXEC(name)                                                                                      \
    inline uint32_t name([[maybe_unused]] ::gap8::Hart& h, [[maybe_unused]] const ::gap8::Decoded& d,        \
                         [[maybe_unused]] uint32_t pc)

namespace gap8::exec {

inline uint32_t next(const Decoded& d, uint32_t pc) { return pc + d.length; }
inline int32_t s(uint32_t v) { return static_cast<int32_t>(v); }

} // namespace gap8::exec
