#pragma once
// ELF32 little-endian RISC-V executables: segments, entry point and symbols.
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace gap8::loader {

/// A file that cannot be loaded; the message names the file and what is wrong with it.
class ElfError : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
};

/// One PT_LOAD segment: `bytes` (p_filesz) at `paddr`, zero-filled up to `mem_size`.
struct Segment {
    uint32_t paddr = 0;
    uint32_t mem_size = 0;
    std::vector<uint8_t> bytes;
};

/// A named function, object or label from .symtab.
struct Symbol {
    std::string name;
    uint32_t value = 0;
    uint32_t size = 0;
    /// STT_FUNC, or an untyped label in an executable section (assembly code such as `_start`).
    bool is_function = false;
};

/// A parsed, fully checked executable (nothing is written into simulated memory here).
struct ElfImage {
    std::string path;
    uint32_t entry = 0;
    std::vector<Segment> segments;
    std::vector<Symbol> symbols; ///< sorted by value

    /// Address of a named symbol, if present.
    std::optional<uint32_t> symbol(const std::string& name) const;
    /// The function or object containing `addr` as "name+0xoff" ("name" at offset 0), or "" if none.
    /// A symbol of size 0 counts only when it is the nearest function at or before `addr`.
    std::string describe(uint32_t addr) const;
};

/// The largest ELF file read_elf() reads by default: 64 MiB. An image that fits GAP8's memories (L2 is
/// 512 KiB) with its symbols and debug information is far smaller; the bound stops an endless or huge input.
constexpr uint64_t kMaxElfFileBytes = uint64_t{64} << 20;

/// Parses an ELF file; throws ElfError for anything that is not a loadable ELF32 LE RISC-V executable,
/// and, without reading it, for a file that is not a regular one (a FIFO, /dev/zero, a directory) or is
/// longer than `max_file_bytes`.
ElfImage read_elf(const std::string& path, uint64_t max_file_bytes = kMaxElfFileBytes);
/// Same for bytes already in memory (the fuzz target's entry); `name` is used in messages.
ElfImage parse_elf(const std::vector<uint8_t>& file, const std::string& name);

} // namespace gap8::loader
