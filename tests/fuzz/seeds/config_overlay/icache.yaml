fc:
  icache:
    size_bytes: 4096
