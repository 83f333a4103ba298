# The golden regression (tests/golden/README.md): resblock-g0.125-nobypass read from its network file (configs/networks), deployed as v3 at FC 250 / cluster 175 MHz.
# Written by tests/golden/make_runs.sh; tests/golden/baseline.json holds its layers. Paths: relative to this file.
model: ../../../configs/networks/resblock-g0.125-nobypass.yaml
clocks: {fc_mhz: 250, cl_mhz: 175}
