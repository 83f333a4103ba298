memory:
  l2:
    size_bytes: 0x40000
    base: 0x1C000000
