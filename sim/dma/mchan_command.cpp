#include "sim/dma/mchan_command.h"

#include <algorithm>

namespace gap8 {

MchanCommand MchanCommand::decode(std::span<const uint32_t> words) {
    const uint32_t cmd = words[0];
    MchanCommand c;
    c.size_bytes = cmd & kSizeMask;
    c.ext_to_l1 = (cmd >> kTypeExtToL1Bit) & 1;
    c.increment = (cmd >> kIncBit) & 1;
    c.two_d = (cmd >> k2dBit) & 1;
    c.event_on_end = (cmd >> kEventOnEndBit) & 1;
    c.irq_on_end = (cmd >> kIrqOnEndBit) & 1;
    c.broadcast = (cmd >> kBroadcastBit) & 1;
    c.l1_addr = words[1];
    c.ext_addr = words[2];
    if (c.two_d) {
        c.line_bytes = words[3] & k2dLineMask;
        c.stride_bytes = (words[3] >> k2dStrideShift) & k2dStrideMask;
    } else {
        c.line_bytes = c.size_bytes;
        c.stride_bytes = c.size_bytes;
    }
    return c;
}

uint32_t MchanCommand::lines() const {
    if (size_bytes == 0 || line_bytes == 0) return 0;
    return (size_bytes + line_bytes - 1) / line_bytes;
}

uint64_t MchanCommand::ext_extent_bytes() const {
    const uint64_t n = lines();
    if (n == 0) return 0;
    const uint64_t last_line = size_bytes - (n - 1) * line_bytes;
    uint64_t extent = (n - 1) * stride_bytes + last_line;
    // With a stride shorter than a line, the full line before the last may reach farther.
    if (n >= 2) extent = std::max(extent, (n - 2) * stride_bytes + line_bytes);
    return extent;
}

MchanBurstCursor::MchanBurstCursor(const MchanCommand& cmd, uint32_t l1_offset, uint32_t ext_offset)
    : bytes_left_(cmd.size_bytes), line_left_(cmd.line_bytes), line_bytes_(cmd.line_bytes),
      stride_bytes_(cmd.stride_bytes), l1_(l1_offset), ext_(ext_offset), ext_line_start_(ext_offset) {}

MchanBurst MchanBurstCursor::next(uint32_t max_burst_bytes) {
    const uint32_t n = std::min({bytes_left_, line_left_, max_burst_bytes});
    MchanBurst b{.l1_offset = l1_, .ext_offset = ext_, .bytes = n};
    bytes_left_ -= n;
    line_left_ -= n;
    l1_ += n;
    ext_ += n;
    if (line_left_ == 0) { // next line: back to the line start, one stride on
        line_left_ = line_bytes_;
        ext_line_start_ += stride_bytes_;
        ext_ = ext_line_start_;
    }
    return b;
}

} // namespace gap8
