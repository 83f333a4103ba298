clocks: {fc_mhz: 150, cl_mhz: 87.5}
