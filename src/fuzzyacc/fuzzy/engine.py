"""The fuzzy inference engine: Mamdani and Takagi-Sugeno, batch first.

>>> out = engine.evaluate({"E2": e2, "Vr": vr})      # dict of arrays, any common shape
>>> y = engine(np.column_stack([e2, vr]))             # (..., n_inputs) -> (..., n_outputs)

Evaluation follows fuzzylite's semantics (General activation): a rule's degree is its
weight times its antecedent; each consequent activates its term with that degree (after
the consequent's hedges); an output aggregates its activated terms and defuzzifies. Rule
bases of flat rules (one connective each) over piecewise-linear inputs run in one compiled
kernel; anything else runs on the general numpy path, which gives the same numbers.
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Mapping, Sequence

import numpy as np

from ..errors import did_you_mean
from . import defuzz
from ._plan import Plan, build_plan
from .errors import FuzzyError
from .hedges import HEDGES
from .norms import SNORMS, TNORMS
from .rules import Connective, Proposition
from .terms import Term
from .variables import InputVariable, OutputVariable, RuleBlock, _Activation


class Engine:
    """A fuzzy inference system.

    Parameters
    ----------
    inputs, outputs : sequences of :class:`InputVariable`, :class:`OutputVariable`
    blocks : sequence of :class:`RuleBlock`
    name, description : str
    """

    def __init__(
        self,
        inputs: Sequence[InputVariable],
        outputs: Sequence[OutputVariable],
        blocks: Sequence[RuleBlock],
        name: str = "engine",
        description: str = "",
    ):
        self.name = name
        self.description = description
        self.inputs = list(inputs)
        self.outputs = list(outputs)
        self.blocks = list(blocks)
        self._check()
        self._geometry: dict[str, defuzz.PLGeometry] = {}
        for out in self.outputs:
            vertices = [t.vertices() for t in out.terms.values()]
            if not out.is_weighted and all(v is not None for v in vertices):
                self._geometry[out.name] = defuzz.PLGeometry(vertices, *out.range)
        self.plan: Plan | None = build_plan(self)
        self._previous = {o.name: math.nan for o in self.outputs}
        # output post-processing, prepared once: the single-sample path is hot
        self._lock_previous = [k for k, o in enumerate(self.outputs) if o.lock_previous]
        self._defaults = np.array([o.default for o in self.outputs])
        self._has_default = not np.isnan(self._defaults).all()
        lo = np.array([o.range[0] if o.lock_range else -np.inf for o in self.outputs])
        hi = np.array([o.range[1] if o.lock_range else np.inf for o in self.outputs])
        self._lock_range = (lo, hi) if any(o.lock_range for o in self.outputs) else None

    # -- validation -------------------------------------------------------------------
    def _check(self) -> None:
        names = [v.name for v in self.inputs + self.outputs]
        dup = {n for n in names if names.count(n) > 1}
        if dup:
            raise FuzzyError(f"engine '{self.name}': duplicate variable names {sorted(dup)}")
        if not self.inputs or not self.outputs:
            raise FuzzyError(f"engine '{self.name}' needs at least one input and one output")
        ins = {v.name: v for v in self.inputs}
        outs = {v.name: v for v in self.outputs}
        for block in self.blocks:
            for rule in block.rules:
                for p in rule.propositions():
                    if p.variable in outs:
                        raise FuzzyError(
                            f"rule '{rule.text()}': output '{p.variable}' in an antecedent "
                            "(chained engines) is not supported"
                        )
                    self._check_prop(rule, p, ins, "input")
                for p in rule.consequents:
                    self._check_prop(rule, p, outs, "output")
                    if not outs[p.variable].is_weighted and block.implication is None:
                        raise FuzzyError(
                            f"rule block '{block.name}' needs an implication for "
                            f"Mamdani output '{p.variable}'"
                        )

    @staticmethod
    def _check_prop(rule, p: Proposition, variables, kind: str) -> None:
        if p.variable not in variables:
            raise FuzzyError(f"rule '{rule.text()}': no {kind} variable '{p.variable}'")
        if p.term and p.term not in variables[p.variable].terms:
            raise FuzzyError(
                f"rule '{rule.text()}': {kind} '{p.variable}' has no term '{p.term}' "
                f"(terms: {', '.join(variables[p.variable].terms)})"
            )

    # -- public helpers ---------------------------------------------------------------
    @property
    def input_names(self) -> list[str]:
        return [v.name for v in self.inputs]

    @property
    def output_names(self) -> list[str]:
        return [v.name for v in self.outputs]

    @property
    def rules(self):
        return [r for b in self.blocks for r in b.rules]

    def is_exact(self, output: str) -> bool:
        """Whether ``output`` is defuzzified exactly (no sampling of its universe)."""
        out = self._output(output)
        return out.is_weighted or (out.resolution is None and self.exact_ok(out))

    def _output(self, name: str) -> OutputVariable:
        for o in self.outputs:
            if o.name == name:
                return o
        raise FuzzyError(f"engine '{self.name}' has no output '{name}'")

    def with_outputs(self, **changes) -> Engine:
        """A copy with every output variable's fields changed, e.g. ``resolution=1000``."""
        outputs = [dataclasses.replace(o, **changes) for o in self.outputs]
        return Engine(self.inputs, outputs, self.blocks, self.name, self.description)

    def with_blocks(self, **changes) -> Engine:
        """A copy with every rule block's fields changed, e.g. ``threshold=1e-6``."""
        blocks = [dataclasses.replace(b, **changes) for b in self.blocks]
        return Engine(self.inputs, self.outputs, blocks, self.name, self.description)

    def reset(self) -> None:
        """Forget the previous outputs kept for ``lock_previous``."""
        self._previous = {o.name: math.nan for o in self.outputs}

    # -- evaluation -------------------------------------------------------------------
    def __call__(self, x):
        """Evaluate on an array ``(..., n_inputs)``; returns ``(..., n_outputs)``."""
        x = np.asarray(x, dtype=float)
        if x.ndim == 0 or x.shape[-1] != len(self.inputs):
            raise FuzzyError(
                f"engine '{self.name}': expected inputs with last axis {len(self.inputs)} "
                f"({', '.join(self.input_names)}), got shape {x.shape}"
            )
        flat = x.reshape(-1, len(self.inputs))
        return self._evaluate_flat(flat).reshape(*x.shape[:-1], len(self.outputs))

    def evaluate(self, inputs: Mapping[str, object]) -> dict[str, np.ndarray | float]:
        """Evaluate on named inputs (arrays broadcast together); returns named outputs,
        arrays of the inputs' common shape, or floats when every input is a scalar."""
        missing = [n for n in self.input_names if n not in inputs]
        extra = [n for n in inputs if n not in self.input_names]
        if missing or extra:
            # one unknown in place of one missing: that is the one meant
            one_for_one = len(extra) == len(missing) == 1
            hint = did_you_mean(extra[0], missing or self.input_names) if extra else ""
            if one_for_one:
                hint = f" (did you mean {missing[0]}?)"
            raise FuzzyError(
                f"engine '{self.name}': inputs {self.input_names} expected"
                + (f"; missing {missing}" if missing else "")
                + (f"; unknown {extra}{hint}" if extra else "")
            )
        arrays = np.broadcast_arrays(
            *(np.asarray(inputs[n], dtype=float) for n in self.input_names)
        )
        shape = arrays[0].shape
        flat = np.stack([a.reshape(-1) for a in arrays], axis=1)
        y = self._evaluate_flat(flat)
        if shape == ():
            return {o.name: float(y[0, k]) for k, o in enumerate(self.outputs)}
        return {o.name: y[:, k].reshape(shape) for k, o in enumerate(self.outputs)}

    def _evaluate_flat(self, x: np.ndarray) -> np.ndarray:
        if self.plan is not None:
            y, bad = self.plan.run(x)  # defaults are applied in the kernel
            if bad:
                self._refuse_nonfinite(x)
            return self._finish(y, defaults=False)
        self._refuse_nonfinite(x)
        return self._finish(self._evaluate_numpy(x))

    def _refuse_nonfinite(self, x: np.ndarray) -> None:
        ok = np.isfinite(x).all(axis=0)
        if not ok.all():
            name = self.inputs[int(np.nonzero(~ok)[0][0])].name
            raise FuzzyError(f"engine '{self.name}': input '{name}' has NaN or infinite values")

    def _finish(self, y: np.ndarray, defaults: bool = True) -> np.ndarray:
        """Apply lock_previous, default and lock_range, in fuzzylite's order."""
        for k in self._lock_previous:
            col = y[:, k]
            prev = self._previous[self.outputs[k].name]
            for i in range(col.size):  # sequential by nature: each row sees the last
                if math.isnan(col[i]):
                    col[i] = prev
                else:
                    prev = col[i]
            if col.size:
                self._previous[self.outputs[k].name] = float(col[-1])
        if self._has_default and (defaults or self._lock_previous):
            # after the kernel, only lock_previous outputs still need their default
            mask = ~np.isnan(self._defaults)
            if not defaults:
                mask &= np.array([o.lock_previous for o in self.outputs])
            np.copyto(y, self._defaults, where=np.isnan(y) & mask)
        if self._lock_range is not None:
            np.clip(y, self._lock_range[0], self._lock_range[1], out=y)
        return y

    # -- general numpy path -----------------------------------------------------------
    def _evaluate_numpy(self, x: np.ndarray) -> np.ndarray:
        acts, xin = self._activations(x)
        y = np.empty((x.shape[0], len(self.outputs)))
        for k, out in enumerate(self.outputs):
            y[:, k] = self._defuzzify(out, acts[out.name], xin, x.shape[0])
        return y

    def _activations(self, x: np.ndarray):
        """Activated terms per output, and the (clamped) inputs, for a batch ``x``."""
        values = {}
        for k, var in enumerate(self.inputs):
            v = x[:, k]
            values[var.name] = np.clip(v, *var.range) if var.clamp else v
        cache: dict[tuple[str, str], np.ndarray] = {}
        acts: dict[str, list[_Activation]] = {o.name: [] for o in self.outputs}
        for block in self.blocks:
            if not block.enabled:
                continue
            for rule in block.rules:
                d = rule.weight * self._antecedent(rule.antecedent, block, values, cache)
                if block.threshold > 0:
                    d = np.where(d > block.threshold, d, 0.0)
                for c in rule.consequents:
                    acts[c.variable].append(
                        _Activation(c.term, _hedge(d, c.hedges), block.implication)
                    )
        xin = np.column_stack([values[n] for n in self.input_names])
        return acts, xin

    def centroid_error_bound(self, x) -> np.ndarray:
        """Bound on the centroid error of each output at inputs ``x`` (..., n_inputs).

        0 where the result is exact (piecewise-linear sets, Takagi-Sugeno); the
        midpoint-rule bound of :func:`defuzz.centroid_error_bound` for smooth sets; NaN
        where no bound is stated (other defuzzifiers or norms).
        """
        x = np.asarray(x, dtype=float)
        flat = x.reshape(-1, len(self.inputs))
        acts, _ = self._activations(flat)
        bound = np.full((flat.shape[0], len(self.outputs)), np.nan)
        for k, out in enumerate(self.outputs):
            if self.is_exact(out.name):
                bound[:, k] = 0.0
                continue
            impls = {a.implication for a in acts[out.name]}
            if (
                out.defuzzifier != "centroid"
                or not acts[out.name]
                or not impls <= set(defuzz.EXACT_IMPLICATIONS)
                or out.aggregation not in defuzz.BOUNDED_AGGREGATIONS
            ):
                continue
            counts = {n: sum(a.term == n for a in acts[out.name]) for n in out.terms}
            lips = {n: t.lipschitz() for n, t in out.terms.items()}
            if out.aggregation == "Maximum":
                lip = max(lips[n] for n in counts if counts[n])
                peak = max(abs(out.terms[n].height) for n in counts if counts[n])
            else:
                lip = sum(counts[n] * lips[n] for n in counts if counts[n])
                peak = sum(counts[n] * abs(out.terms[n].height) for n in counts)
            res = out.resolution or defuzz.NUMERIC_RESOLUTION
            area = defuzz.grid(
                acts[out.name], out.terms, *out.range, out.aggregation, "area", res, flat.shape[0]
            )
            bound[:, k] = defuzz.centroid_error_bound(lip, peak, area, *out.range, res)
        return bound.reshape(*x.shape[:-1], len(self.outputs))

    def _antecedent(self, node, block: RuleBlock, values, cache) -> np.ndarray:
        if isinstance(node, Connective):
            a = self._antecedent(node.left, block, values, cache)
            b = self._antecedent(node.right, block, values, cache)
            op = TNORMS[block.conjunction] if node.op == "and" else SNORMS[block.disjunction]
            return op(a, b)
        if node.hedges and node.hedges[-1] == "any":
            base = np.ones_like(values[node.variable])
            return _hedge(base, node.hedges[:-1])
        key = (node.variable, node.term)
        if key not in cache:
            term: Term = self._input(node.variable).terms[node.term]
            cache[key] = term.membership(values[node.variable])
        return _hedge(cache[key], node.hedges)

    def _input(self, name: str) -> InputVariable:
        return next(v for v in self.inputs if v.name == name)

    def exact_ok(self, out: OutputVariable) -> bool:
        """Whether ``out`` is defuzzified exactly (its clipped shapes' geometry known,
        and one implication and an aggregation the exact path covers)."""
        impls = {
            b.implication
            for b in self.blocks
            for r in b.rules
            if any(c.variable == out.name for c in r.consequents)
        }
        return (
            out.name in self._geometry
            and out.aggregation in defuzz.EXACT_AGGREGATIONS
            and len(impls) <= 1
            and impls <= set(defuzz.EXACT_IMPLICATIONS)
        )

    def _defuzzify(self, out: OutputVariable, acts, xin, batch) -> np.ndarray:
        if not acts:
            return np.full(batch, np.nan)
        if out.is_weighted:
            return _weighted(out, acts, xin, batch)
        if out.resolution is None and self.exact_ok(out):
            names = list(out.terms)
            levels = np.column_stack([np.broadcast_to(a.degree, (batch,)) for a in acts])
            index = np.array([names.index(a.term) for a in acts])
            return defuzz.exact(
                levels,
                index,
                self._geometry[out.name],
                acts[0].implication,
                out.aggregation,
                out.defuzzifier,
            )
        resolution = out.resolution or defuzz.NUMERIC_RESOLUTION
        return defuzz.grid(
            acts, out.terms, *out.range, out.aggregation, out.defuzzifier, resolution, batch
        )

    def __repr__(self) -> str:
        return (
            f"Engine({self.name!r}, inputs={self.input_names}, outputs={self.output_names}, "
            f"rules={len(self.rules)}, compiled={self.plan is not None})"
        )


def _hedge(y: np.ndarray, hedges: tuple[str, ...]) -> np.ndarray:
    for h in reversed(hedges):
        y = HEDGES[h](y)
    return y


def _weighted(out: OutputVariable, acts, xin: np.ndarray, batch: int) -> np.ndarray:
    """Takagi-Sugeno weighted average or sum; degrees of one term are aggregated first."""
    agg = SNORMS[out.aggregation or "UnboundedSum"]
    grouped: dict[str, np.ndarray] = {}
    for a in acts:
        d = np.broadcast_to(a.degree, (batch,))
        grouped[a.term] = agg(grouped[a.term], d) if a.term in grouped else d
    num = np.zeros(batch)
    den = np.zeros(batch)
    for name, w in grouped.items():
        num = num + w * out.terms[name].value(xin)
        den = den + w
    with np.errstate(all="ignore"):
        return num / den if out.defuzzifier == "wtaver" else num
