#pragma once
// The running cluster cores in the order the cluster runs them (cluster.h): by cycle, ties by their
// round-robin rank at that cycle. The cluster reads the earliest core and the one after it (how far the
// earliest may run) once per quantum; a scan over every core for each was most of the cluster's
// scheduling cost (bench/README.md, "Cluster scheduling").
//
// A doubly-linked list over the core indices, kept sorted by each core's key. Only the core that just
// ran, a core woken or started, and a core that stops running change it. A core goes back in by a walk
// from the latest end: a core that ran to the end of its epoch is the latest, and belongs there.
#include <array>
#include <cstdint>
#include <stdexcept>

#include <fmt/format.h>

namespace gap8 {

class CoreOrder {
  public:
    /// As many cores as the event unit's masks have bits.
    static constexpr uint32_t kMaxCores = 32;

    /// Where a core is in the order: its cycle, then its round-robin rank at that cycle.
    struct Key {
        uint64_t cycle = 0;
        uint32_t rank = 0;
    };

    /// An empty order for cores 0 .. cores - 1 (at most kMaxCores).
    explicit CoreOrder(uint32_t cores) {
        if (cores > kMaxCores)
            throw std::invalid_argument(
                fmt::format("a cluster has at most {} cores, not {}", kMaxCores, cores));
        next_.fill(kOut);
        prev_.fill(kOut);
        next_[kEnd] = prev_[kEnd] = kEnd;
    }

    bool empty() const { return next_[kEnd] == kEnd; }
    uint32_t size() const { return size_; }
    bool contains(uint32_t core) const { return prev_[core] != kOut; }
    /// The earliest core, or -1 if the order is empty.
    int first() const { return index(next_[kEnd]); }
    /// The core after first(), or -1 if there is none.
    int second() const { return next_[kEnd] == kEnd ? -1 : index(next_[next_[kEnd]]); }
    /// The core after `core` (which must be in), or -1 after the latest.
    int after(uint32_t core) const { return index(next_[core]); }
    /// The key `core` was placed with (it must be in).
    const Key& key(uint32_t core) const { return keys_[core]; }

    /// Puts `core` where `key` belongs: inserts it, or moves it if it is in.
    void place(uint32_t core, Key key) {
        if (contains(core)) unlink(core);
        keys_[core] = key;
        uint32_t at = prev_[kEnd]; // the latest; walk towards the earliest to the last core before `core`
        while (at != kEnd && before(core, at))
            at = prev_[at];
        link_after(at, core);
    }
    /// Takes `core` out (nothing happens if it is not in).
    void erase(uint32_t core) {
        if (contains(core)) unlink(core);
    }

    /// The order's rule: a's key, then the core index (a tie the cluster never has: ranks differ at a cycle).
    bool before(uint32_t a, uint32_t b) const {
        const Key &ka = keys_[a], &kb = keys_[b];
        if (ka.cycle != kb.cycle) return ka.cycle < kb.cycle;
        return ka.rank != kb.rank ? ka.rank < kb.rank : a < b;
    }

  private:
    static constexpr uint32_t kEnd = kMaxCores; ///< the list's head and tail
    static constexpr uint32_t kOut = ~0u;       ///< the links of a core that is not in

    static int index(uint32_t link) { return link == kEnd ? -1 : static_cast<int>(link); }
    void unlink(uint32_t core) {
        next_[prev_[core]] = next_[core];
        prev_[next_[core]] = prev_[core];
        next_[core] = prev_[core] = kOut;
        --size_;
    }
    void link_after(uint32_t at, uint32_t core) {
        next_[core] = next_[at];
        prev_[core] = at;
        prev_[next_[at]] = core;
        next_[at] = core;
        ++size_;
    }

    std::array<Key, kMaxCores> keys_{};
    std::array<uint32_t, kMaxCores + 1> next_{}, prev_{};
    uint32_t size_ = 0;
};

} // namespace gap8
