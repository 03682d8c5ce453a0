# Gentle stops: a lead braking at 0.5-2 m/s² to a stop from 30-120 km/h, the host
# following it at its time gap (the lead starts at the host's speed, at the safe
# distance). Rerun it, or draw another family with another seed:
#   fuzzyacc sweep examples/families/gentle-stops.yaml --out out/gentle-stops.parquet
base: lead-brake-2ms2
samples: 24
seed: 1
profile: iso15622
parameters:
  "scenario.host.speed_kmh, scenario.lead.speed_kmh": {min: 30, max: 120}
  scenario.lead.events[0].brake.rate_ms2: {min: 0.5, max: 2.0}
  scenario.host.time_gap_s: [1.0, 1.5, 2.0]
  scenario.host.set_speed_kmh: [130]
  scenario.duration_s: [100]
metrics: [min_gap_m, final_gap_m, min_ttc_s, min_decel_2s, rms_jerk, iso_pass]
