fc:
  icache:
    line_bytes: 1024
