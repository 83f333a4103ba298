# Host side of the CNN workload: network definitions (net/), the exact int8 reference (ref/),
# their parameters (weights/) and the planner (plan/), one library each.
gap8_layer(kernels/net LIBS fmt::fmt)
gap8_layer(kernels/ref USES kernels/net LIBS fmt::fmt)
gap8_layer(kernels/weights USES kernels/net kernels/ref LIBS fmt::fmt)
# NEMO-integerized ONNX graphs folded into DORY's layers (Debian's libonnx-dev and libprotobuf-dev).
find_package(Protobuf REQUIRED)
find_package(ONNX CONFIG REQUIRED)
gap8_layer(kernels/onnx USES kernels/net kernels/ref LIBS fmt::fmt onnx_proto protobuf::libprotobuf)
# Networks written by hand: the YAML network file (kernels/netfile/README.md), read with sim/config's errors.
gap8_layer(kernels/netfile USES kernels/net kernels/ref kernels/weights sim/config LIBS fmt::fmt yaml-cpp)
gap8_layer(kernels/plan USES kernels/net platform/gap8 LIBS fmt::fmt nlohmann_json::nlohmann_json)
# The deployment image (descriptor shared with the target code: kernels/target/include/dronet/image.h).
add_library(dronet_image INTERFACE)
target_include_directories(dronet_image INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/target/include)
gap8_layer(kernels/deploy USES kernels/net kernels/plan kernels/ref LIBS fmt::fmt dronet_image)
# Running a variant on the simulated GAP8: the deployment image, the simulation, the per-layer results.
gap8_layer(kernels/run USES kernels/deploy kernels/net kernels/plan kernels/ref kernels/weights platform/gap8 sim/core sim/engine
           sim/loader sim/mem sim/periph sim/power sim/trace sim/tracing LIBS fmt::fmt)
# The target code (kernels/target: PULP-NN kernels, the layer runner), and the runner's ELF embedded in the
# run library.
add_subdirectory(target)
embed_binary_file(TARGET kernels_run FILE ${DRONET_RUNNER_ELF} SYMBOL dronet_runner_elf DEPENDS dronet_runner)
