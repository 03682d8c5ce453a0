"""Peer side of bench/fuzzy.py, run in .venv-peers (the peers need numpy < 2).

Reads {"rules": [[E2, Vr, Kp, Ki, Kd], ...], "inputs": [[e2, vr], ...]} on stdin and prints
JSON timings per peer: batch (evaluations/s) and single call (µs).
"""

import json
import sys
import time
import warnings

import numpy as np

warnings.filterwarnings("ignore")
TERMS = ["NB", "NM", "NS", "ZO", "PS", "PM", "PB"]
OUTS = ["Kp", "Ki", "Kd"]
job = json.load(sys.stdin)
X = np.asarray(job["inputs"], dtype=float)


def corners(k):
    return max(-3, k - 4), k - 3, min(3, k - 2)


def best(fn, repeats=3):
    times = []
    for _ in range(repeats):
        t = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t)
    return min(times)


def pyfuzzylite():
    import fuzzylite as fl

    def var(cls, name, **kw):
        v = cls(name=name, minimum=-3.0, maximum=3.0, **kw)
        v.terms = [fl.Triangle(t, *corners(k)) for k, t in enumerate(TERMS)]
        return v

    outs = [
        var(fl.OutputVariable, n, aggregation=fl.Maximum(), defuzzifier=fl.Centroid()) for n in OUTS
    ]
    rules = [
        fl.Rule.create(
            f"if E2 is {r[0]} and Vr is {r[1]} then "
            + " and ".join(f"{o} is {t}" for o, t in zip(OUTS, r[2:]))
        )
        for r in job["rules"]
    ]
    engine = fl.Engine(
        input_variables=[var(fl.InputVariable, n) for n in ("E2", "Vr")],
        output_variables=outs,
        rule_blocks=[
            fl.RuleBlock(
                conjunction=fl.Minimum(),
                implication=fl.Minimum(),
                activation=fl.General(),
                rules=rules,
            )
        ],
    )

    def run(x):
        engine.input_values = x
        engine.process()
        return engine.output_values

    nb, ns = 2000, 200
    batch = best(lambda: run(X[:nb]))
    single = best(lambda: [run(X[i : i + 1]) for i in range(ns)])
    return {
        "batch_evals_per_s": nb / batch,
        "single_call_us": single / ns * 1e6,
        "batch_size": nb,
        "single_calls": ns,
    }


def skfuzzy():
    import skfuzzy as fuzz
    from skfuzzy import control as ctrl

    universe = np.linspace(-3, 3, 601)

    def var(cls, name):
        v = cls(universe, name)
        for k, t in enumerate(TERMS):
            v[t] = fuzz.trimf(universe, list(corners(k)))
        return v

    e2, vr = var(ctrl.Antecedent, "E2"), var(ctrl.Antecedent, "Vr")
    outs = {n: var(ctrl.Consequent, n) for n in OUTS}
    rules = [
        ctrl.Rule(e2[r[0]] & vr[r[1]], tuple(outs[o][t] for o, t in zip(OUTS, r[2:])))
        for r in job["rules"]
    ]
    sim = ctrl.ControlSystemSimulation(ctrl.ControlSystem(rules), cache=False)

    def one(a, b):
        sim.input["E2"], sim.input["Vr"] = a, b
        sim.compute()
        return [sim.output[o] for o in OUTS]

    # the array path fails on this rule base: Ki never uses PB (scikit-fuzzy #313),
    # so a batch is a loop of single calls
    n = 60
    t = best(lambda: [one(a, b) for a, b in X[:n]])
    return {
        "batch_evals_per_s": n / t,
        "single_call_us": t / n * 1e6,
        "batch_size": n,
        "single_calls": n,
        "note": "no array path (scikit-fuzzy #313): batch = loop",
    }


def simpful():
    import simpful as sf

    fs = sf.FuzzySystem(show_banner=False, verbose=False)
    for name in ("E2", "Vr", *OUTS):
        sets = [sf.TriangleFuzzySet(*corners(k), term=t) for k, t in enumerate(TERMS)]
        fs.add_linguistic_variable(name, sf.LinguisticVariable(sets, universe_of_discourse=[-3, 3]))
    fs.add_rules(
        [
            f"IF (E2 IS {r[0]}) AND (Vr IS {r[1]}) THEN ({o} IS {t})"
            for r in job["rules"]
            for o, t in zip(OUTS, r[2:])
        ],
        verbose=False,
    )

    def one(a, b):
        fs.set_variable("E2", a, verbose=False)
        fs.set_variable("Vr", b, verbose=False)
        return fs.Mamdani_inference(OUTS, verbose=False)

    n = 20
    t = best(lambda: [one(a, b) for a, b in X[:n]], repeats=2)
    return {
        "batch_evals_per_s": n / t,
        "single_call_us": t / n * 1e6,
        "batch_size": n,
        "single_calls": n,
        "note": "no batch API: batch = loop",
    }


print(
    json.dumps(
        {
            "numpy": np.__version__,
            "peers": {
                "pyfuzzylite": pyfuzzylite(),
                "scikit-fuzzy": skfuzzy(),
                "simpful": simpful(),
            },
        }
    )
)
