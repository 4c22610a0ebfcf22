#!/usr/bin/python3
"""Two awdsim run folders' signals drawn together (awdsim compare --plot).

Usage: awdsim_compare.py RUN_A RUN_B --out FILE.png [--signals a,b,...]

Reads RUN_A/timeseries.csv and RUN_B/timeseries.csv and draws each chosen column of both runs
over time in its own panel, A solid and B dashed, into FILE.png. Default columns: pressure and
stiffness for bench runs (pressure_Pa, pressure_setpoint_Pa, stiffness_Pa_s_m3); speed, axle
torques and pressure for car runs (vehicle_speed_m_s, rear_axle_torque_Nm, pressure_Pa).
Uses Debian's python3-matplotlib (run with /usr/bin/python3, not a pyenv interpreter).
Exit codes: 0 written, 2 bad input (missing folder or file, a column neither run has).
"""
import os
import sys

sys.dont_write_bytecode = True  # no __pycache__ in the source tree
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from awdsim_plot import read_columns  # noqa: E402  (the same timeseries.csv reader)

BENCH_DEFAULT = ["pressure_Pa", "pressure_setpoint_Pa", "stiffness_Pa_s_m3"]
CAR_DEFAULT = ["vehicle_speed_m_s", "rear_axle_torque_Nm", "pressure_Pa"]


def fail(message):
    print(f"awdsim compare: error: {message}", file=sys.stderr)
    sys.exit(2)


def take_option(args, name):
    if name not in args:
        return None
    i = args.index(name)
    if i + 1 >= len(args):
        fail(f"{name} needs a value")
    value = args[i + 1]
    del args[i:i + 2]
    return value


def main(argv):
    args = list(argv[1:])
    if any(a in ("-h", "--help") for a in args):
        print(__doc__)
        sys.exit(0)
    out = take_option(args, "--out")
    signals = take_option(args, "--signals")
    if len(args) != 2 or out is None:
        print(__doc__, file=sys.stderr)
        sys.exit(2)
    runs = []
    for run_dir in args:
        if not os.path.isdir(run_dir):
            fail(f"{run_dir}: not a folder")
        runs.append((run_dir, read_columns(os.path.join(run_dir, "timeseries.csv"), fail)))
    if signals:
        names = [s for s in signals.split(",") if s]
    else:
        names = CAR_DEFAULT if "vehicle_speed_m_s" in runs[0][1] else BENCH_DEFAULT
    for name in names:
        if all(name not in c for _, c in runs):
            fail(f"column '{name}' is in neither run's timeseries.csv")

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(len(names), 1, sharex=True, figsize=(9, 2.4 * len(names)),
                             squeeze=False)
    for ax, name in zip(axes[:, 0], names):
        for (run_dir, c), style in zip(runs, ("-", "--")):
            if name in c:
                ax.plot(c["time_s"], c[name], style, linewidth=1.0,
                        label=f"{os.path.basename(os.path.normpath(run_dir))}")
        ax.set_ylabel(name)
        ax.grid(True, alpha=0.3)
        ax.legend(loc="best", fontsize=8)
    axes[-1, 0].set_xlabel("time_s")
    fig.suptitle(f"A: {args[0]}  (solid)    B: {args[1]}  (dashed)", fontsize=9)
    fig.tight_layout()
    try:
        fig.savefig(out, dpi=100)
    except OSError as e:
        fail(f"{out}: cannot write: {e.strerror}")
    print(f"wrote {out}")


if __name__ == "__main__":
    main(sys.argv)
