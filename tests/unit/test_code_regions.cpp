// Code regions (sim/core/code_regions.h, region_clock.h): the table built from function names, and on a
// whole program each core's cycles by region against an instruction trace that attributes every
// instruction's cycles to the function its pc is in.
#include <catch2/catch.hpp>

#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "platform/gap8/elf_code_regions.h"
#include "platform/gap8/soc.h"
#include "tests/support/encode.h"
#include "tests/support/test_machine.h"

using namespace gap8;

namespace {

using Range = CodeRegions::Range;

std::vector<CodeRegionSpec> specs_of(std::initializer_list<CodeRegionSpec> s) { return s; }

} // namespace

TEST_CASE("code regions: functions map to regions by name prefix, gaps are other", "[regions]") {
    const auto specs = specs_of({{"matmul", {"pulp_nn_matmul"}},
                                 {"im2col", {"pulp_nn_im2col", "pulp_nn_zero_mem"}},
                                 {"wide", {"pulp_nn_"}}});
    const std::vector<CodeFunction> fns = {
        {"main", 0x100, 0x180},
        {"pulp_nn_im2col_u8", 0x200, 0x240},
        {"pulp_nn_zero_mem", 0x240, 0x260}, // touches the one before: merged
        {"pulp_nn_matmul_4x2", 0x300, 0x380},
        {"pulp_nn_add", 0x400, 0x410},   // only the short prefix matches
        {"pulp_nn_empty", 0x500, 0x500}, // no code: left out
    };
    const CodeRegions t = CodeRegions::from_functions(specs, fns);
    CHECK(t.names() == std::vector<std::string>{"other", "matmul", "im2col", "wide"});
    REQUIRE(t.ranges().size() == 3);
    CHECK(t.ranges()[0].lo == 0x200);
    CHECK(t.ranges()[0].hi == 0x260);
    CHECK(t.ranges()[0].region == 2);
    CHECK(t.ranges()[1].region == 1); // pulp_nn_matmul_4x2: the longer prefix wins over "pulp_nn_"
    CHECK(t.ranges()[2].region == 3);
    CHECK(t.region_at(0x100) == CodeRegions::kOther);
    CHECK(t.region_at(0x1ff) == CodeRegions::kOther);
    CHECK(t.region_at(0x200) == 2);
    CHECK(t.region_at(0x25f) == 2);
    CHECK(t.region_at(0x260) == CodeRegions::kOther);
    CHECK(t.region_at(0x37e) == 1);
    CHECK(t.region_at(0x380) == CodeRegions::kOther);
    CHECK(t.region_at(0xfffffffe) == CodeRegions::kOther);
    // A slice is the widest stretch of one region around the pc: a jump inside it changes nothing.
    const CodeRegions::Slice gap = t.slice_at(0x270);
    CHECK(gap.lo == 0x260);
    CHECK(gap.contains(0x2fe));
    CHECK_FALSE(gap.contains(0x300));
    CHECK_FALSE(gap.contains(0x25e));
    const CodeRegions::Slice first = t.slice_at(0);
    CHECK(first.contains(0x1fe));
    CHECK_FALSE(first.contains(0x200));
    const CodeRegions::Slice last = t.slice_at(0x410);
    CHECK(last.contains(0xfffffffe));
    CHECK_FALSE(last.contains(0x40e));
    // No ranges at all: one slice, the whole address space.
    const CodeRegions none({}, {});
    CHECK(none.slice_at(0x1234).contains(0));
    CHECK(none.slice_at(0x1234).contains(0xfffffffe));
}

TEST_CASE("code regions: overlaps of two regions and bad names are refused", "[regions]") {
    const auto specs = specs_of({{"a", {"fa"}}, {"b", {"fb"}}});
    const std::vector<CodeFunction> overlap = {
        {"fa1", 0x100, 0x200}, {"fx", 0x120, 0x130}, {"fb1", 0x1f0, 0x210}};
    CHECK_THROWS_WITH(CodeRegions::from_functions(specs, overlap),
                      Catch::Contains("fa1") && Catch::Contains("fb1"));
    // The same region may overlap itself (an alias, a label inside a function).
    const std::vector<CodeFunction> alias = {{"fa1", 0x100, 0x200}, {"fa_alias", 0x100, 0x200}};
    CHECK(CodeRegions::from_functions(specs_of({{"a", {"fa"}}}), alias).ranges().size() == 1);
    CHECK_THROWS_WITH(CodeRegions::from_functions(specs_of({{"a", {"f"}}, {"b", {"g", "f"}}}), alias),
                      Catch::Contains("prefix \"f\" is in code regions \"a\" and \"b\""));
    CHECK_THROWS_AS(CodeRegions::from_functions(specs_of({{"a", {""}}}), alias), CodeRegionError);
    CHECK_THROWS_AS(CodeRegions({"x", "x"}, {}), CodeRegionError);
    CHECK_THROWS_AS(CodeRegions({"other"}, {}), CodeRegionError);
    CHECK_THROWS_AS(CodeRegions({"a/b"}, {}), CodeRegionError);
    CHECK_THROWS_AS(CodeRegions({""}, {}), CodeRegionError);
    CHECK_THROWS_AS(CodeRegions({"a"}, {Range{0x10, 0x10, 1}}), CodeRegionError);
    CHECK_THROWS_AS(CodeRegions({"a"}, {Range{0x10, 0x20, 2}}), CodeRegionError);
    std::vector<std::string> many;
    for (uint32_t i = 0; i < CodeRegions::kMaxRegions; ++i)
        many.push_back(fmt::format("r{}", i));
    CHECK_THROWS_AS(CodeRegions(many, {}), CodeRegionError);
    many.pop_back();
    CHECK(CodeRegions(many, {}).count() == CodeRegions::kMaxRegions);
}

TEST_CASE("code regions: the --regions text", "[regions]") {
    const auto s = parse_code_region_specs("im2col=pulp_nn_im2col, pulp_nn_zero_mem; matmul=pulp_nn_matmul;");
    REQUIRE(s.size() == 2);
    CHECK(s[0].name == "im2col");
    CHECK(s[0].prefixes == std::vector<std::string>{"pulp_nn_im2col", "pulp_nn_zero_mem"});
    CHECK(s[1].name == "matmul");
    CHECK(s[1].prefixes == std::vector<std::string>{"pulp_nn_matmul"});
    CHECK_THROWS_WITH(parse_code_region_specs("im2col"), Catch::Contains("NAME=PREFIX"));
    CHECK_THROWS_AS(parse_code_region_specs("a="), CodeRegionError);
}

TEST_CASE("code regions from an ELF: a size-0 symbol reaches the next symbol or its segment's end",
          "[regions]") {
    loader::ElfImage image;
    image.segments.push_back({0x1000, 0x100, {}});
    image.symbols = {
        {"sized", 0x1000, 0x20, true},  {"asm_kernel", 0x1020, 0, true}, // no .size: up to the next symbol
        {"table", 0x1040, 0x10, false}, // an object: not a function, but it ends the one before
        {"asm_tail", 0x1080, 0, true},  // the last: up to the end of its segment
        {"outside", 0x9000, 0, true},   // in no segment: left out
    };
    const std::vector<CodeFunction> f = code_functions(image);
    REQUIRE(f.size() == 3);
    CHECK((f[0].lo == 0x1000 && f[0].hi == 0x1020));
    CHECK((f[1].name == "asm_kernel" && f[1].lo == 0x1020 && f[1].hi == 0x1040));
    CHECK((f[2].name == "asm_tail" && f[2].lo == 0x1080 && f[2].hi == 0x1100));
}

namespace {

const std::string kProgram = std::string(GAP8SIM_BINARY_DIR) + "/tests/programs/code_regions.elf";
const std::vector<std::string> kRegionNames = {"other", "compute", "wait", "dma"};

std::shared_ptr<const CodeRegions> program_regions(const loader::ElfImage& image) {
    const auto specs = specs_of({{"compute", {"rg_compute", "rg_leaf"}},
                                 {"wait", {"gap8_cl_team_barrier", "gap8_dma_wait"}},
                                 {"dma", {"gap8_dma_l2_to_l1"}}});
    return std::make_shared<CodeRegions>(code_regions_from_elf(image, specs));
}

/// The region of a pc as the test sees it: the exact functions' symbol ranges, looked up directly.
struct Functions {
    std::vector<std::pair<CodeFunction, int>> fns; ///< [lo, hi) -> region index in kRegionNames

    explicit Functions(const loader::ElfImage& image) {
        const std::map<std::string, int> of = {{"rg_compute", 1},
                                               {"rg_leaf", 1},
                                               {"gap8_cl_team_barrier", 2},
                                               {"gap8_dma_wait", 2},
                                               {"gap8_dma_l2_to_l1", 3}};
        for (const loader::Symbol& s : image.symbols)
            if (auto it = of.find(s.name); it != of.end()) {
                REQUIRE(s.size > 0);
                fns.push_back({{s.name, s.value, s.value + s.size}, it->second});
            }
        REQUIRE(fns.size() == of.size());
    }
    int region(uint32_t pc) const {
        for (const auto& [f, r] : fns)
            if (pc >= f.lo && pc < f.hi) return r;
        return 0;
    }
};

/// Every instruction's cycles, from the end of the one before (its fetch stalls and any sleep before it
/// included) to its own end, go to the region of its pc.
class RegionTracer : public InsnTracer {
  public:
    RegionTracer(const Functions& f, const Cluster& cl, uint32_t core) : f_(f), cl_(cl), core_(core) {}
    void on_insn(const Hart& h, uint64_t, uint32_t pc, const Decoded&) override {
        if (!started_) last_end_ = cl_.start_cycle(core_), started_ = true;
        last_region_ = f_.region(pc);
        cycles[last_region_] += h.cycles - last_end_;
        last_end_ = h.cycles;
    }
    /// With the cycles after the last instruction (a sleep) up to a cycle count of `now`.
    std::vector<uint64_t> at(uint64_t now) const {
        std::vector<uint64_t> c = cycles;
        if (started_) c[last_region_] += now - last_end_;
        return c;
    }
    std::vector<uint64_t> cycles = std::vector<uint64_t>(4, 0);

  private:
    const Functions& f_;
    const Cluster& cl_;
    uint32_t core_;
    bool started_ = false;
    int last_region_ = 0;
    uint64_t last_end_ = 0;
};

std::map<std::string, uint64_t> snapshot(const ActivityRegistry& reg, TimePs at) {
    std::map<std::string, uint64_t> values;
    for (const ActivityCounter& c : reg.counters())
        values[c.path] = c.read(at);
    return values;
}

std::vector<uint64_t> region_counters(const ActivityRegistry& reg, const std::string& core, TimePs at) {
    std::vector<uint64_t> v;
    for (const std::string& name : kRegionNames)
        v.push_back(reg.value(core + "/region/" + name, at));
    return v;
}

constexpr uint32_t kCores = 4;

} // namespace

TEST_CASE("code regions on 4 cluster cores: each region's cycles are its instructions' cycles, sleep "
          "included, and without a table nothing changes",
          "[regions][programs]") {
    if (!std::filesystem::exists(kProgram)) FAIL("not built: " << kProgram);
    const loader::ElfImage image = loader::read_elf(kProgram);
    const Functions functions(image);

    // Without a table: no region counters.
    Gap8Soc plain(test::default_params(), nullptr);
    plain.load(image);
    const RunResult r0 = plain.run(2'000'000'000);
    REQUIRE(r0.end == RunResult::End::Exited);
    const auto before = snapshot(plain.activity(), r0.time_ps);
    CHECK(before.count("cluster/core0/region/other") == 0);

    // With a table, and every cluster core traced.
    Gap8Soc soc(test::default_params(), nullptr);
    soc.set_code_regions(program_regions(image));
    CHECK_THROWS_AS(soc.set_code_regions(program_regions(image)), std::logic_error);
    soc.load(image);
    std::vector<std::unique_ptr<RegionTracer>> tracers;
    for (uint32_t i = 0; i < kCores; ++i) {
        tracers.push_back(std::make_unique<RegionTracer>(functions, soc.cluster(), i));
        soc.cluster().core(i).set_tracer(tracers.back().get());
    }
    const RunResult r = soc.run(2'000'000'000);
    REQUIRE(r.end == RunResult::End::Exited);
    CHECK(soc.stdout_device().output() == plain.stdout_device().output());
    const ActivityRegistry& reg = soc.activity();
    const auto after = snapshot(reg, r.time_ps);
    // Every counter there was is the same: the table (and the trace) change no cycle.
    for (const auto& [path, value] : before) {
        INFO(path);
        REQUIRE(after.count(path) == 1);
        CHECK(after.at(path) == value);
    }
    CHECK(after.size() == before.size() + kRegionNames.size() * (1 + soc.cluster().cores()));

    for (uint32_t i = 0; i < kCores; ++i) {
        const std::string core = "cluster/core" + std::to_string(i);
        INFO(core);
        const uint64_t cycles = reg.value(core + "/cycles", r.time_ps);
        const std::vector<uint64_t> got = region_counters(reg, core, r.time_ps);
        const uint64_t now = cycles + soc.cluster().start_cycle(i);
        CHECK(got == tracers[i]->at(now));
        CHECK(got[0] + got[1] + got[2] + got[3] == cycles);
        CHECK(got[1] > 0);
        CHECK(got[2] > 0);
        CHECK(got[0] > 0);
        // Only core 0 starts the DMA; the compute of core i is (1 + i) rounds (core 0: 8), so the others
        // wait longer the less they compute.
        CHECK((i == 0) == (got[3] > 0));
        if (i > 1) CHECK(got[2] < region_counters(reg, "cluster/core" + std::to_string(i - 1), r.time_ps)[2]);
    }
    // Core 0 computes twice as long as core 3 (8 rounds against 4); the leaf calls are the same code.
    const uint64_t c0 = region_counters(reg, "cluster/core0", r.time_ps)[1],
                   c3 = region_counters(reg, "cluster/core3", r.time_ps)[1];
    CHECK(c0 > 19 * c3 / 10);
    CHECK(c0 < 21 * c3 / 10);
    // Cores the program does not start have no cycles, in any region.
    for (const std::string& name : kRegionNames)
        CHECK(reg.value("cluster/core7/region/" + name, r.time_ps) == 0);
    // The FC: its regions add up to its cycles (it runs none of the functions: all "other").
    const std::vector<uint64_t> fc = region_counters(reg, "fc", r.time_ps);
    CHECK(fc[0] == reg.value("fc/cycles", r.time_ps));
    CHECK(fc[1] + fc[2] + fc[3] == 0);
}

TEST_CASE("code regions: a core asleep in a region counts its sleep there up to the time asked, and a "
          "paused run resumes to the same counts",
          "[regions][programs]") {
    if (!std::filesystem::exists(kProgram)) FAIL("not built: " << kProgram);
    const loader::ElfImage image = loader::read_elf(kProgram);
    const Functions functions(image);

    Gap8Soc whole(test::default_params(), nullptr);
    whole.set_code_regions(program_regions(image));
    whole.load(image);
    const RunResult rw = whole.run(2'000'000'000);
    REQUIRE(rw.end == RunResult::End::Exited);

    Gap8Soc soc(test::default_params(), nullptr);
    soc.set_code_regions(program_regions(image));
    soc.load(image);
    std::vector<std::unique_ptr<RegionTracer>> tracers;
    for (uint32_t i = 0; i < kCores; ++i) {
        tracers.push_back(std::make_unique<RegionTracer>(functions, soc.cluster(), i));
        soc.cluster().core(i).set_tracer(tracers.back().get());
    }
    // Paused while core 0 computes (8 rounds) and cores 1-3 (2-4 rounds) sleep in the first barrier:
    // at 80 % of core 0's compute, i.e. of the cluster's run from its start.
    const Cluster& cl = soc.cluster();
    const uint64_t compute0 = region_counters(whole.activity(), "cluster/core0", rw.time_ps)[1];
    const uint64_t pause_cycle = whole.cluster().start_cycle(0) + compute0 * 8 / 10;
    const uint64_t pause_fc = whole.fc_domain().cycle_at(whole.cluster().domain().time_of_cycle(pause_cycle));
    const RunResult r = soc.run(pause_fc);
    REQUIRE(r.end == RunResult::End::Limit);
    REQUIRE(cl.state(0) == Cluster::CoreState::Running);
    const ActivityRegistry& reg = soc.activity();
    const ClockDomain& domain = soc.cluster().domain();
    for (uint32_t i = 1; i < kCores; ++i) {
        INFO("cluster core " << i);
        REQUIRE(cl.state(i) == Cluster::CoreState::Sleeping);
        const std::string core = "cluster/core" + std::to_string(i);
        for (const TimePs at : {r.time_ps, r.time_ps + 1'000'000, r.time_ps + 5'000'000}) {
            const uint64_t cycles = reg.value(core + "/cycles", at);
            const std::vector<uint64_t> got = region_counters(reg, core, at);
            CHECK(got == tracers[i]->at(cycles + cl.start_cycle(i)));
            CHECK(got[0] + got[1] + got[2] + got[3] == cycles);
        }
        // The sleep goes on in the barrier: 1000 cluster cycles later, 1000 cycles more there.
        const uint64_t now = domain.cycle_at(r.time_ps);
        const TimePs later = domain.time_of_cycle(now + 1000);
        CHECK(region_counters(reg, core, later)[2] == region_counters(reg, core, r.time_ps)[2] + 1000);
        CHECK(region_counters(reg, core, later)[1] == region_counters(reg, core, r.time_ps)[1]);
    }
    // Resumed, the run ends with the counts of the run that never stopped.
    const RunResult end = soc.run(2'000'000'000);
    REQUIRE(end.end == RunResult::End::Exited);
    CHECK(end.time_ps == rw.time_ps);
    for (uint32_t i = 0; i < kCores; ++i) {
        const std::string core = "cluster/core" + std::to_string(i);
        INFO(core);
        CHECK(region_counters(reg, core, end.time_ps) == region_counters(whole.activity(), core, rw.time_ps));
    }
}

namespace {

/// Per pc range: the cycles of the instructions there (as RegionTracer, on one core, one region).
struct RangeTracer : InsnTracer {
    uint32_t lo = 0, hi = 0;
    uint64_t last_end = 0, inside = 0;
    void on_insn(const Hart& h, uint64_t, uint32_t pc, const Decoded&) override {
        if (pc >= lo && pc < hi) inside += h.cycles - last_end;
        last_end = h.cycles;
    }
};

} // namespace

TEST_CASE("code regions: a trap enters the handler's region after its entry cycles, mret leaves it",
          "[regions]") {
    using namespace test;
    TestMachine m;
    const uint32_t base = TestMachine::kTcdmBase, handler = base + 0x40; // no icache: no fetch stalls
    m.load_words({csrw(csr::kMtvec, 5), addi(6, 0, 10), kEcall, addi(6, 6, 1), jal(0, 0)}, base);
    m.load_words({csrr(7, csr::kMepc), addi(7, 7, 4), csrw(csr::kMepc, 7), addi(8, 0, 1), kMret}, handler);
    m.soc().fc().reset(base);
    m.x(5) = handler;
    const CodeRegions table({"handler"}, {{handler, handler + 20, 1}});
    Ri5cyCore& fc = m.soc().fc();
    fc.set_code_regions(&table);
    RangeTracer t;
    t.lo = handler, t.hi = handler + 20;
    fc.set_tracer(&t);
    m.run(200);
    CHECK(m.x(6) == 11); // returned past the ecall
    CHECK(m.x(8) == 1);
    REQUIRE(fc.hart().stats.traps == 1);
    const RegionClock& clock = *fc.region_clock();
    const uint64_t now = fc.hart().cycles;
    // The trace gives the handler's first instruction the ecall's cycle and the trap entry too (the
    // ecall itself is not traced): those stay with the code that trapped.
    const uint64_t entry = fc.hart().stats.trap_entry_cycles;
    REQUIRE(entry > 0);
    CHECK(clock.cycles(1, now) == t.inside - m.soc().params().fc.timing.system_cycles - entry);
    CHECK(clock.cycles(0, now) + clock.cycles(1, now) == now);
    CHECK(clock.current() == CodeRegions::kOther);
    // Taken out again: no more counting, and nothing breaks.
    fc.set_code_regions(nullptr);
    CHECK(fc.region_clock() == nullptr);
    m.run(20);
}

TEST_CASE("code regions: a prefix that no function begins is an error, not a region of 0 cycles",
          "[regions]") {
    const std::vector<CodeFunction> fns = {{"pulp_nn_matmul_4x2", 0x100, 0x200}, {"main", 0x200, 0x300}};
    CHECK_NOTHROW(CodeRegions::from_functions(specs_of({{"mm", {"pulp_nn_matmul"}}}), fns));
    CHECK_THROWS_WITH(
        CodeRegions::from_functions(specs_of({{"mm", {"pulp_nn_matmul"}}, {"i2c", {"pulp_nn_im2col"}}}), fns),
        "code region \"i2c\": prefix \"pulp_nn_im2col\" matches no function of the program");
}
