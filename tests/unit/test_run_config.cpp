// Run files of `gap8sim run` (configs/runs/*.yaml): what they set, their relative paths, and errors that name
// the file, the line and the YAML path.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <sys/stat.h>

#include "kernels/net/family.h"
#include "kernels/ref/image.h"
#include "kernels/weights/dory_blob.h"
#include "platform/gap8/default_config.h"
#include "platform/gap8/opp_presets.h"
#include "sim/power/power_config.h"
#include "sim/session/run_config.h"

using namespace gap8;
namespace fs = std::filesystem;

namespace {

/// A run file in a folder of its own under the build tree (CTest runs the cases in parallel).
struct RunFile {
    fs::path dir, path;
    RunFile(const std::string& name, const std::string& text)
        : dir(fs::path(GAP8SIM_BINARY_DIR) / "tests" / "run_config_tmp" / name), path(dir / "run.yaml") {
        fs::create_directories(dir);
        std::ofstream(path) << text;
    }
    ~RunFile() { fs::remove_all(dir); }
    std::string file() const { return path.string(); }
};

/// The message of the ConfigError that reading `text` throws ("" if none).
std::string read_error(const RunFile& f) {
    try {
        session::read_run_file(f.file());
    } catch (const config::ConfigError& e) {
        return e.what();
    }
    return "";
}

} // namespace

TEST_CASE("run file: every key, relative paths from the file's folder, platform keys in order",
          "[run_config]") {
    RunFile f("all_keys", "network:\n"
                          "  block: depthwise\n"
                          "  gamma: 0.125\n"
                          "  bypass: false\n"
                          "input: images/frame.pgm\n"
                          "crop: true\n"
                          "weights: /abs/blobs\n"
                          "seed: 7\n"
                          "cores: 4\n"
                          "clocks: {fc_mhz: 50, cl_mhz: 100}\n"
                          "tiles: dory\n"
                          "l1_budget_bytes: 38000\n"
                          "frames: 3\n"
                          "check: layers\n"
                          "platform:\n"
                          "  cluster:\n"
                          "    tcdm: {banks: 8}\n"
                          "  fc.icache.ways: 2\n"
                          "deploy: dory-gap8\n");
    const session::RunChoices c = session::read_run_file(f.file());
    CHECK(c.deploy == deploy::DeployStyle::DoryGap8);
    CHECK(c.network == "depthwise");
    CHECK(c.gamma == 0.125);
    CHECK(c.bypass == false);
    CHECK(c.input == (f.dir / "images/frame.pgm").string());
    CHECK(c.crop == true);
    CHECK(c.weights == "/abs/blobs"); // absolute: as written
    CHECK(c.seed == 7u);
    CHECK(c.tiles == run::Tiles::Dory);
    CHECK(c.l1_budget_bytes == 38000);
    CHECK(c.l1_budget_origin == f.file() + ":12: l1_budget_bytes");
    CHECK(c.frames == 3u);
    CHECK(c.check == run::Check::Layers);
    REQUIRE(c.platform.size() == 5);
    CHECK(c.platform[0].path == "cluster.tcdm.banks");
    CHECK(c.platform[0].source == f.file() + ":17");
    CHECK(c.platform[1].path == "fc.icache.ways");
    CHECK(c.platform[2].path == "cluster.cores");
    CHECK(c.platform[2].yaml_path == "cores");
    CHECK(c.platform[3].path == "clocks.fc_mhz");
    CHECK(c.platform[4].path == "clocks.cl_mhz");

    config::Config cfg = default_config();
    session::apply_platform(cfg, c.platform);
    CHECK(cfg.get_uint("cluster.tcdm.banks") == 8);
    CHECK(cfg.get_uint("fc.icache.ways") == 2);
    CHECK(cfg.get_uint("cluster.cores") == 4);
    CHECK(cfg.get_double("clocks.fc_mhz") == 50.0);
    CHECK(cfg.get_double("clocks.cl_mhz") == 100.0);
    CHECK(cfg.origin("cluster.cores") == f.file() + ":9");
}

TEST_CASE("run file: the synthetic input stays synthetic, an empty file sets nothing", "[run_config]") {
    RunFile f("synthetic", "input: synthetic\n");
    CHECK(session::read_run_file(f.file()).input == "synthetic");
    RunFile e("empty", "# nothing\n");
    const session::RunChoices c = session::read_run_file(e.file());
    CHECK(!c.network);
    CHECK(!c.input);
    CHECK(c.platform.empty());
}

TEST_CASE("run file: unknown keys name the file, the line and the YAML path", "[run_config]") {
    RunFile near("unknown_near", "input: synthetic\nnetwrok: {block: resblock}\n");
    CHECK(read_error(near) == near.file() + ":2: netwrok: unknown key (did you mean network?)");
    RunFile nested("unknown_nested", "network:\n  block: resblock\n  gama: 0.5\n");
    CHECK(read_error(nested) ==
          nested.file() + ":3: network.gama: unknown key (did you mean network.gamma?)");
    RunFile far("unknown_far", "frames: 2\nxyzzy_speed: 3\n");
    CHECK(read_error(far) ==
          far.file() + ":2: xyzzy_speed: unknown key (a run file has network, input, crop, weights, seed, "
                       "opp, cores, clocks, tiles, deploy, l1_budget_bytes, l2_budget_bytes, frames, check, "
                       "model, bn_bits, "
                       "expected, trace, platform, power)");
    RunFile dup("duplicate", "frames: 2\nframes: 3\n");
    CHECK(read_error(dup) == dup.file() + ":2: frames: duplicate key");
}

TEST_CASE("run file: a network name with control bytes or a NUL is shown escaped and whole", "[run_config]") {
    // YAML's "\0" and "\e" put a NUL and an ESC in the string: the message shows them as \xNN (a raw ESC
    // would drive the terminal, a NUL would end what() there) and keeps what follows them.
    RunFile block("block_ctrl", "network: {block: \"res\\0\\e[2Jx\\\\y\"}\n");
    CHECK(read_error(block) == block.file() +
                                   ":1: network.block: unknown network 'res\\x00\\x1B[2Jx\\\\y' (known: "
                                   "resblock, depthwise)");
    CHECK_THROWS_WITH(gap8::net::parse_block(std::string("a\0b\x07", 4)),
                      "unknown network 'a\\x00b\\x07' (known: resblock, depthwise)");
}

TEST_CASE("run file: bad values name the file, the line and the YAML path", "[run_config]") {
    RunFile gamma("gamma", "network:\n  gamma: 0.3\n");
    CHECK(read_error(gamma) ==
          gamma.file() + ":2: network.gamma: gamma 0.3 is not one of 0.125, 0.25, 0.5, 1.0");
    RunFile block("block", "network: {block: mobilenet}\n");
    CHECK(read_error(block) == block.file() +
                                   ":1: network.block: unknown network 'mobilenet' (known: resblock, "
                                   "depthwise)");
    RunFile tiles("tiles", "\ntiles: foo\n");
    CHECK(read_error(tiles) == tiles.file() + ":2: tiles: 'foo' is neither planner nor dory");
    RunFile style("deploy", "\ndeploy: upstream\n");
    CHECK(read_error(style) == style.file() +
                                   ":2: deploy: 'upstream' is neither v3 (the PULP-Dronet v3 fork) "
                                   "nor dory-gap8 (upstream DORY for GAP8 boards)");
    RunFile check("check", "check: all\n");
    CHECK(read_error(check) == check.file() + ":1: check: 'all' is not outputs, layers or none");
    RunFile frames("frames", "frames: 0\n");
    CHECK(read_error(frames) == frames.file() + ":1: frames: 0 is out of range [1, 1000]");
    RunFile cores("cores", "cores: 9\n");
    CHECK(read_error(cores) == cores.file() + ":1: cores: 9 is out of range [1, 8]");
    RunFile type("type", "crop: maybe\n");
    CHECK(read_error(type) == type.file() + ":1: crop: expected true or false, got \"maybe\"");
    RunFile opp("opp", "opp: eco\n");
    CHECK(read_error(opp) == opp.file() + ":1: opp: unknown operating point 'eco' (known: energy-efficient, "
                                          "max-performance; or a .yaml file)");
    RunFile opp_empty("opp_empty", "opp: ''\n");
    CHECK(read_error(opp_empty) == opp_empty.file() + ":1: opp: an empty operating point");
    RunFile input("input", "input: ''\n");
    CHECK(read_error(input) == input.file() + ":1: input: an empty path");
    RunFile not_map("not_map", "- input\n");
    CHECK(read_error(not_map).rfind(not_map.file() + ":1: expected a map with keys network, input,", 0) == 0);
}

TEST_CASE("run file: platform keys are checked as -p checks them, named by their YAML path", "[run_config]") {
    RunFile f("platform_unknown", "frames: 1\nplatform:\n  cluster:\n    tcdm: {bankz: 8}\n");
    config::Config cfg = default_config();
    const session::RunChoices c = session::read_run_file(f.file());
    try {
        session::apply_platform(cfg, c.platform);
        FAIL("no error");
    } catch (const config::ConfigError& e) {
        CHECK(std::string(e.what()) ==
              f.file() + ":4: platform.cluster.tcdm.bankz: unknown key (did you mean cluster.tcdm.banks?)");
    }
    RunFile range("platform_range", "platform: {cluster.cores: 0}\n");
    try {
        session::apply_platform(cfg, session::read_run_file(range.file()).platform);
        FAIL("no error");
    } catch (const config::ConfigError& e) {
        CHECK(std::string(e.what()) == range.file() + ":1: platform.cluster.cores: 0 is out of range [1, 8]");
    }
    RunFile list("platform_list", "platform:\n  cluster.cores: [1, 2]\n");
    CHECK(read_error(list) == list.file() + ":2: platform.cluster.cores: expected a value or a map of keys");
    RunFile dup("platform_dup", "platform:\n  cluster.cores: 2\n  cluster: {cores: 4}\n");
    CHECK(read_error(dup) == dup.file() + ":3: platform.cluster.cores: duplicate key");
}

TEST_CASE("run file: a missing file is a ConfigError naming it", "[run_config]") {
    const std::string missing = GAP8SIM_BINARY_DIR "/tests/run_config_tmp/no_such_run.yaml";
    try {
        session::read_run_file(missing);
        FAIL("no error");
    } catch (const config::ConfigError& e) {
        CHECK(std::string(e.what()) == missing + ": cannot open: No such file or directory");
    }
}

TEST_CASE("run choices: the command line's choices win, platform settings add up", "[run_config]") {
    session::RunChoices file, given;
    file.network = "depthwise";
    file.gamma = 0.125;
    file.frames = 3;
    file.l1_budget_bytes = 30000;
    file.l1_budget_origin = "run.yaml:4: l1_budget_bytes";
    file.platform.push_back({"cluster.cores", "4", "run.yaml:2", "cores"});
    given.gamma = 0.5;
    given.l1_budget_bytes = 20000;
    given.l1_budget_origin = "--l1-budget-bytes";
    file.merge(given);
    CHECK(file.network == "depthwise");
    CHECK(file.gamma == 0.5);
    CHECK(file.frames == 3u);
    CHECK(file.l1_budget_bytes == 20000);
    CHECK(file.l1_budget_origin == "--l1-budget-bytes");
    CHECK(file.platform.size() == 1);
}

TEST_CASE("run file: the shipped run files read, and the deployed networks find their data", "[run_config]") {
    const std::string runs = GAP8SIM_SOURCE_DIR "/configs/runs/";
    for (const char* name : {"tiny-pulp-dronet", "energy-efficient", "max-performance"}) {
        INFO(name);
        const session::RunChoices c = session::read_run_file(runs + name + ".yaml");
        CHECK(c.network == "resblock");
        CHECK(c.gamma == 0.125);
        CHECK(c.bypass == false);
        CHECK(!c.weights);
    }
    // The two operating-point run files name their preset (configs/opp/).
    config::Config cfg = default_config();
    const session::RunChoices ee = session::read_run_file(runs + "energy-efficient.yaml");
    REQUIRE(ee.opp == "energy-efficient");
    apply_opp(cfg, *ee.opp, "opp");
    CHECK(cfg.get_double("clocks.fc_mhz") == 50.0);
    CHECK(cfg.get_double("clocks.cl_mhz") == 100.0);
    CHECK(cfg.get_double("clocks.cl_vdd_v") == 1.0);
    const session::RunChoices mp = session::read_run_file(runs + "max-performance.yaml");
    REQUIRE(mp.opp == "max-performance");
    apply_opp(cfg, *mp.opp, "opp");
    CHECK(cfg.get_double("clocks.fc_mhz") == 250.0);
    CHECK(cfg.get_double("clocks.cl_mhz") == 175.0);
    CHECK(cfg.get_double("clocks.cl_vdd_v") == 1.2);

    struct Deployed {
        const char* file;
        net::Block block;
        double gamma;
        bool bypass;
    };
    for (const Deployed& d : {Deployed{"pulp-dronet-v3", net::Block::ResBlock, 1.0, true},
                              Deployed{"tiny-pulp-dronet-v3", net::Block::Depthwise, 0.125, false}}) {
        INFO(d.file);
        const session::RunChoices c = session::read_run_file(runs + d.file + ".yaml");
        REQUIRE(c.network);
        CHECK(net::parse_block(*c.network) == d.block);
        CHECK(c.gamma == d.gamma);
        CHECK(c.bypass == d.bypass);
        CHECK(c.check == run::Check::Outputs);
        REQUIRE(c.weights);
        REQUIRE(c.input);
        // The paths are relative to configs/runs/ and reach the project's data/ folder.
        const net::Network net = net::build_network({d.block, d.gamma, d.bypass});
        CHECK_NOTHROW(weights::load_dory_params(net, *c.weights));
        CHECK_NOTHROW(ref::load_input_image(*c.input, false));
    }
}

TEST_CASE("run file: opp names a preset, or a YAML file relative to the run file", "[run_config]") {
    RunFile preset("opp_preset", "opp: energy-efficient\n");
    CHECK(session::read_run_file(preset.file()).opp == "energy-efficient");
    RunFile file("opp_file", "opp: my_point.yaml\n");
    std::ofstream(file.dir / "my_point.yaml") << "clocks: {fc_mhz: 120, fc_vdd_v: 1.1}\n";
    const session::RunChoices c = session::read_run_file(file.file());
    REQUIRE(c.opp == (file.dir / "my_point.yaml").string());
    config::Config cfg = default_config();
    apply_opp(cfg, *c.opp, "opp");
    CHECK(cfg.get_double("clocks.fc_mhz") == 120.0);
    CHECK(cfg.get_double("clocks.fc_vdd_v") == 1.1);
    CHECK(cfg.get_double("clocks.cl_vdd_v") == 1.2);
}

TEST_CASE("run file: a power experiment, supplies, the trace and power model keys", "[run_config]") {
    RunFile f("power_experiment", "clocks:\n"
                                  "  cl_vdd_v: 1.1\n"
                                  "  vdd_v: 1.0\n"
                                  "  fc_mhz: 50\n"
                                  "trace: {dir: out/traces, sample_rate: 1000}\n"
                                  "power:\n"
                                  "  calibration: {dynamic_scale: 1.25}\n"
                                  "platform: {clocks.fc_vdd_v: 1.2}\n");
    const session::RunChoices c = session::read_run_file(f.file());
    CHECK(c.trace_dir == (f.dir / "out/traces").string());
    CHECK(c.sample_rate_Hz == 1000u);
    CHECK(c.sample_rate_origin == f.file() + ":5: trace.sample_rate");
    REQUIRE(c.power.size() == 1);
    CHECK(c.power[0].path == "power.calibration.dynamic_scale");
    CHECK(c.power[0].yaml_path == "power.calibration.dynamic_scale");
    // The platform map first, then vdd_v (both supplies), then the clock keys that refine it.
    REQUIRE(c.platform.size() == 5);
    CHECK(c.platform[0].yaml_path == "platform.clocks.fc_vdd_v");
    CHECK(c.platform[1].path == "clocks.fc_vdd_v");
    CHECK(c.platform[1].yaml_path == "clocks.vdd_v");
    CHECK(c.platform[2].path == "clocks.cl_vdd_v");
    CHECK(c.platform[3].path == "clocks.cl_vdd_v");
    CHECK(c.platform[3].yaml_path == "clocks.cl_vdd_v");
    CHECK(c.platform[4].path == "clocks.fc_mhz");
    config::Config cfg = default_config();
    session::apply_platform(cfg, c.platform);
    CHECK(cfg.get_double("clocks.fc_vdd_v") == 1.0); // vdd_v over the platform map's
    CHECK(cfg.get_double("clocks.cl_vdd_v") == 1.1); // cl_vdd_v over vdd_v, though written before it
    CHECK(cfg.origin("clocks.cl_vdd_v") == f.file() + ":2");
}

TEST_CASE("run file: the trace and supply keys are checked", "[run_config]") {
    RunFile rate("bad_rate", "trace: {dir: t, sample_rate: 500}\n");
    CHECK(read_error(rate) == rate.file() +
                                  ":1: trace.sample_rate: 500 is not a RocketLogger rate (1, 10, 100, 1000, "
                                  "2000, 4000, 8000, 16000, 32000, 64000 Sps)");
    RunFile dir("empty_dir", "trace: {dir: ''}\n");
    CHECK(read_error(dir) == dir.file() + ":1: trace.dir: an empty path");
    RunFile vdd("low_vdd", "clocks: {vdd_v: 0.5}\n");
    CHECK(read_error(vdd) == vdd.file() + ":1: clocks.vdd_v: 0.5 is out of range [0.8, 1.2]");
    RunFile power("power_unknown", "power: {calibration: {dynamic_scal: 1}}\n");
    const session::RunChoices c = session::read_run_file(power.file());
    config::Config cfg = power::default_power_config();
    CHECK_THROWS_WITH(session::apply_platform(cfg, c.power),
                      Catch::StartsWith(power.file() + ":1: power.calibration.dynamic_scal: unknown key"));
}

TEST_CASE("run file: an unknown key says where it belongs", "[run_config]") {
    RunFile rate("rate_at_top", "sample_rate: 1000\n");
    CHECK(read_error(rate) == rate.file() + ":1: sample_rate: unknown key (did you mean trace.sample_rate?)");
    RunFile vdd("vdd_at_top", "vdd_v: 1.0\n");
    CHECK(read_error(vdd) == vdd.file() + ":1: vdd_v: unknown key (did you mean clocks.vdd_v?)");
    RunFile platform("platform_at_top", "cluster: {tcdm: {banks: 8}}\n");
    CHECK(read_error(platform) ==
          platform.file() + ":1: cluster: unknown key (a platform key: write it under platform:, as "
                            "platform.cluster)");
    RunFile dotted("dotted_platform_at_top", "fc.icache.ways: 2\n");
    CHECK(read_error(dotted) ==
          dotted.file() + ":1: fc.icache.ways: unknown key (a platform key: write it under platform:, as "
                          "platform.fc.icache.ways)");
    RunFile power("power_at_top", "calibration: {dynamic_scale: 1.2}\n");
    CHECK(read_error(power) == power.file() + ":1: calibration: unknown key (a power model key: write it "
                                              "under power:, as power.calibration)");
}

TEST_CASE("run file: a FIFO is refused, not read as an empty run file", "[run_config]") {
    const fs::path dir = fs::path(GAP8SIM_BINARY_DIR) / "tests" / "run_config_tmp" / "fifo";
    fs::create_directories(dir);
    const std::string fifo = (dir / "run.yaml").string();
    fs::remove(fifo);
    REQUIRE(mkfifo(fifo.c_str(), 0600) == 0);
    CHECK_THROWS_WITH(session::read_run_file(fifo),
                      fifo + ": a FIFO (named pipe), not a regular file: a run file is a YAML file");
    fs::remove_all(dir);
}
