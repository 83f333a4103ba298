#pragma once
// A DebugTarget (sim/debug/debug_target.h) of a few threads with registers and 64 KiB of RAM at 0x1c000000,
// that records breakpoints and watchpoints: what the protocol's tests and its fuzz target drive.
#include <algorithm>
#include <array>
#include <cstring>
#include <string>
#include <tuple>
#include <vector>

#include "sim/debug/debug_target.h"
#include "sim/debug/registers.h"

namespace gap8::test {

class FakeDebugTarget : public debug::DebugTarget {
  public:
    static constexpr uint32_t kRamBase = 0x1c000000, kRamBytes = 0x10000;
    int threads = 9;
    std::vector<std::array<uint32_t, 33>> regs = std::vector<std::array<uint32_t, 33>>(9);
    std::vector<uint8_t> ram = std::vector<uint8_t>(kRamBytes);
    std::vector<std::tuple<debug::PointKind, uint32_t, uint32_t>> points;
    int off_thread = 9; ///< this thread cannot step (a powered-down core)

    int thread_count() const override { return threads; }
    std::string thread_info(int t) const override { return "core " + std::to_string(t); }
    std::optional<uint32_t> read_register(int t, uint32_t n) override {
        if (n < 33) return regs[size_t(t - 1)][n];
        if (n == debug::kCsrRegisterBase + 0x300) return 0x1800; // mstatus
        return std::nullopt;
    }
    bool write_register(int t, uint32_t n, uint32_t v) override {
        if (n >= 33) return false;
        regs[size_t(t - 1)][n] = v;
        return true;
    }
    size_t read_memory(int, uint32_t addr, uint8_t* out, size_t length) override {
        size_t n = 0;
        for (; n < length; ++n) {
            const uint32_t a = addr + uint32_t(n);
            if (a < kRamBase || a - kRamBase >= kRamBytes) break;
            out[n] = ram[a - kRamBase];
        }
        return n;
    }
    bool write_memory(int, uint32_t addr, const uint8_t* data, size_t length) override {
        if (addr < kRamBase || uint64_t(addr - kRamBase) + length > kRamBytes) return false;
        std::memcpy(ram.data() + (addr - kRamBase), data, length);
        return true;
    }
    bool insert_point(debug::PointKind k, uint32_t addr, uint32_t length, int) override {
        if (debug::is_watchpoint(k) && (addr < kRamBase || addr - kRamBase >= kRamBytes)) return false;
        points.emplace_back(k, addr, length);
        return true;
    }
    bool remove_point(debug::PointKind k, uint32_t addr, uint32_t length) override {
        std::erase(points, std::make_tuple(k, addr, length));
        return true;
    }
    std::string cannot_step(int t) const override { return t == off_thread ? "powered down" : ""; }
};

} // namespace gap8::test
