"""FMI 2.0 co-simulation: our ACC and our car as FMUs, plant FMUs in our loop.

- :func:`export_controller`, :func:`export_vehicle`: build FMUs (pythonfmu).
- :func:`cosimulate`: a fixed-step master stepping a controller FMU and a plant FMU
  through a scenario (its vehicles ahead and radar are ours), results as
  :func:`fuzzyacc.simulate`'s DataFrame.
- A scenario's ``host.vehicle: {fmu: ...}`` runs our ACC against a plant FMU in
  :func:`fuzzyacc.sim.closed_loop.simulate` (:mod:`fuzzyacc.vehicle.fmu`,
  :mod:`fuzzyacc.sim.fmu_plant`).

Needs the ``fmi`` extra: ``pip install 'fuzzyacc[fmi]'`` (docs/fmi.md).
"""

from ..vehicle.fmu import FmuPlantSpec, PlantFMU
from .cosim import cosimulate
from .export import export_controller, export_vehicle

__all__ = ["FmuPlantSpec", "PlantFMU", "cosimulate", "export_controller", "export_vehicle"]
