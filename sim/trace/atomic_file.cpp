#include "sim/trace/atomic_file.h"

#include <atomic>
#include <cerrno>
#include <cstring>
#include <unistd.h>

#include "sim/trace/power_trace.h"

namespace gap8::trace {

namespace {

/// The .partial paths of the open AtomicFiles, for unlink_open_partials(). A slot is claimed and released
/// with atomics; a path longer than a slot, or more files open than slots, is not cleaned by a signal
/// (the destructor still removes it on every normal exit path).
constexpr size_t kSlots = 32, kPathBytes = 4096;
struct Slot {
    std::atomic<bool> used{false};
    std::atomic<bool> ready{false};
    char path[kPathBytes];
};
Slot g_slots[kSlots];

int claim_slot(const std::string& partial) {
    if (partial.size() >= kPathBytes) return -1;
    for (size_t i = 0; i < kSlots; ++i) {
        bool expected = false;
        if (g_slots[i].used.compare_exchange_strong(expected, true)) {
            std::memcpy(g_slots[i].path, partial.c_str(), partial.size() + 1);
            g_slots[i].ready.store(true);
            return int(i);
        }
    }
    return -1;
}

void release_slot(int slot) {
    if (slot < 0) return;
    g_slots[slot].ready.store(false);
    g_slots[slot].used.store(false);
}

} // namespace

void AtomicFile::unlink_open_partials() noexcept {
    for (Slot& s : g_slots)
        if (s.ready.load()) ::unlink(s.path);
}

AtomicFile::AtomicFile(std::string path) : path_(std::move(path)), partial_(path_ + ".partial") {
    file_ = std::fopen(partial_.c_str(), "wb");
    if (!file_) throw TraceError(partial_ + ": cannot open for writing: " + std::strerror(errno));
    slot_ = claim_slot(partial_);
}

AtomicFile::~AtomicFile() {
    if (file_) {
        std::fclose(file_);
        std::remove(partial_.c_str());
    }
    release_slot(slot_);
}

void AtomicFile::write(const std::string& text) {
    if (!file_ || std::fwrite(text.data(), 1, text.size(), file_) != text.size())
        throw TraceError(path_ + ": write error");
}

void AtomicFile::commit() {
    if (!file_) throw TraceError(path_ + ": committed twice");
    bool ok = std::fclose(file_) == 0;
    file_ = nullptr;
    if (!ok) {
        std::remove(partial_.c_str());
        throw TraceError(path_ + ": write error at close");
    }
    if (std::rename(partial_.c_str(), path_.c_str()) != 0) {
        const int err = errno;
        std::remove(partial_.c_str());
        release_slot(slot_), slot_ = -1;
        throw TraceError(path_ + ": cannot rename " + partial_ + " to it: " + std::strerror(err));
    }
    release_slot(slot_), slot_ = -1;
}

} // namespace gap8::trace
