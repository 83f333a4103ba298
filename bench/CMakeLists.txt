# (filled in by the target-side work)
