cluster:
  stack_core0_bytes: 1026
  cores: 4
