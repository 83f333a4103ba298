// AtomicFile: PATH appears whole or not at all; its temporary is a fresh name of its own (never an
// existing file or symlink, never another writer's); a device or FIFO is written in place; errors give
// the reason; the registry of open temporaries that a SIGINT/SIGTERM handler empties.
#include <catch2/catch.hpp>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <memory>
#include <thread>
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

/// The temporaries of `path` that exist: PATH.XXXXXX.partial.
std::vector<std::string> partials_of(const std::string& path) {
    std::vector<std::string> out;
    const fs::path p(path);
    const std::string prefix = p.filename().string() + ".";
    for (const auto& e : fs::directory_iterator(p.parent_path())) {
        const std::string name = e.path().filename().string();
        if (name.starts_with(prefix) && name.ends_with(".partial") && name.size() == prefix.size() + 14)
            out.push_back(e.path().string());
    }
    return out;
}

} // namespace

TEST_CASE("AtomicFile: a fresh PATH.XXXXXX.partial while writing, PATH after commit", "[trace][atomic]") {
    std::string path = temp_path("a.txt");
    {
        AtomicFile f(path);
        f.write("hello\n");
        CHECK(fs::exists(f.partial_path()));
        CHECK(f.partial_path().starts_with(path + "."));
        CHECK(f.partial_path().ends_with(".partial"));
        CHECK(partials_of(path).size() == 1);
        CHECK_FALSE(fs::exists(path));
        CHECK_FALSE(f.in_place());
        f.commit();
    }
    CHECK(text_of(path) == "hello\n");
    CHECK(partials_of(path).empty());
    std::string gone = temp_path("b.txt");
    {
        AtomicFile f(gone);
        f.write("half");
    } // destroyed without commit
    CHECK_FALSE(fs::exists(gone));
    CHECK(partials_of(gone).empty());
}

TEST_CASE("AtomicFile: an unwritable path fails at open with the reason", "[trace][atomic]") {
    std::string path = temp_path("no_such_dir") + "/x.svg";
    CHECK_THROWS_WITH(AtomicFile(path), path + ": cannot open for writing: No such file or directory");
}

TEST_CASE("AtomicFile: a directory at PATH fails at open and stays", "[trace][atomic]") {
    std::string path = temp_path("dir_target");
    fs::create_directories(fs::path(path) / "inside");
    CHECK_THROWS_WITH(AtomicFile(path), path + ": cannot open for writing: Is a directory");
    CHECK(fs::is_directory(fs::path(path) / "inside"));
}

TEST_CASE("AtomicFile: two writers of one PATH never share a temporary", "[trace][atomic]") {
    // Before, both wrote PATH.partial (fopen "wb": the second truncated the first one's inode) and the
    // first commit renamed a mix of the two.
    std::string path = temp_path("two_writers.csv");
    AtomicFile a(path), b(path);
    CHECK(a.partial_path() != b.partial_path());
    a.write(std::string(10000, 'a'));
    b.write(std::string(20000, 'b'));
    a.commit();
    CHECK(text_of(path) == std::string(10000, 'a'));
    b.commit();
    CHECK(text_of(path) == std::string(20000, 'b'));
    CHECK(partials_of(path).empty());
}

TEST_CASE("AtomicFile: a planted PATH.partial symlink is not followed", "[trace][atomic]") {
    std::string path = temp_path("planted.svg"), victim = temp_path("victim.txt");
    std::ofstream(victim) << "keep me\n";
    fs::create_symlink(victim, path + ".partial");
    {
        AtomicFile f(path);
        f.write("<svg/>");
        f.commit();
    }
    CHECK(text_of(victim) == "keep me\n");
    CHECK(fs::is_symlink(path + ".partial")); // not ours: left as it was
    CHECK(text_of(path) == "<svg/>");
    fs::remove(path + ".partial");
}

TEST_CASE("AtomicFile: a device is written in place, never replaced", "[trace][atomic]") {
    if (!fs::exists("/dev/null")) return;
    // Through a symlink, so that a test run as root cannot replace /dev/null itself by mistake.
    std::string path = temp_path("null.svg");
    fs::create_symlink("/dev/null", path);
    {
        AtomicFile f(path);
        CHECK(f.in_place());
        f.write("<svg/>");
        f.commit();
    }
    CHECK(fs::is_symlink(path));
    CHECK(fs::is_character_file(path));
    CHECK(partials_of(path).empty());
}

TEST_CASE("AtomicFile: a full device reports the write error", "[trace][atomic]") {
    if (!fs::exists("/dev/full")) return;
    // Before, /dev/full was replaced by a regular file (a rename over it) and never said it was full.
    std::string path = temp_path("full.rld");
    fs::create_symlink("/dev/full", path);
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
    CHECK(fs::is_character_file(path));
    CHECK(partials_of(path).empty());
}

TEST_CASE("AtomicFile: a FIFO is written in place", "[trace][atomic]") {
    std::string path = temp_path("pipe.csv");
    REQUIRE(::mkfifo(path.c_str(), 0600) == 0);
    std::string got;
    std::thread reader([&] { got = text_of(path); });
    {
        AtomicFile f(path);
        CHECK(f.in_place());
        f.write("t,v\n");
        f.commit();
    }
    reader.join();
    CHECK(got == "t,v\n");
    CHECK(fs::is_fifo(path));
}

TEST_CASE("AtomicFile: flush reports a full device before the end", "[trace][atomic]") {
    if (!fs::exists("/dev/full")) return;
    std::string path = temp_path("probe_full");
    fs::create_symlink("/dev/full", path);
    AtomicFile f(path);
    f.write("x");
    CHECK_THROWS_WITH(f.flush(), path + ": write error: No space left on device");
}

TEST_CASE("AtomicFile::unlink_open_partials removes every open temporary (for a signal handler)",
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
    REQUIRE(fs::exists(fa.partial_path()));
    REQUIRE(fs::exists(fb.partial_path()));
    AtomicFile::unlink_open_partials();
    CHECK_FALSE(fs::exists(fa.partial_path()));
    CHECK_FALSE(fs::exists(fb.partial_path()));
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
    CHECK(partials_of(temp_path("one_too_many")).empty());
    open.pop_back();
    CHECK_NOTHROW(AtomicFile(temp_path("fits_again")));
}
