# An overlay for `gap8sim exec --config FILE`: only the keys to change, the rest
# comes from the built-in configs/gap8.yaml.
# The FC at its 1.0 V maximum (gap8.md A10) with the 4 KB instruction cache of
# the SDK documentation instead of GVSoC's 1 KiB (gap8.md A2, E).
clocks:
  fc_mhz: 150
fc:
  icache:
    size_bytes: 4096
