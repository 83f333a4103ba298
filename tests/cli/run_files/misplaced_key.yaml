# A platform key written where run keys go.
cluster: {tcdm: {banks: 8}}
