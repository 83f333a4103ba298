#pragma once
// Reading an ELF file into memory, bounded, and bounds-checked reads from it there.
#include "sim/loader/elf.h"

#include <bit>
#include <cstdint>
#include <cstring>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace gap8::loader {

// Structs are copied straight from the file, which is little-endian like the host.
static_assert(std::endian::native == std::endian::little, "the ELF loader assumes a little-endian host");

/// The bytes of the regular file `path`, at most `max_bytes` of them. Throws ElfError naming the file for
/// a file that cannot be opened or read, is not a regular file (a directory, a FIFO, a device such as
/// /dev/zero: never read, so that it cannot block or run on), or is longer than `max_bytes` (the message
/// gives the limit).
std::vector<uint8_t> read_file_bytes(const std::string& path, uint64_t max_bytes);

/// The bytes of one file and its name; every read checks its range and throws ElfError if it is outside.
class FileBytes {
  public:
    FileBytes(const std::vector<uint8_t>& bytes, const std::string& name) : bytes_(bytes), name_(name) {}

    uint64_t size() const { return bytes_.size(); }
    uint8_t at(uint64_t offset) const { return offset < bytes_.size() ? bytes_[offset] : 0; }

    /// Throws ElfError("<name>: <what>").
    [[noreturn]] void fail(std::string_view what) const;

    /// Throws "truncated file" unless [offset, offset + length) lies inside the file. 64-bit arithmetic on
    /// 32-bit ELF fields cannot wrap, and the comparison is written so that it cannot wrap either.
    void require(uint64_t offset, uint64_t length, std::string_view what) const;

    std::span<const uint8_t> span(uint64_t offset, uint64_t length, std::string_view what) const {
        require(offset, length, what);
        return {bytes_.data() + offset, static_cast<size_t>(length)};
    }

    template <class T>
    T read(uint64_t offset, std::string_view what) const {
        require(offset, sizeof(T), what);
        T value;
        std::memcpy(&value, bytes_.data() + offset, sizeof(T));
        return value;
    }

  private:
    const std::vector<uint8_t>& bytes_;
    const std::string& name_;
};

} // namespace gap8::loader
