# Your own scenario: the host cruising at 100 km/h closes in on a slower car, which then
# brakes; a 4 % downhill and a noisy radar. Format: docs/scenarios.md.
# Run: fuzzyacc run examples/my-scenario.yaml --out out/mine
description: close in on a car at 70 km/h, which brakes to 40 km/h, downhill
duration_s: 45
host: {speed_kmh: 100, set_speed_kmh: 100, time_gap_s: 1.8}
lead:
  gap_m: 80                    # or "safe"; any number may be a range {min: 60, max: 100}
  speed_kmh: 70
  events: [{at_s: 20, brake: {rate_ms2: 2, to_kmh: 40}}]
road: {grade_pct: -4}
radar: {range_noise_m: 0.2, dropout: 0.05}
