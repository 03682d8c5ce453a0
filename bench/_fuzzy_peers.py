"""The paper's FC rule base built by hand in each peer library, run in .venv-peers.

Imported by tests/peers/paper_fc.py (agreement) and run by bench/fuzzy.py (speed): reads
{"rules": [[E2, Vr, Kp, Ki, Kd], ...], "inputs": [[e2, vr], ...]} on stdin and prints JSON
timings per peer, batch (evaluations/s) and single call (µs). Seven triangles with peaks
at -3..3 on [-3, 3], min/max, centroid, as in fc-paper.yaml.
"""

import json
import sys
import time
import warnings

import numpy as np

TERMS = ["NB", "NM", "NS", "ZO", "PS", "PM", "PB"]
OUTS = ["Kp", "Ki", "Kd"]


def corners(k):
    return max(-3, k - 4), k - 3, min(3, k - 2)


def rule_text(r):
    return f"if E2 is {r[0]} and Vr is {r[1]} then " + " and ".join(
        f"{o} is {t}" for o, t in zip(OUTS, r[2:])
    )


def pyfuzzylite(rules, resolution=1000):
    """Batch evaluator ``f(x) -> (n, 3)`` built with pyfuzzylite."""
    import fuzzylite as fl

    def var(cls, name, **kw):
        v = cls(name=name, minimum=-3.0, maximum=3.0, **kw)
        v.terms = [fl.Triangle(t, *corners(k)) for k, t in enumerate(TERMS)]
        return v

    engine = fl.Engine(
        input_variables=[var(fl.InputVariable, n) for n in ("E2", "Vr")],
        output_variables=[
            var(fl.OutputVariable, n, aggregation=fl.Maximum(), defuzzifier=fl.Centroid(resolution))
            for n in OUTS
        ],
        rule_blocks=[
            fl.RuleBlock(
                conjunction=fl.Minimum(),
                implication=fl.Minimum(),
                activation=fl.General(),
                rules=[fl.Rule.create(rule_text(r)) for r in rules],
            )
        ],
    )

    def run(x):
        engine.input_values = np.atleast_2d(x)
        engine.process()
        return np.atleast_2d(engine.output_values)

    return run


def skfuzzy(rules, points=601):
    """Single-sample evaluator ``f(e2, vr) -> [Kp, Ki, Kd]`` built with scikit-fuzzy.

    Its array path fails on this rule base (Ki never uses PB: scikit-fuzzy #313).
    """
    import skfuzzy as fuzz
    from skfuzzy import control as ctrl

    universe = np.linspace(-3, 3, points)

    def var(cls, name):
        v = cls(universe, name)
        for k, t in enumerate(TERMS):
            v[t] = fuzz.trimf(universe, list(corners(k)))
        return v

    e2, vr = var(ctrl.Antecedent, "E2"), var(ctrl.Antecedent, "Vr")
    outs = {n: var(ctrl.Consequent, n) for n in OUTS}
    sim = ctrl.ControlSystemSimulation(
        ctrl.ControlSystem(
            [
                ctrl.Rule(e2[r[0]] & vr[r[1]], tuple(outs[o][t] for o, t in zip(OUTS, r[2:])))
                for r in rules
            ]
        ),
        cache=False,
    )

    def one(a, b):
        sim.input["E2"], sim.input["Vr"] = a, b
        sim.compute()
        return [sim.output[o] for o in OUTS]

    return one


def simpful(rules):
    """Single-sample evaluator built with simpful (no batch API)."""
    import simpful as sf

    fs = sf.FuzzySystem(show_banner=False, verbose=False)
    for name in ("E2", "Vr", *OUTS):
        sets = [sf.TriangleFuzzySet(*corners(k), term=t) for k, t in enumerate(TERMS)]
        fs.add_linguistic_variable(name, sf.LinguisticVariable(sets, universe_of_discourse=[-3, 3]))
    fs.add_rules(
        [
            f"IF (E2 IS {r[0]}) AND (Vr IS {r[1]}) THEN ({o} IS {t})"
            for r in rules
            for o, t in zip(OUTS, r[2:])
        ],
        verbose=False,
    )

    def one(a, b):
        fs.set_variable("E2", a, verbose=False)
        fs.set_variable("Vr", b, verbose=False)
        return fs.Mamdani_inference(OUTS, verbose=False)

    return one


def best(fn, repeats=3):
    times = []
    for _ in range(repeats):
        t = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t)
    return min(times)


def timings(rules, x):
    batch_fl = pyfuzzylite(rules)
    nb, ns = 2000, 200
    out = {
        "pyfuzzylite": {
            "batch_evals_per_s": nb / best(lambda: batch_fl(x[:nb])),
            "single_call_us": best(lambda: [batch_fl(x[i : i + 1]) for i in range(ns)]) / ns * 1e6,
            "batch_size": nb,
            "single_calls": ns,
        }
    }
    for name, build, n, note in (
        ("scikit-fuzzy", skfuzzy, 60, "no array path (scikit-fuzzy #313): batch = loop"),
        ("simpful", simpful, 20, "no batch API: batch = loop"),
    ):
        one = build(rules)
        t = best(lambda one=one, n=n: [one(a, b) for a, b in x[:n]], repeats=2)
        out[name] = {
            "batch_evals_per_s": n / t,
            "single_call_us": t / n * 1e6,
            "batch_size": n,
            "single_calls": n,
            "note": note,
        }
    return out


if __name__ == "__main__":
    warnings.filterwarnings("ignore")
    job = json.load(sys.stdin)
    x = np.asarray(job["inputs"], dtype=float)
    print(json.dumps({"numpy": np.__version__, "peers": timings(job["rules"], x)}))
