// The registry: one slot per path. A slot is Free, Filling (its path being copied in: a handler must not
// read it) or Live. A signal handler only reads Live slots, so it never sees a half-copied path.
#include "sim/trace/cleanup_registry.h"

#include <unistd.h>

#include <atomic>
#include <cstring>

namespace gap8::trace::cleanup {

namespace {

enum SlotState : int { kFree = 0, kFilling = 1, kLive = 2 };
static_assert(std::atomic<int>::is_always_lock_free);

struct Slot {
    std::atomic<int> state{kFree};
    char path[kMaxPathBytes];
};
Slot g_slots[kMaxPaths];

} // namespace

int add(const std::string& path) {
    if (path.size() + 1 > kMaxPathBytes) return -1;
    for (int i = 0; i < kMaxPaths; ++i) {
        int expected = kFree;
        if (g_slots[i].state.compare_exchange_strong(expected, kFilling, std::memory_order_acquire)) {
            std::memcpy(g_slots[i].path, path.c_str(), path.size() + 1);
            g_slots[i].state.store(kLive, std::memory_order_release);
            return i;
        }
    }
    return -1;
}

void release(int slot) noexcept {
    if (slot >= 0 && slot < kMaxPaths) g_slots[slot].state.store(kFree, std::memory_order_release);
}

void unlink_all() noexcept {
    for (Slot& s : g_slots)
        if (s.state.load(std::memory_order_acquire) == kLive) ::unlink(s.path);
}

} // namespace gap8::trace::cleanup
