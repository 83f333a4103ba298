# The golden regression (tests/golden/README.md): DORY's example dscnn_test on its input.txt, deployed as v3 at FC 50 / cluster 100 MHz.
# Written by tests/golden/make_runs.sh; tests/golden/baseline.json holds its layers. Paths: relative to this file.
model: ../../../data/dory-examples/dscnn_test/model_int.onnx
bn_bits: 64
input: ../../../data/dory-examples/dscnn_test/input.txt
deploy: v3
clocks: {fc_mhz: 50, cl_mhz: 100}
