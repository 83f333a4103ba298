#include "sim/mem/ram.h"

#include <algorithm>
#include <cstring>

namespace gap8 {

Ram::Ram(std::string name, uint32_t size_bytes)
    : name_(std::move(name)), bytes_(size_bytes, 0), page_flags_((size_bytes >> kPageShift) + 1, 0) {}

void Ram::invalidate_code(uint32_t offset, uint32_t len) {
    if (!decoded_ || len == 0) return;
    // A 32-bit instruction that starts one halfword before `offset` overlaps it too.
    uint32_t first = offset >= 2 ? (offset - 2) >> 1 : 0;
    uint32_t last = std::min<uint32_t>((offset + len - 1) >> 1, size_bytes() / 2);
    for (uint32_t i = first; i <= last; ++i)
        decoded_[i].exec = nullptr;
}

void Ram::write_block(uint32_t offset, std::span<const uint8_t> bytes) {
    std::memcpy(bytes_.data() + offset, bytes.data(), bytes.size());
    invalidate_code(offset, static_cast<uint32_t>(bytes.size()));
}

void Ram::fill(uint32_t offset, uint32_t len, uint8_t value) {
    std::memset(bytes_.data() + offset, value, len);
    invalidate_code(offset, len);
}

} // namespace gap8
