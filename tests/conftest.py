"""Shared fixtures: the peer environment (.venv-peers), Debian's fuzzylite tool, the
OpenACC excerpts and an offline Chromium working in a report."""

from __future__ import annotations

import json
import os
import shutil
import signal
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
PEER_SCRIPTS = Path(__file__).resolve().parent / "peers"


def _peers_python() -> str | None:
    exe = os.environ.get("FUZZYACC_PEERS_PYTHON") or str(ROOT / ".venv-peers" / "bin" / "python")
    return exe if Path(exe).is_file() else None


@pytest.fixture(scope="session")
def peers():
    """Run a script of tests/peers/ in the peer environment: ``peers(script, *args, stdin=obj)``.

    The peer libraries (pyfuzzylite, scikit-fuzzy, simpful) need numpy < 2 and live in
    ``.venv-peers``, which ``make test`` builds. JSON goes in on stdin and comes back.
    """
    exe = _peers_python()
    if exe is None:
        pytest.skip("peer environment .venv-peers missing: run `make peers` (make test does)")

    def run(script: str, *args: str, stdin=None):
        proc = subprocess.run(
            [exe, str(PEER_SCRIPTS / script), *args],
            input=json.dumps(stdin) if stdin is not None else None,
            capture_output=True,
            text=True,
            check=False,
        )
        if proc.returncode != 0:
            raise AssertionError(f"{script} failed:\n{proc.stderr}")
        return json.loads(proc.stdout)

    return run


@pytest.fixture(scope="session")
def fuzzylite_examples(peers) -> Path:
    """pyfuzzylite's bundled examples (.fll engines with .fld tables)."""
    return Path(peers("fuzzylite_eval.py", "examples"))


@pytest.fixture(scope="session")
def fuzzylite_tool() -> str:
    """Debian's ``fuzzylite`` command (C++ library 6.0)."""
    exe = shutil.which("fuzzylite")
    if exe is None:
        pytest.skip("Debian's fuzzylite tool is missing (make test installs it as root)")
    return exe


@pytest.fixture
def python_exe() -> str:
    return sys.executable


def _default_sigint() -> None:
    signal.signal(signal.SIGINT, signal.SIG_DFL)


@pytest.fixture
def interruptible():
    """``preexec_fn`` for a child that a test interrupts with SIGINT: a shell's
    background job inherits SIGINT ignored, and a Python started so never sees it."""
    return _default_sigint


EXCERPT_S = 120.0  # s of platoon 7 the trace tests cut out
VEHICLE_ORDER = "Audi(A8),Tesla(Model3),BMW(X5),Audi(A6),Mercedes(A class)"


def write_pair_excerpts(folder: Path, seconds: float = EXCERPT_S) -> list[Path]:
    """The first ``seconds`` of the bundled platoon-7 pair files, as plain pair CSVs."""
    import pandas as pd

    from fuzzyacc.scenario.recorded import _platoons

    folder.mkdir(parents=True, exist_ok=True)
    out = []
    for src in _platoons()["platoon7"]:
        frame = pd.read_csv(src)
        target = folder / src.name.removesuffix(".gz")
        frame[frame["t"] - frame["t"].iloc[0] <= seconds].to_csv(target, index=False)
        out.append(target)
    return out


def write_raw_openacc(path: Path, seconds: float = EXCERPT_S) -> Path:
    """Platoon 7's first ``seconds`` in JRC's raw layout (five metadata lines, then
    Time, per car Speed/Lat/Lon/E/N/U, per follower IVS), rebuilt from the pair files."""
    import numpy as np

    from fuzzyacc.scenario.recorded import resolve_platoon

    tr = resolve_platoon("platoon7")
    keep = tr.t <= seconds
    n = tr.speeds.shape[0]
    names = ["Time"]
    cols = [tr.t[keep] + 1.0]
    for k in range(n):
        x = np.cumsum(np.r_[0.0, 0.05 * (tr.speeds[k][1:] + tr.speeds[k][:-1])])[keep]
        names += [
            f"Speed{k + 1}",
            f"Lat{k + 1}",
            f"Lon{k + 1}",
            f"E{k + 1}",
            f"N{k + 1}",
            f"U{k + 1}",
        ]
        cols += [tr.speeds[k][keep], np.full(x.size, 57.78), np.full(x.size, 12.77), x,
                 np.zeros(x.size), np.zeros(x.size)]  # fmt: skip
    for k in range(n - 1):
        names.append(f"IVS{k + 1}")
        cols.append(tr.gaps[k][keep])
    meta = [f"Vehicle order,{VEHICLE_ORDER}", "Driver,Human,ACC,ACC,ACC,ACC",
            "ACC,off,on,on,on,on", "Distance setting,-,min,min,min,min",
            "Date,04/07/2019"]  # fmt: skip
    rows = [",".join(f"{v:.4f}" for v in r) for r in np.column_stack(cols)]
    path.write_text("\n".join([*meta, ",".join(names), *rows]) + "\n", encoding="utf-8")
    return path


@pytest.fixture
def pair_excerpts(tmp_path) -> list[Path]:
    """Platoon 7's first EXCERPT_S seconds as four pair files in ``tmp_path/platoon7``."""
    return write_pair_excerpts(tmp_path / "platoon7")


@pytest.fixture
def raw_openacc(tmp_path) -> Path:
    """Platoon 7's first EXCERPT_S seconds as a raw OpenACC file."""
    return write_raw_openacc(tmp_path / "ASta_040719_platoon7.csv")


def _offline_chromium():
    """Headless Chromium with every request off the machine blocked and every request
    logged; skips where Debian's chromium and chromium-driver are missing."""
    driver_exe = shutil.which("chromedriver")
    browser = shutil.which("chromium") or shutil.which("chromium-browser")
    if not driver_exe or not browser:
        pytest.skip(
            "Debian's chromium and chromium-driver are missing (make test installs them as root)"
        )
    from selenium import webdriver
    from selenium.webdriver.chrome.service import Service

    options = webdriver.ChromeOptions()
    options.binary_location = browser
    for flag in ("--headless=new", "--no-sandbox", "--disable-dev-shm-usage", "--disable-gpu",
                 "--window-size=1400,1000", "--host-resolver-rules=MAP * ~NOTFOUND"):  # fmt: skip
        options.add_argument(flag)
    options.set_capability("goog:loggingPrefs", {"browser": "ALL", "performance": "ALL"})
    driver = webdriver.Chrome(service=Service(driver_exe), options=options)
    driver.execute_cdp_cmd("Network.enable", {})
    driver.execute_cdp_cmd("Network.setBlockedURLs",
                           {"urls": ["http://*", "https://*", "ws://*", "wss://*"]})  # fmt: skip
    return driver


def _work_in_report(driver, report: Path, legend_entry: str) -> None:
    """What a user does in an interactive report, each step asserted: the summary table
    is there; a marked (failing) row's click opens its scenario, whose figure draws;
    ``legend_entry``'s click hides its traces in every panel; a drag zooms the top panel
    and every panel's time axis follows; no request leaves the page, no console error."""
    from selenium.webdriver.common.action_chains import ActionChains
    from selenium.webdriver.common.by import By
    from selenium.webdriver.support.ui import WebDriverWait

    driver.get(report.as_uri())
    rows = driver.find_elements(By.CSS_SELECTOR, "table.summary tr.link")
    assert rows, "no summary table"
    marked = [r for r in rows if r.find_elements(By.CSS_SELECTOR, "td.fail, td.warn")]
    assert marked, "no failing row to click"
    target = marked[0].get_attribute("data-target")
    marked[0].click()
    assert driver.execute_script("return location.hash") == f"#{target}"
    plot = driver.find_element(By.ID, target).find_element(By.CSS_SELECTOR, ".plot")
    WebDriverWait(driver, 60).until(lambda _: "js-plotly-plot" in plot.get_attribute("class"))

    entries = plot.find_elements(By.CSS_SELECTOR, "g.legend g.traces")
    names = [e.find_element(By.CSS_SELECTOR, "text.legendtext").text for e in entries]
    assert legend_entry in names, names
    entries[names.index(legend_entry)].find_element(By.CSS_SELECTOR, "rect.legendtoggle").click()
    script = ("return arguments[0].data.filter(t => (t.legendgroup || t.name) === "
              "arguments[1]).map(t => t.visible);")  # fmt: skip
    # plotly waits out its double-click delay before it toggles
    WebDriverWait(driver, 10).until(
        lambda _: set(driver.execute_script(script, plot, legend_entry)) == {"legendonly"}
    )
    marks = driver.execute_script("return arguments[0]._fullLayout.shapes.filter(s => "
                                  "s.legendgroup === arguments[1]).map(s => s.visible);",
                                  plot, legend_entry)  # fmt: skip
    assert all(v == "legendonly" for v in marks), marks  # its collision marks go with it

    before = driver.execute_script("return arguments[0]._fullLayout.xaxis.range.slice();", plot)
    drag = plot.find_element(By.CSS_SELECTOR, "g.draglayer g.xy rect.nsewdrag")
    width = drag.size["width"]
    (ActionChains(driver).move_to_element_with_offset(drag, -int(0.3 * width), 0)
     .click_and_hold().move_by_offset(int(0.15 * width), 0).move_by_offset(int(0.15 * width), 0)
     .release().perform())  # fmt: skip
    script = ("const l = arguments[0]._fullLayout; return Object.keys(l).filter("
              "k => /^xaxis[0-9]*$/.test(k)).map(k => l[k].range);")  # fmt: skip
    WebDriverWait(driver, 10).until(lambda _: driver.execute_script(script, plot)[0] != before)
    ranges = driver.execute_script(script, plot)
    assert len(ranges) >= 2
    span = before[1] - before[0]
    assert ranges[0][1] - ranges[0][0] < 0.5 * span, (before, ranges)  # zoomed in
    assert all(r == ranges[0] for r in ranges), ranges  # the linked axes followed

    errors = [e for e in driver.get_log("browser") if e["level"] == "SEVERE"]
    assert errors == []
    sent = [json.loads(e["message"])["message"] for e in driver.get_log("performance")]
    urls = [m["params"]["request"]["url"] for m in sent
            if m["method"] == "Network.requestWillBeSent"]  # fmt: skip
    assert urls and all(u.startswith(("file:", "data:", "blob:")) for u in urls), urls


@pytest.fixture
def work_in_report():
    """``work_in_report(path, legend_entry)``: :func:`_work_in_report` in a fresh
    offline Chromium."""
    driver = _offline_chromium()
    try:
        yield lambda report, entry: _work_in_report(driver, report, entry)
    finally:
        driver.quit()
