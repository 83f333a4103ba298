#include "sim/udma/l3_memory.h"

#include <algorithm>
#include <new>
#include <stdexcept>
#include <sys/mman.h>

#include <fmt/format.h>

namespace gap8 {
namespace {

void check(const L3Memory& m, uint32_t offset, std::size_t len) {
    if (!m.contains(offset, len))
        throw std::out_of_range(fmt::format("L3: 0x{:x} + {} bytes is outside the {} bytes of HyperRAM",
                                            offset, len, m.size_bytes()));
}

} // namespace

L3Memory::L3Memory(uint32_t size_bytes) : size_bytes_(size_bytes) {
    if (size_bytes == 0) return;
    // Anonymous private pages read as zeros and take host memory only when written (MAP_NORESERVE: no
    // swap is reserved for pages that may never be).
    void* p =
        mmap(nullptr, size_bytes, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS | MAP_NORESERVE, -1, 0);
    if (p == MAP_FAILED) throw std::bad_alloc();
    bytes_ = static_cast<uint8_t*>(p);
}

L3Memory::~L3Memory() {
    if (bytes_) munmap(bytes_, size_bytes_);
}

void L3Memory::write(uint32_t offset, std::span<const uint8_t> bytes) {
    check(*this, offset, bytes.size());
    std::copy(bytes.begin(), bytes.end(), bytes_ + offset);
}

void L3Memory::read(uint32_t offset, std::span<uint8_t> out) const {
    check(*this, offset, out.size());
    std::copy_n(bytes_ + offset, out.size(), out.begin());
}

} // namespace gap8
