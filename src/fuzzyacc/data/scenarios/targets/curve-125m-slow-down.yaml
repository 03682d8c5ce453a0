# Curve speed: the host cruises at 100 km/h towards a 125 m left bend, which allows
# 57 km/h at 2 m/s² of lateral acceleration; it slows before the bend at its planned
# deceleration, a slower car in the outer lane ahead of it all along.
description: slowing from 100 km/h for a 125 m bend, a slower car in the outer lane
duration_s: 60
host: {speed_kmh: 100, set_speed_kmh: 100, lane: 2, profile: iso15622}
road:
  lanes: 2
  lane_width_m: 3.5
  curves: [{start_m: 600, transition_m: 60, radius_m: 125, length_m: 600, turn: left}]
radar: {range_noise_m: 0.2, rate_noise_ms: 0.1, azimuth_noise_deg: 0.3, dropout: 0.02}
vehicles:
  - {name: outer, lane: 1, gap_m: 120, speed_kmh: 45}
