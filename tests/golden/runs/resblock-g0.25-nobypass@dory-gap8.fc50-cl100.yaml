# The golden regression (tests/golden/README.md): resblock-g0.25-nobypass, synthetic image and parameters (seed 1), deployed as dory-gap8 at FC 50 / cluster 100 MHz.
# Written by tests/golden/make_runs.sh; tests/golden/baseline.json holds its layers. Paths: relative to this file.
network: {block: resblock, gamma: 0.25, bypass: false}
deploy: dory-gap8
clocks: {fc_mhz: 50, cl_mhz: 100}
