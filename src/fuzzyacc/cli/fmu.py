"""``fuzzyacc fmu export``: our ACC or our car as an FMI 2.0 co-simulation FMU."""

from __future__ import annotations

from ..control.settings import POLICIES
from ..units import kmh_to_ms
from .common import check_output, profile_argument, settings_argument


def cmd_fmu_export(args) -> None:
    from ..fmi.export import export_controller, export_vehicle

    check_output("--out", args.out)
    if args.what == "controller":
        path = export_controller(args.out, args.settings, args.controller, args.profile,
                                 args.policy, 1.0 / args.control_rate_hz, args.lower_controller,
                                 args.vehicle)  # fmt: skip
    else:
        speed = float(kmh_to_ms(args.initial_speed_kmh))
        path = export_vehicle(args.out, args.vehicle, speed, args.settle_s, args.track_a_des)
    print(f"wrote {path}")


def add(sub) -> None:
    f = sub.add_parser("fmu", help="FMI 2.0 co-simulation FMUs of our ACC and car")
    fs = f.add_subparsers(dest="fmu_command", required=True)
    e = fs.add_parser("export", help="export the ACC (controller) or the car (vehicle) as an FMU")
    e.add_argument("what", choices=("controller", "vehicle"))
    e.add_argument("--out", required=True, help="the FMU to write (.fmu)")
    e.add_argument("--vehicle", default="c-class-hatchback",
                   help="vehicle file or built-in name: the car, or the lower controller's "
                   "model of it (default: c-class-hatchback)")  # fmt: skip
    g = e.add_argument_group("controller")
    settings_argument(g)
    g.add_argument("--controller", default="fuzzy-pid", choices=("fuzzy-pid", "pid"))
    profile_argument(g)
    g.add_argument("--policy", default="constant-time-gap", choices=POLICIES,
                   help="safe-distance policy (default: constant-time-gap)")  # fmt: skip
    g.add_argument("--control-rate-hz", type=float, default=50.0,
                   help="the controller's rate (default: 50)")  # fmt: skip
    g.add_argument("--lower-controller", action="store_true",
                   help="also output throttle and brake pressure (lower controller)")  # fmt: skip
    c = e.add_argument_group("vehicle")
    c.add_argument("--initial-speed-kmh", type=float, default=0.0,
                   help="start value of the initial_speed parameter (default: 0)")  # fmt: skip
    c.add_argument("--settle-s", type=float, default=5.0,
                   help="time the powertrain settles at the start speed (default: 5)")  # fmt: skip
    c.add_argument("--track-a-des", action="store_true",
                   help="our lower controller inside: the car follows its a_des input")  # fmt: skip
    e.set_defaults(func=cmd_fmu_export)
