#!/usr/bin/env bash
# Installs the Debian packages gap8sim needs to build and test, if any is missing.
# Everything comes from Debian's archive; nothing else is downloaded.
set -euo pipefail
packages=(
  g++ cmake ninja-build             # host build
  libboost-program-options-dev libboost-dev libfmt-dev libyaml-cpp-dev nlohmann-json3-dev
  catch2                            # tests (Catch2 v2, through CTest)
  clang lld llvm                    # target programs for riscv32 (clang, ld.lld, llvm-objcopy/ar)
  libclang-rt-14-dev                # libFuzzer + sanitizer runtimes for the RLD reader fuzz test (clang++ -fsanitize=fuzzer)
  qemu-user                         # the differential tests run the same programs under qemu-riscv32
  pkg-config librsvg2-dev           # PDF figures (trace plot -o FILE.pdf): librsvg draws the SVG onto cairo's PDF surface
  parallel                          # tests/cli/sweep.sh: a sweep's four shards run through GNU parallel, then merged
  librsvg2-bin                      # tests/cli/sweep.sh: rsvg-convert reads the sweep's Pareto SVG (a valid figure)
  gdb-multiarch                     # the --gdb tests drive Debian's gdb-multiarch in batch mode (sim/debug)
  libonnx-dev libprotobuf-dev       # kernels/onnx: reading NEMO-integerized ONNX graphs (onnx-ml.pb.h, libonnx_proto; protobuf runtime)
  libssl-dev                        # sim/regress: SHA-256 of the run files a regression baseline keeps (libcrypto)
  libxml2-utils                     # tests: xmllint checks that gap8sim regress check --junit writes well-formed XML
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "gap8sim: installing missing Debian packages: ${missing[*]}"
  SUDO=""; [ "$(id -u)" -ne 0 ] && SUDO="sudo"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
