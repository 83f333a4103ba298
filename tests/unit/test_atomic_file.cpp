// AtomicFile: PATH appears whole or not at all; errors give the reason; the registry of open .partial
// files that a SIGINT/SIGTERM handler empties with unlink_open_partials().
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <memory>
#include <vector>

#include "sim/trace/atomic_file.h"
#include "sim/trace/power_trace.h"

using namespace gap8::trace;
namespace fs = std::filesystem;

namespace {

std::string temp_path(const std::string& name) {
    auto dir = fs::path(GAP8SIM_BINARY_DIR) / "tests" / "atomic_tmp";
    fs::create_directories(dir);
    fs::remove_all(dir / name);
    fs::remove(dir / (name + ".partial"));
    return (dir / name).string();
}

std::string text_of(const std::string& path) {
    std::ifstream f(path);
    return {std::istreambuf_iterator<char>(f), {}};
}

} // namespace

TEST_CASE("AtomicFile: PATH.partial while writing, PATH after commit", "[trace][atomic]") {
    std::string path = temp_path("a.txt");
    {
        AtomicFile f(path);
        f.write("hello\n");
        CHECK(fs::exists(path + ".partial"));
        CHECK_FALSE(fs::exists(path));
        f.commit();
    }
    CHECK(text_of(path) == "hello\n");
    CHECK_FALSE(fs::exists(path + ".partial"));
    std::string gone = temp_path("b.txt");
    {
        AtomicFile f(gone);
        f.write("half");
    } // destroyed without commit
    CHECK_FALSE(fs::exists(gone));
    CHECK_FALSE(fs::exists(gone + ".partial"));
}

TEST_CASE("AtomicFile: an unwritable path fails at open with the reason", "[trace][atomic]") {
    std::string path = temp_path("no_such_dir") + "/x.svg";
    CHECK_THROWS_WITH(AtomicFile(path),
                      path + ".partial: cannot open for writing: No such file or directory");
}

TEST_CASE("AtomicFile: a failed rename says why and leaves no .partial", "[trace][atomic]") {
    // PATH is a non-empty directory: rename(2) onto it fails.
    std::string path = temp_path("dir_target");
    fs::create_directories(fs::path(path) / "inside");
    AtomicFile f(path);
    f.write("data");
    try {
        f.commit();
        FAIL("commit succeeded");
    } catch (const TraceError& e) {
        CHECK_THAT(e.what(), Catch::StartsWith(path + ": cannot rename " + path + ".partial to it: "));
        CHECK_THAT(e.what(), Catch::Contains("directory")); // "Is a directory" / "Directory not empty"
    }
    CHECK_FALSE(fs::exists(path + ".partial"));
    CHECK(fs::is_directory(path));
}

TEST_CASE("AtomicFile: a write error gives the reason and removes the .partial", "[trace][atomic]") {
    if (!fs::exists("/dev/full")) return;
    // PATH.partial is a link to /dev/full: every write fails with ENOSPC (at the latest when flushed).
    std::string path = temp_path("full.rld");
    fs::create_symlink("/dev/full", path + ".partial");
    AtomicFile f(path);
    try {
        for (int i = 0; i < 100; ++i) // more than the stdio buffer
            f.write(std::string(4096, 'x'));
        f.commit();
        FAIL("no write error");
    } catch (const TraceError& e) {
        CHECK_THAT(e.what(), Catch::StartsWith(path + ": write error"));
        CHECK_THAT(e.what(), Catch::EndsWith(": No space left on device"));
    }
    CHECK_FALSE(fs::exists(fs::symlink_status(path + ".partial")));
    CHECK_FALSE(fs::exists(path));
}

TEST_CASE("AtomicFile::unlink_open_partials removes every open .partial (for a signal handler)",
          "[trace][atomic]") {
    std::string a = temp_path("sig_a.rld"), b = temp_path("sig_b.csv"), done = temp_path("sig_done.svg");
    {
        AtomicFile committed(done);
        committed.write("<svg/>");
        committed.commit();
    }
    AtomicFile fa(a), fb(b);
    fa.write("a");
    fb.write("b");
    REQUIRE(fs::exists(a + ".partial"));
    REQUIRE(fs::exists(b + ".partial"));
    AtomicFile::unlink_open_partials();
    CHECK_FALSE(fs::exists(a + ".partial"));
    CHECK_FALSE(fs::exists(b + ".partial"));
    CHECK(fs::exists(done)); // a committed file is not touched
    CHECK_FALSE(fs::exists(a));
    CHECK_FALSE(fs::exists(b));
}

TEST_CASE("AtomicFile registry: slots are released, and a full registry is an error", "[trace][atomic]") {
    std::string base = temp_path("many");
    for (int i = 0; i < 3 * AtomicFile::kMaxOpen; ++i) { // open and close many more than the slots
        AtomicFile f(base + std::to_string(i % 4));
        if (i % 2) f.commit();
    }
    std::vector<std::unique_ptr<AtomicFile>> open;
    for (int i = 0; i < AtomicFile::kMaxOpen; ++i)
        open.push_back(std::make_unique<AtomicFile>(temp_path("slot" + std::to_string(i))));
    CHECK_THROWS_WITH(AtomicFile(temp_path("one_too_many")),
                      Catch::Contains("too many output files open at once"));
    CHECK_FALSE(fs::exists(temp_path("one_too_many") + ".partial"));
    open.pop_back();
    CHECK_NOTHROW(AtomicFile(temp_path("fits_again")));
}
