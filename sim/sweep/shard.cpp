#include "sim/sweep/shard.h"

#include <charconv>
#include <stdexcept>

#include <fmt/format.h>

namespace gap8::sweep {

std::string Shard::text() const { return fmt::format("{}/{}", index, count); }

Shard parse_shard(const std::string& text) {
    const auto bad = [&] {
        return std::invalid_argument(
            fmt::format("'{}': expected I/N, the I-th of N slices, 1 <= I <= N (e.g. 2/4; Slurm: "
                        "$SLURM_ARRAY_TASK_ID/$SLURM_ARRAY_TASK_COUNT with --array=1-N)",
                        text));
    };
    const size_t slash = text.find('/');
    if (slash == std::string::npos) throw bad();
    Shard s;
    const char* end = text.data() + text.size();
    auto [p1, e1] = std::from_chars(text.data(), text.data() + slash, s.index);
    auto [p2, e2] = std::from_chars(text.data() + slash + 1, end, s.count);
    if (e1 != std::errc() || p1 != text.data() + slash || e2 != std::errc() || p2 != end || slash == 0 ||
        slash + 1 == text.size())
        throw bad();
    if (s.count < 1 || s.index < 1 || s.index > s.count) throw bad();
    return s;
}

} // namespace gap8::sweep
