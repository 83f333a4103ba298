fc:
	icache: {enabled: yes}
