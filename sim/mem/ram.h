#pragma once
// A RAM or ROM: host bytes, plus per-page flags that tell a store when it must
// invalidate decoded code or notify a watcher, and the observer of its code (the
// core layer's decode cache, shared by every core that fetches here), which it owns.
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "sim/mem/code_observer.h"

namespace gap8 {

class Ram {
  public:
    static constexpr uint32_t kPageShift = 8; ///< 256-byte pages for the store-side flags
    enum PageFlag : uint8_t { kHasCode = 1, kWatched = 2, kReadOnly = 4 };

    Ram(std::string name, uint32_t size_bytes);

    const std::string& name() const { return name_; }
    uint32_t size_bytes() const { return static_cast<uint32_t>(bytes_.size()); }
    uint8_t* data() { return bytes_.data(); }
    const uint8_t* data() const { return bytes_.data(); }

    /// What caches code decoded from here, or nullptr before the first fetch.
    CodeObserver* code_observer() { return code_observer_.get(); }
    /// Attaches it (once); the RAM owns it and tells it of every change to code.
    void set_code_observer(std::unique_ptr<CodeObserver> observer) { code_observer_ = std::move(observer); }
    /// Records that the halfword at `offset` holds decoded code, so stores there invalidate it.
    void mark_code(uint32_t offset) { page_flags_[offset >> kPageShift] |= kHasCode; }
    uint8_t page_flags(uint32_t offset) const { return page_flags_[offset >> kPageShift]; }
    /// Forgets decoded instructions overlapping [offset, offset + len): tells the observer, for each page
    /// marked as holding code (mark_code), the part of the range in it.
    void invalidate_code(uint32_t offset, uint32_t len);
    /// Marks the page holding `offset` so that stores to it take the slow path.
    void watch(uint32_t offset) { page_flags_[offset >> kPageShift] |= kWatched; }
    /// Makes stores from initiators fault (a ROM); write_block() and debug pokes still work.
    void set_read_only() {
        for (uint8_t& f : page_flags_)
            f |= kReadOnly;
    }
    bool read_only() const { return page_flags_[0] & kReadOnly; }

    /// Copies bytes in (the ELF loader); invalidates decoded code there. The caller checks the range;
    /// an empty span (a segment with no file bytes) writes nothing.
    void write_block(uint32_t offset, std::span<const uint8_t> bytes);
    /// Sets [offset, offset + len) to `value` (the zero-filled part of a segment); len 0 writes nothing.
    void fill(uint32_t offset, uint32_t len, uint8_t value);

  private:
    std::string name_;
    std::vector<uint8_t> bytes_;
    std::vector<uint8_t> page_flags_;
    std::unique_ptr<CodeObserver> code_observer_;
};

} // namespace gap8
