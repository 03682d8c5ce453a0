# ISO 15622-style target acquisition: a slower vehicle first 250 m ahead, beyond the
# radar's 150 m; the ACC takes it as its target once in range and settles behind it.
description: a car at 60 km/h first 250 m ahead of the host at 100 km/h
duration_s: 60
host: {speed_kmh: 100, set_speed_kmh: 100, profile: iso15622}
road: {lanes: 2, lane_width_m: 3.5}
radar: {range_m: 150, range_noise_m: 0.2, rate_noise_ms: 0.1, azimuth_noise_deg: 0.3}
vehicles:
  - {name: in-lane, gap_m: 250, speed_kmh: 60}
