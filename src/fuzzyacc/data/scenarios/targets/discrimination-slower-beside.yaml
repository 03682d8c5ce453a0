# ISO 15622-style target discrimination: a slower vehicle in the lane to the right,
# near its left edge, and a faster one further ahead in the host's lane. The host
# passes the slower one without braking for it.
description: passing a car at 60 km/h on the right while following one at 90 km/h
duration_s: 40
host: {speed_kmh: 95, set_speed_kmh: 100, lane: 2, profile: iso15622}
road: {lanes: 3, lane_width_m: 3.5}
radar: {range_noise_m: 0.2, rate_noise_ms: 0.1, azimuth_noise_deg: 0.3, dropout: 0.02}
vehicles:
  - {name: in-lane, gap_m: 110, speed_kmh: 90}
  - {name: beside, lane: 1, offset_m: 0.4, gap_m: 45, speed_kmh: 60}
