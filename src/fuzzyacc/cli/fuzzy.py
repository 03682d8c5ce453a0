"""``fuzzyacc demo`` and ``fuzzyacc fuzzy surface|eval|convert``: fuzzy engines."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from ..fuzzy.io import builtin_engine, load_engine, save_engine
from ..fuzzy.surface import control_surface
from .common import UserError, check_output, save_figure


def _engine(spec: str, resolution=None):
    path = Path(spec)
    if path.suffix.lower() in (".yaml", ".yml", ".fll", ".fis") or path.exists():
        return load_engine(path, resolution=resolution)
    return builtin_engine(spec)


def _resolution(text: str | None):
    if text is None or text in ("exact", "file"):
        return None if text in (None, "exact") else "file"
    try:
        value = int(text)
    except ValueError:
        raise UserError(
            f"--resolution: expected 'exact', 'file' or a whole number, got '{text}'"
        ) from None
    if value < 1:
        raise UserError(f"--resolution: must be >= 1, got {value}")
    return value


def _write_surface(engine, out_dir: Path, points: int) -> Path:
    from ..report.surface import plot_surface

    target = out_dir / f"surface_{engine.name}.png"
    surface = control_surface(engine, points=points)
    save_figure(plot_surface(surface, title=f"{engine.name}: control surface"), target, dpi=120)
    return target


def _print_grid(engine, points: int = 7) -> None:
    surface = control_surface(engine, points=points)
    for name, z in surface.z.items():
        print(f"\n{name}  (rows {surface.y_name}, columns {surface.x_name})")
        print("        " + "".join(f"{v:8.2f}" for v in surface.x))
        for yv, row in zip(surface.y, z):
            print(f"{yv:8.2f}" + "".join(f"{v:8.3f}" for v in row))


def cmd_demo(args) -> None:
    out = check_output("--out", args.out, folder=True)
    engine = builtin_engine("fc-paper")
    print(f"{engine.name}: {engine.description}")
    print("Gain surface at the term peaks (normalised units, exact centroid):")
    _print_grid(engine)
    print(f"\nwrote {_write_surface(engine, out, args.points)}")


def cmd_surface(args) -> None:
    out = check_output("--out", args.out, folder=True)
    engine = _engine(args.engine, _resolution(args.resolution))
    _print_grid(engine, args.grid)
    if out:
        print(f"\nwrote {_write_surface(engine, out, args.points)}")


def cmd_eval(args) -> None:
    engine = _engine(args.engine, _resolution(args.resolution))
    values = {}
    for item in args.input:
        name, sep, value = item.partition("=")
        if not sep:
            raise UserError(f"--input: expected NAME=VALUE, got '{item}'")
        try:
            values[name] = float(value)
        except ValueError:
            raise UserError(f"--input {name}: '{value}' is not a number") from None
    out = engine.evaluate(values)
    for name, value in out.items():
        print(f"{name} = {float(np.asarray(value)):.10g}")


def cmd_convert(args) -> None:
    target = check_output("target", args.target)
    engine = _engine(args.source, _resolution(args.resolution))
    save_engine(engine, target)
    print(f"wrote {target}")


def add(sub) -> None:
    d = sub.add_parser("demo", help="print the paper's FC gain surface and plot it")
    d.add_argument("--out", default="out", help="folder for figures (default: out)")
    d.add_argument("--points", type=int, default=61, help="grid points per axis of the plot")
    d.set_defaults(func=cmd_demo)
    f = sub.add_parser("fuzzy", help="work with fuzzy engines (.yaml, .fll, .fis, built-in)")
    fs = f.add_subparsers(dest="fuzzy_command", required=True)
    for name, func, helptext in (
        ("surface", cmd_surface, "print an engine's surface and optionally plot it"),
        ("eval", cmd_eval, "evaluate an engine at one point"),
    ):
        c = fs.add_parser(name, help=helptext)
        c.add_argument("engine", help="engine file or built-in name (fuzzyacc list engines)")
        c.add_argument(
            "--resolution", help="'exact' (default), 'file' or cells of the midpoint rule"
        )
        c.set_defaults(func=func)
    sp = fs.choices["surface"]
    sp.add_argument("--grid", type=int, default=7, help="printed grid points per axis")
    sp.add_argument("--points", type=int, default=61, help="plotted grid points per axis")
    sp.add_argument("--out", help="folder to write the plot to")
    fs.choices["eval"].add_argument("--input", action="append", default=[], metavar="NAME=VALUE")
    cv = fs.add_parser("convert", help="convert an engine file (.fis/.fll/.yaml -> .fll/.yaml)")
    cv.add_argument("source")
    cv.add_argument("target")
    cv.add_argument("--resolution")
    cv.set_defaults(func=cmd_convert)
