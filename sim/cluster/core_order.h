#pragma once
// The running cluster cores in the order the cluster runs them (cluster.h): by cycle, ties by their
// round-robin rank at that cycle. The cluster reads the earliest core and the one after it (how far the
// earliest may run) once per quantum; a scan over every core for each was most of the cluster's
// scheduling cost (bench/README.md, "Cluster scheduling").
//
// A doubly-linked list over the core indices, kept sorted by each core's key. Only the core that just
// ran, a core woken or started, and a core that stops running change it. A core goes back in by a walk
// from the latest end: a core that ran to the end of its epoch is the latest, and belongs there.
#include <cstdint>
#include <vector>

namespace gap8 {

class CoreOrder {
  public:
    /// Where a core is in the order: its cycle, then its round-robin rank at that cycle.
    struct Key {
        uint64_t cycle = 0;
        uint32_t rank = 0;
    };

    /// An empty order for cores 0 .. cores - 1.
    explicit CoreOrder(uint32_t cores)
        : keys_(cores), next_(cores + 1, kNone), prev_(cores + 1, kNone), in_(cores, 0), end_(cores) {
        next_[end_] = prev_[end_] = end_;
    }

    bool empty() const { return size_ == 0; }
    uint32_t size() const { return size_; }
    bool contains(uint32_t core) const { return in_[core] != 0; }
    /// The earliest core, or -1 if the order is empty.
    int first() const { return next_[end_] == end_ ? -1 : static_cast<int>(next_[end_]); }
    /// The core after first(), or -1 if there is none.
    int second() const {
        const uint32_t f = next_[end_];
        return f == end_ || next_[f] == end_ ? -1 : static_cast<int>(next_[f]);
    }
    /// The core after `core` (which must be in), or -1 after the latest.
    int after(uint32_t core) const { return next_[core] == end_ ? -1 : static_cast<int>(next_[core]); }
    /// The key `core` was placed with (it must be in).
    const Key& key(uint32_t core) const { return keys_[core]; }

    /// Puts `core` where `key` belongs: inserts it, or moves it if it is in.
    void place(uint32_t core, Key key) {
        if (in_[core]) unlink(core);
        keys_[core] = key;
        uint32_t at = prev_[end_]; // the latest; walk towards the earliest to the last core before `core`
        while (at != end_ && before(core, at))
            at = prev_[at];
        link_after(at, core);
    }
    /// Takes `core` out (nothing happens if it is not in).
    void erase(uint32_t core) {
        if (in_[core]) unlink(core);
    }

    /// The order's rule: a's key, then the core index (a tie the cluster never has: ranks differ at a cycle).
    bool before(uint32_t a, uint32_t b) const {
        const Key &ka = keys_[a], &kb = keys_[b];
        if (ka.cycle != kb.cycle) return ka.cycle < kb.cycle;
        return ka.rank != kb.rank ? ka.rank < kb.rank : a < b;
    }

  private:
    static constexpr uint32_t kNone = ~0u;

    void unlink(uint32_t core) {
        next_[prev_[core]] = next_[core];
        prev_[next_[core]] = prev_[core];
        in_[core] = 0;
        --size_;
    }
    void link_after(uint32_t at, uint32_t core) {
        next_[core] = next_[at];
        prev_[core] = at;
        prev_[next_[at]] = core;
        next_[at] = core;
        in_[core] = 1;
        ++size_;
    }

    std::vector<Key> keys_;
    std::vector<uint32_t> next_, prev_; ///< links; index end_ is the list's head and tail
    std::vector<uint8_t> in_;           ///< 1 while the core is in the order
    uint32_t end_;
    uint32_t size_ = 0;
};

} // namespace gap8
