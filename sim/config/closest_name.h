#pragma once
// "did you mean --network?": the name a mistyped one was meant to be, for errors (an unknown option, an
// unknown key). It only words the error: nothing is ever taken for the name it resembles.
#include <cstddef>
#include <span>
#include <string>
#include <string_view>

namespace gap8::config {

/// Levenshtein distance: the fewest insertions, deletions and substitutions that turn `a` into `b`.
std::size_t edit_distance(std::string_view a, std::string_view b);

/// The name in `names` that `typed` most likely meant, or "" when none is near: the shortest name that
/// `typed` begins ("trace" -> "trace-dir"), else the nearest within an edit distance of max(2, length / 4)
/// ("netwrk" -> "network"); the first in `names` on a tie.
std::string closest_name(std::string_view typed, std::span<const std::string> names);

} // namespace gap8::config
