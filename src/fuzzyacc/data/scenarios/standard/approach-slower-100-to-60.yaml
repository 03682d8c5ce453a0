# Approach a slower vehicle: from 100 km/h on one at 60 km/h first seen at 150 m.
description: approach a vehicle at 60 km/h from 100 km/h, 160 m ahead at the start
duration_s: 50
host: {speed_kmh: 100, set_speed_kmh: 100, profile: iso15622}
lead: {gap_m: 160, speed_kmh: 60}
