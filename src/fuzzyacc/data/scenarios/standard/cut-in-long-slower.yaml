# A much slower car cuts in at long range: 50 m ahead at 60 km/h, host at 100 km/h.
description: cut-in 50 m ahead at 60 km/h, host at 100 km/h
duration_s: 40
host: {speed_kmh: 100, set_speed_kmh: 100, profile: iso15622}
lead:
  gap_m: 50
  speed_kmh: 60
  events: [{at_s: 5, cut_in: true}]
