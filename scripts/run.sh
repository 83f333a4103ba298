#!/usr/bin/env bash
# Builds gap8sim and runs the default simulation. Until the CNN workload lands,
# the default simulation is the hello example on the fabric controller.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
exec ./build/sim/gap8sim exec build/examples/hello.elf "$@"
