// The GDB remote protocol's commands (sim/debug/gdb_protocol.h) on a fake target: what gdb-multiarch asks
// and what it must hear, the empty reply for anything unknown, and what each resume command means.
#include <catch2/catch.hpp>

#include <string>

#include <fmt/format.h>

#include "sim/debug/gdb_protocol.h"
#include "sim/debug/registers.h"
#include "sim/debug/rsp_hex.h"
#include "tests/support/fake_debug_target.h"

using namespace gap8;
using namespace gap8::debug;

namespace {

struct Session {
    test::FakeDebugTarget target;
    GdbProtocol gdb{target};
    Resume resume;
    std::string operator()(const std::string& packet) { return gdb.handle(packet, resume); }
};

} // namespace

TEST_CASE("gdb protocol: qSupported, the target description, threads", "[gdb]") {
    Session s;
    CHECK(s("qSupported:multiprocess+;swbreak+;hwbreak+") ==
          "PacketSize=4000;qXfer:features:read+;swbreak+;hwbreak+;vContSupported+");
    const std::string first = s("qXfer:features:read:target.xml:0,400");
    REQUIRE(first.size() == 0x401);
    CHECK(first[0] == 'm');
    std::string xml = first.substr(1);
    for (size_t off = xml.size();;) {
        const std::string part = s("qXfer:features:read:target.xml:" + fmt::format("{:x},400", off));
        REQUIRE(!part.empty());
        xml += part.substr(1);
        off += part.size() - 1;
        if (part[0] == 'l') break;
    }
    CHECK(xml == target_xml());
    for (const char* want :
         {"<architecture>riscv:rv32</architecture>", "org.gnu.gdb.riscv.cpu", "name=\"pc\"",
          "name=\"mstatus\" bitsize=\"32\" type=\"int\" regnum=\"833\"", "name=\"mepc\"", "name=\"mcause\"",
          "name=\"mtvec\"", "name=\"lpstart0\"", "name=\"lpcount1\"", "name=\"pccr16\"", "name=\"pcer\""})
        CHECK(xml.find(want) != std::string::npos);
    CHECK(s("qXfer:features:read:other.xml:0,10") == "E00");
    CHECK(s("qfThreadInfo") == "m1,2,3,4,5,6,7,8,9");
    CHECK(s("qsThreadInfo") == "l");
    CHECK(s("qThreadExtraInfo,5") == to_hex("core 5"));
    CHECK(s("qThreadExtraInfo,a") == "E01");
    CHECK(s("T9") == "OK");
    CHECK(s("Ta") == "E01");
    CHECK(s("qAttached") == "1");
}

TEST_CASE("gdb protocol: registers and memory of the selected thread", "[gdb]") {
    Session s;
    s.target.regs[2][10] = 0x12345678; // thread 3's a0
    s.target.regs[2][32] = 0x1c0000a6; // and pc
    CHECK(s("Hg3") == "OK");
    const std::string g = s("g");
    REQUIRE(g.size() == 33 * 8);
    CHECK(g.substr(10 * 8, 8) == "78563412");
    CHECK(g.substr(32 * 8, 8) == "a600001c");
    CHECK(s("p20") == "a600001c");
    CHECK(s(fmt::format("p{:x}", kCsrRegisterBase + 0x300)) == "00180000");
    CHECK(s("p1000") == "E01");
    CHECK(s("P5=efbeadde") == "OK");
    CHECK(s.target.regs[2][5] == 0xdeadbeef);
    CHECK(s("Pzz=00000000") == "E01");
    CHECK(s("M1c000010,4:01020304") == "OK");
    CHECK(s("m1c000010,4") == "01020304");
    CHECK(s("X1c000020,3:a}\x03"
            "b") == "OK"); // '#' escaped in binary data
    CHECK(s("m1c000020,3") == "612362");
    CHECK(s("m1c00fffe,4") == "0000"); // stops at the end of RAM
    CHECK(s("m1a100000,4") == "E01");  // nothing readable there
    CHECK(s("M1c000010,4:0102") == "E01");
    CHECK(s("X1c000000,0:") == "OK");
}

TEST_CASE("gdb protocol: breakpoints and watchpoints reach the target", "[gdb]") {
    Session s;
    CHECK(s("Z0,1c00073c,2") == "OK");
    CHECK(s("Z1,1c000740,4") == "OK");
    CHECK(s("Z2,1c000100,4") == "OK");
    CHECK(s("Z4,1a100000,4") == "E01"); // the target refuses it
    CHECK(s("Z0,1c00073c,3") == "E01"); // a breakpoint's kind is 2 or 4
    CHECK(s("Z5,1c000000,4") == "");    // unknown type: the empty reply
    CHECK(s("Z0,1c00073c,2;X2,ab") == "");
    CHECK(s.target.points.size() == 3);
    CHECK(s("z0,1c00073c,2") == "OK");
    CHECK(s.target.points.size() == 2);
}

TEST_CASE("gdb protocol: vCont, the legacy resumes, detach and kill", "[gdb]") {
    Session s;
    CHECK(s("vCont?") == "vCont;c;C;s;S");
    CHECK(s("vCont;c") == "");
    CHECK(s.resume.kind == Resume::Kind::Continue);
    CHECK(s.resume.focus_thread == 0);
    CHECK(s("vCont;s:3;c") == "");
    CHECK(s.resume.kind == Resume::Kind::Step);
    CHECK(s.resume.step_thread == 3);
    CHECK(s.resume.focus_thread == 0); // the others were resumed: their stops count
    CHECK(s("vCont;c:6") == "");       // GDB's software single step: thread 6 alone
    CHECK(s.resume.kind == Resume::Kind::Continue);
    CHECK(s.resume.focus_thread == 6);
    CHECK(s("vCont;s:9") == "E01"); // a core that cannot step
    CHECK(s.resume.kind == Resume::Kind::None);
    CHECK(s("vCont;x") == "E01");
    CHECK(s("vCont;c:zz") == "E01");
    CHECK(s("vCont;C05:2") == "");
    CHECK(s.resume.kind == Resume::Kind::Continue);
    CHECK(s("Hc4") == "OK");
    CHECK(s("s") == "");
    CHECK(s.resume.kind == Resume::Kind::Step);
    CHECK(s.resume.step_thread == 4);
    CHECK(s("D") == "OK");
    CHECK(s.resume.kind == Resume::Kind::Detach);
    CHECK(s("k") == "");
    CHECK(s.resume.kind == Resume::Kind::Kill);
    CHECK(s("vMustReplyEmpty") == "");
    CHECK(s("qTStatus") == "");
    CHECK(s("!") == "");
    CHECK(s.resume.kind == Resume::Kind::None);
}

TEST_CASE("gdb protocol: stop replies name the thread and the reason", "[gdb]") {
    Session s;
    CHECK(s.gdb.stop_reply({.reason = StopInfo::Reason::Breakpoint, .thread = 5}) == "T05thread:5;swbreak:;");
    CHECK(s("?") == "T05thread:5;swbreak:;");
    CHECK(s("qC") == "QC5");
    CHECK(s.gdb.stop_reply({.reason = StopInfo::Reason::HardwareBreakpoint, .thread = 1}) ==
          "T05thread:1;hwbreak:;");
    CHECK(s.gdb.stop_reply({.reason = StopInfo::Reason::Watch,
                            .thread = 2,
                            .watch = PointKind::Write,
                            .watch_addr = 0x10000010}) == "T05thread:2;watch:10000010;");
    CHECK(s.gdb.stop_reply({.reason = StopInfo::Reason::Watch,
                            .thread = 2,
                            .watch = PointKind::Read,
                            .watch_addr = 0x10000010}) == "T05thread:2;rwatch:10000010;");
    CHECK(s.gdb.stop_reply({.reason = StopInfo::Reason::Interrupt, .thread = 3, .signal = 2}) ==
          "T02thread:3;");
    // The stop's thread is the one selected for registers.
    s.target.regs[2][32] = 0x1c000002;
    CHECK(s("p20") == "0200001c");
}
