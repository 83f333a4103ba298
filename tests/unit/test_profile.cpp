// The profile (sim/profile/): on whole programs, every core's cycles, instructions and stall cycles by cause
// per function add up to the core's registry counters, each function's instructions are the ones an
// independent attribution (the ELF's describe(), per traced pc) gives it, the folded stacks parse and add
// up to the same cycles, and the runner's four code regions are a view of it.
#include <catch2/catch.hpp>

#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "platform/gap8/elf_code_regions.h"
#include "platform/gap8/soc.h"
#include "sim/profile/profile.h"
#include "sim/profile/profile_report.h"
#include "sim/tracing/fanout_tracer.h"
#include "tests/support/test_machine.h"

using namespace gap8;

namespace {

const std::string kMatmul = std::string(GAP8SIM_BINARY_DIR) + "/examples/matmul.elf";
const std::string kRegionsProgram = std::string(GAP8SIM_BINARY_DIR) + "/tests/programs/code_regions.elf";

/// Instructions per function name, from ElfImage::describe() ("name+0x10" -> "name"): not the profile's
/// table, so that an attribution to the wrong function shows.
class DescribeCounter : public InsnTracer {
  public:
    explicit DescribeCounter(const loader::ElfImage& image) : image_(image) {}
    void on_insn(const Hart&, uint64_t, uint32_t pc, const Decoded&) override {
        std::string s = image_.describe(pc);
        if (auto plus = s.find('+'); plus != std::string::npos) s.resize(plus);
        ++counts[s.empty() ? "?" : s];
    }
    std::map<std::string, uint64_t> counts;

  private:
    const loader::ElfImage& image_;
};

std::string text_of(const std::function<void(std::FILE*)>& write) {
    char* buf = nullptr;
    size_t size = 0;
    std::FILE* f = open_memstream(&buf, &size);
    write(f);
    std::fclose(f);
    std::string s(buf, size);
    std::free(buf);
    return s;
}

std::vector<std::string> split(const std::string& line, char sep) {
    std::vector<std::string> v;
    std::stringstream ss(line);
    for (std::string cell; std::getline(ss, cell, sep);)
        v.push_back(cell);
    return v;
}

std::string core_prefix(const std::string& name) {
    return name == "fc" ? "fc" : "cluster/core" + name.substr(2); // "cl3" -> cluster/core3
}

struct Traced {
    std::unique_ptr<Gap8Soc> soc;
    std::unique_ptr<profile::Profile> profile;
    std::vector<std::unique_ptr<DescribeCounter>> counters;
    std::vector<std::unique_ptr<FanoutTracer>> fanouts;
    RunResult result;
};

Traced run_profiled(const loader::ElfImage& image, std::shared_ptr<const CodeRegions> regions = nullptr) {
    Traced t;
    t.soc = std::make_unique<Gap8Soc>(test::default_params(), nullptr);
    if (regions) t.soc->set_code_regions(regions);
    t.soc->load(image);
    t.profile = std::make_unique<profile::Profile>(*t.soc, image);
    std::vector<Ri5cyCore*> cores = {&t.soc->fc()};
    for (uint32_t i = 0; i < t.soc->cluster().cores(); ++i)
        cores.push_back(&t.soc->cluster().core(i));
    for (std::size_t i = 0; i < cores.size(); ++i) {
        t.counters.push_back(std::make_unique<DescribeCounter>(image));
        t.fanouts.push_back(std::make_unique<FanoutTracer>());
        t.fanouts.back()->add(t.profile->cores()[i].get());
        t.fanouts.back()->add(t.counters.back().get());
        cores[i]->set_tracer(t.fanouts.back().get());
    }
    t.result = t.soc->run(UINT64_MAX);
    return t;
}

} // namespace

TEST_CASE("profile of the matmul example: per function, every column adds up to the core's counters",
          "[profile][programs]") {
    if (!std::filesystem::exists(kMatmul)) FAIL("not built: " << kMatmul);
    const loader::ElfImage image = loader::read_elf(kMatmul);
    Traced t = run_profiled(image);
    REQUIRE(t.result.end == RunResult::End::Exited);
    const ActivityRegistry& reg = t.soc->activity();
    const TimePs end = t.result.time_ps;
    const std::string table = text_of([&](std::FILE* f) { profile::write_table(f, *t.profile, end); });
    const std::vector<std::string> lines = split(table, '\n');
    REQUIRE(lines.at(0) == profile::table_header());
    const std::vector<std::string> header = split(lines[0], '\t');

    // Sums of every column per core, and instructions per (core, function).
    std::map<std::string, std::map<std::string, uint64_t>> sums;
    std::map<std::string, std::map<std::string, uint64_t>> insns;
    for (std::size_t i = 1; i < lines.size(); ++i) {
        const std::vector<std::string> row = split(lines[i], '\t');
        REQUIRE(row.size() == header.size());
        CHECK(row[0] == "all");
        CHECK(row[2] == "function");
        uint64_t causes = 0;
        for (std::size_t c = 4; c < row.size(); ++c) {
            sums[row[1]][header[c]] += std::stoull(row[c]);
            if (c >= 6) causes += std::stoull(row[c]);
        }
        CHECK(causes == std::stoull(row[4])); // a row's causes are its cycles
        insns[row[1]][row[3]] += std::stoull(row[5]);
    }
    REQUIRE(sums.count("fc") == 1);
    REQUIRE(sums.count("cl7") == 1);
    for (std::size_t core = 0; core < t.profile->cores().size(); ++core) {
        const std::string name = t.profile->cores()[core]->name();
        const std::string p = core_prefix(name);
        INFO(name);
        auto& s = sums[name];
        CHECK(s["cycles"] == reg.value(p + "/cycles", end));
        CHECK(s["running"] == reg.value(p + "/state/running", end));
        CHECK(s["sleep"] == reg.value(p + "/state/asleep", end));
        CHECK(s["cycles"] - s["running"] - s["sleep"] == reg.value(p + "/state/stalled", end));
        for (const char* cause : {"load_use", "branch_taken", "jump", "jalr_dependency", "mul_div",
                                  "csr_system", "trap_entry", "unaligned_target", "icache_miss", "elw_extra"})
            CHECK(s[cause] == reg.value(p + "/stall/" + cause, end));
        const Ri5cyCore& c = core == 0 ? t.soc->fc() : t.soc->cluster().core(uint32_t(core - 1));
        CHECK(s["instructions"] == c.hart().stats.instructions());
        // Every function's instructions are the independent count's.
        std::map<std::string, uint64_t> want = t.counters[core]->counts;
        std::map<std::string, uint64_t> got;
        for (const auto& [fn, n] : insns[name])
            if (n) got[fn] = n;
        CHECK(got == want);
    }
    // The cluster cores run the kernels, the FC never does.
    CHECK(insns["cl0"]["mm_2rows_usp"] > 0);
    CHECK(insns["fc"].count("mm_2rows_usp") == 0);

    // The folded stacks: "core;outer;...;inner N", each core's lines adding up to its cycles.
    const std::string folded = text_of([&](std::FILE* f) { profile::write_folded(f, *t.profile, end); });
    std::map<std::string, uint64_t> folded_sum;
    bool main_under_start = false;
    for (const std::string& line : split(folded, '\n')) {
        const auto space = line.rfind(' ');
        REQUIRE(space != std::string::npos);
        const std::vector<std::string> frames = split(line.substr(0, space), ';');
        REQUIRE(frames.size() >= 2);
        for (const std::string& f : frames)
            CHECK(!f.empty());
        folded_sum[frames[0]] += std::stoull(line.substr(space + 1));
        if (frames[0] == "fc" && frames.size() >= 3 && frames[1] == "_start" && frames[2] == "main")
            main_under_start = true;
    }
    CHECK(main_under_start);
    for (const auto& [core, s] : sums)
        CHECK(folded_sum[core] == s.at("cycles"));

    const std::vector<profile::TopFunction> top = profile::top_functions(*t.profile, end, 3);
    REQUIRE(top.size() == 3);
    CHECK(top[0].cycles >= top[1].cycles);
    CHECK(top[1].cycles >= top[2].cycles);
}

TEST_CASE("profile: code regions are a view of it (each region's functions' cycles are its counter)",
          "[profile][regions][programs]") {
    if (!std::filesystem::exists(kRegionsProgram)) FAIL("not built: " << kRegionsProgram);
    const loader::ElfImage image = loader::read_elf(kRegionsProgram);
    const std::vector<CodeRegionSpec> specs = {{"compute", {"rg_compute", "rg_leaf"}},
                                               {"wait", {"gap8_cl_team_barrier", "gap8_dma_wait"}},
                                               {"dma", {"gap8_dma_l2_to_l1"}}};
    Traced t = run_profiled(image, std::make_shared<CodeRegions>(code_regions_from_elf(image, specs)));
    REQUIRE(t.result.end == RunResult::End::Exited);
    t.profile->set_layers({}, specs);
    const std::vector<std::string>& regions = t.profile->region_names();
    REQUIRE(regions == std::vector<std::string>{"other", "compute", "wait", "dma"});
    for (std::size_t core = 0; core < t.profile->cores().size(); ++core) {
        const std::string name = t.profile->cores()[core]->name();
        INFO(name);
        const std::vector<profile::Cost> costs = t.profile->cores()[core]->by_function(t.result.time_ps);
        std::vector<uint64_t> view(regions.size(), 0);
        for (std::size_t f = 0; f < costs.size(); ++f)
            view[t.profile->function_regions()[f]] += costs[f].total_cycles();
        for (std::size_t r = 0; r < regions.size(); ++r)
            CHECK(view[r] ==
                  t.soc->activity().value(core_prefix(name) + "/region/" + regions[r], t.result.time_ps));
    }
}

TEST_CASE("profile: function table lookups, aliases and gaps", "[profile]") {
    const profile::FunctionTable t({{"b", 0x200, 0x280}, {"a", 0x100, 0x180}, {"a_alias", 0x100, 0x120}});
    REQUIRE(t.size() == 3);
    CHECK(t.name(t.index_of(0x100)) == "a");
    CHECK(t.name(t.index_of(0x17e)) == "a");
    CHECK(t.index_of(0x180) == profile::FunctionTable::kUnknown);
    CHECK(t.name(t.index_of(0x27e)) == "b");
    CHECK(t.name(t.index_of(0x100)) == "a"); // after a hit elsewhere
    CHECK(t.index_of(0x0) == profile::FunctionTable::kUnknown);
    CHECK(t.index_of(0xfffffffe) == profile::FunctionTable::kUnknown);
}
