from __future__ import annotations

import shutil
from pathlib import Path

import pytest

EXAMPLES = Path(__file__).parents[2] / "examples"

SMALL = """\
controller: fuzzy-pid
profile: iso15622
parameters:
  following.base_gains[0]: {{min: 0.02, max: 0.3, log: true}}
  following.base_gains[2]: {{min: 0.1, max: 1.0, log: true}}
  floor_jerk: {{min: 1.5, max: 3.5}}
train:
  scenarios: [cut-in-short-slower, lead-brake-2ms2]
  random:
    - {{sweep: tune/cut-ins.yaml, samples: 2, seed: 1}}
validation:
  scenarios: [approach-slower-100-to-60]
objectives: {{itae_spacing: 1.0, rms_jerk: 1.0}}
optimizer: {{population: 4, generations: {generations}}}
seed: 3
"""


@pytest.fixture
def tune_examples(tmp_path) -> Path:
    """The example sweeps copied into ``tmp_path/tune``: a tune file names files beside
    it or below it."""
    shutil.copytree(EXAMPLES / "tune", tmp_path / "tune")
    return tmp_path


@pytest.fixture
def small_tune(tmp_path, tune_examples):
    """A tune file of a few candidates on a few scenarios (``generations`` to choose)."""

    def make(generations: int = 3, name: str = "small.yaml") -> Path:
        path = tmp_path / name
        path.write_text(SMALL.format(generations=generations))
        return path

    return make
