# Following control (FC) gain schedule: the paper's Figure 13 rule table.
#
# Source: "Vehicle ACC Control Based on Fuzzy PID", Figure 13 (49 rules), as copied in
# the project reference (fuzzy-rules.md). Rows: spacing deviation E2 = d - d_safe;
# columns: relative speed Vr = v_lead - v. Each cell holds (Kp2, Ki2, Kd2).
#
# Membership functions: the paper names none. Seven triangles with peaks at the
# integers of the normalised universe [-3, 3], each reaching zero at its neighbours'
# peaks (a strong partition: memberships sum to 1 everywhere), with half triangles at
# the ends. This is the usual choice of the fuzzy-PID literature the paper follows.
# Inputs are mapped onto [-3, 3] and outputs back from it by scaling factors that
# belong to the controller, not to this file.
# Inference: Mamdani, AND = min, implication = min, aggregation = max, centroid
# (computed exactly: see docs/fuzzy.md).
name: fc-paper
description: Paper's FC fuzzy gain table (Figure 13), E2 x Vr -> Kp2, Ki2, Kd2
conjunction: min
disjunction: max
implication: min
aggregation: max
defuzzifier: centroid
default: 0.0
inputs:
  E2:
    range: [-3, 3]
    terms: &seven
      NB: [trimf, -3, -3, -2]
      NM: [trimf, -3, -2, -1]
      NS: [trimf, -2, -1, 0]
      ZO: [trimf, -1, 0, 1]
      PS: [trimf, 0, 1, 2]
      PM: [trimf, 1, 2, 3]
      PB: [trimf, 2, 3, 3]
  Vr: {range: [-3, 3], terms: *seven}
outputs:
  Kp: {range: [-3, 3], terms: *seven}
  Ki: {range: [-3, 3], terms: *seven}
  Kd: {range: [-3, 3], terms: *seven}
table:
  rows: E2
  columns: Vr
  outputs: [Kp, Ki, Kd]
  column_terms: [NB, NM, NS, ZO, PS, PM, PB]
  cells:
    NB: [PB NS PS, PB NS PS, PM ZO ZO, PM PS ZO, PS PS NS, PS PM NS, ZO PM NM]
    NM: [PM NM NS, PM NM NS, PS NS ZO, PS NS ZO, ZO ZO PS, NS ZO PS, NM PS PM]
    NS: [PS NS ZO, PS NS ZO, ZO ZO PS, ZO PS PS, NS PS PM, NM PM PM, NB PM PB]
    ZO: [ZO NS NM, ZO NS NM, NS NM NS, NS NM ZO, NM NM ZO, NM NM PS, NB NB PM]
    PS: [PS NS ZO, PS NS ZO, ZO ZO PS, ZO PS PS, NS PS PM, NM PM PM, NB PM PB]
    PM: [PM NM NS, PM NM NS, PS NS ZO, PS NS ZO, ZO ZO PS, NS ZO PS, NM PS PM]
    PB: [PB NS PS, PB NS PS, PM ZO ZO, PM PS ZO, PS PS NS, PS PM NS, ZO PM NM]
