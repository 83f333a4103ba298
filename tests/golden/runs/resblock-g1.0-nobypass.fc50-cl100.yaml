# The golden regression (tests/golden/README.md): resblock-g1.0-nobypass, synthetic image and parameters (seed 1), deployed as v3 (its default) at FC 50 / cluster 100 MHz.
# Written by tests/golden/make_runs.sh; tests/golden/baseline.json holds its layers. Paths: relative to this file.
network: {block: resblock, gamma: 1.0, bypass: false}
clocks: {fc_mhz: 50, cl_mhz: 100}
