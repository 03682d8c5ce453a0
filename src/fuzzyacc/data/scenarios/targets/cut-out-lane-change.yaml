# A cut-out as a lane change: the car ahead moves to the left lane over 3 s and
# reveals a slower one 60 m further on; the ACC lets go of the first once it leaves
# its path and takes the second.
description: the lead at 90 km/h changes lanes, revealing a car at 50 km/h
duration_s: 40
host: {speed_kmh: 90, set_speed_kmh: 100, lane: 1, profile: iso15622}
road: {lanes: 2, lane_width_m: 3.5}
radar: {range_noise_m: 0.2, rate_noise_ms: 0.1, azimuth_noise_deg: 0.3, dropout: 0.02}
vehicles:
  - {name: leaving, gap_m: 40, speed_kmh: 90, events: [{at_s: 5, cut_out: {duration_s: 3}}]}
  - {name: revealed, gap_m: 140, speed_kmh: 50}
