# A lead braking to a stop from 100 km/h: how hard (within ACC's authority), the host
# how fast, at which time gap, on which grade, with how noisy a radar.
# Run: fuzzyacc sweep examples/sweep-lead-brake.yaml --out out/lead-brake.parquet
base: lead-brake-3.5ms2            # a built-in scenario, or a scenario file beside this one
mode: random
samples: 200
seed: 7
batch: 100
parameters:
  scenario.lead.events[0].brake.rate_ms2: {min: 1.0, max: 3.5}
  scenario.host.speed_kmh: {min: 90, max: 110}
  scenario.host.time_gap_s: [1.0, 1.5, 2.0]
  scenario.road.grade_pct: {min: -4, max: 4}
  scenario.radar.range_noise_m: {min: 0.0, max: 0.5}
metrics: [min_gap_m, min_ttc_s, min_time_gap_s, max_required_decel, min_decel_2s, rms_jerk]
worst: {metric: min_gap_m, keep: 5}
