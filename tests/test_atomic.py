"""Files written whole or not at all, without following what is planted beside them;
outputs one run at a time."""

from __future__ import annotations

import errno
import os
import subprocess
import sys

import pytest

from fuzzyacc.atomic import Busy, atomic_path, output_lock, write_text


def test_written_whole_with_nothing_left_beside(tmp_path):
    path = tmp_path / "sub" / "m.jsonl"
    write_text(path, "{}\n")
    assert path.read_text() == "{}\n"
    assert [p.name for p in path.parent.iterdir()] == ["m.jsonl"]
    umask = os.umask(0)
    os.umask(umask)
    assert path.stat().st_mode & 0o777 == 0o666 & ~umask  # as any new file


def test_a_failed_write_leaves_the_old_file_and_no_temporary(tmp_path):
    path = tmp_path / "fig.png"
    path.write_text("old")
    with pytest.raises(OSError, match="disk full"):
        with atomic_path(path) as tmp:
            assert tmp.suffix == ".png" and tmp.parent == tmp_path
            tmp.write_text("half")
            raise OSError("disk full")
    assert path.read_text() == "old"
    assert [p.name for p in tmp_path.iterdir()] == ["fig.png"]


def test_a_full_disk_is_named_by_the_file_not_its_temporary(tmp_path):
    path = tmp_path / "part.parquet"
    with pytest.raises(OSError) as raised:
        with atomic_path(path) as tmp:
            raise OSError(errno.ENOSPC, "No space left on device", str(tmp))
    assert raised.value.filename == str(path) and raised.value.errno == errno.ENOSPC
    assert list(tmp_path.iterdir()) == []


def test_a_symlink_under_the_name_is_replaced_not_written_through(tmp_path):
    precious = tmp_path / "precious.txt"
    precious.write_text("keep")
    link = tmp_path / "out.txt"
    link.symlink_to(precious)
    write_text(link, "new")
    assert precious.read_text() == "keep"
    assert not link.is_symlink() and link.read_text() == "new"


def test_a_second_run_onto_a_locked_output_is_refused_and_the_lock_goes(tmp_path):
    out = tmp_path / "results.parquet"
    holder = subprocess.Popen(
        [sys.executable, "-c", "import sys, time\nfrom fuzzyacc.atomic import output_lock\n"
         f"with output_lock({str(out)!r}):\n    print('held', flush=True)\n    time.sleep(60)"],
        stdout=subprocess.PIPE, text=True,
    )  # fmt: skip
    try:
        assert holder.stdout.readline().strip() == "held"
        with pytest.raises(Busy, match="another fuzzyacc run is writing it"), output_lock(out):
            pass
    finally:
        holder.kill()
        holder.wait()
    with output_lock(out):  # a killed holder blocks no one
        assert (tmp_path / "results.parquet.lock").exists()
    assert sorted(p.name for p in tmp_path.iterdir()) == []
