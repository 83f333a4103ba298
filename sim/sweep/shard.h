#pragma once
// `--shard I/N`: the I-th of N disjoint slices of a sweep's points. Point k belongs to slice k mod N + 1
// (round robin): the slices cover every point once, each depends only on the point's index (stable when
// the sweep is run again, on any machine), and neighbouring points, which often differ only in the fastest
// axis, are spread over the slices so that slow and fast points share out evenly.
#include <optional>
#include <string>

namespace gap8::sweep {

struct Shard {
    int index = 1; ///< I, 1-based
    int count = 1; ///< N
    bool contains(int point) const { return point % count == index - 1; }
    std::string text() const; ///< "I/N"
};

/// "I/N" with 1 <= I <= N; anything else throws std::invalid_argument saying what is expected.
Shard parse_shard(const std::string& text);

} // namespace gap8::sweep
