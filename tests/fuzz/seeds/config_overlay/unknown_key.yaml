fc:
  icache:
    way: 2
