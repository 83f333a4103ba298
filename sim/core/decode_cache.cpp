#include "sim/core/decode_cache.h"

#include <algorithm>
#include <new>
#include <stdexcept>
#include <type_traits>

#include <sys/mman.h>

namespace gap8 {

// The slots start as zero bytes that no constructor wrote: zero must mean "not decoded" (exec == nullptr),
// and a slot must be a type whose objects the bytes can hold without construction.
static_assert(std::is_trivially_copyable_v<Decoded> && std::is_trivially_destructible_v<Decoded>);

DecodeCache::DecodeCache(uint32_t size_bytes)
    : size_bytes_(size_bytes), mapped_bytes_((size_t{size_bytes} / 2 + 1) * sizeof(Decoded)) {
    // MAP_NORESERVE: the reservation is address space only; pages are allocated on first write.
    void* p = mmap(nullptr, mapped_bytes_, PROT_READ | PROT_WRITE,
                   MAP_PRIVATE | MAP_ANONYMOUS | MAP_NORESERVE, -1, 0);
    if (p == MAP_FAILED) throw std::bad_alloc();
    slots_ = static_cast<Decoded*>(p);
}

DecodeCache::~DecodeCache() { munmap(slots_, mapped_bytes_); }

DecodeCache& DecodeCache::of(Ram& ram) {
    if (!ram.code_observer()) ram.set_code_observer(std::make_unique<DecodeCache>(ram.size_bytes()));
    // Only the decode cache observes a RAM's code; the check is off the hot path.
    auto* cache = dynamic_cast<DecodeCache*>(ram.code_observer());
    if (!cache)
        throw std::logic_error("RAM " + ram.name() + " has a code observer that is not a decode cache");
    return *cache;
}

void DecodeCache::invalidate_code(uint32_t offset, uint32_t len) {
    // A 32-bit instruction that starts one halfword before `offset` overlaps it too.
    uint32_t first = offset >= 2 ? (offset - 2) >> 1 : 0;
    uint32_t last = std::min<uint32_t>((offset + len - 1) >> 1, size_bytes_ / 2);
    // The generation moves only if a decoded instruction's bytes were written: stores of data into a page
    // that also holds code (or next to a 16-bit instruction) leave every block current.
    bool changed = false;
    for (uint32_t i = first; i <= last; ++i) {
        Decoded& slot = slots_[i];
        if (!slot.exec) continue;
        if (2 * i + slot.length > offset) changed = true;
        slot.exec = nullptr;
    }
    if (changed) ++generation_;
}

} // namespace gap8
