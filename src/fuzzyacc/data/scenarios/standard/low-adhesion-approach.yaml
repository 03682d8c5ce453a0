# A wet road with low adhesion (0.5 of dry): approach a vehicle at 40 km/h from
# 90 km/h, first seen at 150 m.
description: at adhesion 0.5, approach a vehicle at 40 km/h from 90 km/h
duration_s: 50
host: {speed_kmh: 90, set_speed_kmh: 90, profile: iso15622}
road: {adhesion: 0.5}
lead: {gap_m: 170, speed_kmh: 40}
