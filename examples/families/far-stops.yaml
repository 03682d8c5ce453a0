# Far stops: a stopped or much slower vehicle first seen at 60-150 m (the radar's reach;
# it starts beyond it), the host at 30-130 km/h, on grades of -10 to +10 %. Some draws
# need more than an ACC may command: the family's checks count those within authority.
#   fuzzyacc sweep examples/families/far-stops.yaml --out out/far-stops.parquet
base: approach-stopped-100kmh
samples: 24
seed: 1
profile: iso15622
parameters:
  "scenario.host.speed_kmh, scenario.host.set_speed_kmh": {min: 30, max: 130}
  scenario.lead.speed_kmh: [0, 0, 5, 10, 20]
  scenario.radar.range_m: {min: 60, max: 150}
  scenario.road.grade_pct: {min: -10, max: 10}
  scenario.lead.gap_m: [160]
  scenario.duration_s: [90]
metrics: [min_gap_m, final_gap_m, min_ttc_s, min_decel_2s, max_required_decel, rms_jerk]
