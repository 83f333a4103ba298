cluster:
  timing: &t {alu_cycles: 2}
fc:
  timing: *t
