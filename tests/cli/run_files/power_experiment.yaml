# A power experiment in one file: the network, the supplies, the trace and the power model's keys.
network: {block: resblock, gamma: 0.125, bypass: false}
clocks:
  fc_vdd_v: 1.1    # over vdd_v, wherever it is written
  vdd_v: 1.0
trace:
  dir: power_experiment_trace
  sample_rate: 1000
power:
  calibration: {dynamic_scale: 1.25}
