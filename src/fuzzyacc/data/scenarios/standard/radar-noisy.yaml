# A noisy, slow radar: range noise 0.3 m, range-rate noise 0.1 m/s (1 sigma), 0.1 s of
# latency; the lead brakes from 80 to 40 km/h at 2 m/s² and speeds up again.
description: noisy radar with latency; the lead brakes 80 -> 40 km/h and back
duration_s: 60
run: {seed: 11}
host: {speed_kmh: 80, set_speed_kmh: 100, profile: iso15622}
radar: {range_noise_m: 0.3, rate_noise_ms: 0.1, latency_s: 0.1}
lead:
  gap_m: safe
  speed_kmh: 80
  events:
    - {at_s: 15, brake: {rate_ms2: 2, to_kmh: 40}}
    - {at_s: 35, accelerate: {rate_ms2: 1, to_kmh: 80}}
