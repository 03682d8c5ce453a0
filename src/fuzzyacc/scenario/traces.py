"""Recorded car following: a string of cars (the leader first) read from a file.

A :class:`Trace` holds, on one time base from 0 s, the speed of every car (the leader,
or platoon head, first) and the gap of every follower to the car ahead (bumper to
bumper). A leader/follower pair is a trace of two cars; a platoon of five, of five.
Three formats are read (:func:`read_trace` tells them apart):

- **pair** (the OpenACC pairs bundled in the package, ``data/traces/openacc/``):
  columns ``t, x_follower, v_follower, a_follower, x_leader, v_leader, a_leader,
  leader_length, spacing, dv``; SI units. Of these ``t``, ``v_leader``, ``v_follower``
  and ``spacing`` are used.
- **openacc** (JRC's raw OpenACC CSV): a few lines of metadata (``Vehicle order,...``,
  ``Driver,...``: five in the AstaZero files), then a column line starting with
  ``Time`` and the data: per car k ``Speedk`` (m/s; positions ``Ek, Nk, Uk`` and
  latitude/longitude, not needed) and per follower ``IVSk`` (m, the spacing between car
  k and car k+1). Car names come from the ``Vehicle order`` line where there is one.
- **csv** (any CSV with a header): a time column and the lead's speed, its position, or
  both; column names given or guessed from the header (:data:`GUESSES`), units stated
  (:data:`SPEED_UNITS`, :data:`TIME_UNITS`). Only a leader: it drives our car, there is
  no recorded follower to compare with.

A folder of pair files that chain (the follower of one is the leader of the next) is one
platoon (:func:`read_platoon`). Samples must be finite, times increasing; unevenly
spaced samples are resampled onto their median step. Every problem is a
:class:`~fuzzyacc.errors.FormatError` naming the file, the line or column, and what is
wrong.
"""

from __future__ import annotations

import csv
import io
import re
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from ..errors import FormatError
from ..units import kmh_to_ms

PAIR_COLUMNS = ("t", "v_leader", "v_follower", "spacing")
SPEED_UNITS = {"m/s": 1.0, "km/h": float(kmh_to_ms(1.0)), "mph": 0.44704}  # to m/s
TIME_UNITS = {"s": 1.0, "ms": 1e-3}
#: header names tried, in order, for each column of the csv format (case-insensitive)
GUESSES = {
    "time": ("t", "time", "time_s", "timestamp", "t_s"),
    "speed": (
        "v_leader",
        "lead_speed",
        "v_lead",
        "leader_speed",
        "speed_leader",
        "speed",
        "v",
        "lead_speed_kmh",
        "speed_kmh",
    ),
    "position": ("x_leader", "lead_position", "x_lead", "leader_position", "position", "x"),
}
HEADER_SEARCH = 12  # lines searched for the raw format's column line
EVEN_STEP = 1e-3  # relative jitter of the time step beyond which samples are resampled
NEGATIVE_SPEED = -0.5  # m/s: below this a speed is an error, above it GPS noise (set to 0)
MAX_TRACE_S = 4 * 3600.0  # s: the longest trace replayed (a run's record grows with it)


@dataclass(frozen=True)
class Trace:
    """A recorded string of cars: ``speeds`` (cars, samples) m/s with the leader first,
    ``gaps`` (cars - 1, samples) m, ``t`` (samples) s from 0."""

    name: str
    t: np.ndarray
    speeds: np.ndarray
    gaps: np.ndarray
    cars: tuple[str, ...]
    source: str
    meta: dict = field(default_factory=dict)

    @property
    def followers(self) -> int:
        return self.speeds.shape[0] - 1

    @property
    def duration(self) -> float:
        return float(self.t[-1])

    def recorded(self, k: int) -> dict:
        """Follower ``k`` (1 = the first) as the columns the metrics read: ``t``,
        ``speed``, ``gap``, ``lead_speed``."""
        return {
            "t": self.t,
            "speed": self.speeds[k],
            "gap": self.gaps[k - 1],
            "lead_speed": self.speeds[k - 1],
        }


def _error(path, message, line=None) -> FormatError:
    return FormatError(path, line, message)


def _numeric(path, table: dict, names, first_line: int) -> dict:
    """Columns ``names`` of ``table`` (lists of strings) as float arrays; the first
    empty or non-numeric cell is an error naming its line and column."""
    out = {}
    for name in names:
        cells = table[name]
        values = np.empty(len(cells))
        for i, cell in enumerate(cells):
            try:
                values[i] = float(cell)
            except (TypeError, ValueError):
                what = "is empty" if cell in (None, "") else f"is not a number: {cell!r}"
                raise _error(path, f"column '{name}' {what}", first_line + i) from None
            if not np.isfinite(values[i]):
                raise _error(path, f"column '{name}' is not finite", first_line + i)
        out[name] = values
    return out


def _read_rows(path, text: str, skip: int = 0):
    """Header and columns (lists of cells) of CSV ``text`` after ``skip`` lines; a row
    with fewer cells than the header (a truncated file) is an error naming its line."""
    reader = csv.reader(io.StringIO(text))
    for _ in range(skip):
        next(reader, None)
    header = next(reader, None)
    if not header:
        raise _error(path, "no header line", skip + 1)
    header = [h.strip() for h in header]
    twice = sorted({h for h in header if header.count(h) > 1})
    if twice:  # which of the two would be read is a guess
        raise _error(path, f"column {twice[0]!r} given twice in the header", skip + 1)
    columns = {h: [] for h in header}
    for row in reader:
        if not row or all(not c.strip() for c in row):
            continue
        if len(row) < len(header):
            line = reader.line_num
            raise _error(path, f"{len(row)} of {len(header)} columns: the row is cut short", line)
        for h, cell in zip(header, row, strict=False):
            columns[h].append(cell.strip())
    return header, columns


def _text(path: Path) -> str:
    try:
        raw = path.read_bytes()
    except OSError as err:
        raise _error(path, err.strerror or "cannot be read") from None
    if path.suffix == ".gz":
        import gzip

        try:
            raw = gzip.decompress(raw)
        except (OSError, EOFError):
            raise _error(path, "not a readable gzip file (cut short?)") from None
    try:
        return raw.decode("utf-8-sig")
    except UnicodeDecodeError:
        raise _error(path, "not a text file (UTF-8)") from None


def _checked_time(path, t: np.ndarray, first_line: int):
    """``t`` from 0 on an even step, and the indices to resample at (None if even)."""
    if t.size < 2:
        raise _error(path, f"column 't': {t.size} sample(s), at least 2 are needed")
    step = np.diff(t)
    bad = np.nonzero(step <= 0)[0]
    if bad.size:
        raise _error(path, "time does not increase", first_line + int(bad[0]) + 1)
    t = t - t[0]
    if t[-1] > MAX_TRACE_S:
        raise _error(path, f"column 't': the trace lasts {t[-1]:.3g} s, more than "
                     f"{MAX_TRACE_S / 3600:g} h (is its time in ms? --time-unit ms)")  # fmt: skip
    median = float(np.median(step))
    if np.abs(step - median).max() <= EVEN_STEP * median:
        return t, None
    even = np.arange(0.0, t[-1] + 0.5 * median, median)
    return even, t


def _speeds(path, values: np.ndarray, name: str, first_line: int) -> np.ndarray:
    low = np.nonzero(values < NEGATIVE_SPEED)[0]
    if low.size:
        raise _error(
            path,
            f"column '{name}': negative speed {values[low[0]]:g} m/s",
            first_line + int(low[0]),
        )
    return np.maximum(values, 0.0)


def _trace(path, name, t, speeds, gaps, cars, source, meta, first_line):
    t, uneven = _checked_time(path, t, first_line)
    if uneven is not None:
        speeds = [np.interp(t, uneven, v) for v in speeds]
        gaps = [np.interp(t, uneven, g) for g in gaps]
    gaps = np.array(gaps, dtype=float).reshape(len(speeds) - 1, t.size)
    return Trace(name, t, np.array(speeds, dtype=float), gaps, tuple(cars), source, meta)


def read_pair(path) -> Trace:
    """A leader/follower pair file (the bundled OpenACC pairs' format)."""
    path = Path(path)
    _, columns = _read_rows(path, _text(path))
    missing = [c for c in PAIR_COLUMNS if c not in columns]
    if missing:
        raise _error(path, f"missing column(s) {', '.join(missing)} of the pair format", 1)
    cols = _numeric(path, columns, PAIR_COLUMNS, 2)
    speeds = [_speeds(path, cols[c], c, 2) for c in ("v_leader", "v_follower")]
    stem = path.name.split(".")[0]
    return _trace(
        path, stem, cols["t"], speeds, [cols["spacing"]], ("leader", "follower"), "pair", {}, 2
    )


def _raw_header_line(path, text: str) -> int:
    for i, line in enumerate(text.splitlines()[:HEADER_SEARCH]):
        if line.split(",")[0].strip().strip('"').lower() == "time":
            return i
    raise _error(path, f"no column line starting with 'Time' in the first {HEADER_SEARCH} lines")


def read_openacc(path) -> Trace:
    """A raw OpenACC file (JRC's format): a whole platoon."""
    path = Path(path)
    text = _text(path)
    skip = _raw_header_line(path, text)
    meta = {}
    for row in csv.reader(io.StringIO("\n".join(text.splitlines()[:skip]))):
        if row and row[0].strip():
            meta[row[0].strip()] = [c.strip() for c in row[1:] if c.strip()]
    header, columns = _read_rows(path, text, skip)
    by_lower = {h.lower(): h for h in header}
    n = 0
    while f"speed{n + 1}" in by_lower:
        n += 1
    if n < 2:
        raise _error(path, "needs columns Speed1 and Speed2 at least (one per car)", skip + 1)
    gap_names = [f"ivs{k}" for k in range(1, n)]
    missing = [g.upper() for g in gap_names if g not in by_lower]
    if missing:
        raise _error(
            path, f"missing column(s) {', '.join(missing)} (spacing per follower)", skip + 1
        )
    names = [by_lower["time"]] + [by_lower[f"speed{k}"] for k in range(1, n + 1)]
    names += [by_lower[g] for g in gap_names]
    cols = _numeric(path, columns, names, skip + 2)
    speeds = [_speeds(path, cols[c], c, skip + 2) for c in names[1 : n + 1]]
    order = next((v for k, v in meta.items() if k.lower().startswith("vehicle")), [])
    cars = order if len(order) == n else [f"car {k}" for k in range(1, n + 1)]
    return _trace(
        path,
        path.name.split(".")[0],
        cols[names[0]],
        speeds,
        [cols[c] for c in names[n + 1 :]],
        cars,
        "openacc",
        meta,
        skip + 2,
    )


def _pick(path, header, given, kind, required=True):
    """The column of ``kind``: ``given`` (which must exist) or the first guess found."""
    if given is not None:
        if given not in header:
            raise _error(path, f"no column '{given}' (asked for as the {kind})", 1)
        return given
    lower = {h.lower(): h for h in header}
    found = next((lower[g] for g in GUESSES[kind] if g in lower), None)
    if found is None and required:
        raise _error(
            path,
            f"cannot tell which column is the {kind}: name it (columns: {', '.join(header)})",
            1,
        )
    return found


def _unit_of(column: str | None) -> str:
    name = (column or "").lower().replace(" ", "")
    if "kmh" in name or "km/h" in name or "kph" in name:
        return "km/h"
    return "mph" if "mph" in name else "m/s"


def read_csv_trace(
    path, time=None, speed=None, position=None, speed_unit=None, time_unit="s"
) -> Trace:
    """A lead's recorded run from any CSV with a header: time and the lead's speed,
    position (m) or both; with only a position the speed is its rate. ``speed_unit``
    None: km/h or mph where the column's name says so, m/s otherwise."""
    path = Path(path)
    if speed_unit is not None and speed_unit not in SPEED_UNITS:
        raise _error(
            path, f"speed unit must be one of {', '.join(SPEED_UNITS)}, got {speed_unit!r}"
        )
    if time_unit not in TIME_UNITS:
        raise _error(path, f"time unit must be one of {', '.join(TIME_UNITS)}, got {time_unit!r}")
    header, columns = _read_rows(path, _text(path))
    t_col = _pick(path, header, time, "time")
    v_col = _pick(path, header, speed, "speed", required=False)
    x_col = _pick(path, header, position, "position", required=False)
    if v_col is None and x_col is None:
        raise _error(
            path,
            "cannot tell which column is the lead's speed or position: name "
            f"one (columns: {', '.join(header)})",
            1,
        )
    names = [c for c in (t_col, v_col, x_col) if c is not None]
    cols = _numeric(path, columns, names, 2)
    t = cols[t_col] * TIME_UNITS[time_unit]
    unit = speed_unit or _unit_of(v_col)
    v = cols[v_col] * SPEED_UNITS[unit] if v_col else np.gradient(cols[x_col], t)
    v = _speeds(path, v, v_col or x_col, 2)
    meta = {
        "columns": {"time": t_col, "speed": v_col, "position": x_col},
        "units": {"time": time_unit, "speed": unit if v_col else None},
    }
    return _trace(path, path.name.split(".")[0], t, [v], [], ("leader",), "csv", meta, 2)


def sniff(path) -> str:
    """The format of a trace file: ``pair``, ``openacc`` or ``csv``."""
    path = Path(path)
    head = _text(path).splitlines()[:HEADER_SEARCH]
    first = [c.strip() for c in (head[0].split(",") if head else [])]
    if set(PAIR_COLUMNS) <= set(first):
        return "pair"
    if any(line.split(",")[0].strip().strip('"').lower() == "time" for line in head[1:]):
        return "openacc"
    return "csv"


def read_trace(path, fmt: str | None = None, **columns) -> Trace:
    """A trace file in any of the formats (``fmt``: ``pair``, ``openacc``, ``csv``; told
    from the file when None). ``columns``: :func:`read_csv_trace`'s options."""
    fmt = fmt or sniff(path)
    if fmt == "pair":
        return read_pair(path)
    if fmt == "openacc":
        return read_openacc(path)
    if fmt == "csv":
        return read_csv_trace(path, **columns)
    raise _error(path, f"unknown trace format {fmt!r} (pair, openacc or csv)")


_FOLLOWER = re.compile(r"_f(\d+)_")


def read_platoon(folder) -> Trace:
    """The pair files of one platoon (a folder, or a list of files) as one trace: the
    files must chain, the follower of one being the leader of the next."""
    files = _pair_files(folder)
    pairs = [read_pair(f) for f in files]
    where = folder if isinstance(folder, str | Path) else files[0].parent
    if len(pairs) == 1:
        return pairs[0]
    t = pairs[0].t
    for p in pairs[1:]:
        if p.t.size != t.size or np.abs(p.t - t).max() > 1e-6:
            raise _error(where, f"{p.name} is not on the time base of {pairs[0].name}")
    chain = _chain(where, pairs)
    speeds = [chain[0].speeds[0]] + [p.speeds[1] for p in chain]
    cars = ["head"] + [_car_name(p.name) for p in chain]
    name = Path(where).name if isinstance(folder, str | Path) else chain[0].name
    return Trace(
        name,
        t,
        np.array(speeds),
        np.array([p.gaps[0] for p in chain]),
        tuple(cars),
        "pairs",
        {"files": [p.name for p in chain]},
    )


def _pair_files(folder) -> list[Path]:
    if isinstance(folder, str | Path):
        folder = Path(folder)
        if not folder.is_dir():
            raise _error(folder, "not a folder of pair files")
        files = sorted(
            p
            for p in folder.iterdir()
            if p.name.endswith((".csv", ".csv.gz")) and p.name != "manifest.csv"
        )
    else:
        files = [Path(f) for f in folder]
    if not files:
        raise _error(folder, "no pair files (.csv, .csv.gz) in it")
    return files


def _chain(where, pairs):
    """Pairs ordered head to tail by matching each leader to another's follower."""

    def same(a, b):
        return np.abs(a - b).max() <= 1e-3

    firsts = [p for p in pairs if not any(same(p.speeds[0], q.speeds[1]) for q in pairs)]
    if len(firsts) != 1:
        raise _error(
            where,
            "pair files do not chain into one platoon (each leader must be "
            "the follower of another file, but for the head's)",
        )
    chain = firsts
    while len(chain) < len(pairs):
        nxt = [q for q in pairs if q not in chain and same(q.speeds[0], chain[-1].speeds[1])]
        if len(nxt) != 1:
            raise _error(where, f"no single pair file follows {chain[-1].name}")
        chain.append(nxt[0])
    return chain


def _car_name(stem: str) -> str:
    m = _FOLLOWER.search(stem)
    return stem[m.end() :].replace("_", " ") if m else stem
