# Approaching a slower vehicle (set speed 100 km/h): how fast, how much slower, how far ahead it is first
# seen. Drawn by tune files (their own samples and seed); also a sweep of its own:
# fuzzyacc sweep examples/tune/approaches.yaml --out out/approaches.parquet
base: approach-slower-100-to-60
samples: 100
parameters:
  scenario.host.speed_kmh: {min: 70, max: 100}
  scenario.lead.speed_kmh: {min: 30, max: 90}
  scenario.lead.gap_m: {min: 80, max: 160}
  scenario.host.time_gap_s: [1.0, 1.5, 2.0]
