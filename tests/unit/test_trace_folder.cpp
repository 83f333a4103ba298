// A run's trace folder: the set published all at once (StagedFiles), an older set kept whole after an
// error, one writer at a time (FolderLock), the checks before a run (preflight_run_traces), the power
// model's current bound, the sampler's limit.
#include <catch2/catch.hpp>

#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "sim/power/power_config.h"
#include "sim/power/power_peak.h"
#include "sim/trace/atomic_file.h"
#include "sim/trace/folder_lock.h"
#include "sim/trace/power_trace.h"
#include "sim/trace/staged_files.h"
#include "sim/tracing/run_traces.h"
#include "sim/tracing/trace_preflight.h"
#include "tests/support/power_series_fixture.h"

using namespace gap8;
using namespace gap8::trace;
namespace fs = std::filesystem;

namespace {

std::string out_dir(const std::string& name) {
    fs::path dir = fs::path(GAP8SIM_BINARY_DIR) / "tests" / "trace_folder_tmp" / name;
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir.string();
}

std::string text_of(const std::string& path) {
    std::ifstream f(path);
    return {std::istreambuf_iterator<char>(f), {}};
}

std::vector<std::string> names_in(const std::string& dir) {
    std::vector<std::string> out;
    for (const auto& e : fs::directory_iterator(dir))
        out.push_back(e.path().filename().string());
    std::sort(out.begin(), out.end());
    return out;
}

} // namespace

TEST_CASE("StagedFiles: nothing shows under the final names before publish", "[trace][staged]") {
    std::string dir = out_dir("staged");
    {
        StagedFiles set;
        for (const char* name : {"a.csv", "b.svg"}) {
            AtomicFile f(set.stage(dir + "/" + name));
            f.write(name);
            f.commit();
        }
        CHECK_FALSE(fs::exists(dir + "/a.csv"));
        CHECK_FALSE(fs::exists(dir + "/b.svg"));
        CHECK(names_in(dir).size() == 2); // the two staged files
        set.publish();
    }
    CHECK(names_in(dir) == std::vector<std::string>{"a.csv", "b.svg"});
    CHECK(text_of(dir + "/b.svg") == "b.svg");
    {
        StagedFiles unpublished;
        AtomicFile f(unpublished.stage(dir + "/a.csv"));
        f.write("new");
        f.commit();
    } // destroyed: the staged file is removed, the published set untouched
    CHECK(names_in(dir) == std::vector<std::string>{"a.csv", "b.svg"});
    CHECK(text_of(dir + "/a.csv") == "a.csv");
}

TEST_CASE("run trace files: a failed second set leaves the first whole", "[trace][staged]") {
    std::string dir = out_dir("older_set");
    PowerSeries s = gap8::test::nine_layer_series(1000, 500);
    write_run_traces(dir, s, "{\"run\": 1}\n", "");
    const std::string rld = text_of(dir + "/power.rld");
    // The second run's report.json cannot be written (a directory of that name appears): before, the
    // files it had renamed over the first run's were removed, leaving neither run's set.
    fs::remove(dir + "/report.json");
    fs::create_directories(dir + "/report.json/x");
    PowerSeries s2 = gap8::test::nine_layer_series(1000, 700);
    CHECK_THROWS_WITH(write_run_traces(dir, s2, "{\"run\": 2}\n", ""),
                      dir + "/report.json: cannot write it: Is a directory");
    CHECK(names_in(dir) ==
          std::vector<std::string>{"power.csv", "power.rld", "power.svg", "power_tidy.csv", "report.json"});
    CHECK(text_of(dir + "/power.rld") == rld); // the first run's, not the second's
}

TEST_CASE("StagedFiles: a signal handler's cleanup removes the staged files", "[trace][staged]") {
    std::string dir = out_dir("staged_signal");
    StagedFiles set;
    const std::string staged = set.stage(dir + "/power.rld");
    CHECK(fs::exists(staged));
    AtomicFile::unlink_open_partials();
    CHECK(names_in(dir).empty());
}

TEST_CASE("StagedFiles: a device among the set is written in place", "[trace][staged]") {
    if (!fs::exists("/dev/null")) return;
    std::string dir = out_dir("staged_device");
    fs::create_symlink("/dev/null", dir + "/power.svg");
    StagedFiles set;
    CHECK(set.stage(dir + "/power.svg") == dir + "/power.svg");
    set.publish();
    CHECK(fs::is_symlink(dir + "/power.svg"));
    CHECK(fs::is_character_file(dir + "/power.svg"));
}

TEST_CASE("FolderLock: a second process is refused while the first holds the folder", "[trace][lock]") {
    std::string dir = out_dir("lock");
    {
        FolderLock lock(dir);
        // flock(2) locks are per open file: another process (a fork) sees the lock, as a second run would.
        const pid_t child = fork();
        if (child == 0) {
            try {
                FolderLock other(dir);
                _exit(1);
            } catch (const TraceError& e) {
                _exit(std::string(e.what()) ==
                              dir + ": another gap8sim run is writing to this folder; wait for "
                                    "it to end or choose another folder"
                          ? 0
                          : 2);
            }
        }
        int status = 0;
        REQUIRE(waitpid(child, &status, 0) == child);
        CHECK(WIFEXITED(status));
        CHECK(WEXITSTATUS(status) == 0);
    }
    CHECK_NOTHROW(FolderLock(dir)); // released with the first
    CHECK_THROWS_WITH(FolderLock(dir + "/none"),
                      dir + "/none: cannot open the folder: No such file or directory");
}

TEST_CASE("preflight: the logger's range, the memory, the folder, in that order", "[trace][preflight]") {
    std::string dir = out_dir("preflight");
    TracePreflightInputs in;
    in.dir = dir + "/new/sub";
    in.sample_rate_Hz = 64000;
    in.min_simulated_s = 1;
    in.fc_peak_A = 0.1;
    in.cl_peak_A = 0.2;
    in.memory_budget_bytes = 64000 * kRunTraceMemoryBytesPerSample; // exactly one second of samples
    {
        TracePreflight ok = preflight_run_traces(in);
        CHECK(ok.max_samples == 64000);
        CHECK(fs::is_directory(in.dir));
        CHECK(names_in(in.dir).empty()); // the probe is gone
    }
    TracePreflightInputs hot = in;
    hot.dir = dir + "/hot";
    hot.cl_peak_A = 9.6;
    CHECK_THROWS_WITH(preflight_run_traces(hot),
                      Catch::StartsWith("the cluster domain can draw up to 9.6 A at this operating point") &&
                          Catch::Contains("beyond the logger's high range (|I| < 2.147 A)") &&
                          Catch::Contains("lower power.calibration.dynamic_scale"));
    CHECK_FALSE(fs::exists(hot.dir)); // refused before the folder is made
    TracePreflightInputs big = in;
    big.dir = dir + "/big";
    big.min_simulated_s = 1.01;
    CHECK_THROWS_WITH(
        preflight_run_traces(big),
        Catch::StartsWith("the run lasts at least 1.01 s simulated, 6.46e+04 samples at 64000 Sps") &&
            Catch::Contains("lower --sample-rate or --frames"));
    CHECK_FALSE(fs::exists(big.dir));
    TracePreflightInputs file = in;
    file.dir = dir + "/plain";
    std::ofstream(file.dir) << "x";
    CHECK_THROWS_WITH(preflight_run_traces(file), "cannot create the folder: Not a directory");
}

TEST_CASE("preflight: a full filesystem fails at the probe", "[trace][preflight]") {
    if (!fs::exists("/dev/full")) return;
    // The probe is written through AtomicFile: a device in its place stands for a full disk.
    std::string dir = out_dir("preflight_full");
    fs::create_symlink("/dev/full", dir + "/.gap8sim-probe");
    TracePreflightInputs in;
    in.dir = dir;
    in.sample_rate_Hz = 1000;
    in.memory_budget_bytes = uint64_t(1) << 30;
    CHECK_THROWS_WITH(preflight_run_traces(in),
                      dir + "/.gap8sim-probe: write error: No space left on device");
}

TEST_CASE("peak power bound: above the calibration point, and scaled by dynamic_scale", "[power][peak]") {
    power::PowerParams p = power::default_power_params();
    const power::PeakPoint pt{.fc_mhz = 50, .cl_mhz = 100, .fc_vdd_v = 1.0, .cl_vdd_v = 1.0};
    const power::PeakPower base = power::peak_power_bound(p, pt);
    // The calibration point draws 34 mW in all: the bound is above it and far below the logger's 2.147 A.
    CHECK(base.fc_W + base.cl_W > 0.034);
    CHECK(base.cl_W / pt.cl_vdd_v < 0.5);
    p.dynamic_scale *= 1000 / 2.2965; // -p power.calibration.dynamic_scale=1000
    const power::PeakPower hot = power::peak_power_bound(p, pt);
    CHECK(hot.cl_W / pt.cl_vdd_v > kLoggerHighRangeLimit_A);
}
