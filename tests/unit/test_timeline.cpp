// The timelines (sim/timeline/): the VCD and the Trace Event JSON of a known program (tests/programs/
// code_regions.c: 4 of the 8 cluster cores compute, meet at barriers, core 0 moves 4096 bytes by DMA), read
// back by strict checkers (tests/support/vcd_check.h, trace_event_check.h) and compared with what the
// simulator knows: the cores' starts, the barriers, the DMA transfer, the end; and the checkers' own rules.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>

#include <unistd.h>

#include <fmt/format.h>

#include "kernels/run/power_run.h"
#include "platform/gap8/soc.h"
#include "sim/power/power_config.h"
#include "sim/session/observers.h"
#include "tests/support/test_machine.h"
#include "tests/support/trace_event_check.h"
#include "tests/support/vcd_check.h"

using namespace gap8;

namespace {

const std::string kProgram = std::string(GAP8SIM_BINARY_DIR) + "/tests/programs/code_regions.elf";

std::string read_file(const std::string& path) {
    std::ifstream in(path);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

struct Observed {
    std::unique_ptr<Gap8Soc> soc;
    RunResult result;
    uint64_t late = 0;
    std::string vcd, json;
};

Observed observe(uint32_t groups = timeline::kAllGroups) {
    // A folder of this process's own: CTest runs the test cases of this file at the same time.
    const std::filesystem::path dir =
        std::filesystem::temp_directory_path() / ("gap8sim_test_timeline." + std::to_string(getpid()));
    std::filesystem::create_directories(dir);
    Observed o;
    const loader::ElfImage image = loader::read_elf(kProgram);
    o.soc = std::make_unique<Gap8Soc>(test::default_params(), nullptr);
    o.soc->load(image);
    session::ObserverRequest req;
    req.vcd = (dir / "t.vcd").string();
    req.vcd_groups = groups;
    req.timeline = (dir / "t.json").string();
    req.version = "gap8sim test";
    session::RunObservers observers(req);
    const power::PowerModel model(power::default_power_params(), run::power_point(*o.soc), o.soc->activity());
    observers.attach(*o.soc, image, &model);
    o.result = o.soc->run(UINT64_MAX);
    observers.finish(o.result.time_ps);
    o.late = observers.late_vcd_changes();
    o.vcd = read_file(req.vcd);
    o.json = read_file(req.timeline);
    std::filesystem::remove_all(dir);
    return o;
}

std::vector<test::VcdChange> after_dumpvars(const test::VcdDump& d, const std::string& path) {
    std::vector<test::VcdChange> v = d.of(path);
    if (!v.empty()) v.erase(v.begin()); // $dumpvars's initial value
    return v;
}

} // namespace

TEST_CASE("VCD of a known program: hierarchy, known edges, strictly valid", "[timeline][programs]") {
    if (!std::filesystem::exists(kProgram)) FAIL("not built: " << kProgram);
    const Observed o = observe();
    REQUIRE(o.result.end == RunResult::End::Exited);
    CHECK(o.late == 0);
    std::istringstream in(o.vcd);
    const test::VcdDump d = test::read_vcd_strict(in);
    CHECK(d.timescale == "1ps");
    for (const char* scope : {"gap8", "gap8.fc", "gap8.cluster", "gap8.cluster.cl0", "gap8.cluster.cl7",
                              "gap8.cluster.dma", "gap8.cluster.dma.ch0", "gap8.cluster.dma.fc",
                              "gap8.cluster.tcdm", "gap8.cluster.event_unit", "gap8.markers", "gap8.power"})
        CHECK(std::find(d.scopes.begin(), d.scopes.end(), scope) != d.scopes.end());
    REQUIRE(d.var("gap8.cluster.cl0.state"));
    CHECK(d.var("gap8.cluster.cl0.pc")->width == 32);
    CHECK(d.var("gap8.power.cluster_mW")->type == "real");

    // The end of the run is the dump's last time.
    CHECK(d.last_time == o.result.time_ps);
    const Cluster& cl = o.soc->cluster();
    const ClockDomain& cd = o.soc->cluster().domain();
    // A core's start: its state leaves off (0) at its first instruction, the cycle the FC started it at.
    for (uint32_t i = 0; i < 4; ++i) {
        INFO("cl" << i);
        const auto state = after_dumpvars(d, fmt::format("gap8.cluster.cl{}.state", i));
        REQUIRE(!state.empty());
        CHECK(state.front().time == cd.time_of_cycle(cl.start_cycle(i)));
        // It fetches its first instruction (an icache miss: stalled, cause 9) or runs it.
        const uint64_t first = test::vcd_number(state.front().value);
        CHECK((first == 1 || first == 2));
        if (first == 2)
            CHECK(test::vcd_number(
                      after_dumpvars(d, fmt::format("gap8.cluster.cl{}.stall", i)).front().value) == 9);
        CHECK(after_dumpvars(d, fmt::format("gap8.cluster.cl{}.pc", i)).front().time == state.front().time);
        // It sleeps at the barriers (3) and runs again.
        bool slept = false;
        for (const test::VcdChange& c : state)
            slept |= test::vcd_number(c.value) == 3;
        CHECK(slept);
    }
    // The cores the program does not use stay off.
    for (uint32_t i = 4; i < 8; ++i)
        CHECK(after_dumpvars(d, fmt::format("gap8.cluster.cl{}.state", i)).empty());
    // The FC runs from time 0.
    CHECK(d.of("gap8.fc.state").at(1).time == 0);

    // Barriers: one change per completion, counting up, the first after the cores started.
    const auto barriers = after_dumpvars(d, "gap8.cluster.event_unit.barriers");
    const uint64_t completions = o.soc->cluster().event_unit().stats().barrier_completions;
    CHECK(completions >= 2);
    REQUIRE(barriers.size() == completions);
    for (std::size_t i = 0; i < barriers.size(); ++i)
        CHECK(test::vcd_number(barriers[i].value) == i + 1);
    CHECK(barriers.front().time > cd.time_of_cycle(cl.start_cycle(3)));

    // The DMA: channel 0 busy once, 4096 bytes when it ends; no other channel moves.
    const auto busy = after_dumpvars(d, "gap8.cluster.dma.ch0.busy");
    REQUIRE(busy.size() == 2);
    CHECK(busy[0].value == "1");
    CHECK(busy[1].value == "0");
    CHECK(busy[0].time > barriers.front().time); // after the first barrier
    const auto bytes = after_dumpvars(d, "gap8.cluster.dma.ch0.bytes");
    REQUIRE(bytes.size() == 1);
    CHECK(test::vcd_number(bytes[0].value) == 4096);
    CHECK(bytes[0].time == busy[1].time);
    CHECK(after_dumpvars(d, "gap8.cluster.dma.ch1.busy").empty());

    // Power: the cluster domain draws something once started, nothing negative anywhere.
    double cl_max = 0;
    for (const test::VcdChange& c : d.of("gap8.power.cluster_mW")) {
        CHECK(std::stod(c.value) >= 0);
        cl_max = std::max(cl_max, std::stod(c.value));
    }
    CHECK(cl_max > 1.0);
}

TEST_CASE("VCD signal groups: only the chosen ones are declared", "[timeline][programs]") {
    if (!std::filesystem::exists(kProgram)) FAIL("not built: " << kProgram);
    const Observed o = observe(timeline::parse_vcd_groups("barriers,dma"));
    std::istringstream in(o.vcd);
    const test::VcdDump d = test::read_vcd_strict(in);
    CHECK(d.var("gap8.cluster.event_unit.barriers"));
    CHECK(d.var("gap8.cluster.dma.ch0.busy"));
    CHECK(!d.var("gap8.cluster.cl0.state"));
    CHECK(!d.var("gap8.cluster.cl0.pc"));
    CHECK(!d.var("gap8.power.fc_soc_mW"));
    CHECK_THROWS_WITH(timeline::parse_vcd_groups("dma,bogus"),
                      Catch::Contains("unknown VCD signal group \"bogus\"") && Catch::Contains("barriers"));
}

TEST_CASE("Trace Event timeline of a known program: tracks, known spans, nested, counters numeric",
          "[timeline][programs]") {
    if (!std::filesystem::exists(kProgram)) FAIL("not built: " << kProgram);
    const Observed o = observe();
    const test::TeTrace t = test::read_trace_events_strict(o.json);
    // One track per core and per DMA channel, then the L3, the layers and the frames.
    CHECK(t.tracks.size() == 1 + 8 + 9 + 3);
    for (const char* track :
         {"fc", "cl0", "cl7", "dma ch0", "dma fc", "l3 (uDMA HyperBus)", "layers", "frames"})
        CHECK(std::any_of(t.tracks.begin(), t.tracks.end(),
                          [&](const auto& kv) { return kv.second == track; }));
    // The DMA transfer: one span on channel 0, 4096 bytes, into L1.
    const auto dma = t.on("dma ch0");
    REQUIRE(dma.size() == 1);
    CHECK(dma[0].name == "L2 -> L1");
    CHECK(dma[0].args.at("bytes") == 4096);
    CHECK(dma[0].dur_ps > 0);
    // The calls: rg_compute on core 0 (8 rounds) lasts longer than on core 1 (2 rounds), and rg_leaf's
    // calls (shorter than 1 µs) are not written.
    auto span_of = [&](const std::string& track, const std::string& name) {
        for (const test::TeSpan& s : t.on(track))
            if (s.name == name) return s;
        FAIL("no span " << name << " on " << track);
        return test::TeSpan{};
    };
    const test::TeSpan c0 = span_of("cl0", "rg_compute"), c1 = span_of("cl1", "rg_compute");
    CHECK(c0.dur_ps > 3 * c1.dur_ps);
    CHECK(c0.start_ps >= o.soc->cluster().domain().time_of_cycle(o.soc->cluster().start_cycle(0)));
    for (const test::TeSpan& s : t.spans)
        CHECK(s.name != "rg_leaf");
    // The main function's span on the FC holds the whole offload.
    const test::TeSpan fc_main = span_of("fc", "main");
    CHECK(fc_main.start_ps < c0.start_ps);
    CHECK(fc_main.end_ps() > c0.end_ps());
    // Power: one counter per 10 µs sample, both domains.
    REQUIRE(t.counters.count("power (mW)") == 1);
    const auto& power = t.counters.at("power (mW)");
    CHECK(power.size() == (o.result.time_ps + 9'999'999) / 10'000'000);
    for (const auto& [time, values] : power) {
        CHECK(values.count("fc_soc") == 1);
        CHECK(values.count("cluster") == 1);
    }
}

TEST_CASE("the VCD checker refuses what breaks the format's rules", "[timeline]") {
    const std::string head =
        "$timescale 1ps $end\n$scope module top $end\n$var wire 4 ! v $end\n"
        "$var wire 1 \" s $end\n$var real 64 # p $end\n$upscope $end\n$enddefinitions $end\n";
    auto check = [](const std::string& text) {
        std::istringstream in(text);
        return test::read_vcd_strict(in);
    };
    CHECK_NOTHROW(check(head + "#0\nb1010 !\n1\"\nr1.5 #\n#5\nb0 !\n"));
    CHECK_THROWS_WITH(check(head + "#0\nb1010 $\n"), Catch::Contains("used before it is declared"));
    CHECK_THROWS_WITH(check(head + "#5\n#5\n"), Catch::Contains("time must increase"));
    CHECK_THROWS_WITH(check(head + "#5\n#4\n"), Catch::Contains("time must increase"));
    CHECK_THROWS_WITH(check(head + "#0\nb10101 !\n"), Catch::Contains("5 bits for the 4-bit"));
    CHECK_THROWS_WITH(check(head + "#0\n1!\n"), Catch::Contains("a scalar value for the 4-bit"));
    CHECK_THROWS_WITH(check(head + "#0\nb1 #\n"), Catch::Contains("a non-real value"));
    CHECK_THROWS_WITH(check(head + "b1 !\n"), Catch::Contains("before the first time"));
    CHECK_THROWS_WITH(
        check("$scope module top $end\n$var wire 1 ! s $end\n$upscope $end\n$enddefinitions $end\n"),
        Catch::Contains("no $timescale"));
    CHECK_THROWS_WITH(
        check("$timescale 1ps $end\n$scope module top $end\n$var wire 1 ! s $end\n$enddefinitions $end\n"),
        Catch::Contains("inside a scope"));
    CHECK_THROWS_WITH(
        check("$timescale 1ps $end\n$scope module t $end\n$var wire 1 ! s $end\n$var wire 1 ! u $end\n"),
        Catch::Contains("declared twice"));
}

TEST_CASE("the Trace Event checker refuses spans that do not nest and fields of the wrong type",
          "[timeline]") {
    const std::string tracks = R"({"ph":"M","pid":1,"tid":1,"name":"thread_name","args":{"name":"a"}})";
    auto doc = [&](const std::string& events) { return "{\"traceEvents\":[" + tracks + events + "]}"; };
    CHECK_NOTHROW(test::read_trace_events_strict(doc(
        R"(,{"ph":"X","pid":1,"tid":1,"name":"p","ts":1.0,"dur":10.0},{"ph":"X","pid":1,"tid":1,"name":"c","ts":2.0,"dur":3.0})")));
    CHECK_THROWS_WITH(
        test::read_trace_events_strict(doc(
            R"(,{"ph":"X","pid":1,"tid":1,"name":"p","ts":1.0,"dur":5.0},{"ph":"X","pid":1,"tid":1,"name":"c","ts":2.0,"dur":5.0})")),
        Catch::Contains("without nesting"));
    CHECK_THROWS_WITH(
        test::read_trace_events_strict(doc(R"(,{"ph":"X","pid":1,"tid":2,"name":"p","ts":1.0,"dur":1.0})")),
        Catch::Contains("unnamed track"));
    CHECK_THROWS_WITH(test::read_trace_events_strict(
                          doc(R"(,{"ph":"C","pid":1,"tid":0,"name":"c","ts":1.0,"args":{"v":"x"}})")),
                      Catch::Contains("not a number"));
    CHECK_THROWS_WITH(
        test::read_trace_events_strict(doc(R"(,{"ph":"X","pid":1,"tid":1,"name":"p","ts":1.0})")),
        Catch::Contains("without ts or dur"));
    CHECK_THROWS_WITH(test::read_trace_events_strict("{\"traceEvents\":[" + tracks),
                      Catch::Contains("not JSON"));
}
