# A radar that loses the target in 30 % of its reports (the ACC's track holds a lost
# target for 0.5 s); the lead brakes to a stop at 2.5 m/s² from 60 km/h.
description: radar drops 30 % of reports; the lead brakes to a stop from 60 km/h
duration_s: 40
run: {seed: 5}
host: {speed_kmh: 60, set_speed_kmh: 80, profile: iso15622}
radar: {dropout: 0.3, range_noise_m: 0.1, rate_noise_ms: 0.05}
lead:
  gap_m: safe
  speed_kmh: 60
  events: [{at_s: 10, brake: {rate_ms2: 2.5, to_kmh: 0}}]
