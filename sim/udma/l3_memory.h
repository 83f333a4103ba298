#pragma once
// L3: the HyperRAM's bytes. No core's bus maps it: only the uDMA HyperBus channel moves them, and the
// host fills them before boot (Gap8Soc::l3()). Plain host bytes: no code runs from L3, so it needs
// none of Ram's page flags or decode cache.
//
// The bytes are zero at reset and are mapped on first touch (anonymous pages, mmap): an 8 MiB HyperRAM
// that a program never uses costs no host memory, and one it uses costs the pages it touches. A read of
// an untouched page reads zeros, as before.
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>

namespace gap8 {

class L3Memory {
  public:
    explicit L3Memory(uint32_t size_bytes);
    ~L3Memory();
    L3Memory(const L3Memory&) = delete;
    L3Memory& operator=(const L3Memory&) = delete;

    uint32_t size_bytes() const { return size_bytes_; }
    uint8_t* data() { return bytes_; }
    const uint8_t* data() const { return bytes_; }
    /// True if [offset, offset + len) lies in L3.
    bool contains(uint64_t offset, uint64_t len) const { return offset + len <= size_bytes_; }

    /// Copies `bytes` to L3 at `offset` (the host, before or between runs); std::out_of_range if they
    /// do not fit.
    void write(uint32_t offset, std::span<const uint8_t> bytes);
    /// Copies `out.size()` bytes from L3 at `offset`; std::out_of_range if they are not all in L3.
    void read(uint32_t offset, std::span<uint8_t> out) const;

  private:
    uint8_t* bytes_ = nullptr;
    uint32_t size_bytes_ = 0;
};

} // namespace gap8
