"""Peer-environment helper: the paper's FC rule base built by hand in the peers.

stdin (JSON): {"rules": [[E2 term, Vr term, Kp, Ki, Kd], ...], "inputs": [[e2, vr], ...],
"skfuzzy_points": N}. stdout: {"pyfuzzylite": [[Kp, Ki, Kd], ...], "skfuzzy": [...]}.
Seven triangles with peaks at -3..3 on [-3, 3], min/max, centroid, as in fc-paper.yaml.
"""

import json
import sys

import fuzzylite as fl
import numpy as np
import skfuzzy as fuzz
from skfuzzy import control as ctrl

TERMS = ["NB", "NM", "NS", "ZO", "PS", "PM", "PB"]
OUTS = ["Kp", "Ki", "Kd"]
job = json.load(sys.stdin)
x = np.asarray(job["inputs"], dtype=float)


def corners(k):
    peak = k - 3
    return max(-3, peak - 1), peak, min(3, peak + 1)


def with_pyfuzzylite():
    def variable(cls, name, **kw):
        v = cls(name=name, minimum=-3.0, maximum=3.0, **kw)
        v.terms = [fl.Triangle(t, *corners(k)) for k, t in enumerate(TERMS)]
        return v

    engine = fl.Engine(
        name="fc",
        input_variables=[variable(fl.InputVariable, n) for n in ("E2", "Vr")],
        output_variables=[
            variable(
                fl.OutputVariable,
                n,
                aggregation=fl.Maximum(),
                defuzzifier=fl.Centroid(job.get("fuzzylite_resolution", 1000)),
            )
            for n in OUTS
        ],
        rule_blocks=[
            fl.RuleBlock(
                conjunction=fl.Minimum(),
                implication=fl.Minimum(),
                activation=fl.General(),
                rules=[
                    fl.Rule.create(
                        f"if E2 is {r[0]} and Vr is {r[1]} then "
                        + " and ".join(f"{o} is {t}" for o, t in zip(OUTS, r[2:]))
                    )
                    for r in job["rules"]
                ],
            )
        ],
    )
    engine.input_values = x
    engine.process()
    return np.atleast_2d(engine.output_values).tolist()


def with_skfuzzy():
    universe = np.linspace(-3, 3, job["skfuzzy_points"])

    def variable(cls, name):
        v = cls(universe, name)
        for k, t in enumerate(TERMS):
            v[t] = fuzz.trimf(universe, list(corners(k)))
        return v

    e2, vr = variable(ctrl.Antecedent, "E2"), variable(ctrl.Antecedent, "Vr")
    outs = {n: variable(ctrl.Consequent, n) for n in OUTS}
    rules = [
        ctrl.Rule(e2[r[0]] & vr[r[1]], tuple(outs[o][t] for o, t in zip(OUTS, r[2:])))
        for r in job["rules"]
    ]
    sim = ctrl.ControlSystemSimulation(ctrl.ControlSystem(rules))
    result = []
    for a, b in x:  # scalar path: the array path crashes on unused terms (skfuzzy #313)
        sim.input["E2"], sim.input["Vr"] = a, b
        sim.compute()
        result.append([sim.output[o] for o in OUTS])
    return result


print(json.dumps({"pyfuzzylite": with_pyfuzzylite(), "skfuzzy": with_skfuzzy()}))
