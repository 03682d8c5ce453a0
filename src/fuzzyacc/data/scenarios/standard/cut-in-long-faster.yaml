# A faster car cuts in at long range, then settles at the host's set speed.
description: cut-in 60 m ahead at 120 km/h slowing to 100, host at 110 km/h
duration_s: 40
host: {speed_kmh: 110, set_speed_kmh: 110, profile: iso15622}
lead:
  gap_m: 60
  speed_kmh: 120
  events: [{at_s: 5, cut_in: true}, {at_s: 8, brake: {rate_ms2: 1, to_kmh: 100}}]
