# FC settings with which the fuzzy PID beats the fixed-gain PID (the same structure with
# these base gains) on all four of the paper's tests, keeps the paper's figures as the
# shipped settings do (the same five misses) and stops 2-5 m behind in stop and go.
# Found by a random search over the FC's base gains and scales (docs/control.md,
# "Fuzzy PID against the fixed-gain PID"); not the default, which every reported figure
# comes from.
# Run: fuzzyacc run paper --settings examples/fc-beats-pid.yaml
#      fuzzyacc run paper --settings examples/fc-beats-pid.yaml --controller pid
following:
  input_scale: [0.0200, 0.0851]     # 150 m and 35 m/s reach the universe's ends
  base_gains: [0.0915, 0.00153, 0.340]
  output_scale: [0.00326, 0.0000179, 0.441]  # at the ends: Kp +-11 %, Ki +-4 %, Kd +-390 % (clipped at 0)
