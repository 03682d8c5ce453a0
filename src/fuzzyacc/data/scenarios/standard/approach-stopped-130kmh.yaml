# Beyond authority: stopping from 130 km/h in the radar's 147 m needs 4.4 m/s², more than
# ACC's 3.5 m/s² (ISO 15622 does not ask ACC to react to stationary objects); the ACC
# must raise a takeover request, not collide silently.
description: approach a stopped vehicle from 130 km/h (needs 4.4 m/s²)
duration_s: 40
beyond_authority: true
host: {speed_kmh: 130, set_speed_kmh: 130, profile: iso15622}
lead: {gap_m: 300, speed_kmh: 0}
