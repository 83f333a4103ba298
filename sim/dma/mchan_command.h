#pragma once
// MCHAN v6 commands: the words a core writes to QUEUE, decoded, and the walk of a
// transfer's bytes in bursts (gap8.md A6; the bit layout is archi/dma/mchan_v6.h, the
// meaning GVSoC's mchan_v6_impl.cpp).
//
//   word 0  CMD: size [15:0] bytes (all lines of a 2D transfer together), TYPE [16]
//           (1 = ext -> L1), INC [17], 2D [18], ELE [19] event on end, ILE [20] IRQ on
//           end, BLE [21] broadcast the end event to every cluster core
//   word 1  L1 (TCDM) address, global (0x1000xxxx) or cluster alias (0x0000xxxx)
//   word 2  ext (L2) address
//   word 3  2D only: stride [30:16] | line length [14:0], both in bytes
//
// A 2D transfer is strided on the ext side only: line i starts at ext + i * stride, the
// L1 side is contiguous, and the last line is what is left of the size (it may be
// shorter than a line). GAP8's v6 packs stride and length in one word (v7 has two).
#include <cstdint>
#include <span>

namespace gap8 {

struct MchanCommand {
    static constexpr uint32_t kSizeMask = 0xFFFF;
    static constexpr uint32_t kTypeExtToL1Bit = 16;
    static constexpr uint32_t kIncBit = 17;
    static constexpr uint32_t k2dBit = 18;
    static constexpr uint32_t kEventOnEndBit = 19;
    static constexpr uint32_t kIrqOnEndBit = 20;
    static constexpr uint32_t kBroadcastBit = 21;
    static constexpr uint32_t k2dLineMask = 0x7FFF; ///< bits [14:0]
    static constexpr uint32_t k2dStrideShift = 16;  ///< bits [30:16]
    static constexpr uint32_t k2dStrideMask = 0x7FFF;

    uint32_t size_bytes = 0;
    bool ext_to_l1 = false;
    bool increment = true; ///< INC: not modelled (GVSoC ignores it too): addresses always increment
    bool two_d = false;
    bool event_on_end = false;
    bool irq_on_end = false;
    bool broadcast = false;
    uint32_t l1_addr = 0;
    uint32_t ext_addr = 0;
    uint32_t line_bytes = 0;   ///< 2D line length; size_bytes for 1D
    uint32_t stride_bytes = 0; ///< 2D distance between ext line starts; line_bytes for 1D

    /// Words a command whose first word is `cmd_word` takes: 3, or 4 for 2D.
    static uint32_t words_needed(uint32_t cmd_word) { return (cmd_word >> k2dBit) & 1 ? 4 : 3; }
    /// Decodes a complete command (words_needed(words[0]) words).
    static MchanCommand decode(std::span<const uint32_t> words);

    uint32_t lines() const;
    /// Bytes from ext_addr to the end of the farthest ext byte the transfer touches.
    uint64_t ext_extent_bytes() const;
};

/// One burst: at most max_burst_bytes, inside one 2D line. Offsets are inside L1 and L2.
struct MchanBurst {
    uint32_t l1_offset = 0;
    uint32_t ext_offset = 0;
    uint32_t bytes = 0;
};

/// Walks a transfer in bursts, in address order: L1 contiguous, ext line by line.
class MchanBurstCursor {
  public:
    MchanBurstCursor() = default;
    MchanBurstCursor(const MchanCommand& cmd, uint32_t l1_offset, uint32_t ext_offset);

    bool done() const { return bytes_left_ == 0; }
    MchanBurst next(uint32_t max_burst_bytes);

  private:
    uint32_t bytes_left_ = 0;
    uint32_t line_left_ = 0;
    uint32_t line_bytes_ = 0;
    uint32_t stride_bytes_ = 0;
    uint32_t l1_ = 0;
    uint32_t ext_ = 0;
    uint32_t ext_line_start_ = 0;
};

} // namespace gap8
