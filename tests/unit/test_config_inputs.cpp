// Bad configuration inputs (issue 10): files that are not files, several YAML documents, deep nesting,
// checks across keys that blame the key the user changed, memory sizes within what GAP8 parts have,
// and the README's table of keys row by row.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <unistd.h>

#include <fmt/format.h>

#include "platform/gap8/default_config.h"
#include "platform/gap8/load_params.h"
#include "platform/gap8/param_decls.h"
#include "sim/config/config.h"

using Catch::Matchers::Contains;
using Catch::Matchers::StartsWith;
using gap8::config::Config;
using gap8::config::ConfigError;

namespace {

template <typename F>
std::string error_of(F&& f) {
    try {
        f();
    } catch (const ConfigError& e) {
        return e.what();
    }
    FAIL("no ConfigError thrown");
    return {};
}

/// A scratch directory, removed at the end of the test.
struct TempDir {
    std::filesystem::path path;
    TempDir() : path(std::filesystem::temp_directory_path() / ("gap8sim_cfg_" + std::to_string(::getpid()))) {
        std::filesystem::create_directories(path);
    }
    ~TempDir() { std::filesystem::remove_all(path); }
    std::string file(const std::string& name, const std::string& text) const {
        std::ofstream(path / name, std::ios::binary) << text;
        return (path / name).string();
    }
};

bool unchanged(const Config& cfg) { return cfg.dump_yaml() == gap8::default_config().dump_yaml(); }

} // namespace

TEST_CASE("a --config file that is a directory, missing, unreadable or endless is an error", "[config]") {
    const TempDir dir;
    Config cfg = gap8::default_config();
    const std::string d = dir.path.string();
    CHECK(error_of([&] { cfg.overlay_file(d); }) == d + ": cannot read: is a directory");
    CHECK(error_of([&] { cfg.overlay_file(d + "/none.yaml"); }) ==
          d + "/none.yaml: cannot open: No such file or directory");
    CHECK(error_of([&] { cfg.overlay_file(""); }) == "\"\": cannot open: No such file or directory");
    CHECK(error_of([&] { cfg.overlay_file("/dev/zero"); }) ==
          "/dev/zero: larger than 1024 KiB, more than a configuration file can be");
    CHECK(error_of([&] { Config::load_file(d, gap8::schema()); }) == d + ": cannot read: is a directory");
    if (::geteuid() != 0) { // root reads any file
        const std::string locked = dir.file("locked.yaml", "fc: {core_id: 1}\n");
        std::filesystem::permissions(locked, std::filesystem::perms::none);
        CHECK(error_of([&] { cfg.overlay_file(locked); }) == locked + ": cannot open: Permission denied");
    }
    CHECK(unchanged(cfg));
}

TEST_CASE("a configuration is one YAML document", "[config]") {
    Config cfg = gap8::default_config();
    SECTION("an overlay with a second document after ---") {
        CHECK(error_of([&] { cfg.overlay("fc:\n  core_id: 1\n---\nfc:\n  core_id: 2\n", "my.yaml"); }) ==
              "my.yaml:3: a second YAML document starts here; a configuration is one document (remove the "
              "\"---\" or \"...\" line and what follows, or merge the documents)");
    }
    SECTION("an empty second document, or one after ...") {
        CHECK_THAT(error_of([&] { cfg.overlay("fc: {core_id: 1}\n---\n", "my.yaml"); }),
                   StartsWith("my.yaml:2: a second YAML document"));
        CHECK_THAT(error_of([&] { cfg.overlay("fc: {core_id: 1}\n...\nfc: {core_id: 2}\n", "my.yaml"); }),
                   StartsWith("my.yaml:3: a second YAML document"));
    }
    SECTION("a second document that is not even valid YAML is still a second document") {
        CHECK_THAT(error_of([&] { cfg.overlay("fc: {core_id: 1}\n---\n[[[\n", "my.yaml"); }),
                   StartsWith("my.yaml:2: a second YAML document"));
    }
    SECTION("one document with its markers is fine") {
        cfg.overlay("%YAML 1.2\n---\nfc: {core_id: 3}\n...\n", "my.yaml");
        CHECK(cfg.get_uint("fc.core_id") == 3);
    }
    SECTION("the full configuration (Config::parse) and -p values too") {
        const std::string yaml = gap8::default_config().dump_yaml();
        CHECK_THAT(error_of([&] { Config::parse(yaml + "---\n" + yaml, "full.yaml", gap8::schema()); }),
                   Contains("a second YAML document starts here"));
        CHECK_THAT(
            error_of([&] { cfg.apply_override("fc.core_id=1\n---\n2"); }),
            StartsWith("-p fc.core_id: cannot parse value \"1\\x0A---\\x0A2\": a second YAML document"));
    }
    CHECK(cfg.get_uint("fc.core_id") <= 3);
}

TEST_CASE("deep YAML nesting is an error that says so, never a crash", "[config]") {
    Config cfg = gap8::default_config();
    const std::string flow = "\n\nfc:\n  core_id: " + std::string(100000, '[') + "\n";
    CHECK_THAT(error_of([&] { cfg.overlay(flow, "deep.yaml"); }),
               StartsWith("deep.yaml:4: YAML nested too deeply"));
    std::string maps;
    for (int i = 0; i < 5000; ++i)
        maps += "{a: ";
    CHECK_THAT(error_of([&] { cfg.overlay(maps, "deep.yaml"); }),
               StartsWith("deep.yaml:1: YAML nested too deeply"));
    std::string block;
    for (int i = 0; i < 5000; ++i)
        block += std::string(i, ' ') + "k:\n";
    CHECK_THAT(error_of([&] { cfg.overlay(block, "deep.yaml"); }), Contains("YAML nested too deeply"));
    std::string seq;
    for (int i = 0; i < 5000; ++i)
        seq += std::string(2 * i, ' ') + "-\n";
    CHECK_THAT(error_of([&] { cfg.overlay(seq, "deep.yaml"); }), Contains("YAML nested too deeply"));
    CHECK_THAT(error_of([&] { cfg.apply_override("fc.core_id=" + std::string(10000, '[')); }),
               Contains("-p fc.core_id: cannot parse value \"[[[[") &&
                   Contains("...\": YAML nested too deeply"));
    CHECK(unchanged(cfg));
}

TEST_CASE("an icache that cannot hold one set blames the key that was changed", "[config]") {
    Config cfg = gap8::default_config();
    const auto load_error = [&] { return error_of([&] { gap8::load_params(cfg); }); };
    SECTION("a longer line") {
        cfg.apply_override("fc.icache.line_bytes=1024");
        const std::string msg = load_error();
        CHECK_THAT(msg,
                   StartsWith("-p fc.icache.line_bytes: one set, fc.icache.ways x fc.icache.line_bytes = 4 x "
                              "1024 = 4096 bytes, does not fit in fc.icache.size_bytes = 1024 ("));
        CHECK_THAT(msg, Contains("fc.icache.size_bytes at <built-in configs/gap8.yaml>:"));
        CHECK_THAT(msg, Contains("fc.icache.ways at <built-in configs/gap8.yaml>:"));
    }
    SECTION("a longer line, from a file") {
        cfg.overlay("fc:\n  icache:\n    line_bytes: 512\n", "my.yaml");
        CHECK_THAT(load_error(), StartsWith("my.yaml:3: fc.icache.line_bytes: one set, fc.icache.ways x "
                                            "fc.icache.line_bytes = 4 x 512 = 2048 bytes"));
    }
    SECTION("a smaller size") {
        cfg.apply_override("cluster.icache.size_bytes=32");
        CHECK_THAT(load_error(), StartsWith("-p cluster.icache.size_bytes: one set"));
    }
    SECTION("a changed size is blamed before a changed line") {
        cfg.apply_override("fc.icache.line_bytes=64");
        cfg.apply_override("fc.icache.size_bytes=128");
        CHECK_THAT(load_error(), StartsWith("-p fc.icache.size_bytes: one set"));
    }
}

TEST_CASE("memory sizes are within what GAP8 parts and the address map allow", "[config]") {
    struct Bound {
        const char* key;
        uint64_t min, max;
        const char* range;
    };
    for (const Bound& b : {Bound{"memory.rom.size_bytes", 0x400, 0x100000, "[0x400, 0x100000]"},
                           Bound{"memory.fc_tcdm.size_bytes", 0x400, 0x10000, "[0x400, 0x10000]"},
                           Bound{"memory.l2.size_bytes", 0x1000, 0x400000, "[0x1000, 0x400000]"},
                           Bound{"cluster.tcdm.size_bytes", 0x400, 0x100000, "[0x400, 0x100000]"}}) {
        INFO(b.key);
        Config cfg = gap8::default_config();
        const std::string key = b.key;
        CHECK(error_of([&] { cfg.apply_override(fmt::format("{}={}", key, b.max + 1)); }) ==
              fmt::format("-p {}: 0x{:X} is out of range {}", key, b.max + 1, b.range));
        CHECK(error_of([&] { cfg.apply_override(fmt::format("{}={}", key, b.min - 1)); }) ==
              fmt::format("-p {}: 0x{:X} is out of range {}", key, b.min - 1, b.range));
        // The 256 MiB L2 of issue 10 (4.4 GB of host memory) is refused for every memory.
        CHECK_THROWS_AS(cfg.apply_override(key + "=0x10000000"), ConfigError);
        cfg.apply_override(fmt::format("{}={}", key, b.max));
        CHECK(cfg.get_uint(key) == b.max);
    }
}

TEST_CASE("configs/README.md's table has one row per key, six cells each, short meanings", "[config]") {
    // Each row is made from one declaration only: no cell of one row carries another key's text.
    std::istringstream table(gap8::keys_markdown(gap8::default_config()));
    std::vector<std::string> rows;
    for (std::string l; std::getline(table, l);)
        rows.push_back(l);
    REQUIRE(rows.size() == gap8::param_decls().size() + 2);
    std::set<std::string> keys;
    for (std::size_t r = 2; r < rows.size(); ++r) {
        const std::string& row = rows[r];
        const gap8::ParamDecl& d = gap8::param_decls()[r - 2];
        INFO(row);
        std::vector<std::string> cells;
        // Split on the bars that are not escaped.
        std::string cell;
        for (std::size_t i = 1; i < row.size(); ++i) {
            if (row[i] == '|' && row[i - 1] != '\\') {
                cells.push_back(cell);
                cell.clear();
            } else {
                cell += row[i];
            }
        }
        REQUIRE(cells.size() == 6);
        CHECK(cells[0] == " `" + d.path + "` ");
        CHECK(keys.insert(d.path).second);
        // The key is named in its own row only, and once.
        CHECK(row.find(d.path) == row.rfind(d.path));
        CHECK(d.meaning.size() <= 80);
        CHECK(cells[4] == " " + d.meaning + " ");
        for (const gap8::ParamDecl& other : gap8::param_decls())
            if (other.path != d.path) CHECK(row.find("`" + other.path + "`") == std::string::npos);
    }
}
