fc:
  core_id: 1
  core_id: 2
