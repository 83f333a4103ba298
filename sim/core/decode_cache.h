#pragma once
// The decoded instructions fetched from one RAM, one slot per halfword, shared by every
// core that fetches there. The RAM owns it (as its CodeObserver) and tells it of stores
// into code; a core looks it up only when its fetch moves to another region, and then
// indexes slots() directly on the hot path.
//
// Host memory: a slot is 32 bytes per 2 bytes of RAM, so the slots are reserved as one
// anonymous mapping of zero pages and the host allocates a page of them (4 KiB: 128 slots,
// 256 bytes of code, one Ram page) on the first access to it, i.e. the first fetch there. Only
// the code a program fetches costs memory (16 bytes per byte of it); the rest of a RAM, data or
// unused, costs none, as long as nothing reads its slots: invalidations come only for pages
// marked as code. The hot path is the same flat index as with an array allocated up front.
#include <cstddef>
#include <cstdint>
#include <memory>

#include "sim/isa/decoded.h"
#include "sim/mem/code_observer.h"
#include "sim/mem/ram.h"

namespace gap8 {

class DecodeCache final : public CodeObserver {
  public:
    explicit DecodeCache(uint32_t size_bytes);
    ~DecodeCache() override;
    DecodeCache(const DecodeCache&) = delete;
    DecodeCache& operator=(const DecodeCache&) = delete;

    /// The decode cache of `ram`, created and attached to it on first use.
    static DecodeCache& of(Ram& ram);

    /// Slot i holds the instruction at byte offset 2 * i (exec == nullptr: not decoded yet).
    Decoded* slots() { return slots_; }

    /// Forgets what was decoded from [offset, offset + len). The RAM calls it only for its pages that
    /// hold code (Ram::invalidate_code), so that a store or DMA into data touches no slot.
    void invalidate_code(uint32_t offset, uint32_t len) override;

    /// Counts invalidate_code() calls: a core's pre-decoded blocks (block_cache.h) built from these slots
    /// are current while it has not moved since they were built.
    const uint64_t* generation() const { return &generation_; }

  private:
    uint32_t size_bytes_;
    uint64_t generation_ = 0;
    size_t mapped_bytes_;
    Decoded* slots_;
};

} // namespace gap8
