#!/usr/bin/env bash
# Builds gap8sim and runs every test (Catch2 unit tests, whole programs,
# differential tests against qemu-riscv32) through CTest.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
ctest --test-dir build --output-on-failure -j"$(nproc)"
