"""Peer-environment helper: pyfuzzylite's examples and evaluation.

``examples``: print the examples folder as JSON.
``eval FLL RESOLUTION``: read rows of inputs (JSON) on stdin, evaluate the engine with
every integral defuzzifier at RESOLUTION, print the outputs (JSON, NaN as null).
"""

import json
import math
import sys
from pathlib import Path

import fuzzylite as fl
import numpy as np

if sys.argv[1] == "examples":
    print(json.dumps(str(Path(fl.__file__).parent / "examples")))
    sys.exit(0)

engine = fl.FllImporter().from_file(sys.argv[2])
resolution = int(sys.argv[3])
for out in engine.output_variables:
    if isinstance(out.defuzzifier, fl.IntegralDefuzzifier):
        out.defuzzifier.resolution = resolution
engine.input_values = np.atleast_2d(np.asarray(json.load(sys.stdin), dtype=float))
engine.process()
values = np.atleast_2d(engine.output_values).tolist()
print(json.dumps([[None if math.isnan(v) else v for v in row] for row in values]))
