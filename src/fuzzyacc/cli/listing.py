"""``fuzzyacc list WHAT``: the built-in scenarios, suites, traces, engines, controllers,
vehicles and saturation profiles, by the names the commands take."""

from __future__ import annotations

from importlib import resources

from ..validate import load_yaml
from .common import DEFAULT_PROFILE, PROFILES

KINDS = ("scenarios", "suites", "traces", "engines", "controllers", "vehicles", "profiles")


def _description(resource) -> str:
    """A shipped YAML file's ``description`` (read, not validated: these are ours), else
    the first sentence of its opening comment."""
    text = resource.read_text(encoding="utf-8")
    data = load_yaml(text, resource.name)
    if isinstance(data, dict) and data.get("description"):
        return " ".join(str(data["description"]).split())
    comment = []
    for line in text.splitlines():
        if not line.startswith("#"):
            break
        comment.append(line.lstrip("# ").strip())
    return " ".join(comment).split(". ")[0].split(" (")[0]


def _scenarios():
    from ..scenario.files import builtin_files
    from ..scenario.library import GROUPS

    member = {n: g for g, names in GROUPS.items() for n in names}
    for name, resource in builtin_files().items():
        group = f"[{member[name]}] " if name in member else ""
        yield name, group + _description(resource)


def _suites():
    from ..scenario.library import GROUPS

    for name, members in GROUPS.items():
        yield name, f"{len(members)} scenarios"


def _traces():
    from ..scenario.recorded import bundled_names, bundled_pairs

    names = bundled_names()  # openacc, then the platoons, then the pairs
    pairs = len(bundled_pairs())
    platoons = len(names) - 1 - pairs
    yield names[0], f"every bundled pair ({pairs})"
    for name in names[1 : 1 + platoons]:
        yield name, "a platoon's pairs"
    for name in names[1 + platoons :]:
        yield name, "an OpenACC leader/follower pair"


def _engines():
    folder = resources.files("fuzzyacc") / "data" / "fuzzy"
    for f in sorted(folder.iterdir(), key=lambda f: f.name):
        if f.name.endswith(".yaml"):
            yield f.name.removesuffix(".yaml"), _description(f)


def _controllers():
    from ..control.registry import controller_spec, names

    for name in names():
        spec = controller_spec(name)
        missing = "" if spec.installed else f" (needs: pip install 'fuzzyacc[{spec.extra}]')"
        yield name, spec.summary + missing


def _vehicles():
    from ..vehicle.params import builtin_vehicles

    folder = resources.files("fuzzyacc") / "data" / "vehicles"
    for name in builtin_vehicles():
        yield name, _description(folder / f"{name}.yaml")


def _profiles():
    for name in PROFILES:
        yield name, "(default)" if name == DEFAULT_PROFILE else ""


def cmd_list(args) -> None:
    rows = list(globals()[f"_{args.what}"]())
    width = max(len(name) for name, _ in rows)
    for name, what in rows:
        print(f"{name:<{width}}  {what}".rstrip())


def add(sub) -> None:
    p = sub.add_parser("list", help="list the built-in scenarios, suites, traces, engines, "
                       "controllers, vehicles or profiles")  # fmt: skip
    p.add_argument("what", choices=KINDS)
    p.set_defaults(func=cmd_list)
