#!/usr/bin/env bash
# Builds gap8sim and runs every test (Catch2 unit tests, whole programs, CLI tests, fuzz targets,
# differential tests against qemu-riscv32) through CTest.
#   bash scripts/test.sh              the suite, in build/
#   bash scripts/test.sh --sanitize   the same, then the whole suite again built with AddressSanitizer and
#                                     UndefinedBehaviorSanitizer (build-asan/, halting on the first report;
#                                     the fuzz targets, sanitized builds of their own, are left out there)
set -euo pipefail
cd "$(dirname "$0")/.."
sanitize=0
for arg in "$@"; do
  case "$arg" in
    --sanitize) sanitize=1 ;;
    -h|--help) sed -n '2,8p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) echo "scripts/test.sh: unknown argument '$arg' (known: --sanitize)" >&2; exit 2 ;;
  esac
done
bash scripts/build.sh
ctest --test-dir build --output-on-failure -j"$(nproc)"
if ((sanitize)); then
  echo "== the suite again with ASan + UBSan (build-asan/)"
  # -O1 -g1: the sanitizers want some optimisation and line tables; more costs CI build time, not findings.
  cmake -S . -B build-asan -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -g1" \
    -DGAP8SIM_SANITIZE=ON >/dev/null
  cmake --build build-asan
  # halt_on_error: the first report fails the test that produced it; detect_leaks: leaks are findings too.
  export ASAN_OPTIONS=halt_on_error=1:abort_on_error=1:detect_leaks=1:strict_string_checks=1:detect_stack_use_after_return=1
  export UBSAN_OPTIONS=halt_on_error=1:abort_on_error=1:print_stacktrace=1
  # The process-lifetime caches of the font libraries behind the PDF figures (tests/lsan_suppressions.txt).
  export LSAN_OPTIONS="suppressions=$PWD/tests/lsan_suppressions.txt:print_suppressions=0"
  ctest --test-dir build-asan --output-on-failure -j"$(nproc)"
fi
