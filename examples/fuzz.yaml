# Random scenarios over wide ranges, within the car's authority and far beyond it: a lead
# at 10-150 km/h braking at 0.5-8 m/s² to a stop, first 5-150 m ahead of a host at 20-150
# km/h, on grades of -10 to +10 % and roads from ice (0.3) to dry. bench/fuzz.py runs
# 100,000 of them; this file runs as any sweep:
#   fuzzyacc sweep examples/fuzz.yaml --out out/fuzz.parquet
base: lead-brake-3.5ms2
samples: 100000
seed: 27
batch: 1000
profile: iso15622
parameters:
  "scenario.host.speed_kmh, scenario.host.set_speed_kmh": {min: 20, max: 150}
  scenario.host.time_gap_s: {min: 1.0, max: 2.5}
  scenario.lead.speed_kmh: {min: 10, max: 150}
  scenario.lead.gap_m: {min: 5, max: 150}
  scenario.lead.events[0].at_s: {min: 2, max: 20}
  scenario.lead.events[0].brake.rate_ms2: {min: 0.5, max: 8}
  scenario.road.grade_pct: {min: -10, max: 10}
  scenario.road.adhesion: {min: 0.3, max: 1.0}
  scenario.radar.range_noise_m: {min: 0.0, max: 0.5}
metrics: [min_gap_m, min_ttc_s, collision_s, takeover_request_s, max_required_decel]
