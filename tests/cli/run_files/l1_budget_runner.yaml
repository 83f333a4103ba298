# L1 budget over the layer runner's L1 buffer (but within L1): the error names this file.
l1_budget_bytes: 65536
