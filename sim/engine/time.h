#pragma once
// Simulated time: integer picoseconds, global to the whole SoC.
#include <cstdint>
#include <limits>

namespace gap8 {

using TimePs = uint64_t;
inline constexpr TimePs kTimeNever = std::numeric_limits<TimePs>::max();
inline constexpr uint64_t kPsPerSecond = 1'000'000'000'000ull;

} // namespace gap8
