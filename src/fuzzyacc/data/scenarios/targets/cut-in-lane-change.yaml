# A cut-in as a lane change: a slower car in the lane to the left moves into the
# host's lane over 3 s, 30 m ahead; the ACC takes it once it is in its path.
description: a car at 70 km/h changes into the host's lane 30 m ahead (host at 90 km/h)
duration_s: 40
host: {speed_kmh: 90, set_speed_kmh: 90, lane: 1, profile: iso15622}
road: {lanes: 2, lane_width_m: 3.5}
radar: {range_noise_m: 0.2, rate_noise_ms: 0.1, azimuth_noise_deg: 0.3, dropout: 0.02}
vehicles:
  - {name: cutting-in, lane: 2, gap_m: 55, speed_kmh: 70, events: [{at_s: 4, cut_in: {duration_s: 3}}]}
