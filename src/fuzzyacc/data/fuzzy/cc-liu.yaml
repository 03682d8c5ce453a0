# Cruise control (CC) gain corrections: the classic fuzzy-PID self-tuning tables.
#
# Source: Liu Jinkun, "Advanced PID Control and MATLAB Simulation", as copied in the
# project reference (fuzzy-rules.md); the paper gives only prose for its CC rules and
# these tables follow it. Rows: speed error e = E1 = v_set - v; columns: its rate ec.
# Outputs are corrections (dKp, dKi, dKd) added to the base gains. The one cell that
# varies between copies, dKd at (e = PM, ec = NM), is NS as in most copies.
#
# Membership functions, universes and inference as in fc-paper.yaml: seven triangles
# on the normalised universe [-3, 3], Mamdani min/max, exact centroid. Liu's output
# ranges (dKp in ±0.3, dKi in ±0.06, dKd in ±3) are output scaling factors of the
# controller.
name: cc-liu
description: Classic fuzzy-PID tables (Liu), e x ec -> dKp, dKi, dKd
conjunction: min
disjunction: max
implication: min
aggregation: max
defuzzifier: centroid
default: 0.0
inputs:
  e:
    range: [-3, 3]
    terms: &seven
      NB: [trimf, -3, -3, -2]
      NM: [trimf, -3, -2, -1]
      NS: [trimf, -2, -1, 0]
      ZO: [trimf, -1, 0, 1]
      PS: [trimf, 0, 1, 2]
      PM: [trimf, 1, 2, 3]
      PB: [trimf, 2, 3, 3]
  ec: {range: [-3, 3], terms: *seven}
outputs:
  dKp: {range: [-3, 3], terms: *seven}
  dKi: {range: [-3, 3], terms: *seven}
  dKd: {range: [-3, 3], terms: *seven}
tables:
  - rows: e
    columns: ec
    outputs: [dKp]
    cells:
      NB: [PB, PB, PM, PM, PS, ZO, ZO]
      NM: [PB, PB, PM, PS, PS, ZO, NS]
      NS: [PM, PM, PM, PS, ZO, NS, NS]
      ZO: [PM, PM, PS, ZO, NS, NM, NM]
      PS: [PS, PS, ZO, NS, NS, NM, NM]
      PM: [PS, ZO, NS, NM, NM, NM, NB]
      PB: [ZO, ZO, NM, NM, NM, NB, NB]
  - rows: e
    columns: ec
    outputs: [dKi]
    cells:
      NB: [NB, NB, NM, NM, NS, ZO, ZO]
      NM: [NB, NB, NM, NS, NS, ZO, ZO]
      NS: [NB, NM, NS, NS, ZO, PS, PS]
      ZO: [NM, NM, NS, ZO, PS, PM, PM]
      PS: [NM, NS, ZO, PS, PS, PM, PB]
      PM: [ZO, ZO, PS, PS, PM, PB, PB]
      PB: [ZO, ZO, PS, PM, PM, PB, PB]
  - rows: e
    columns: ec
    outputs: [dKd]
    cells:
      NB: [PS, NS, NB, NB, NB, NM, PS]
      NM: [PS, NS, NB, NM, NM, NS, ZO]
      NS: [ZO, NS, NM, NM, NS, NS, ZO]
      ZO: [ZO, NS, NS, NS, NS, NS, ZO]
      PS: [ZO, ZO, ZO, ZO, ZO, ZO, ZO]
      PM: [PB, NS, PS, PS, PS, PS, PB]
      PB: [PB, PM, PM, PM, PS, PS, PB]
