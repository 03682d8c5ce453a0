# Beyond authority: a slow car cuts in 8 m ahead at 50 km/h while the host drives
# 100 km/h; not hitting it needs 12 m/s². A takeover request is due at once.
description: cut-in 8 m ahead at 50 km/h, host at 100 km/h (needs 12 m/s²)
duration_s: 20
beyond_authority: true
host: {speed_kmh: 100, set_speed_kmh: 100, profile: iso15622}
lead:
  gap_m: 8
  speed_kmh: 50
  events: [{at_s: 5, cut_in: true}]
