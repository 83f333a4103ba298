#pragma once
// The register map of the event unit v3 (gap8.md A4): offsets inside its two windows and
// the event lines of a cluster core. Values from the PULP archi header archi/eu/eu_v3.h.
#include <cstdint>

namespace gap8::eu_v3 {

// Global window (cluster: 0x10200800, 0x800 bytes).
inline constexpr uint32_t kCoresAreaOffset = 0x000; ///< one 0x40 area per core, 16 slots
inline constexpr uint32_t kCoreAreaBytes = 0x40;
inline constexpr uint32_t kCoreSlots = 16;
inline constexpr uint32_t kBarrierAreaOffset = 0x400; ///< one 0x20 area per barrier
inline constexpr uint32_t kBarrierAreaBytes = 0x200;
inline constexpr uint32_t kBarrierBytes = 0x20;
inline constexpr uint32_t kSwEventsAreaOffset = 0x600;
inline constexpr uint32_t kSwEventsAreaBytes = 0x100;
inline constexpr uint32_t kSocEventsAreaOffset = 0x700; ///< not modelled
inline constexpr uint32_t kExtEventsAreaOffset = 0x780; ///< not modelled
inline constexpr uint32_t kGlobalWindowBytes = 0x800;

// Per-core (demux) window (0x00204000 / 0x10204000, 0x400 bytes): the requesting core's own view.
inline constexpr uint32_t kDemuxCoreOffset = 0x000;
inline constexpr uint32_t kDemuxLoopOffset = 0x060; ///< not modelled
inline constexpr uint32_t kDemuxDispatchOffset = 0x080;
inline constexpr uint32_t kDemuxMutexOffset = 0x0C0;
inline constexpr uint32_t kDemuxSwEventsOffset = 0x100;
inline constexpr uint32_t kDemuxBarrierOffset = 0x200;
inline constexpr uint32_t kDemuxWindowBytes = 0x400;

// Per-core registers (offsets inside a core area).
inline constexpr uint32_t kMask = 0x00;
inline constexpr uint32_t kMaskAnd = 0x04;
inline constexpr uint32_t kMaskOr = 0x08;
inline constexpr uint32_t kMaskIrq = 0x0C;
inline constexpr uint32_t kMaskIrqAnd = 0x10;
inline constexpr uint32_t kMaskIrqOr = 0x14;
inline constexpr uint32_t kStatus = 0x18;
inline constexpr uint32_t kBuffer = 0x1C;
inline constexpr uint32_t kBufferMasked = 0x20;
inline constexpr uint32_t kBufferIrqMasked = 0x24;
inline constexpr uint32_t kBufferClear = 0x28;
inline constexpr uint32_t kSwEventsMask = 0x2C;
inline constexpr uint32_t kSwEventsMaskAnd = 0x30;
inline constexpr uint32_t kSwEventsMaskOr = 0x34;
inline constexpr uint32_t kEventWait = 0x38;
inline constexpr uint32_t kEventWaitClear = 0x3C;

// SW events (offsets inside a SW events area): +4*n for event n.
inline constexpr uint32_t kSwEvents = 8;
inline constexpr uint32_t kTriggerSwEvent = 0x00;          ///< write: the written core mask (0: all)
inline constexpr uint32_t kTriggerSwEventWait = 0x40;      ///< read: trigger, then EVENT_WAIT
inline constexpr uint32_t kTriggerSwEventWaitClear = 0x80; ///< read: trigger, then EVENT_WAIT_CLEAR

// One barrier (offsets inside its 0x20 area).
inline constexpr uint32_t kBarTriggerMask = 0x00;
inline constexpr uint32_t kBarStatus = 0x04;
inline constexpr uint32_t kBarStatusSummary = 0x08;
inline constexpr uint32_t kBarTargetMask = 0x0C;
inline constexpr uint32_t kBarTrigger = 0x10;
inline constexpr uint32_t kBarTriggerSelf = 0x14;
inline constexpr uint32_t kBarTriggerWait = 0x18;
inline constexpr uint32_t kBarTriggerWaitClear = 0x1C;

// Dispatch (offsets inside the dispatch area).
inline constexpr uint32_t kDispatchFifoAccess = 0x0;
inline constexpr uint32_t kDispatchTeamConfig = 0x4;

// Event lines of a cluster core (gap8.md A4; GVSoC gap.json).
inline constexpr uint32_t kEventSw0 = 0; ///< SW events 0..7
inline constexpr uint32_t kEventDma0 = 8;
inline constexpr uint32_t kEventDma1 = 9;
inline constexpr uint32_t kEventTimer0 = 10;
inline constexpr uint32_t kEventTimer1 = 11;
inline constexpr uint32_t kEventBarrier = 16;
inline constexpr uint32_t kEventMutex = 17;
inline constexpr uint32_t kEventDispatch = 18;

} // namespace gap8::eu_v3
