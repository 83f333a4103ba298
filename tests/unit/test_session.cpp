// sim/session: exec and run as a caller asks for them, without the command line.
#include <catch2/catch.hpp>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "kernels/run/network_run.h"
#include "platform/gap8/default_config.h"
#include "platform/gap8/load_params.h"
#include "sim/session/exec_session.h"
#include "sim/session/network_session.h"
#include "sim/session/request_error.h"

using namespace gap8;
namespace fs = std::filesystem;

namespace {

std::string example(const char* name) {
    return std::string(GAP8SIM_BINARY_DIR) + "/examples/" + name + ".elf";
}

} // namespace

TEST_CASE("exec_program runs an ELF and returns exec's summary", "[session]") {
    session::ExecRequest request;
    request.program = example("hello");
    request.platform = load_params(default_config());
    std::ostringstream out;
    request.program_output = &out;
    const session::ExecResult r = session::exec_program(request);
    CHECK(r.run.end == RunResult::End::Exited);
    CHECK(r.run.exit_code == 0);
    CHECK(r.report["end"] == "exited");
    CHECK(r.report["program"] == request.program);
    CHECK_FALSE(r.report.contains("status")); // the process status is the caller's
    CHECK_FALSE(out.str().empty());           // the program's output, echoed
    CHECK(r.fault_text.empty());
    CHECK(r.fc_at.rfind("pc 0x", 0) == 0);
    CHECK(r.output_errors.empty());
}

TEST_CASE("exec_program stops at max_fc_cycles and says where the FC is", "[session]") {
    session::ExecRequest request;
    request.program = example("matmul");
    request.platform = load_params(default_config());
    request.max_fc_cycles = 1000;
    const session::ExecResult r = session::exec_program(request);
    CHECK(r.run.end == RunResult::End::Limit);
    CHECK(r.report["end"] == "max_cycles");
}

TEST_CASE("prepare_network_run fills the defaults of gap8sim run --help", "[session]") {
    session::NetworkRequest request;
    request.platform = load_params(default_config());
    const run::RunSpec spec = session::prepare_network_run(request);
    CHECK(spec.variant.block == net::Block::ResBlock);
    CHECK(spec.variant.gamma == 1.0);
    CHECK(spec.variant.bypass);
    CHECK(spec.input == "synthetic");
    CHECK(spec.seed == 1);
    CHECK(spec.frames == 1);
    CHECK(spec.check == run::Check::None);
    CHECK_FALSE(spec.input_tensor); // synthetic: made by the run
    CHECK_FALSE(spec.params);
}

TEST_CASE("prepare_network_run refuses choices that cannot go together", "[session]") {
    session::NetworkRequest request;
    request.platform = load_params(default_config());
    request.choices.expected = "somewhere";
    CHECK_THROWS_AS(session::prepare_network_run(request), session::RequestError);
    request.choices = {};
    request.choices.bn_bits = 64;
    CHECK_THROWS_AS(session::prepare_network_run(request), session::RequestError);
    request.choices = {};
    request.choices.l1_budget_bytes = int64_t{1} << 30;
    request.choices.l1_budget_origin = "--l1-budget-bytes";
    CHECK_THROWS_WITH(session::prepare_network_run(request),
                      Catch::StartsWith("--l1-budget-bytes: 1073741824 is more than the L1"));
}

TEST_CASE("prepare_network_run reads the input image once, the run does not read it again", "[session]") {
    const fs::path dir = fs::path(GAP8SIM_BINARY_DIR) / "tests" / "session_input_once";
    fs::create_directories(dir);
    const std::string frame = (dir / "frame.pgm").string();
    fs::copy_file(std::string(GAP8SIM_SOURCE_DIR) + "/data/pulp-dronet/images-v2-himax-frames/frame_1.pgm",
                  frame, fs::copy_options::overwrite_existing);
    session::NetworkRequest request;
    request.platform = load_params(default_config());
    request.choices.network = "resblock";
    request.choices.gamma = 0.125;
    request.choices.bypass = false;
    request.choices.input = frame;
    request.choices.crop = true;
    const run::RunSpec spec = session::prepare_network_run(request);
    REQUIRE(spec.input_tensor);
    CHECK(spec.input_tensor->shape.w == 200);
    fs::remove(frame); // what the run reads is in the spec
    const run::NetworkRunResult r = run::run_network(spec);
    CHECK(r.sim.end == RunResult::End::Exited);
    CHECK(r.input_name == frame);
    CHECK(r.frames.size() == 1);
}
