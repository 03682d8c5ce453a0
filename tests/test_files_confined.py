"""Files named inside a file: beside it or below it (or below the working folder)."""

from __future__ import annotations

import pytest

from fuzzyacc.errors import FormatError
from fuzzyacc.files import confined


@pytest.fixture
def tree(tmp_path, monkeypatch):
    (tmp_path / "work" / "cars").mkdir(parents=True)
    (tmp_path / "work" / "cars" / "car.yaml").write_text("x: 1\n")
    (tmp_path / "work" / "cars" / "here.yaml").write_text("x: 1\n")
    (tmp_path / "secret.yaml").write_text("x: 1\n")
    monkeypatch.chdir(tmp_path / "work")
    return tmp_path


def test_beside_below_and_in_the_working_folder(tree):
    folder = tree / "work" / "cars"
    assert confined("here.yaml", folder, "f.yaml", "v") == folder / "here.yaml"
    assert confined("cars/car.yaml", None, "f.yaml", "v") == folder / "car.yaml"
    assert confined("cars/car.yaml", tree / "work" / "cars", "f.yaml", "v") == folder / "car.yaml"


def test_a_name_that_is_no_file_is_left_to_the_built_ins(tree):
    assert confined("c-class-hatchback", tree / "work" / "cars", "f.yaml", "v") is None


@pytest.mark.parametrize("spec", ["../../secret.yaml", "../secret.yaml", "../missing.yaml"])
def test_a_path_out_of_both_folders_is_refused(tree, spec):
    with pytest.raises(FormatError, match=r"v: .* leads outside this file's folder"):
        confined(spec, tree / "work" / "cars", "f.yaml", "v")


def test_an_absolute_path_is_refused(tree):
    with pytest.raises(FormatError, match=r"f\.yaml: v: an absolute path"):
        confined(str(tree / "secret.yaml"), tree / "work", "f.yaml", "v")


def test_a_symlink_out_of_the_folder_is_refused(tree):
    (tree / "work" / "cars" / "link.yaml").symlink_to(tree / "secret.yaml")
    with pytest.raises(FormatError, match="leads outside"):
        confined("link.yaml", tree / "work" / "cars", "f.yaml", "v")
