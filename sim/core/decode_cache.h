#pragma once
// The decoded instructions fetched from one RAM, one slot per halfword, shared by every
// core that fetches there. The RAM owns it (as its CodeObserver) and tells it of stores
// into code; a core looks it up only when its fetch moves to another region, and then
// indexes slots() directly on the hot path.
#include <cstdint>
#include <memory>

#include "sim/isa/decoded.h"
#include "sim/mem/code_observer.h"
#include "sim/mem/ram.h"

namespace gap8 {

class DecodeCache final : public CodeObserver {
  public:
    explicit DecodeCache(uint32_t size_bytes);

    /// The decode cache of `ram`, created and attached to it on first use.
    static DecodeCache& of(Ram& ram);

    /// Slot i holds the instruction at byte offset 2 * i (exec == nullptr: not decoded yet).
    Decoded* slots() { return slots_.get(); }

    void invalidate_code(uint32_t offset, uint32_t len) override;

  private:
    uint32_t size_bytes_;
    std::unique_ptr<Decoded[]> slots_;
};

} // namespace gap8
