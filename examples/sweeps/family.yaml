# The nine networks of configs/networks/ (the eight ResBlock gamma x by-pass variants and the depthwise
# gamma 0.125 one) at the two operating points of configs/opp/: 18 points. Paths are relative to this file.
# gap8sim sweep examples/sweeps/family.yaml -o sweeps/family && gap8sim sweep plot sweeps/family -o family.svg
axes:
  model:
    - ../../configs/networks/resblock-g0.125-nobypass.yaml
    - ../../configs/networks/resblock-g0.125-bypass.yaml
    - ../../configs/networks/resblock-g0.25-nobypass.yaml
    - ../../configs/networks/resblock-g0.25-bypass.yaml
    - ../../configs/networks/resblock-g0.5-nobypass.yaml
    - ../../configs/networks/resblock-g0.5-bypass.yaml
    - ../../configs/networks/resblock-g1.0-nobypass.yaml
    - ../../configs/networks/resblock-g1.0-bypass.yaml
    - ../../configs/networks/depthwise-g0.125-nobypass.yaml
  opp: [energy-efficient, max-performance]
