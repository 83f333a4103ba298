# The golden regression (tests/golden/README.md): DORY's example Residual_connection_test_1 on its input.txt, deployed as v3 at FC 250 / cluster 175 MHz.
# Written by tests/golden/make_runs.sh; tests/golden/baseline.json holds its layers. Paths: relative to this file.
model: ../../../data/dory-examples/Residual_connection_test_1/model_int.onnx
bn_bits: 32
input: ../../../data/dory-examples/Residual_connection_test_1/input.txt
deploy: v3
clocks: {fc_mhz: 250, cl_mhz: 175}
