// libFuzzer target: the GDB server's packet parser and commands (sim/debug/rsp_framing.h, gdb_protocol.h).
// Any bytes, cut at a point the input chooses (two reads, as a socket delivers them), must give events and
// never a crash, a sanitizer report or a payload beyond the limit; every packet is then served by the
// protocol over a fake target, whose replies must frame and parse back to what was sent.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>
#include <vector>

#include "sim/debug/gdb_protocol.h"
#include "sim/debug/rsp_framing.h"
#include "sim/debug/rsp_hex.h"
#include "tests/support/fake_debug_target.h"

namespace {

void check(bool ok) {
    if (!ok) std::abort();
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    using namespace gap8::debug;
    const std::string_view bytes(reinterpret_cast<const char*>(data), size);
    const size_t cut = size ? data[0] % (size + 1) : 0;
    RspFramer framer(512);
    std::vector<RspEvent> events;
    framer.feed(bytes.substr(0, cut), events);
    framer.feed(bytes.substr(cut), events);
    gap8::test::FakeDebugTarget target;
    GdbProtocol gdb(target);
    for (const RspEvent& e : events) {
        check(e.payload.size() <= 512);
        if (e.kind != RspEvent::Kind::Packet) continue;
        Resume resume;
        const std::string reply = gdb.handle(e.payload, resume);
        check(reply.size() <= kMaxPacketBytes);
        // The reply as the server sends it reads back whole through a framer.
        RspFramer back(kMaxPacketBytes * 2);
        std::vector<RspEvent> got;
        back.feed(frame_packet(reply), got);
        check(got.size() == 1 && got[0].kind == RspEvent::Kind::Packet);
        const auto unescaped = unescape_binary(got[0].payload);
        check(unescaped && std::string(unescaped->begin(), unescaped->end()) == reply);
        if (resume.kind == Resume::Kind::Step) check(target.cannot_step(resume.step_thread).empty());
    }
    return 0;
}
