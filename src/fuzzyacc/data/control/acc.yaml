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
# Fuzzy PIDs: K = K0 + scale * dK, dK from the fuzzy engine on the normalised universe
# [-3, 3]; inputs are mapped there by input_scale (quantisation gains), clipped at the
# ends. The paper gives none of these numbers: they were chosen by a random search over
# closed-loop runs of the paper's tests, stop and go and the standard suite
# (docs/control.md) [fit].
cruise:                  # CC: speed error e = v_set - v (m/s), its rate ec (m/s^2)
  engine: cc-liu
  input_scale: [0.3, 0.3]        # 10 m/s and 10 m/s^2 reach the universe's ends
  base_gains: [0.74, 0.37, 0.1]  # Kp (1/s), Ki (1/s^2), Kd (-)
  output_scale: [0.12, 0.07, 0.03]  # +-0.36, +-0.21, +-0.09 at the universe's ends
  integral_band: 1.0             # m/s: the integral acts near the set speed only
  command_limits: [-0.85, 1.6]   # m/s^2: cruise comfort limits (docs/control.md)
  derivative_filter: 0.1         # s: time constant of the measurement filter
following:               # FC: spacing deviation E2 = d - d_safe (m), Vr = v_lead - v (m/s)
  engine: fc-paper
  input_scale: [0.01813, 0.02713]  # 165 m and 111 m/s reach the universe's ends
  base_gains: [0.07779, 0.001651, 0.3312]  # Kp (1/s^2), Ki (1/s^3), Kd (1/s): damping
                                 # ~0.66 at a 1.5 s time gap (docs/control.md)
  output_scale: [0.001068, 0.00007595, 0.3445]  # at the ends: Kp +-4 %, Ki +-14 %,
                                 # Kd +-312 % (clipped at 0): the schedule is mostly Kd
  integral_band: 5.0             # m: the integral acts near the safe distance only
  derivative_filter: 0.3         # s: E2 moves with d_safe(v), so with every gear shift's
                                 # speed wobble; 0.3 s keeps most of it out of the command
# bumpless transfer: the controller taking over starts from the applied command and the
# difference fades with this time constant (s) [est]
transfer_time_constant: 1.5
# stop and go: below stop_speed behind a lead slower than go_speed the car holds with
# hold_accel (brakes on: no creep on the converter's idle torque); the lead moving off
# faster than go_speed releases it [est]
standstill:
  stop_speed: 0.3        # m/s
  go_speed: 1.0          # m/s
  hold_accel: -1.5       # m/s^2
# closing in, the command is never above the constant deceleration that removes the
# closing speed before the gap falls to the standstill gap, -Vr^2 / (2 (d - d0)): the
# kinematic floor production ACCs keep under their comfort controller [est]
kinematic_floor: true
lead_accel_time_constant: 0.5  # s: filter of the lead's estimated acceleration [est]
# the floor is the lower of two needs, the lead's braking and the closing speed's own;
# each rises by these per m/s of opening speed and per m of gap beyond the safe
# distance, so it acts only on a real threat and never switches on with a jump; for the
# closing need the gap surplus counts only while barely closing (its share falls as
# exp(-closing speed / floor_closing_speed)): a long gap closed fast still brakes [est]
floor_relaxation: [1.0, 0.2]   # 1/s, 1/s^2
floor_closing_speed: 2.0       # m/s
# the floor binds at once (it is not faded in like a change of controller) but pulls the
# command down at most this fast: ISO 15622's comfort jerk at speed, so no step in the
# command exceeds it [est]
floor_jerk: 2.5                # m/s^3
# a third need, behind a lead that brakes harder than this (beyond gentle service
# braking: it may be stopping): the deceleration that stops the host at the standstill
# gap behind where the lead will stop. It binds when the host comes in fast on a lead
# braking to a stop (a gap closed at speed, US06's last stop); below the threshold the
# lead's own braking (relaxed as above) is the need, as in steady following [est]
floor_lead_braking: 1.0        # m/s^2
# target track: a target the radar loses (a dropout, a glint) is held this long, its
# range extrapolated with its last range rate, before the ACC goes back to cruise, as
# production radars track targets through short losses [est]
target_hold: 0.5               # s
# a range this far from where the track expects it (last range plus range rate times the
# step) is another vehicle (a cut-in ahead of the target, a cut-out revealing one
# further on): the ACC takes it as a new target, as when one appears, so its filters
# and the lead's estimated acceleration start afresh rather than from a jump [est]
target_jump: 3.0               # m
# fuzzy evaluation in the closed loop: 0 evaluates the engines exactly (exact centroids)
# at every step; N >= 2 interpolates their outputs bilinearly on an N x N table over the
# input universes instead, about a fifth faster for large batches (docs/control.md#time).
# At 241 points the paper's tests stay within 0.005 km/h and 0.003 m/s^2 of exact
# evaluation (tests/sim/test_gain_table.py); results are always reported from exact
# evaluation.
gain_table: 0
