"""Report writing: the standard suite's HTML report (one controller) and the comparison
of every installed controller on it, timed apart from the simulations they show.

The goal (issue: reports engineers can work in) stands beside our figure as the peer:
the standard suite's report in under 10 s. The figures before the interactive reports
(static matplotlib pages) are in docs/performance.md.

    .venv/bin/python bench/report.py [--repeats N]

Ends with one JSON line: ``suite_report_s``, ``compare_report_s``, ``suite_report_mb``,
``compare_report_mb``, ``controllers``.
"""

from __future__ import annotations

import argparse
import json

from _timing import timed
from fuzzyacc.control.registry import installed
from fuzzyacc.metrics.controllers import compare_controllers
from fuzzyacc.metrics.suite import run_suite
from fuzzyacc.report.compare import compare_report
from fuzzyacc.report.suite import suite_report
from fuzzyacc.scenario.library import resolve

GOAL_S = 10.0  # the standard suite's report


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeats", type=int, default=3, help="best of (default 3)")
    args = parser.parse_args()
    cases = resolve("standard")
    scenarios = [s for s, _ in cases]
    runs, rows = run_suite(scenarios)
    page = {}

    def write_suite():
        page["suite"] = suite_report("suite", "standard", cases, runs, rows)

    suite_s = timed(write_suite, args.repeats)
    controllers = list(installed())
    compared, table = compare_controllers(scenarios, controllers)

    def write_compare():
        page["compare"] = compare_report("compare", "standard", scenarios, compared, table)

    compare_s = timed(write_compare, args.repeats)
    mb = {k: len(v.encode()) / 1e6 for k, v in page.items()}
    print(f"{'report':<44} {'ours (s)':>9} {'goal (s)':>9} {'ratio':>6} {'size (MB)':>10}")
    print(f"{f'suite standard, {len(rows)} scenarios':<44} {suite_s:9.2f} {GOAL_S:9.1f} "
          f"{suite_s / GOAL_S:6.2f} {mb['suite']:10.1f}")  # fmt: skip
    print(f"{f'compare standard, {len(controllers)} controllers':<44} {compare_s:9.2f} "
          f"{'-':>9} {'-':>6} {mb['compare']:10.1f}")  # fmt: skip
    print(json.dumps({"suite_report_s": suite_s, "compare_report_s": compare_s,
                      "suite_report_mb": mb["suite"], "compare_report_mb": mb["compare"],
                      "controllers": controllers}))  # fmt: skip


if __name__ == "__main__":
    main()
