# Approach a slower vehicle at motorway speed.
description: approach a vehicle at 80 km/h from 130 km/h, 160 m ahead at the start
duration_s: 50
host: {speed_kmh: 130, set_speed_kmh: 130, profile: iso15622}
lead: {gap_m: 160, speed_kmh: 80}
