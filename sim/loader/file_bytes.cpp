#include "sim/loader/file_bytes.h"

#include <fmt/format.h>

namespace gap8::loader {

void FileBytes::fail(std::string_view what) const { throw ElfError(fmt::format("{}: {}", name_, what)); }

void FileBytes::require(uint64_t offset, uint64_t length, std::string_view what) const {
    if (offset <= size() && length <= size() - offset) return;
    fail(
        fmt::format("truncated file: {} (offset {:#x}, {} bytes) extends past the end of the file ({} bytes)",
                    what, offset, length, size()));
}

} // namespace gap8::loader
