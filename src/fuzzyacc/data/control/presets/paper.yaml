# The paper's structure (`--settings paper`): the following PID's derivative on the
# spacing error, its gains as they reproduce the paper's four tests, and no approach
# planner. The shipped defaults differ where the paper's structure cannot be string
# stable or ride gently (docs/control.md); everything else is the defaults'.
following:
  base_gains: [0.07779, 0.001651, 0.3312]  # Kp (1/s^2), Ki (1/s^3), Kd (1/s): damping
                                 # ~0.66 at a 1.5 s time gap
  derivative_on: error           # dE2/dt = Vr - h a: the host's acceleration damps the loop
  error_limits: [-.inf, .inf]    # m: the error as it is
  derivative_filter: 0.3         # s: E2 moves with d_safe(v), so with every gear shift's
                                 # speed wobble; 0.3 s keeps most of it out of the command
approach:
  enabled: false
floor_lead_need: true            # the floor's need of the lead's braking
floor_stop_horizon: .inf         # s: its stopping need for any lead braking to a stop
