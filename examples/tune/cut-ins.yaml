# A vehicle cutting in ahead of the host (set speed 100 km/h): how close, how much slower.
base: cut-in-short-slower
samples: 100
parameters:
  scenario.lead.gap_m: {min: 20, max: 50}
  scenario.lead.speed_kmh: {min: 60, max: 95}
  scenario.host.speed_kmh: {min: 80, max: 100}
