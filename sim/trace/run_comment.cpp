#include "sim/trace/run_comment.h"

namespace gap8::trace {

uint64_t run_samples(const std::string& comment) {
    size_t at = comment.find("run_samples=");
    if (at == std::string::npos) return 0;
    uint64_t n = 0;
    for (at += 12; at < comment.size() && comment[at] >= '0' && comment[at] <= '9'; ++at)
        if (n < UINT64_MAX / 10) n = n * 10 + uint64_t(comment[at] - '0');
    return n;
}

} // namespace gap8::trace
