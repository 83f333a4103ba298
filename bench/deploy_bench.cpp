// Reading and deploying a network (not a test, bench/README.md "Deploy"): per network of DORY's example
// suite, the host CPU time of reading its ONNX graph (kernels/onnx) and its input.txt, and of deploying it
// (run::deploy_network: plan, L1 tiles, L2 placement, L3 blobs, the runner program and the image), N times;
// min and median. Nothing is simulated.
// Usage: gap8sim_deploy_bench [runs]
#include <algorithm>
#include <cstdlib>
#include <ctime>
#include <memory>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "kernels/run/network_run.h"
#include "platform/gap8/default_config.h"
#include "platform/gap8/load_params.h"
#include "sim/session/model_source.h"

namespace {

double thread_seconds() {
    timespec t{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
    return double(t.tv_sec) + double(t.tv_nsec) * 1e-9;
}

struct Example {
    const char* id;
    int bn_bits;
};
constexpr Example kExamples[] = {
    {"PenguiNet_32", 32}, {"Residual_connection_test_1", 32}, {"dscnn_test", 64}};

} // namespace

int main(int argc, char** argv) {
    using namespace gap8;
    const int runs = std::max(1, argc > 1 ? std::atoi(argv[1]) : 10);
    const Gap8Params platform = load_params(default_config());
    for (const Example& e : kExamples) {
        const std::string dir = std::string(GAP8SIM_SOURCE_DIR "/data/dory-examples/") + e.id;
        std::vector<double> read_s, deploy_s;
        size_t image_bytes = 0;
        for (int i = 0; i < runs; ++i) {
            const double t0 = thread_seconds();
            const std::shared_ptr<const run::ModelNetwork> m =
                session::load_model(dir + "/model_int.onnx", e.bn_bits);
            ref::Tensor input = session::load_model_input(dir + "/input.txt", m->net.input, 1);
            const double t1 = thread_seconds();
            run::RunSpec spec;
            spec.platform = platform;
            spec.model = m;
            spec.input_tensor = std::move(input);
            spec.input = "input.txt";
            const run::Deployment d = run::deploy_network(spec);
            const double t2 = thread_seconds();
            image_bytes = d.img.l2_bytes.size() + d.img.l3_bytes.size();
            read_s.push_back(t1 - t0);
            deploy_s.push_back(t2 - t1);
        }
        std::sort(read_s.begin(), read_s.end());
        std::sort(deploy_s.begin(), deploy_s.end());
        fmt::print(
            "{:<27} {} runs: read (ONNX + input.txt) min {:.3f} ms median {:.3f} ms; deploy min {:.3f} ms "
            "median {:.3f} ms; image {} B (L2 + L3)\n",
            e.id, runs, read_s.front() * 1e3, read_s[read_s.size() / 2] * 1e3, deploy_s.front() * 1e3,
            deploy_s[deploy_s.size() / 2] * 1e3, image_bytes);
    }
    return 0;
}
