#pragma once
// A Value Change Dump (IEEE 1364 §18) for GTKWave, written as the simulation streams: the header with its
// scopes (one per component, so that GTKWave shows the hierarchy) and variables, timescale 1 ps, then the
// changes in time order. The sources (cores, the DMA, the sampler) report changes a little out of order
// (each core runs ahead of the others within a scheduler round), so changes are buffered and written up to
// a time before which no source can report any more (flush(), called from a time hook).
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include "sim/engine/time.h"

namespace gap8::timeline {

class VcdWriter {
  public:
    /// Writes to `out` (not owned); `version` goes into $version.
    VcdWriter(std::FILE* out, std::string version);

    // The header: scopes and variables, then end_definitions() (before any change).
    void begin_scope(const std::string& name);
    void end_scope();
    /// A `wire` of `width` bits (1..64), initially 0; returns its index for change().
    uint32_t add_wire(const std::string& name, uint32_t width);
    /// A `real` variable, initially 0.
    uint32_t add_real(const std::string& name);
    void end_definitions();

    /// Signal `signal` takes `value` at `t` (a value equal to the signal's last one is no change).
    void change(TimePs t, uint32_t signal, uint64_t value);
    void change_real(TimePs t, uint32_t signal, double value);
    /// Writes the changes before `before`, in time order.
    void flush(TimePs before);
    /// Writes every change left, then the end time `end` (so that viewers show the last values up to it).
    void finish(TimePs end);
    /// Changes reported for a time already written (written at the last written time instead): 0 when
    /// every source kept to the flush rule.
    uint64_t late_changes() const { return late_; }
    uint64_t changes_written() const { return written_; }

  private:
    struct Signal {
        std::string id;
        uint32_t width = 1; ///< 0: real
        uint64_t last = 0;
    };
    struct Change {
        TimePs time;
        uint32_t signal;
        uint64_t value; ///< a real's bits for a real
    };
    void write_value(const Signal& s, uint64_t value);

    std::FILE* out_;
    std::vector<Signal> signals_;
    std::vector<Change> pending_;
    TimePs written_time_ = 0;
    bool time_written_ = false;
    bool defined_ = false;
    uint64_t late_ = 0, written_ = 0;
};

/// The VCD identifier of the n-th variable: printable ASCII 33..126, base 94 ("!", "\"", ..., "!!", ...).
std::string vcd_identifier(uint32_t n);

} // namespace gap8::timeline
