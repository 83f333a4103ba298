// Whole programs built by the project (tests/programs, examples) run on the
// simulated FC: exit codes, faults, the accounting of cycles, and loading.
#include <catch2/catch.hpp>

#include <filesystem>

#include "platform/gap8/soc.h"
#include "sim/core/timing.h"
#include "tests/support/encode.h"
#include "tests/support/test_machine.h"

using namespace gap8;
using Catch::Matchers::Contains;

namespace {

std::string program_path(const std::string& name) {
    return std::string(GAP8SIM_BINARY_DIR) + "/tests/programs/" + name + ".elf";
}

struct Ran {
    RunResult result;
    std::string output;
    CoreStats stats;
    uint64_t memory_stall_cycles = 0;
};

Ran run_program(const std::string& path, uint64_t max_cycles = 200'000'000) {
    Gap8Soc soc(test::default_params(), nullptr);
    soc.load(loader::read_elf(path));
    Ran r{soc.run(max_cycles), {}, {}, 0};
    r.output = soc.stdout_device().output();
    r.stats = soc.fc().hart().stats;
    for (const Region& reg : soc.fc_bus().regions())
        r.memory_stall_cycles += reg.stats.load_stall_cycles + reg.stats.store_stall_cycles;
    return r;
}

} // namespace

TEST_CASE("every cycle is accounted for: cycles = instructions + stalls", "[programs]") {
    for (const char* name :
         {"crc", "sort", "recursion", "muldiv", "printf_fmt", "strings", "traps", "compressed"}) {
        std::string path = program_path(name);
        if (!std::filesystem::exists(path)) FAIL("not built: " << path);
        INFO(name);
        Ran r = run_program(path);
        REQUIRE(r.result.end == RunResult::End::Exited);
        const CoreStats& s = r.stats;
        uint64_t stalls = s.load_use_stall_cycles + s.branch_taken_stall_cycles + s.jump_stall_cycles +
                          s.jalr_dependency_stall_cycles + s.muldiv_stall_cycles + s.csr_stall_cycles +
                          s.trap_entry_cycles + s.unaligned_target_stall_cycles + s.icache_stall_cycles +
                          r.memory_stall_cycles;
        CHECK(r.result.fc_cycles == s.instructions() + stalls);
    }
}

TEST_CASE("exit codes come from exit() and from tohost", "[programs]") {
    Ran r = run_program(program_path("exitcode"));
    CHECK(r.result.end == RunResult::End::Exited);
    CHECK(r.result.exit_code == 42);
    CHECK(r.result.exit_how == "soc_ctrl CORESTATUS");
    Ran sig = run_program(program_path("arch_sig"));
    CHECK(sig.result.end == RunResult::End::Exited);
    CHECK(sig.result.exit_code == 0);
    CHECK(sig.result.exit_how == "tohost");
}

TEST_CASE("an illegal instruction and an unmapped store stop the FC with the cause, pc and address",
          "[programs]") {
    loader::ElfImage image = loader::read_elf(program_path("illegal"));
    Ran ill = run_program(program_path("illegal"));
    REQUIRE(ill.result.end == RunResult::End::Fault);
    CHECK(ill.result.fault->cause == TrapCause::IllegalInstruction);
    CHECK_THAT(image.describe(ill.result.fault->pc), Contains("main"));
    CHECK_THAT(ill.output, Contains("illegal"));

    Ran st = run_program(program_path("unmapped_store"));
    REQUIRE(st.result.end == RunResult::End::Fault);
    CHECK(st.result.fault->cause == TrapCause::StoreAccessFault);
    CHECK(st.result.fault->tval == 0x30000000u);
}

TEST_CASE("max-cycles stops a runaway program at the limit", "[programs]") {
    Ran r = run_program(program_path("spin"), 100'000);
    CHECK(r.result.end == RunResult::End::Limit);
    CHECK(r.result.fc_cycles >= 100'000);
    CHECK(r.result.fc_cycles < 100'000 + 64); // the instruction in flight finishes
}

TEST_CASE("the FC clock sets the simulated time", "[programs]") {
    Gap8Soc fast(test::default_params({"clocks.fc_mhz=250"}), nullptr),
        slow(test::default_params({"clocks.fc_mhz=100"}), nullptr);
    loader::ElfImage image = loader::read_elf(program_path("crc"));
    fast.load(image);
    slow.load(image);
    RunResult a = fast.run(UINT64_MAX), b = slow.run(UINT64_MAX);
    CHECK(a.fc_cycles == b.fc_cycles);       // cycles do not depend on the frequency (one domain)
    CHECK(a.time_ps == a.fc_cycles * 4000);  // 4 ns per cycle at 250 MHz
    CHECK(b.time_ps == b.fc_cycles * 10000); // 10 ns at 100 MHz
}

TEST_CASE("a program with a segment outside memory is not loaded at all", "[programs][loader]") {
    Gap8Soc soc(test::default_params(), nullptr);
    loader::ElfImage image;
    image.path = "bad.elf";
    image.entry = 0x1C000000;
    image.segments.push_back({0x1C000000, 4, {0x13, 0, 0, 0}});                 // fits: a nop in L2
    image.segments.push_back({0x30000000, 16, std::vector<uint8_t>(16, 0xAA)}); // unmapped
    CHECK_THROWS_WITH(soc.load(image),
                      Contains("bad.elf") && Contains("segment 1") && Contains("0x30000000"));
    uint32_t word = 0xFFFFFFFF;
    REQUIRE(soc.fc_bus().peek(0x1C000000, 4, word));
    CHECK(word == 0); // the first segment was not written either
    // A segment that straddles the end of L2 is rejected too.
    image.segments.pop_back();
    image.segments.push_back({0x1C07FFF0, 32, std::vector<uint8_t>(32, 1)});
    CHECK_THROWS_AS(soc.load(image), LoadError);
}

TEST_CASE("a store over code already run invalidates its decoded form", "[programs][isa]") {
    // 0x00 addi a0,a0,1 ; sw a2,0(a1) ; addi a3,a3,-1 ; bne a3,x0,0x00 ; ebreak
    // The first pass runs the addi, then overwrites it with "addi a0,a0,5"; the second pass must run the new
    // one.
    test::TestMachine m;
    m.load_words({0x00150513, 0x00c5a023, 0xfff68693, 0xfe069ae3, 0x00100073});
    m.x(11) = test::TestMachine::kCodeBase;
    m.x(12) = 0x00550513; // addi a0, a0, 5
    m.x(13) = 2;
    m.run();
    REQUIRE(m.ended_on_ebreak());
    CHECK(m.x(10) == 1 + 5);
}

TEST_CASE("the ROM can be read and executed but a store to it faults", "[programs][mem]") {
    test::TestMachine m;
    const uint32_t rom = 0x1A000000;
    m.soc().fc_bus().poke(rom + 0x80, 4, 0x12345678); // as the loader would place ROM contents
    // lw a0, 0x80(a1) ; sw a0, 0x84(a1) ; ebreak
    m.load_words({0x0805a503, 0x08a5a223, 0x00100073});
    m.x(11) = rom;
    m.run();
    REQUIRE(m.fault());
    CHECK(m.x(10) == 0x12345678u);
    CHECK(m.fault()->cause == TrapCause::StoreAccessFault);
    CHECK(m.fault()->tval == rom + 0x84);
}

TEST_CASE("the FC sees its TCDM at the alias address 0 too", "[programs][mem]") {
    test::TestMachine m;
    // sw a2, 0x10(zero) ; lw a0, 0x10(a1) ; ebreak   with a1 = FC TCDM base
    m.load_words({0x00c02823, 0x0105a503, 0x00100073});
    m.x(11) = test::TestMachine::kTcdmBase;
    m.x(12) = 0xCAFEF00D;
    m.run();
    REQUIRE(m.ended_on_ebreak());
    CHECK(m.x(10) == 0xCAFEF00Du);
}

TEST_CASE("with mtvec set, an unmapped load and a misaligned peripheral access go to the handler",
          "[programs][traps]") {
    using namespace gap8::test;
    // 0x00 csrrw x0, mtvec, t0     (t0 = handler)
    // 0x04 lw a3, 0(a4)            (a4 = unmapped / misaligned peripheral address)
    // 0x08 ...
    // 0x20 handler: csrrs a0, mcause, x0 ; csrrs a1, mtval, x0 ; csrrs a2, mepc, x0 ; jal x0, 0 (spin)
    for (auto [addr, cause] : {std::pair<uint32_t, uint32_t>{0x30000000u, 5u}, {0x1A111001u, 4u}}) {
        TestMachine m;
        std::vector<uint32_t> prog(12, kNop);
        prog[0] = csrrw(0, 0x305, 5);
        prog[1] = lw(13, 14, 0);
        prog[8] = csrrs(10, 0x342, 0);
        prog[9] = csrrs(11, 0x343, 0);
        prog[10] = csrrs(12, 0x341, 0);
        prog[11] = jal(0, 0);
        m.load_words(prog);
        m.x(5) = TestMachine::kCodeBase + 0x20;
        m.x(14) = addr;
        m.run(2000);
        CHECK_FALSE(m.fault());
        CHECK(m.x(10) == cause);
        CHECK(m.x(11) == addr);
        CHECK(m.x(12) == TestMachine::kCodeBase + 4);
        CHECK(m.hart().stats.traps == 1);
    }
}
