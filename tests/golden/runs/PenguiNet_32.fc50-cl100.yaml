# The golden regression (tests/golden/README.md): DORY's example PenguiNet_32 on its input.txt, deployed as dory-gap8 (its default) at FC 50 / cluster 100 MHz.
# Written by tests/golden/make_runs.sh; tests/golden/baseline.json holds its layers. Paths: relative to this file.
model: ../../../data/dory-examples/PenguiNet_32/model_int.onnx
bn_bits: 32
input: ../../../data/dory-examples/PenguiNet_32/input.txt
clocks: {fc_mhz: 50, cl_mhz: 100}
