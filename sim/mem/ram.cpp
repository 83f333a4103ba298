#include "sim/mem/ram.h"

#include <algorithm>
#include <cstring>

namespace gap8 {

Ram::Ram(std::string name, uint32_t size_bytes)
    : name_(std::move(name)), bytes_(size_bytes, 0), page_flags_((size_bytes >> kPageShift) + 1, 0) {}

void Ram::invalidate_code(uint32_t offset, uint32_t len) {
    if (!code_observer_ || len == 0) return;
    // Only the pages that hold decoded code: the observer's slots elsewhere were never written, and even
    // reading them would make the host allocate them. A 32-bit instruction that starts in the page
    // before `offset` has its upper half marked in the page of `offset`, so it is found too.
    const uint64_t end = uint64_t{offset} + len;
    for (uint64_t page = offset >> kPageShift; page <= (end - 1) >> kPageShift; ++page) {
        if (!(page_flags_[page] & kHasCode)) continue;
        const uint64_t from = std::max<uint64_t>(offset, page << kPageShift);
        const uint64_t to = std::min<uint64_t>(end, (page + 1) << kPageShift);
        code_observer_->invalidate_code(static_cast<uint32_t>(from), static_cast<uint32_t>(to - from));
    }
}

// A segment with no file bytes (.bss only) comes as an empty span whose data() is null: memcpy and
// memset must not see a null pointer even for 0 bytes.
void Ram::write_block(uint32_t offset, std::span<const uint8_t> bytes) {
    if (bytes.empty()) return;
    std::memcpy(bytes_.data() + offset, bytes.data(), bytes.size());
    invalidate_code(offset, static_cast<uint32_t>(bytes.size()));
}

void Ram::fill(uint32_t offset, uint32_t len, uint8_t value) {
    if (len == 0) return;
    std::memset(bytes_.data() + offset, value, len);
    invalidate_code(offset, len);
}

} // namespace gap8
