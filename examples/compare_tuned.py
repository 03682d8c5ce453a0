"""The tuned fuzzy PID, the tuned fixed-gain PID, the shipped settings and the MPC side
by side on a tune file's validation scenarios (README: "Does fuzzy PID beat plain PID?").

Run after both tunes:
    fuzzyacc tune examples/tune-fuzzy-pid.yaml --out out/tune-fuzzy-pid
    fuzzyacc tune examples/tune-pid.yaml --out out/tune-pid
    python examples/compare_tuned.py out/tune-fuzzy-pid out/tune-pid
It prints a Markdown table (means over the scenarios but where it says otherwise) and
writes out/tuned-comparison.csv (every scenario's figures).
"""

from __future__ import annotations

import sys
from pathlib import Path

from fuzzyacc.control.registry import controller_spec
from fuzzyacc.control.settings import load_settings
from fuzzyacc.tune import load_tune
from fuzzyacc.tune.evaluate import scenario_set, score_controllers

HERE = Path(__file__).parent


def main(fuzzy_out: str, pid_out: str) -> None:
    tune = load_tune(HERE / "tune-fuzzy-pid.yaml")
    scenarios = scenario_set(tune.spec.validation, tune.folder, tune.where, "validation")
    entries = {
        "fuzzy PID, tuned": ("fuzzy-pid", load_settings(Path(fuzzy_out) / "best-settings.yaml")),
        "fixed PID, tuned": ("pid", load_settings(Path(pid_out) / "best-settings.yaml")),
        "fuzzy PID, shipped": ("fuzzy-pid", None),
        "fixed PID, shipped": ("pid", None),
    }
    if controller_spec("mpc").installed:
        entries["MPC (openpilot-style)"] = ("mpc", None)
    table = score_controllers(scenarios, entries, tune.spec.profile, tune.spec.constraints)
    Path("out").mkdir(exist_ok=True)
    table.to_csv("out/tuned-comparison.csv", index=False)
    print(f"{len(scenarios)} validation scenarios of {tune.where}\n")
    print("| controller | collisions | constraint violations | least TTC (s) | RMS jerk (m/s³) "
          "| 2 s decel beyond need (m/s²) | ITAE spacing (10³ m s²) |")
    print("|---|---|---|---|---|---|---|")
    for label, part in table.groupby("label", sort=False):
        itae = part.itae_spacing.mean() / 1e3
        print(f"| {label} | {int(part.collision.sum())} | {part.violations.sum():.1f} | "
              f"{part.min_ttc_s.min():.2f} | {part.rms_jerk.mean():.3f} | "
              f"{part.decel_over_need.mean():.3f} | {itae:.2f} |")  # fmt: skip

if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit("usage: python examples/compare_tuned.py FUZZY_TUNE_OUT PID_TUNE_OUT")
    main(*sys.argv[1:])
