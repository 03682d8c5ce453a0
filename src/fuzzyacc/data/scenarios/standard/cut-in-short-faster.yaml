# A faster car cuts in close: 10 m ahead at 110 km/h, host at 100 km/h: no braking needed,
# the gap opens by itself.
description: cut-in 10 m ahead at 110 km/h, host at 100 km/h
duration_s: 40
host: {speed_kmh: 100, set_speed_kmh: 100, profile: iso15622}
lead:
  gap_m: 10
  speed_kmh: 110
  events: [{at_s: 5, cut_in: true}]
