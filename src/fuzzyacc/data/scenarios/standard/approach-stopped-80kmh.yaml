# Approach a stopped vehicle from 80 km/h; the radar sees it from 150 m. Within
# authority: stopping in 147 m from 80 km/h needs 1.68 m/s².
description: approach a stopped vehicle from 80 km/h, stop behind it
duration_s: 60
host: {speed_kmh: 80, set_speed_kmh: 80, profile: iso15622}
lead: {gap_m: 250, speed_kmh: 0}
