# The golden regression (tests/golden/README.md): resblock-g1.0-bypass, synthetic image and parameters (seed 1), deployed as v3 (its default) at FC 250 / cluster 175 MHz.
# Written by tests/golden/make_runs.sh; tests/golden/baseline.json holds its layers. Paths: relative to this file.
network: {block: resblock, gamma: 1.0, bypass: true}
clocks: {fc_mhz: 250, cl_mhz: 175}
