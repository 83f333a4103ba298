#include "sim/trace/run_comment.h"

namespace gap8::trace {

namespace {

/// The digits after `key` in the comment (saturating), or 0 when the key is absent.
uint64_t number_field(const std::string& comment, const std::string& key) {
    size_t at = comment.find(key);
    if (at == std::string::npos) return 0;
    uint64_t n = 0;
    for (at += key.size(); at < comment.size() && comment[at] >= '0' && comment[at] <= '9'; ++at)
        if (n < UINT64_MAX / 10) n = n * 10 + uint64_t(comment[at] - '0');
    return n;
}

} // namespace

uint64_t run_samples(const std::string& comment) { return number_field(comment, "run_samples="); }

uint64_t run_end_ps(const std::string& comment) { return number_field(comment, "run_end_ps="); }

} // namespace gap8::trace
