#pragma once
// The paths a signal handler removes before the process ends: the temporaries of open AtomicFiles and the
// staged files of a StagedFiles set. A fixed static table of lock-free slots, so that the handler reads it
// without allocating or locking (async-signal-safe).
#include <cstddef>
#include <string>

namespace gap8::trace::cleanup {

/// Most paths registered at once.
inline constexpr int kMaxPaths = 64;
/// Longest path (bytes, NUL included) that can be registered.
inline constexpr size_t kMaxPathBytes = 4096;

/// A slot holding `path`, or -1 when none is free or the path is too long.
int add(const std::string& path);
/// Frees `slot` (-1: nothing).
void release(int slot) noexcept;
/// unlink(2) of every registered path. Async-signal-safe.
void unlink_all() noexcept;

} // namespace gap8::trace::cleanup
