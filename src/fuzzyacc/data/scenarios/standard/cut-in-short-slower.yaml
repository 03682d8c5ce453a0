# A slower car cuts in close: 15 m ahead at 80 km/h while the host cruises at 100 km/h.
description: cut-in 15 m ahead at 80 km/h, host at 100 km/h
duration_s: 40
host: {speed_kmh: 100, set_speed_kmh: 100, profile: iso15622}
lead:
  gap_m: 15
  speed_kmh: 80
  events: [{at_s: 5, cut_in: true}]
