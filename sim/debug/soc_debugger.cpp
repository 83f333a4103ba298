#include "sim/debug/soc_debugger.h"

#include <algorithm>
#include <chrono>
#include <csignal>
#include <ostream>

#include <fmt/format.h>

#include "sim/debug/registers.h"
#include "sim/isa/hart.h"
#include "sim/isa/trap.h"

namespace gap8::debug {

namespace {

/// RI5CY's hardware-loop CSRs (registers.cpp): loop 0 at 0x7B0..0x7B2, loop 1 at 0x7B4..0x7B6.
uint32_t* hwloop_field(HwLoops& l, uint32_t csr) {
    if (csr < 0x7B0 || csr > 0x7B6 || csr == 0x7B3) return nullptr;
    const unsigned i = csr >= 0x7B4 ? 1 : 0;
    switch ((csr - 0x7B0) & 3) {
    case 0: return &l.start[i];
    case 1: return &l.end[i];
    default: return &l.count[i];
    }
}

std::string exit_reply(const RunResult& r) {
    switch (r.end) {
    case StopReason::Exited: return fmt::format("W{:02x}", static_cast<uint32_t>(r.exit_code) & 0xff);
    case StopReason::Fault: return fmt::format("X{:02x}", r.fault ? fault_signal(*r.fault) : SIGSEGV);
    case StopReason::Limit: return fmt::format("X{:02x}", SIGXCPU); // --max-cycles
    case StopReason::Deadlock: return fmt::format("X{:02x}", SIGABRT);
    default: return fmt::format("X{:02x}", SIGKILL); // interrupted
    }
}

} // namespace

int fault_signal(const Fault& f) {
    if (f.is_device_fault()) return SIGSEGV;
    switch (f.cause) {
    case TrapCause::IllegalInstruction: return SIGILL;
    case TrapCause::InstructionMisaligned:
    case TrapCause::LoadMisaligned:
    case TrapCause::StoreMisaligned: return SIGBUS;
    case TrapCause::Breakpoint: return SIGTRAP;
    default: return SIGSEGV;
    }
}

SocDebugger::SocDebugger(Gap8Soc& soc, GdbServer& server, std::ostream* log)
    : soc_(soc), server_(server), log_(log), protocol_(*this) {
    cores_.push_back(&soc.fc());
    for (uint32_t i = 0; i < soc.cluster().cores(); ++i)
        cores_.push_back(&soc.cluster().core(i));
    for (Ri5cyCore* c : cores_)
        c->set_debug(this);
}

SocDebugger::~SocDebugger() {
    for (Ri5cyCore* c : cores_) {
        c->set_debug(nullptr);
        c->bus().set_watcher(nullptr, {});
    }
}

int SocDebugger::thread_of(const Ri5cyCore& core) const {
    for (size_t i = 0; i < cores_.size(); ++i)
        if (cores_[i] == &core) return static_cast<int>(i) + 1;
    return 1;
}

std::string SocDebugger::state_of(int t) const {
    const Ri5cyCore& c = *cores_[size_t(t - 1)];
    if (c.fault()) return "stopped on a fault";
    if (t == 1) return soc_.fc_sleeping() ? "asleep" : "running";
    switch (soc_.cluster().state(uint32_t(t - 2))) {
    case CoreLife::State::Off: return soc_.cluster().ever_started() ? "off (not started)" : "powered down";
    case CoreLife::State::Running: return "running";
    case CoreLife::State::Sleeping: return "asleep (event unit)";
    case CoreLife::State::Stopped: return "stopped";
    }
    return "running";
}

std::string SocDebugger::thread_info(int t) const {
    const Ri5cyCore& c = *cores_[size_t(t - 1)];
    return fmt::format("{}: {}, cycle {}", c.name(), state_of(t), c.hart().cycles);
}

std::string SocDebugger::cannot_step(int t) const {
    if (t < 1 || t > thread_count()) return "no such thread";
    const Ri5cyCore& c = *cores_[size_t(t - 1)];
    if (c.fault()) return c.name() + " stopped on a fault";
    if (t > 1) {
        const CoreLife::State s = soc_.cluster().state(uint32_t(t - 2));
        if (s == CoreLife::State::Off || s == CoreLife::State::Stopped)
            return c.name() + " is " + state_of(t) + ": it retires no instruction";
    }
    return {};
}

std::optional<uint32_t> SocDebugger::read_register(int t, uint32_t regno) {
    Hart& h = cores_[size_t(t - 1)]->hart();
    if (regno < 32) return h.x[regno];
    if (regno == kPcRegister) return h.pc;
    if (regno < kCsrRegisterBase || !find_csr(regno - kCsrRegisterBase)) return std::nullopt;
    const uint32_t n = regno - kCsrRegisterBase;
    if (uint32_t* f = hwloop_field(h.hwloop, n)) return *f;
    // The counters as the next instruction would read them (csr_read counts the reading instruction).
    const uint64_t cycles = h.cycles + h.csr.mcycle_offset;
    const uint64_t instret = h.stats.instructions() + h.csr.minstret_offset;
    switch (n) {
    case csr::kMcycle: return uint32_t(cycles);
    case csr::kMcycleh: return uint32_t(cycles >> 32);
    case csr::kMinstret: return uint32_t(instret);
    case csr::kMinstreth: return uint32_t(instret >> 32);
    default: break;
    }
    try {
        return csr_read(h, n, 0);
    } catch (const Trap&) {
        return std::nullopt;
    }
}

bool SocDebugger::write_register(int t, uint32_t regno, uint32_t value) {
    Hart& h = cores_[size_t(t - 1)]->hart();
    if (regno < 32) {
        if (regno) h.x[regno] = value;
        return true;
    }
    if (regno == kPcRegister) {
        h.pc = value;
        return true;
    }
    if (regno < kCsrRegisterBase || !find_csr(regno - kCsrRegisterBase)) return false;
    const uint32_t n = regno - kCsrRegisterBase;
    if (uint32_t* f = hwloop_field(h.hwloop, n)) {
        *f = value;
        h.hwloop.update(0);
        h.hwloop.update(1);
        return true;
    }
    try {
        csr_write(h, n, value, 0);
        return true;
    } catch (const Trap&) {
        return false;
    }
}

size_t SocDebugger::read_memory(int t, uint32_t addr, uint8_t* out, size_t length) {
    Bus& bus = cores_[size_t(t - 1)]->bus();
    for (size_t i = 0; i < length; ++i) {
        uint32_t v = 0;
        if (!bus.peek(addr + uint32_t(i), 1, v)) return i; // a device or nothing: not read (README)
        out[i] = static_cast<uint8_t>(v);
    }
    return length;
}

bool SocDebugger::write_memory(int t, uint32_t addr, const uint8_t* data, size_t length) {
    Bus& bus = cores_[size_t(t - 1)]->bus();
    for (size_t i = 0; i < length; ++i) {
        uint32_t v = 0;
        if (!bus.peek(addr + uint32_t(i), 1, v)) return false;
    }
    for (size_t i = 0; i < length; ++i)
        bus.poke(addr + uint32_t(i), 1, data[i]);
    memory_written_ = true;
    return true;
}

bool SocDebugger::insert_point(PointKind kind, uint32_t addr, uint32_t length, int t) {
    if (!is_watchpoint(kind)) {
        auto& list = kind == PointKind::Software ? breaks_sw_ : breaks_hw_;
        if (std::find(list.begin(), list.end(), addr) == list.end()) list.push_back(addr);
        return true;
    }
    Region* r = cores_[size_t(t - 1)]->bus().find(addr, length);
    if (!r || !r->ram) return false; // only RAM is watched (a device's accesses have effects of their own)
    watches_.push_back({kind, addr, length, r->ram, addr - r->base});
    update_watchers();
    return true;
}

bool SocDebugger::remove_point(PointKind kind, uint32_t addr, uint32_t length) {
    if (!is_watchpoint(kind)) {
        auto& list = kind == PointKind::Software ? breaks_sw_ : breaks_hw_;
        std::erase(list, addr);
        return true;
    }
    const auto it = std::find_if(watches_.begin(), watches_.end(), [&](const Watch& w) {
        return w.kind == kind && w.addr == addr && w.length == length;
    });
    if (it == watches_.end()) return true;
    watches_.erase(it);
    update_watchers();
    return true;
}

bool SocDebugger::breakpoint_at(uint32_t pc) const {
    for (const uint32_t b : breaks_sw_)
        if (b == pc) return true;
    for (const uint32_t b : breaks_hw_)
        if (b == pc) return true;
    return false;
}

void SocDebugger::update_watchers() {
    std::vector<const Ram*> rams;
    for (const Watch& w : watches_)
        if (std::find(rams.begin(), rams.end(), w.ram) == rams.end()) rams.push_back(w.ram);
    for (Ri5cyCore* c : cores_)
        c->bus().set_watcher(rams.empty() ? nullptr : this, rams);
}

void SocDebugger::on_access(const Bus& bus, const Ram& ram, uint32_t offset, uint32_t size, bool is_write) {
    if (watch_hit_) return; // the first hit is the one reported
    for (const Watch& w : watches_) {
        if (w.ram != &ram || offset + size <= w.offset || offset >= w.offset + w.length) continue;
        if ((w.kind == PointKind::Write && !is_write) || (w.kind == PointKind::Read && is_write)) continue;
        int thread = 1;
        for (size_t i = 0; i < cores_.size(); ++i)
            if (&cores_[i]->bus() == &bus) thread = static_cast<int>(i) + 1;
        StopInfo s{.reason = StopInfo::Reason::Watch, .thread = thread, .signal = SIGTRAP, .watch = w.kind};
        s.watch_addr = w.addr + (std::max(offset, w.offset) - w.offset);
        watch_hit_ = s;
        return;
    }
}

void SocDebugger::client_gone() {
    connected_ = awaiting_stop_ = attach_pending_ = interrupt_pending_ = false;
    early_packets_.clear();
    // GDB inserts its breakpoints again when it resumes; nobody would hear of a hit now.
    breaks_sw_.clear();
    breaks_hw_.clear();
    watches_.clear();
    update_watchers();
    step_thread_ = 0;
    if (log_)
        *log_ << "gap8sim: GDB client disconnected; waiting for the next on " << server_.address() << "\n";
}

void SocDebugger::take_events() {
    server_.clear_attention();
    while (auto e = server_.poll()) {
        switch (e->kind) {
        case ChannelEvent::Kind::Connected:
            connected_ = true;
            attach_pending_ = true;
            if (log_) *log_ << "gap8sim: GDB client connected\n";
            break;
        case ChannelEvent::Kind::Interrupt: interrupt_pending_ = connected_; break;
        case ChannelEvent::Kind::Disconnected: client_gone(); break;
        case ChannelEvent::Kind::Packet: early_packets_.push_back(std::move(e->payload)); break;
        }
    }
}

bool SocDebugger::before_insn(Ri5cyCore& core, uint32_t pc) {
    if (killed_) return true;
    // The common case, once per instruction of every core: nothing to do.
    if (!server_.attention() && !watch_hit_ && !step_thread_ && !skip_thread_ && !interrupt_pending_ &&
        !attach_pending_ && !breakpoint_at(pc))
        return false;
    const int t = thread_of(core);
    std::optional<StopInfo> stop;
    if (server_.attention()) take_events();
    // While GDB resumed one thread alone (a step over a breakpoint, a software single step), the others run
    // as always but do not stop: GDB expects to hear of that thread only. A Ctrl-C waits for its stop.
    const bool quiet = focus_thread_ && t != focus_thread_;
    if (quiet && watch_hit_ && watch_hit_->thread != focus_thread_) watch_hit_.reset();
    if (quiet) {
        // nothing stops this thread
    } else if (watch_hit_) {
        stop = watch_hit_;
        watch_hit_.reset();
    } else if (attach_pending_) {
        stop = StopInfo{.reason = StopInfo::Reason::Attach, .thread = t};
    } else if (interrupt_pending_) {
        stop = StopInfo{.reason = StopInfo::Reason::Interrupt, .thread = t, .signal = SIGINT};
    }
    const bool skip = t == skip_thread_ && pc == skip_pc_;
    if (t == skip_thread_) skip_thread_ = 0;
    if (!stop && !skip && !quiet && breakpoint_at(pc))
        stop = StopInfo{.reason = std::find(breaks_sw_.begin(), breaks_sw_.end(), pc) != breaks_sw_.end()
                                      ? StopInfo::Reason::Breakpoint
                                      : StopInfo::Reason::HardwareBreakpoint,
                        .thread = t};
    if (!stop && step_thread_ == t) {
        if (step_begun_)
            stop = StopInfo{.reason = StopInfo::Reason::Step, .thread = t};
        else
            step_begun_ = true;
    }
    if (!stop) return false;
    return serve(*stop, t);
}

bool SocDebugger::serve(const StopInfo& stop, int caller) {
    attach_pending_ = interrupt_pending_ = false;
    step_thread_ = 0;
    memory_written_ = false;
    const uint32_t caller_pc = caller ? cores_[size_t(caller - 1)]->hart().pc : 0;
    const std::string reply = protocol_.stop_reply(stop);
    if (connected_ && awaiting_stop_) server_.send(reply);
    awaiting_stop_ = false;
    Resume resume;
    for (;;) {
        std::string packet;
        if (!early_packets_.empty()) {
            packet = std::move(early_packets_.front());
            early_packets_.pop_front();
        } else {
            ChannelEvent e = server_.wait();
            if (e.kind == ChannelEvent::Kind::Connected) {
                connected_ = true;
                protocol_.reset_selection();
                if (log_) *log_ << "gap8sim: GDB client connected\n";
                continue;
            }
            if (e.kind == ChannelEvent::Kind::Disconnected) {
                client_gone(); // the SoC stays where it stopped for the next client
                continue;
            }
            if (e.kind == ChannelEvent::Kind::Interrupt) continue; // stopped already
            packet = std::move(e.payload);
        }
        const std::string answer = protocol_.handle(packet, resume);
        if (resume.kind == Resume::Kind::Continue || resume.kind == Resume::Kind::Step) {
            awaiting_stop_ = true;
            break;
        }
        if (resume.kind != Resume::Kind::Kill || !answer.empty()) server_.send(answer);
        if (resume.kind == Resume::Kind::Detach) {
            breaks_sw_.clear();
            breaks_hw_.clear();
            watches_.clear();
            update_watchers();
            if (log_) *log_ << "gap8sim: GDB detached; the run goes on\n";
            break;
        }
        if (resume.kind == Resume::Kind::Kill) {
            killed_ = true;
            soc_.scheduler().request_interrupt();
            if (log_) *log_ << "gap8sim: killed by GDB\n";
            server_.close_client();
            return true;
        }
    }
    server_.clear_attention();
    take_events(); // what came while it was stopped (the queue is empty but for a race)
    attach_pending_ = interrupt_pending_ = false;
    // The caller fetches again if its pc or memory changed; its first instruction then ignores its
    // breakpoint, as it does when it resumes where it stopped.
    const bool refetch = caller && (memory_written_ || cores_[size_t(caller - 1)]->hart().pc != caller_pc);
    if (caller) {
        skip_thread_ = caller;
        skip_pc_ = cores_[size_t(caller - 1)]->hart().pc;
    }
    focus_thread_ = resume.focus_thread;
    if (resume.kind == Resume::Kind::Step) {
        step_thread_ = resume.step_thread;
        // The caller is about to execute the instruction it stepped, unless it fetches again.
        step_begun_ = resume.step_thread == caller && !refetch;
    }
    return refetch;
}

void SocDebugger::start() {
    if (log_)
        *log_ << "gap8sim: waiting for GDB on " << server_.address() << " (target remote "
              << server_.address() << ")\n"
              << std::flush;
    // Nothing has run: the FC is at the entry point. The stop is served before the first instruction.
    while (!connected_) {
        ChannelEvent e = server_.wait();
        if (e.kind == ChannelEvent::Kind::Connected) {
            connected_ = true;
            if (log_) *log_ << "gap8sim: GDB client connected\n";
        }
    }
    server_.clear_attention();
    serve(StopInfo{.reason = StopInfo::Reason::Attach, .thread = 1}, 0);
}

void SocDebugger::finish(const RunResult& result) {
    if (server_.attention()) take_events();
    if (!connected_ || killed_) return;
    if (result.end == StopReason::Fault && result.fault) {
        int thread = 1;
        for (size_t i = 0; i < cores_.size(); ++i)
            if (cores_[i]->name() == result.fault_core) thread = static_cast<int>(i) + 1;
        // The last look at the core that faulted; whatever the client does next, the program is over.
        serve(StopInfo{.reason = StopInfo::Reason::Signal,
                       .thread = thread,
                       .signal = fault_signal(*result.fault)},
              0);
        if (!connected_ || killed_) return;
    }
    if (awaiting_stop_) server_.send(exit_reply(result));
    server_.close_client();
    // Let the client read the exit before the connection goes (it closes its end, or a second passes).
    const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(1);
    while (std::chrono::steady_clock::now() < until) {
        const auto e = server_.wait_for(100);
        if (e && e->kind == ChannelEvent::Kind::Disconnected) break;
    }
}

} // namespace gap8::debug
