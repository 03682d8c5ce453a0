"""The throughput figure of bench/throughput.py: vehicle-seconds per wall second against
batch size (ours, SUMO's levels, the goal), peak memory, and our cost against scenario
length and control rate."""

from __future__ import annotations


def throughput_figure(rate: dict, rss: dict, sumo: dict, lengths: dict, rates: dict):
    """``rate``, ``rss``: by batch size (str); ``sumo``: by step (s); ``lengths``: by
    scenario length (s, str); ``rates``: by control rate (Hz, str)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(1, 3, figsize=(12, 3.6))
    sizes = [int(k) for k in rate]
    ax[0].loglog(sizes, list(rate.values()), "o-", label="ours (full powertrain)")
    for dt, value in sumo.items():
        ax[0].axhline(value, ls="--", lw=1, color="C1" if dt == 0.1 else "C3",
                      label=f"SUMO ACC, dt {dt:g} s")  # fmt: skip
    ax[0].axhline(5e4, ls=":", color="k", lw=1, label="goal 5e4")
    ax[0].set_xlabel("scenarios in the batch")
    ax[0].set_ylabel("vehicle-s per wall s")
    ax[0].legend(fontsize=7)
    ax[1].semilogx(sizes, list(rss.values()), "o-")
    ax[1].set_xlabel("scenarios in the batch")
    ax[1].set_ylabel("peak resident memory (MB)")
    ax[2].plot([float(k) for k in lengths], list(lengths.values()), "o-", label="by length (s)")
    twin = ax[2].twiny()
    twin.plot([float(k) for k in rates], list(rates.values()), "s--", color="C2",
              label="by control rate (Hz)")  # fmt: skip
    ax[2].set_xlabel("scenario length (s), batch 1000")
    twin.set_xlabel("control rate (Hz)", color="C2")
    ax[2].set_ylabel("vehicle-s per wall s")
    lines = ax[2].get_lines() + twin.get_lines()
    ax[2].legend(lines, [ln.get_label() for ln in lines], fontsize=7)
    for a in ax:
        a.grid(alpha=0.3, which="both")
    fig.tight_layout()
    return fig
