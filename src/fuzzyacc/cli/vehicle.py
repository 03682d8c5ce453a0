"""``fuzzyacc vehicle``: a vehicle's sanity figures and its maps."""

from __future__ import annotations

from .common import check_output, save_figure


def cmd_vehicle(args) -> None:
    from ..report import vehicle as plots
    from ..vehicle import Vehicle, load_vehicle
    from ..vehicle.figures import full_throttle, measure
    from ..vehicle.tracking import tracking_grid

    out = check_output("--out", args.out, folder=True)
    car = Vehicle(load_vehicle(args.vehicle))
    print(f"vehicle: {car.params.name}")
    figures = measure(car)
    width = max(len(r[0]) for r in figures.table())
    for name, ours, theirs in figures.table():
        print(f"  {name:<{width}}  {ours:>16}   ({theirs})")
    save_figure(plots.tractive_force(car), out / "vehicle_tractive_force.png")
    save_figure(plots.shift_map(car), out / "vehicle_shift_map.png")
    save_figure(plots.engine_map(car), out / "vehicle_engine_map.png")
    save_figure(
        plots.full_throttle_run(full_throttle(car, duration=40.0)),
        out / "vehicle_full_throttle.png",
    )
    if not args.no_tracking:
        result = tracking_grid(car)
        frame = result.frame()
        print(
            f"  tracking: {frame.rms.notna().sum()} of {len(frame)} cases scored, "
            f"worst RMS {frame.rms.max():.3f} m/s² (shift transients left out: "
            f"{frame.shift_excluded_s.sum():.1f} s; beyond full throttle: "
            f"{frame.infeasible_s.sum():.1f} s)"
        )
        save_figure(plots.tracking(result), out / "vehicle_tracking.png")
    print(f"wrote figures to {out}/")


def add(sub) -> None:
    v = sub.add_parser("vehicle", help="print a vehicle's sanity figures and plot its maps")
    v.add_argument("vehicle", nargs="?", default="c-class-hatchback",
                   help="vehicle file or built-in name (default: c-class-hatchback)")  # fmt: skip
    v.add_argument("--out", default="out", help="folder for figures (default: out)")
    v.add_argument("--no-tracking", action="store_true", help="skip the tracking grid")
    v.set_defaults(func=cmd_vehicle)
