#pragma once
// What the GDB protocol needs from the machine it debugs: threads (one per core), their registers, memory as
// a thread sees it, breakpoints and watchpoints. The SoC implements it (soc_debugger.h); the protocol's tests
// and its fuzz target use small fakes.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>

namespace gap8::debug {

/// The kinds of `Z`/`z` packets: 0 software breakpoint, 1 hardware breakpoint, 2 write, 3 read, 4 access
/// watchpoint.
enum class PointKind : uint8_t { Software = 0, Hardware = 1, Write = 2, Read = 3, Access = 4 };

inline bool is_watchpoint(PointKind k) { return k >= PointKind::Write; }

class DebugTarget {
  public:
    virtual ~DebugTarget() = default;
    /// Threads are numbered 1..thread_count().
    virtual int thread_count() const = 0;
    /// What qThreadExtraInfo says of a thread: its name and state ("cl3: asleep (p.elw), cycle 1234").
    virtual std::string thread_info(int thread) const = 0;
    /// Register `regno` (registers.h numbering); nothing for a register it does not have.
    virtual std::optional<uint32_t> read_register(int thread, uint32_t regno) = 0;
    virtual bool write_register(int thread, uint32_t regno, uint32_t value) = 0;
    /// Reads up to `length` bytes at `addr` as `thread` sees memory; returns how many it could (it stops at
    /// the first byte that is not in RAM).
    virtual size_t read_memory(int thread, uint32_t addr, uint8_t* out, size_t length) = 0;
    /// Writes all of them, or none and false.
    virtual bool write_memory(int thread, uint32_t addr, const uint8_t* data, size_t length) = 0;
    /// Sets a breakpoint or watchpoint at `addr`, `length` bytes (a breakpoint's kind: 2 or 4), in the
    /// address space of `thread`; false if it cannot.
    virtual bool insert_point(PointKind kind, uint32_t addr, uint32_t length, int thread) = 0;
    virtual bool remove_point(PointKind kind, uint32_t addr, uint32_t length) = 0;
    /// Empty if `thread` can step now; else why not ("cl5 is powered down").
    virtual std::string cannot_step(int thread) const = 0;
};

} // namespace gap8::debug
