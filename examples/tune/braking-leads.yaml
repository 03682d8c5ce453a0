# A lead braking while the host follows it at 100 km/h: how hard, down to which speed,
# at which time gap, on which grade (within ACC's authority: up to 3.5 m/s²).
base: lead-brake-3.5ms2
samples: 100
parameters:
  scenario.lead.events[0].brake.rate_ms2: {min: 1.0, max: 3.5}
  scenario.lead.events[0].brake.to_kmh: [0, 30, 60]
  scenario.host.time_gap_s: [1.0, 1.5, 2.0]
  scenario.road.grade_pct: {min: -4, max: 4}
