# ISO 15622-style target discrimination: two vehicles side by side ahead, one in the
# host's lane, one in the lane to its left a little towards it. After 20 s the one in
# lane speeds up; the ACC must follow it, not hold back for the one beside.
description: two vehicles side by side at 70 km/h; the in-lane one speeds up to 90
duration_s: 50
host: {speed_kmh: 90, set_speed_kmh: 100, lane: 2, profile: iso15622}
road: {lanes: 3, lane_width_m: 3.5}
radar: {range_noise_m: 0.2, rate_noise_ms: 0.1, azimuth_noise_deg: 0.3, dropout: 0.02}
vehicles:
  - {name: in-lane, gap_m: 80, speed_kmh: 70,
     events: [{at_s: 20, accelerate: {rate_ms2: 1.0, to_kmh: 90}}]}
  - {name: beside, lane: 3, offset_m: -0.4, gap_m: 80, speed_kmh: 70}
