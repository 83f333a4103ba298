// AtomicFile, and the registry of open .partial files that a signal handler may remove.
#include "sim/trace/atomic_file.h"

#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>

#include "sim/trace/power_trace.h"

namespace gap8::trace {

namespace {

// The registry: one slot per open .partial. A slot is Free, Filling (its path being copied in or
// the slot being released: a handler must not read it) or Live. A signal handler only reads slots
// that are Live, so it never sees a half-copied path; the states are lock-free atomics, which is
// what makes reading them from a handler safe.
enum SlotState : int { kFree = 0, kFilling = 1, kLive = 2 };
static_assert(std::atomic<int>::is_always_lock_free);

struct Slot {
    std::atomic<int> state{kFree};
    char path[AtomicFile::kMaxPathBytes];
};
Slot g_slots[AtomicFile::kMaxOpen];

/// A slot holding `path`, or -1 when none is free or the path is too long.
int register_partial(const std::string& path) {
    if (path.size() + 1 > AtomicFile::kMaxPathBytes) return -1;
    for (int i = 0; i < AtomicFile::kMaxOpen; ++i) {
        int expected = kFree;
        if (g_slots[i].state.compare_exchange_strong(expected, kFilling, std::memory_order_acquire)) {
            std::memcpy(g_slots[i].path, path.c_str(), path.size() + 1);
            g_slots[i].state.store(kLive, std::memory_order_release);
            return i;
        }
    }
    return -1;
}

void unregister_partial(int slot) {
    if (slot >= 0) g_slots[slot].state.store(kFree, std::memory_order_release);
}

} // namespace

void AtomicFile::unlink_open_partials() noexcept {
    for (Slot& s : g_slots)
        if (s.state.load(std::memory_order_acquire) == kLive) ::unlink(s.path);
}

AtomicFile::AtomicFile(std::string path) : path_(std::move(path)), partial_(path_ + ".partial") {
    // Registered before it exists: a signal between open and registration would leave it behind.
    slot_ = register_partial(partial_);
    if (slot_ < 0)
        throw TraceError(
            partial_ + ": cannot open for writing: " +
            (partial_.size() + 1 > kMaxPathBytes ? "path too long" : "too many output files open at once"));
    file_ = std::fopen(partial_.c_str(), "wb");
    if (!file_) {
        int error = errno;
        unregister_partial(slot_);
        throw TraceError(partial_ + ": cannot open for writing: " + std::strerror(error));
    }
}

AtomicFile::~AtomicFile() { discard(); }

void AtomicFile::discard() noexcept {
    if (file_) {
        std::fclose(file_);
        file_ = nullptr;
        std::remove(partial_.c_str());
    }
    unregister_partial(slot_);
    slot_ = -1;
}

void AtomicFile::fail(const std::string& what, int error) {
    discard();
    throw TraceError(path_ + ": " + what + ": " + std::strerror(error));
}

void AtomicFile::write(const void* data, size_t bytes) {
    if (!file_) throw TraceError(path_ + ": write after commit or an error");
    errno = 0;
    if (std::fwrite(data, 1, bytes, file_) != bytes) fail("write error", errno ? errno : EIO);
}

void AtomicFile::write(const std::string& text) { write(text.data(), text.size()); }

void AtomicFile::seek(long offset) {
    if (!file_) throw TraceError(path_ + ": seek after commit or an error");
    if (std::fseek(file_, offset, SEEK_SET) != 0) fail("seek error", errno);
}

void AtomicFile::commit() {
    if (!file_) throw TraceError(path_ + ": committed twice or after an error");
    errno = 0;
    bool ok = std::fflush(file_) == 0 && std::ferror(file_) == 0;
    int error = errno ? errno : EIO;
    if (std::fclose(file_) != 0 && ok) ok = false, error = errno ? errno : EIO;
    file_ = nullptr;
    if (ok && std::rename(partial_.c_str(), path_.c_str()) != 0) {
        std::string why = "cannot rename " + partial_ + " to it: " + std::strerror(errno);
        std::remove(partial_.c_str());
        discard();
        throw TraceError(path_ + ": " + why);
    }
    if (!ok) {
        std::remove(partial_.c_str());
        discard();
        throw TraceError(path_ + ": write error at close: " + std::strerror(error));
    }
    discard(); // only releases the registry slot: the file is closed and renamed
}

} // namespace gap8::trace
