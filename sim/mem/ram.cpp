#include "sim/mem/ram.h"

#include <cstring>

namespace gap8 {

Ram::Ram(std::string name, uint32_t size_bytes)
    : name_(std::move(name)), bytes_(size_bytes, 0), page_flags_((size_bytes >> kPageShift) + 1, 0) {}

void Ram::invalidate_code(uint32_t offset, uint32_t len) {
    if (code_observer_ && len != 0) code_observer_->invalidate_code(offset, len);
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
