#pragma once
// The instruction trace (--trace insn[:FILE]): one line per executed instruction.
// Columns are documented in traces/README.md.
#include <cstdio>

#include "sim/core/ri5cy_core.h"
#include "sim/engine/clock_domain.h"
#include "sim/loader/elf.h"

namespace gap8 {

class InsnTrace : public InsnTracer {
  public:
    /// The one `#` header line of a trace file (all cores share it): write it once, before the first line.
    static void write_header(std::FILE* out);
    /// Writes to `out` (not owned); `image` names the functions; `domain` gives the time.
    InsnTrace(std::FILE* out, const char* core_name, const loader::ElfImage* image,
              const ClockDomain& domain);
    void on_insn(const Hart& hart, uint64_t start_cycle, uint32_t pc, const Decoded& insn) override;

  private:
    std::FILE* out_;
    const char* core_name_;
    const loader::ElfImage* image_;
    const ClockDomain& domain_;
};

} // namespace gap8
