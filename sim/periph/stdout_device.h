#pragma once
// GVSoC's virtual stdout: each core has a PUTC register; characters are kept per
// core until a newline so that lines from different cores stay whole.
#include <cstdint>
#include <map>
#include <ostream>
#include <string>

#include "sim/mem/device.h"

namespace gap8 {

class StdoutDevice : public Device {
  public:
    /// Whole lines go to `echo` (if any) as they complete, and are kept in output().
    explicit StdoutDevice(std::ostream* echo) : echo_(echo) {}

    std::string_view name() const override { return "stdout"; }
    bool access(MemRequest& request) override;

    /// Everything printed so far (complete lines, then flush() adds partial ones).
    const std::string& output() const { return output_; }
    /// Emits the characters of unfinished lines (at the end of a run).
    void flush();

  private:
    void emit(const std::string& text);

    std::ostream* echo_;
    std::string output_;
    std::map<uint32_t, std::string> pending_; ///< by PUTC offset (cluster, core)
};

} // namespace gap8
