#pragma once
// What a RAM tells the cache of decoded instructions fetched from it when bytes that may
// hold code change. Declared here, implemented above memory (sim/core's DecodeCache), so
// that memory needs nothing of the ISA.
#include <cstdint>

namespace gap8 {

class CodeObserver {
  public:
    virtual ~CodeObserver() = default;
    /// Bytes [offset, offset + len) of the RAM changed: forget what was decoded from them.
    virtual void invalidate_code(uint32_t offset, uint32_t len) = 0;
};

} // namespace gap8
