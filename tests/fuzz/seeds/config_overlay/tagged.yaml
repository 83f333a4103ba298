clocks:
  fc_mhz: "250"
  cl_mhz: !!float 1e2
