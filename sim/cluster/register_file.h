#pragma once
// A window of plain 32-bit registers that are kept and read back but drive nothing: for
// controllers whose effect the model does not need (the cluster icache controller's
// enable and flush: the cache is always on and never holds stale code).
#include <string>
#include <vector>

#include "sim/mem/device.h"

namespace gap8 {

class RegisterFile : public Device {
  public:
    RegisterFile(std::string name, uint32_t size_bytes) : name_(std::move(name)), regs_(size_bytes / 4) {}
    std::string_view name() const override { return name_; }
    bool access(MemRequest& r) override {
        if (r.size != 4 || (r.offset & 3) || r.offset / 4 >= regs_.size()) return false;
        if (r.is_write)
            regs_[r.offset / 4] = r.data;
        else
            r.data = regs_[r.offset / 4];
        return true;
    }

  private:
    std::string name_;
    std::vector<uint32_t> regs_;
};

} // namespace gap8
