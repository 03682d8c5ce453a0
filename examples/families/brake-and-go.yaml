# Leads that brake and go again: from 50-120 km/h the lead (at the host's speed, the
# host at its time gap) brakes at 1-3.5 m/s² to 10-80 % of its speed and speeds up
# again at 0.5-2 m/s² some seconds later.
#   fuzzyacc sweep examples/families/brake-and-go.yaml --out out/brake-and-go.parquet
base: bases/brake-and-go.yaml
samples: 24
seed: 1
profile: iso15622
parameters:
  "scenario.host.speed_kmh, scenario.lead.speed_kmh, scenario.lead.events[1].accelerate.to_kmh": {min: 50, max: 120}
  scenario.lead.events[0].brake.rate_ms2: {min: 1.0, max: 3.5}
  scenario.lead.events[0].brake.to_kmh: {min: 10, max: 60}
  scenario.lead.events[1].at_s: {min: 18, max: 35}
  scenario.lead.events[1].accelerate.rate_ms2: {min: 0.5, max: 2.0}
  scenario.host.time_gap_s: [1.0, 1.5, 2.0]
  scenario.host.set_speed_kmh: [130]
metrics: [min_gap_m, min_ttc_s, min_time_gap_s, min_decel_2s, rms_jerk, iso_pass]
