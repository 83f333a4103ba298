#pragma once
// A core's pre-decoded straight-line blocks: from an entry pc up to and including the first instruction
// that can send control elsewhere or change what the next ones do (a branch, a jump, a system or CSR
// instruction, fence.i, p.elw, a hardware-loop set-up), within one fetch region. Each entry is a copy of
// the decode-cache slot plus what the timing rules know about it statically, given that the entry before
// it in the block ran just before it: whether its fetch reaches a new icache line and whether it waits
// for the previous entry's load (gap8.md B1). The block loop (block_loop.cpp) then checks per instruction
// only what can happen at that instruction; the first entry of a block is checked as the per-instruction
// loop checks every instruction, since control may come from anywhere.
//
// A block is built from the decode cache of its RAM (decode_cache.h) and is current while that cache's
// generation has not moved (a store or a DMA transfer into code). Blocks are owned by one core (its timing
// table and icache line size are built in) and never freed while the core lives, so a successor pointer
// stays valid: a stale block is rebuilt in place.
#include <array>
#include <cstdint>
#include <memory>
#include <unordered_map>
#include <vector>

#include "sim/isa/decoded.h"

namespace gap8 {

struct BlockEntry {
    /// What the block loop checks at this entry (none: the instruction only executes).
    enum Check : uint8_t {
        kFirst = 1,   ///< the block's first entry: its icache line and load-use stall as the per-instruction
                      ///< loop checks them (control may come from anywhere)
        kLine = 2,    ///< its fetch reaches line `line`, another than the entry before it
        kLines = 4,   ///< ... or two others: Ri5cyCore::fetch_lines
        kStall = 8,   ///< waits for the previous entry's load: the load-use stall, known statically
        kMem = 16,    ///< reaches memory: the cluster's sync limit before, the decode generation after
        kDynamic = 32 ///< Decoded::kDynamic: cycles computed at execution (div, mulh, jumps, CSRs)
    };
    Decoded d;
    /// The decode-cache slot it was copied from: its kStrict flag is shared by every core that fetches
    /// there (a device access marks it), so the sync check reads it there.
    Decoded* slot = nullptr;
    uint32_t pc = 0;
    uint32_t line = 0;      ///< the icache line its fetch ends on (pc + length - 1 >> line shift)
    uint32_t rd_mask = 0;   ///< the hazard state it leaves: 1 << rd (not x0) ...
    uint32_t load_mask = 0; ///< ... and the same if it is a load, else 0
    uint8_t checks = 0;
};

struct Block {
    uint32_t pc = 0;         ///< the entry pc
    uint64_t generation = 0; ///< of the decode cache when built
    std::vector<BlockEntry> entries;
    uint32_t count = 0; ///< entries.size()
    /// The blocks that followed this one last (the two most recent), within the same fetch region.
    std::array<uint32_t, 2> next_pc{1, 1}; ///< odd: none
    std::array<Block*, 2> next{nullptr, nullptr};
    /// The hardware-loop cut for the watched loop ends `cut_watch`: how many entries run (the last is a
    /// loop end).
    std::array<uint32_t, 2> cut_watch{1, 1};
    uint32_t cut_entries = 0;

    /// Remembers `b` as a successor at `pc`, the most recent first.
    void chain(uint32_t pc_, Block* b) {
        next_pc[1] = next_pc[0], next[1] = next[0];
        next_pc[0] = pc_, next[0] = b;
    }
    /// Entries to run while hardware loops watch `watch` (HwLoops::watch): up to the first entry at a
    /// watched pc (a loop end, whose jump back the loop makes after it), else all.
    uint32_t entries_to_run(const uint32_t* watch) {
        if (watch[0] != cut_watch[0] || watch[1] != cut_watch[1]) {
            cut_watch = {watch[0], watch[1]};
            cut_entries = count;
            for (uint32_t i = 0; i < count; ++i)
                if (entries[i].pc == watch[0] || entries[i].pc == watch[1]) {
                    cut_entries = i + 1;
                    break;
                }
        }
        return cut_entries;
    }
};

/// One core's blocks by entry pc: a direct-mapped table in front of a map that owns them.
class BlockCache {
  public:
    /// The block at `pc`, or nullptr if none was built there.
    Block* find(uint32_t pc) {
        Slot& s = table_[(pc >> 1) & (kSlots - 1)];
        if (s.pc == pc) [[likely]]
            return s.block;
        auto it = blocks_.find(pc);
        if (it == blocks_.end()) return nullptr;
        s = {pc, it->second.get()};
        return s.block;
    }
    /// A new, empty block at `pc` (none may exist there).
    Block& add(uint32_t pc) {
        auto& owned = blocks_[pc];
        owned = std::make_unique<Block>();
        owned->pc = pc;
        table_[(pc >> 1) & (kSlots - 1)] = {pc, owned.get()};
        return *owned;
    }

  private:
    static constexpr uint32_t kSlots = 4096;
    struct Slot {
        uint32_t pc = 1; ///< odd: empty
        Block* block = nullptr;
    };
    std::array<Slot, kSlots> table_{};
    std::unordered_map<uint32_t, std::unique_ptr<Block>> blocks_;
};

} // namespace gap8
