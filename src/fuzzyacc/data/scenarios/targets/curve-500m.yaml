# ISO 15622-style curve capability at 500 m radius: a lead in the host's lane (the
# inner one of a left bend) and a slower car in the outer lane, where a radar looking
# straight ahead points in the bend. The host follows its lead through the bend and
# neither brakes for the outer car nor loses its lead.
description: following through a 500 m left bend, a slower car in the outer lane
duration_s: 60
host: {speed_kmh: 110, set_speed_kmh: 110, lane: 2, profile: iso15622}
road:
  lanes: 2
  lane_width_m: 3.5
  curves: [{start_m: 150, transition_m: 60, radius_m: 500, length_m: 1500, turn: left}]
radar: {range_noise_m: 0.2, rate_noise_ms: 0.1, azimuth_noise_deg: 0.3, dropout: 0.02}
vehicles:
  - {name: in-lane, gap_m: 45, speed_kmh: 108}
  - {name: outer, lane: 1, gap_m: 90, speed_kmh: 70}
