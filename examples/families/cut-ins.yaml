# Close cut-ins, slower and faster: a vehicle moves in 10-50 m ahead of the host
# (60-120 km/h) at 40 km/h slower to 30 km/h faster. The closest and slowest need more
# than an ACC may command: the family's checks count those within authority.
#   fuzzyacc sweep examples/families/cut-ins.yaml --out out/cut-ins.parquet
base: cut-in-short-slower
samples: 24
seed: 1
profile: iso15622
parameters:
  "scenario.host.speed_kmh, scenario.host.set_speed_kmh": {min: 60, max: 120}
  scenario.lead.gap_m: {min: 10, max: 50}
  scenario.lead.speed_kmh: {min: 40, max: 140}
  scenario.duration_s: [60]
metrics: [min_gap_m, min_ttc_s, min_time_gap_s, min_decel_2s, max_required_decel, rms_jerk]
