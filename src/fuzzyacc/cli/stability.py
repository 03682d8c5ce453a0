"""``fuzzyacc stability``: the following loop's string stability, linearised."""

from __future__ import annotations

from .common import UserError, check_output, save_figure, settings_argument, text_table


def _numbers(option: str, text: str, low: float, high: float) -> list[float]:
    try:
        values = [float(x) for x in text.split(",")]
    except ValueError:
        raise UserError(f"{option}: a comma-separated list of numbers, got {text!r}") from None
    if not values or not all(low <= v <= high for v in values):
        raise UserError(f"{option}: every value must lie in [{low:g}, {high:g}], got {text!r}")
    return values


def cmd_stability(args) -> None:
    from ..control import stability as S
    from ..control.settings import load_settings
    from ..report.stability import bode
    from ..units import kmh_to_ms
    from ..vehicle import Vehicle, load_vehicle
    from ..vehicle.identify import identify

    speeds = _numbers("--speeds-kmh", args.speeds_kmh, 10.0, 200.0)
    gaps = _numbers("--time-gaps", args.time_gaps, 0.5, 5.0)
    out = check_output("--out", args.out, folder=True)
    settings = load_settings(args.settings)
    car = Vehicle(load_vehicle(args.vehicle))
    lags = identify(car, [float(kmh_to_ms(v)) for v in speeds])
    gains = S.loop_gains(settings, scheduled=args.controller == "fuzzy-pid")
    table = S.grid(gains, lags, gaps)
    print(f"{args.controller}: Kp {gains.kp:.4g} 1/s², Ki {gains.ki:.4g} 1/s³, "
          f"Kd {gains.kd:.4g} 1/s at steady following; the actuator's response measured on "
          f"{car.params.name} (tau: its lag at 1 Hz)")  # fmt: skip
    shown = table.assign(speed_kmh=table.speed * 3.6)[
        ["speed_kmh", "time_gap", "tau", "peak_db", "at_hz", "stable"]]  # fmt: skip
    print(text_table(shown.round(3)))
    worst = table.loc[table.peak_db.idxmax()]
    verdict = "string stable" if table.stable.all() else "not string stable"
    print(f"peak car-to-car gain {worst.peak_db:+.2f} dB at {worst.at_hz:.3g} Hz "
          f"({worst.speed * 3.6:.0f} km/h, {worst.time_gap:g} s): {verdict} on the "
          "grid")  # fmt: skip
    if out is not None:
        curves = {f"{lag.speed * 3.6:.0f} km/h, {h:g} s":
                  (S.OMEGA, S.car_to_car(S.OMEGA, gains, h, lag.model(S.OMEGA)))
                  for lag in lags for h in gaps}  # fmt: skip
        save_figure(bode(curves, f"Car-to-car gain, {args.controller}"), out / "stability_bode.png")
        table.to_csv(out / "stability.csv", index=False)
        print(f"wrote {out}/stability_bode.png and {out}/stability.csv")


def add(sub) -> None:
    p = sub.add_parser("stability", help="string stability of the following loop, linearised "
                       "with the car's identified lag")  # fmt: skip
    p.add_argument("--controller", default="fuzzy-pid", choices=("fuzzy-pid", "pid"),
                   help="the fuzzy PID (its gains at steady following) or the fixed "
                   "PID")  # fmt: skip
    settings_argument(p)
    p.add_argument("--vehicle", default="c-class-hatchback", help="vehicle file or name")
    p.add_argument("--speeds-kmh", default="36,72,108", help="speeds of the grid (km/h)")
    p.add_argument("--time-gaps", default="1.0,1.5,2.0", help="time gaps of the grid (s)")
    p.add_argument("--out", help="folder for the Bode plot and the table")
    p.set_defaults(func=cmd_stability)
