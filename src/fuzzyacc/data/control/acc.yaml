# ACC upper-controller settings: saturation profiles and safe-distance policies.
# SI units (m, s, m/s, m/s^2, m/s^3).
saturation:
  paper:                 # the paper's saturation block: +-3 m/s^2
    a_min: -3.0
    a_max: 3.0
  iso15622:              # ISO 15622 limits, ISO 22179 jerk (standards-and-peers.md)
    a_min: -3.5
    a_max: 2.0
    jerk_low_speed: 5.0  # m/s^3 at and below speed_low
    jerk_high_speed: 2.5 # m/s^3 at and above speed_high
    speed_low: 5.0
    speed_high: 20.0
safe_distance:
  constant-time-gap:     # ISO 15622 style; 1.5 s lies in the selectable 1.5-2.2 s band
    standstill_gap: 3.0
    time_gap: 1.5
  variable-headway:      # headway grows when closing in or braking [est]
    standstill_gap: 3.0
    time_gap: 1.5
    closing_gain: 0.05   # s per m/s of closing speed
    braking_gain: 0.1    # s per m/s^2 of deceleration
    min_time_gap: 1.0
    max_time_gap: 2.5
  paper:                 # calibrated: 79 m behind a lead at 80 km/h = 3 m + 3.42 s * 22.2 m/s
    standstill_gap: 3.0
    time_gap: 3.42
