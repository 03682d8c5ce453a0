# Stop-and-go queues: three stops and starts behind a lead at 20-50 km/h, braking at
# 1-3 m/s² and pulling away at 0.5-2 m/s², the host at its time gap.
#   fuzzyacc sweep examples/families/stop-and-go.yaml --out out/stop-and-go.parquet
base: stop-and-go-queue
samples: 24
seed: 1
profile: iso15622
parameters:
  "scenario.host.speed_kmh, scenario.lead.speed_kmh": {min: 20, max: 50}
  scenario.lead.events[0].brake.rate_ms2: {min: 1.0, max: 3.0}
  scenario.lead.events[2].brake.rate_ms2: {min: 1.0, max: 3.0}
  scenario.lead.events[4].brake.rate_ms2: {min: 1.0, max: 3.0}
  scenario.lead.events[1].accelerate.rate_ms2: {min: 0.5, max: 2.0}
  scenario.lead.events[3].accelerate.rate_ms2: {min: 0.5, max: 2.0}
  scenario.lead.events[5].accelerate.rate_ms2: {min: 0.5, max: 2.0}
  scenario.host.time_gap_s: [1.0, 1.5, 2.0]
metrics: [min_gap_m, final_gap_m, min_ttc_s, min_time_gap_s, min_decel_2s, rms_jerk]
