"""Membership functions (fuzzy terms).

Each term is a shape with fixed parameters and an optional height ``h`` (default 1).
``membership(x)`` evaluates it element-wise on an array of any shape. Parameter order
follows fuzzylite's FLL terms; :mod:`fuzzyacc.fuzzy.mf` offers the same shapes under
MATLAB's names and parameter conventions (``trimf``, ``gaussmf``, ...).

Piecewise-linear terms also return their ``vertices()``: the exact centroid uses them.
"""

from __future__ import annotations

import math

import numpy as np

from .errors import FuzzyError

_INF = math.inf


def _arr(x):
    return np.asarray(x, dtype=float)


class Term:
    """Base class: a membership function with parameters ``params`` and ``height``."""

    #: FLL name of the shape and names of its parameters, in order.
    kind: str = ""
    param_names: tuple[str, ...] = ()

    def __init__(self, *params: float, height: float = 1.0):
        if len(params) != len(self.param_names):
            raise FuzzyError(
                f"{self.kind} takes {len(self.param_names)} parameters "
                f"({', '.join(self.param_names)}), got {len(params)}"
            )
        self.params = tuple(float(p) for p in params)
        self.height = float(height)
        if any(math.isnan(p) for p in self.params) or math.isnan(self.height):
            raise FuzzyError(f"{self.kind}: parameters must not be NaN, got {self.params}")
        self._check()

    def _check(self) -> None:
        """Validate parameters; subclasses raise FuzzyError on a bad shape."""

    # -- evaluation -------------------------------------------------------------------
    def membership(self, x) -> np.ndarray:
        """Membership degree of ``x`` (array of any shape), NaN where ``x`` is NaN."""
        x = _arr(x)
        with np.errstate(all="ignore"):
            y = self.height * self._mu(x)
        return np.where(np.isnan(x), np.nan, y)

    __call__ = membership

    def _mu(self, x: np.ndarray) -> np.ndarray:
        raise NotImplementedError

    def vertices(self):
        """Piecewise-linear form ``(xs, ys, left, right)`` or ``None``.

        ``xs`` ascending (repeated for a vertical edge), ``left``/``right`` the constant
        values before the first and after the last vertex.
        """
        return None

    @property
    def is_piecewise_linear(self) -> bool:
        return self.vertices() is not None

    def lipschitz(self) -> float:
        """Upper bound of ``|dμ/dx|``, used for the numeric centroid's error bound."""
        v = self.vertices()
        if v is None:
            raise NotImplementedError(f"{self.kind}: no Lipschitz bound")
        xs, ys, _, _ = v
        dx = np.diff(xs)
        dy = np.abs(np.diff(ys))
        if np.any((dx == 0) & (dy > 0)):
            return _INF
        ok = dx > 0
        return float(np.max(dy[ok] / dx[ok])) if np.any(ok) else 0.0

    # -- identity ---------------------------------------------------------------------
    def fll_params(self) -> list[float]:
        vals = list(self.params)
        if self.height != 1.0:
            vals.append(self.height)
        return vals

    def __eq__(self, other) -> bool:
        return (
            type(self) is type(other)
            and self.params == other.params
            and self.height == other.height
        )

    def __hash__(self) -> int:
        return hash((type(self).__name__, self.params, self.height))

    def __repr__(self) -> str:
        h = "" if self.height == 1.0 else f", height={self.height:g}"
        return f"{type(self).__name__}({', '.join(f'{p:g}' for p in self.params)}{h})"


# --------------------------------------------------------------------------- linear shapes
class Triangle(Term):
    """Triangle with feet ``left``, ``right`` and peak ``top`` (MATLAB ``trimf``)."""

    kind = "Triangle"
    param_names = ("left", "top", "right")

    def _check(self):
        a, b, c = self.params
        if not a <= b <= c:
            raise FuzzyError(f"Triangle needs left <= top <= right, got {self.params}")

    def _mu(self, x):
        a, b, c = self.params
        up = np.where(b > a, (x - a) / (b - a), 1.0) if a > -_INF else 1.0
        down = np.where(c > b, (c - x) / (c - b), 1.0) if c < _INF else 1.0
        y = np.where(x < b, up, np.where(x > b, down, 1.0))
        return np.where((x < a) | (x > c), 0.0, y)

    def vertices(self):
        a, b, c = self.params
        h = self.height
        xs, ys = [], []
        left = h if a == -_INF else 0.0
        right = h if c == _INF else 0.0
        if a > -_INF:
            xs.append(a)
            ys.append(0.0)
        if math.isfinite(b):
            xs.append(b)
            ys.append(h)
        if c < _INF:
            xs.append(c)
            ys.append(0.0)
        return np.array(xs), np.array(ys), left, right


class Trapezoid(Term):
    """Trapezoid with feet ``a``, ``d`` and shoulders ``b``, ``c`` (MATLAB ``trapmf``)."""

    kind = "Trapezoid"
    param_names = ("bottom_left", "top_left", "top_right", "bottom_right")

    def _check(self):
        a, b, c, d = self.params
        if not a <= b <= c <= d:
            raise FuzzyError(f"Trapezoid needs a <= b <= c <= d, got {self.params}")

    def _mu(self, x):
        a, b, c, d = self.params
        up = (x - a) / (b - a) if a > -_INF and b > a else 1.0
        down = (d - x) / (d - c) if d < _INF and d > c else 1.0
        y = np.where(x < b, up, np.where(x > c, down, 1.0))
        return np.where((x < a) | (x > d), 0.0, y)

    def vertices(self):
        a, b, c, d = self.params
        h = self.height
        xs, ys = [], []
        if a > -_INF:
            xs.append(a)
            ys.append(0.0)
        xs += [b, c]
        ys += [h, h]
        if d < _INF:
            xs.append(d)
            ys.append(0.0)
        pts = [(x, y) for x, y in zip(xs, ys) if math.isfinite(x)]
        return (
            np.array([p[0] for p in pts]),
            np.array([p[1] for p in pts]),
            h if a == -_INF else 0.0,
            h if d == _INF else 0.0,
        )


class Rectangle(Term):
    """Height ``h`` on ``[start, end]``, 0 elsewhere."""

    kind = "Rectangle"
    param_names = ("start", "end")

    def _mu(self, x):
        s, e = sorted(self.params)
        return ((x >= s) & (x <= e)).astype(float)

    def vertices(self):
        s, e = sorted(self.params)
        h = self.height
        return np.array([s, s, e, e]), np.array([0.0, h, h, 0.0]), 0.0, 0.0


class Ramp(Term):
    """Linear from 0 at ``start`` to ``h`` at ``end``, flat beyond."""

    kind = "Ramp"
    param_names = ("start", "end")

    def _check(self):
        if self.params[0] == self.params[1]:
            raise FuzzyError(f"Ramp needs start != end, got {self.params}")

    def _mu(self, x):
        s, e = self.params
        return np.clip((x - s) / (e - s), 0.0, 1.0)

    def vertices(self):
        s, e = self.params
        h = self.height
        if s < e:
            return np.array([s, e]), np.array([0.0, h]), 0.0, h
        return np.array([e, s]), np.array([h, 0.0]), h, 0.0


class Binary(Term):
    """Height ``h`` from ``start`` towards ``direction`` (``±inf``), 0 on the other side."""

    kind = "Binary"
    param_names = ("start", "direction")

    def _mu(self, x):
        s, d = self.params
        return (((d > s) & (x >= s)) | ((d < s) & (x <= s))).astype(float)

    def vertices(self):
        s, d = self.params
        h = self.height
        if d > s:
            return np.array([s, s]), np.array([0.0, h]), 0.0, h
        if d < s:
            return np.array([s, s]), np.array([h, 0.0]), h, 0.0
        return np.array([s]), np.array([0.0]), 0.0, 0.0


class Discrete(Term):
    """Linear interpolation through points ``(x_i, y_i)``, constant beyond the ends."""

    kind = "Discrete"
    param_names = ()

    def __init__(self, xy, height: float = 1.0):
        xy = np.asarray(xy, dtype=float).reshape(-1, 2) if len(xy) else np.empty((0, 2))
        if len(xy) == 0:
            raise FuzzyError("Discrete needs at least one (x, y) pair")
        if np.any(np.diff(xy[:, 0]) < 0):
            raise FuzzyError("Discrete points must be sorted by x")
        if np.any(~np.isfinite(xy)):
            raise FuzzyError("Discrete points must be finite")
        self.xy = xy
        self.params = tuple(xy.ravel().tolist())
        self.height = float(height)

    def _mu(self, x):
        return np.interp(x, self.xy[:, 0], self.xy[:, 1])

    def vertices(self):
        h = self.height
        ys = h * self.xy[:, 1]
        return self.xy[:, 0].copy(), ys, float(ys[0]), float(ys[-1])

    def __repr__(self) -> str:
        return f"Discrete({self.xy.tolist()}, height={self.height:g})"


# --------------------------------------------------------------------------- smooth shapes
class Gaussian(Term):
    """``h·exp(-(x-mean)²/(2σ²))`` (MATLAB ``gaussmf`` with ``[σ, mean]``)."""

    kind = "Gaussian"
    param_names = ("mean", "standard_deviation")

    def _check(self):
        if not self.params[1] > 0:
            raise FuzzyError(f"Gaussian needs standard_deviation > 0, got {self.params[1]}")

    def _mu(self, x):
        m, s = self.params
        return np.exp(-np.square(x - m) / (2.0 * s * s))

    def lipschitz(self):
        return abs(self.height) / (self.params[1] * math.sqrt(math.e))


class GaussianProduct(Term):
    """Left Gaussian below ``mean_a``, right one above ``mean_b`` (MATLAB ``gauss2mf``)."""

    kind = "GaussianProduct"
    param_names = ("mean_a", "standard_deviation_a", "mean_b", "standard_deviation_b")

    def _check(self):
        if not (self.params[1] > 0 and self.params[3] > 0):
            raise FuzzyError(f"GaussianProduct needs positive deviations, got {self.params}")

    def _mu(self, x):
        ma, sa, mb, sb = self.params
        a = np.where(x < ma, np.exp(-np.square(x - ma) / (2 * sa * sa)), 1.0)
        b = np.where(x > mb, np.exp(-np.square(x - mb) / (2 * sb * sb)), 1.0)
        return a * b

    def lipschitz(self):
        _, sa, _, sb = self.params
        return 2 * abs(self.height) / (min(sa, sb) * math.sqrt(math.e))


class Bell(Term):
    """Generalised bell ``h/(1+|(x-c)/w|^(2s))`` (MATLAB ``gbellmf`` with ``[w, s, c]``)."""

    kind = "Bell"
    param_names = ("center", "width", "slope")

    def _check(self):
        if self.params[1] == 0:
            raise FuzzyError("Bell needs width != 0")

    def _mu(self, x):
        c, w, s = self.params
        return 1.0 / (1.0 + np.power(np.abs((x - c) / w), 2.0 * s))

    def lipschitz(self):
        _, w, s = self.params
        # max of |d/du 1/(1+u^(2s))| for u>=0 is attained at u^(2s) = (2s-1)/(2s+1)
        p = 2.0 * abs(s)
        if p <= 1:
            return _INF
        u = ((p - 1) / (p + 1)) ** (1 / p)
        return abs(self.height) * p * u ** (p - 1) / (1 + u**p) ** 2 / abs(w)


class Sigmoid(Term):
    """``h/(1+exp(-slope·(x-inflection)))`` (MATLAB ``sigmf`` with ``[slope, inflection]``)."""

    kind = "Sigmoid"
    param_names = ("inflection", "slope")

    def _mu(self, x):
        i, s = self.params
        return 1.0 / (1.0 + np.exp(-s * (x - i)))

    def lipschitz(self):
        return abs(self.height * self.params[1]) / 4.0


class SigmoidDifference(Term):
    """``|sig(left, rising) - sig(right, falling)|`` (MATLAB ``dsigmf``)."""

    kind = "SigmoidDifference"
    param_names = ("left", "rising", "falling", "right")

    def _mu(self, x):
        l_, r1, f, r_ = self.params
        return np.abs(1.0 / (1.0 + np.exp(-r1 * (x - l_))) - 1.0 / (1.0 + np.exp(-f * (x - r_))))

    def lipschitz(self):
        return abs(self.height) * (abs(self.params[1]) + abs(self.params[2])) / 4.0


class SigmoidProduct(Term):
    """``sig(left, rising) · sig(right, falling)`` (MATLAB ``psigmf``)."""

    kind = "SigmoidProduct"
    param_names = ("left", "rising", "falling", "right")

    def _mu(self, x):
        l_, r1, f, r_ = self.params
        return 1.0 / (1.0 + np.exp(-r1 * (x - l_))) / (1.0 + np.exp(-f * (x - r_)))

    def lipschitz(self):
        return abs(self.height) * (abs(self.params[1]) + abs(self.params[2])) / 4.0


def _s_curve(x, s, e):
    """MATLAB ``smf``: 0 below s, two parabolas, 1 above e."""
    if s >= e:
        return (x >= (s + e) / 2).astype(float)
    m = 0.5 * (s + e)
    t = (x - s) / (e - s)
    return np.where(
        x <= s, 0.0, np.where(x <= m, 2 * t * t, np.where(x < e, 1 - 2 * (1 - t) ** 2, 1.0))
    )


class SShape(Term):
    """S-curve from 0 at ``start`` to ``h`` at ``end`` (MATLAB ``smf``)."""

    kind = "SShape"
    param_names = ("start", "end")

    def _mu(self, x):
        return _s_curve(x, *self.params)

    def lipschitz(self):
        s, e = self.params
        return _INF if s >= e else 2 * abs(self.height) / (e - s)


class ZShape(Term):
    """Z-curve from ``h`` at ``start`` to 0 at ``end`` (MATLAB ``zmf``)."""

    kind = "ZShape"
    param_names = ("start", "end")

    def _mu(self, x):
        s, e = self.params
        if s >= e:
            return (x <= (s + e) / 2).astype(float)
        return 1.0 - _s_curve(x, s, e)

    def lipschitz(self):
        s, e = self.params
        return _INF if s >= e else 2 * abs(self.height) / (e - s)


class PiShape(Term):
    """S-curve up on ``[a, b]`` times Z-curve down on ``[c, d]`` (MATLAB ``pimf``)."""

    kind = "PiShape"
    param_names = ("bottom_left", "top_left", "top_right", "bottom_right")

    def _mu(self, x):
        a, b, c, d = self.params
        return _s_curve(x, a, b) * (1.0 - _s_curve(x, c, d) if c < d else (x <= c))

    def lipschitz(self):
        a, b, c, d = self.params
        if a >= b or c >= d:
            return _INF
        return 2 * abs(self.height) * (1 / (b - a) + 1 / (d - c))


class Spike(Term):
    """``h·exp(-|10(x-center)/width|)``."""

    kind = "Spike"
    param_names = ("center", "width")

    def _mu(self, x):
        c, w = self.params
        return np.exp(-np.abs(10.0 / w * (x - c)))

    def lipschitz(self):
        return abs(self.height) * 10.0 / abs(self.params[1])


class Cosine(Term):
    """Raised cosine of ``width`` around ``center``, 0 outside."""

    kind = "Cosine"
    param_names = ("center", "width")

    def _mu(self, x):
        c, w = self.params
        inside = (x >= c - 0.5 * w) & (x <= c + 0.5 * w)
        return np.where(inside, 0.5 * (1.0 + np.cos(2.0 / w * np.pi * (x - c))), 0.0)

    def lipschitz(self):
        return abs(self.height) * math.pi / abs(self.params[1])


class Concave(Term):
    """Concave curve reaching ``h`` at ``end``, 0.5h at ``inflection``."""

    kind = "Concave"
    param_names = ("inflection", "end")

    def _mu(self, x):
        i, e = self.params
        inc = (i <= e) & (x < e)
        dec = (i >= e) & (x > e)
        return np.where(
            inc, (e - i) / (2 * e - i - x), np.where(dec, (i - e) / (i - 2 * e + x), 1.0)
        )

    def lipschitz(self):
        i, e = self.params
        return _INF if i == e else abs(self.height) / abs(e - i)


class Arc(Term):
    """Quarter circle from ``start`` (0) to ``end`` (h), flat at h beyond ``end``."""

    kind = "Arc"
    param_names = ("start", "end")

    def _mu(self, x):
        s, e = self.params
        r = e - s
        c = s + r
        on = ((s > e) & (c <= x) & (x <= s)) | ((s < e) & (s <= x) & (x <= c))
        flat = ((s > e) & (x < e)) | ((s < e) & (x > e))
        return np.where(on, np.sqrt(r * r - np.square(x - c)) / abs(r), flat.astype(float))

    def lipschitz(self):
        return _INF


class SemiEllipse(Term):
    """Half ellipse over ``[start, end]``."""

    kind = "SemiEllipse"
    param_names = ("start", "end")

    def _mu(self, x):
        s, e = sorted(self.params)
        r = (e - s) / 2
        c = s + r
        return np.where((x >= s) & (x <= e), np.sqrt(r * r - np.square(x - c)) / r, 0.0)

    def lipschitz(self):
        return _INF


# --------------------------------------------------------------------------- Takagi-Sugeno
class Constant(Term):
    """Takagi-Sugeno consequent: a constant value."""

    kind = "Constant"
    param_names = ("value",)

    def _mu(self, x):
        return np.full_like(x, self.params[0])

    def membership(self, x):
        return np.full_like(_arr(x), self.params[0])

    def value(self, inputs: np.ndarray) -> np.ndarray:
        """Consequent value for inputs of shape ``(B, n_inputs)``."""
        return np.full(inputs.shape[0], self.params[0])

    def fll_params(self):
        return [self.params[0]]


class Linear(Term):
    """Takagi-Sugeno consequent ``c·inputs + k``.

    ``coefficients`` holds one number per input variable, optionally followed by the
    constant ``k`` (FLL's convention); ``k`` is 0 when it is left out.
    """

    kind = "Linear"
    param_names = ()

    def __init__(self, coefficients):
        self.params = tuple(float(c) for c in coefficients)
        self.height = 1.0
        if not all(math.isfinite(c) for c in self.params):
            raise FuzzyError(f"Linear coefficients must be finite, got {self.params}")

    def membership(self, x):
        raise FuzzyError("Linear terms are Takagi-Sugeno consequents, not membership functions")

    def value(self, inputs: np.ndarray) -> np.ndarray:
        n = inputs.shape[1]
        if len(self.params) not in (n, n + 1):
            raise FuzzyError(
                f"Linear term has {len(self.params)} coefficients for {n} inputs "
                f"(expected {n}, or {n + 1} with the constant)"
            )
        k = self.params[n] if len(self.params) > n else 0.0
        return inputs @ np.asarray(self.params[:n]) + k

    def fll_params(self):
        return list(self.params)

    def __repr__(self):
        return f"Linear({list(self.params)})"


#: FLL shape name -> class.
TERM_TYPES: dict[str, type[Term]] = {
    cls.kind: cls
    for cls in (
        Triangle,
        Trapezoid,
        Rectangle,
        Ramp,
        Binary,
        Discrete,
        Gaussian,
        GaussianProduct,
        Bell,
        Sigmoid,
        SigmoidDifference,
        SigmoidProduct,
        SShape,
        ZShape,
        PiShape,
        Spike,
        Cosine,
        Concave,
        Arc,
        SemiEllipse,
        Constant,
        Linear,
    )
}


def make_term(kind: str, values: list[float]) -> Term:
    """Build a term from its FLL name and the numbers that follow it.

    A trailing extra number is the height, as in FLL.
    """
    cls = TERM_TYPES.get(kind)
    if cls is None:
        raise FuzzyError(f"unknown term type '{kind}'")
    if cls is Discrete:
        if len(values) % 2:
            return Discrete(values[:-1], height=values[-1])
        return Discrete(values)
    if cls is Linear:
        return Linear(values)
    n = len(cls.param_names)
    if len(values) == n + 1 and cls is not Constant:
        return cls(*values[:n], height=values[n])
    return cls(*values)
