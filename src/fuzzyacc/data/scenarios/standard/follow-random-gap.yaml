# Following from a start off the safe distance, drawn from the run's seed: the gap is
# a range, so another seed gives another start (fuzzyacc suite --seed).
description: close a gap drawn from 20-70 m behind a lead at 70 km/h
duration_s: 60
run: {seed: 7}
host: {speed_kmh: 70, set_speed_kmh: 90, profile: iso15622}
lead: {gap_m: {min: 20, max: 70}, speed_kmh: 70}
