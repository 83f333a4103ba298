#include "sim/debug/gdb_protocol.h"

#include <algorithm>
#include <vector>

#include <fmt/format.h>

#include "sim/debug/registers.h"
#include "sim/debug/rsp_framing.h"
#include "sim/debug/rsp_hex.h"

namespace gap8::debug {

namespace {

constexpr const char* kError = "E01";
/// The most bytes one `m` reply carries (two hex digits a byte within PacketSize).
constexpr size_t kMaxReadBytes = kMaxPacketBytes / 2 - 16;

bool starts_with(std::string_view s, std::string_view prefix) { return s.substr(0, prefix.size()) == prefix; }

/// "addr,length" as two hex numbers.
bool parse_addr_length(std::string_view text, uint32_t& addr, uint32_t& length) {
    const auto parts = split(text, ',');
    if (parts.size() != 2) return false;
    const auto a = parse_hex(parts[0]), l = parse_hex(parts[1]);
    if (!a || !l) return false;
    addr = *a, length = *l;
    return true;
}

} // namespace

void GdbProtocol::reset_selection() { g_thread_ = c_thread_ = last_stop_.thread; }

std::string GdbProtocol::stop_reply(const StopInfo& stop) {
    last_stop_ = stop;
    g_thread_ = c_thread_ = stop.thread;
    std::string r = fmt::format("T{:02x}thread:{:x};", stop.signal & 0xff, stop.thread);
    switch (stop.reason) {
    case StopInfo::Reason::Breakpoint: r += "swbreak:;"; break;
    case StopInfo::Reason::HardwareBreakpoint: r += "hwbreak:;"; break;
    case StopInfo::Reason::Watch: {
        const char* kind = stop.watch == PointKind::Read     ? "rwatch"
                           : stop.watch == PointKind::Access ? "awatch"
                                                             : "watch";
        r += fmt::format("{}:{:x};", kind, stop.watch_addr);
        break;
    }
    default: break;
    }
    return r;
}

int GdbProtocol::thread_of(std::string_view id, bool allow_all) const {
    if (id == "-1") return allow_all ? -1 : 0;
    if (id == "0") return last_stop_.thread; // any thread
    const auto t = parse_hex(id);
    if (!t || *t < 1 || *t > uint32_t(target_.thread_count())) return 0;
    return int(*t);
}

std::string GdbProtocol::handle(std::string_view p, Resume& resume) {
    resume = {};
    if (p.empty()) return "";
    switch (p[0]) {
    case '?': return stop_reply(last_stop_);
    case 'g': return p.size() == 1 ? read_registers() : "";
    case 'G': return write_registers(p.substr(1));
    case 'p': {
        const auto n = parse_hex(p.substr(1));
        if (!n) return kError;
        const auto v = target_.read_register(g_thread_, *n);
        return v ? le32_hex(*v) : kError;
    }
    case 'P': {
        const size_t eq = p.find('=');
        if (eq == std::string_view::npos) return kError;
        const auto n = parse_hex(p.substr(1, eq - 1));
        const auto v = parse_le32_hex(p.substr(eq + 1));
        if (!n || !v) return kError;
        return target_.write_register(g_thread_, *n, *v) ? "OK" : kError;
    }
    case 'm': return read_memory(p.substr(1));
    case 'M': return write_memory(p.substr(1), false);
    case 'X': return write_memory(p.substr(1), true);
    case 'Z': return point(p.substr(1), true);
    case 'z': return point(p.substr(1), false);
    case 'H': return select_thread(p.substr(1));
    case 'T': return thread_of(p.substr(1), false) ? "OK" : kError;
    case 'c':
        if (p.size() > 1) return ""; // resuming at another address is not supported
        resume.kind = Resume::Kind::Continue;
        return "";
    case 's': {
        if (p.size() > 1) return "";
        const int t = c_thread_ > 0 ? c_thread_ : last_stop_.thread;
        if (const std::string why = target_.cannot_step(t); !why.empty()) return kError;
        resume = {Resume::Kind::Step, t};
        return "";
    }
    case 'D': resume.kind = Resume::Kind::Detach; return "OK";
    case 'k': resume.kind = Resume::Kind::Kill; return "";
    case 'q':
    case 'Q': return query(p);
    case 'v': return v_packet(p, resume);
    default: return "";
    }
}

std::string GdbProtocol::query(std::string_view p) {
    if (starts_with(p, "qSupported"))
        return fmt::format("PacketSize={:x};qXfer:features:read+;swbreak+;hwbreak+;vContSupported+",
                           kMaxPacketBytes);
    if (starts_with(p, "qXfer:features:read:")) {
        // qXfer:features:read:ANNEX:OFFSET,LENGTH
        const std::string_view rest = p.substr(20);
        const size_t colon = rest.find(':');
        if (colon == std::string_view::npos) return kError;
        if (rest.substr(0, colon) != "target.xml") return "E00";
        uint32_t offset = 0, length = 0;
        if (!parse_addr_length(rest.substr(colon + 1), offset, length)) return kError;
        const std::string& xml = target_xml();
        if (offset >= xml.size()) return "l";
        const size_t n = std::min({size_t{length}, xml.size() - offset, kMaxReadBytes});
        std::string reply(1, offset + n >= xml.size() ? 'l' : 'm'); // l: the last part
        return reply.append(xml, offset, n);
    }
    if (p == "qfThreadInfo") {
        std::string r = "m";
        for (int t = 1; t <= target_.thread_count(); ++t)
            r += fmt::format("{}{:x}", t > 1 ? "," : "", t);
        return r;
    }
    if (p == "qsThreadInfo") return "l";
    if (p == "qC") return fmt::format("QC{:x}", last_stop_.thread);
    if (starts_with(p, "qThreadExtraInfo,")) {
        const int t = thread_of(p.substr(17), false);
        return t ? to_hex(target_.thread_info(t)) : kError;
    }
    if (p == "qAttached") return "1"; // quitting GDB detaches: the simulation runs to its end
    if (p == "qSymbol::") return "OK";
    return "";
}

std::string GdbProtocol::read_registers() {
    std::string r;
    for (uint32_t i = 0; i < kGRegisters; ++i) {
        const auto v = target_.read_register(g_thread_, i);
        r += v ? le32_hex(*v) : "xxxxxxxx";
    }
    return r;
}

std::string GdbProtocol::write_registers(std::string_view hex) {
    if (hex.size() != kGRegisters * 8) return kError;
    for (uint32_t i = 0; i < kGRegisters; ++i) {
        const auto v = parse_le32_hex(hex.substr(8 * i, 8));
        if (!v) return kError;
        if (i && !target_.write_register(g_thread_, i, *v)) return kError; // x0 stays 0
    }
    return "OK";
}

std::string GdbProtocol::read_memory(std::string_view args) {
    uint32_t addr = 0, length = 0;
    if (!parse_addr_length(args, addr, length)) return kError;
    if (length == 0) return "";
    std::vector<uint8_t> bytes(std::min<size_t>(length, kMaxReadBytes));
    const size_t n = target_.read_memory(g_thread_, addr, bytes.data(), bytes.size());
    return n ? to_hex(bytes.data(), n) : kError;
}

std::string GdbProtocol::write_memory(std::string_view args, bool binary) {
    const size_t colon = args.find(':');
    if (colon == std::string_view::npos) return kError;
    uint32_t addr = 0, length = 0;
    if (!parse_addr_length(args.substr(0, colon), addr, length)) return kError;
    const std::string_view data = args.substr(colon + 1);
    const auto bytes = binary ? unescape_binary(data) : parse_hex_bytes(data);
    if (!bytes || bytes->size() != length) return kError;
    if (length == 0) return "OK"; // GDB's probe for X
    return target_.write_memory(g_thread_, addr, bytes->data(), bytes->size()) ? "OK" : kError;
}

std::string GdbProtocol::point(std::string_view args, bool insert) {
    // TYPE,ADDR,KIND (conditions and commands after a ';' are not supported: the empty reply)
    if (args.find(';') != std::string_view::npos) return "";
    const auto parts = split(args, ',');
    if (parts.size() != 3 || parts[0].size() != 1 || parts[0][0] < '0' || parts[0][0] > '4') return "";
    const auto kind = static_cast<PointKind>(parts[0][0] - '0');
    const auto addr = parse_hex(parts[1]), length = parse_hex(parts[2]);
    if (!addr || !length) return kError;
    if (!is_watchpoint(kind) && *length != 2 && *length != 4) return kError;
    if (is_watchpoint(kind) && (*length == 0 || *length > 4096)) return kError;
    const bool ok = insert ? target_.insert_point(kind, *addr, *length, g_thread_)
                           : target_.remove_point(kind, *addr, *length);
    return ok ? "OK" : kError;
}

std::string GdbProtocol::select_thread(std::string_view p) {
    if (p.empty()) return kError;
    const char which = p[0];
    if (which != 'g' && which != 'c') return "";
    const int t = thread_of(p.substr(1), true);
    if (!t) return kError;
    if (which == 'g')
        g_thread_ = t > 0 ? t : last_stop_.thread;
    else
        c_thread_ = t;
    return "OK";
}

std::string GdbProtocol::v_packet(std::string_view p, Resume& resume) {
    if (p == "vCont?") return "vCont;c;C;s;S";
    if (starts_with(p, "vCont;")) return resume_with(p.substr(6), resume);
    if (starts_with(p, "vKill")) {
        resume.kind = Resume::Kind::Kill;
        return "OK";
    }
    return ""; // vMustReplyEmpty and everything else
}

std::string GdbProtocol::resume_with(std::string_view actions, Resume& resume) {
    // ACTION[:THREAD];...: the first action that names a thread, or the default one, applies. A step of
    // one thread while the others continue or stay is the same on the SoC: time advances for every core.
    int step = 0;
    bool any = false, others = false;
    int named = 0;
    for (std::string_view a : split(actions, ';')) {
        const size_t colon = a.find(':');
        const std::string_view act = a.substr(0, colon);
        if (act.empty() || (act[0] != 'c' && act[0] != 'C' && act[0] != 's' && act[0] != 'S')) return kError;
        if ((act[0] == 'C' || act[0] == 'S') && (act.size() != 3 || !parse_hex(act.substr(1)))) return kError;
        if ((act[0] == 'c' || act[0] == 's') && act.size() != 1) return kError;
        int t = -1;
        if (colon != std::string_view::npos) {
            t = thread_of(a.substr(colon + 1), true);
            if (!t) return kError;
        }
        any = true;
        if (t == -1)
            others = true;
        else if (!named)
            named = t;
        if ((act[0] == 's' || act[0] == 'S') && !step)
            step = t > 0 ? t : c_thread_ > 0 ? c_thread_ : last_stop_.thread;
    }
    if (!any) return kError;
    if (step) {
        if (const std::string why = target_.cannot_step(step); !why.empty()) return kError;
        resume = {Resume::Kind::Step, step, others ? 0 : named};
    } else {
        resume = {Resume::Kind::Continue, 0, others ? 0 : named};
    }
    return "";
}

} // namespace gap8::debug
