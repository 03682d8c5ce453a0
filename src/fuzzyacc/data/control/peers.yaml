# Peer controllers' parameters (reference/standards-and-peers.md).
#
# SUMO's "ACC" car-following model: Milanes & Shladover (2014) as SUMO's MSCFModel_ACC
# implements it. Spacing error e = gap - time_gap * v, relative speed dv = v_lead - v.
sumo-acc:
  time_gap: 1.0               # s (SUMO's tau default)
  speed_gain: 0.4             # 1/s: speed control, a = k (v_set - v)
  speed_control_gap: 120.0    # m: above, speed control
  gap_control_gap: 100.0      # m: below, gap control; between, the previous mode holds
  # gap control, three regimes: (dv gain 1/s, e gain 1/s^2)
  settled: [0.07, 0.23]       # |e| < settled_gap and |v - v_set| < settled_speed
  too_close: [0.23, 0.8]      # e < 0
  closing: [0.8, 0.04]        # otherwise: closing the gap
  settled_gap: 0.2            # m
  settled_speed: 0.1          # m/s
# The Intelligent Driver Model (Treiber, Hennecke, Helbing 2000), the usual human-like
# reference; Treiber and Kesting's textbook values for a car on a motorway.
idm:
  time_gap: 1.5               # s, T
  standstill_gap: 2.0         # m, s0
  max_accel: 1.0              # m/s^2, a
  comfort_decel: 1.5          # m/s^2, b
  exponent: 4.0               # delta
