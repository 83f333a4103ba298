#pragma once
// What a device calls to resume a core it put to sleep (MemRequest::wait): the event
// unit when an event arrives, the DMA when a transfer counter frees up.
#include <cstdint>

namespace gap8 {

class CoreWaker {
  public:
    virtual ~CoreWaker() = default;
    /// Resumes core `core` (its index inside its cluster; 0 for the FC) at cycle `cycle` of its
    /// clock domain; the load that put it to sleep returns `value`.
    virtual void wake(uint32_t core, uint64_t cycle, uint32_t value) = 0;
};

} // namespace gap8
