#!/usr/bin/env python3
"""The figure of `navbox-sim fly` (its first run): the top view and x, y, z of
truth, estimate and reference; the tracking error (reference − estimate,
while flying), the estimate error (estimate − truth) and, near obstacles, the
true clearance; the state machine's state and the thrust over time."""

import math

import report_data


def main():
    args = report_data.command_line(
        __doc__, "the report of `navbox-sim fly --json REPORT.json --plot FILE.png` "
                 "(its series, *_series.csv, beside it)")
    plt = report_data.pyplot()
    report = report_data.load_report(args.report)
    plot = report_data.plot_section(report, args.report, "navbox-sim fly")
    s = report_data.read_series(args.report, plot["series_csv"])
    run = report["runs"][0]
    t = s["t_s"]
    fig = plt.figure(figsize=(12, 20), constrained_layout=True)
    grid = fig.add_gridspec(6, 1, height_ratios=(2.2, 1, 1, 1, 1, 1))
    ax = [fig.add_subplot(grid[i]) for i in range(6)]
    fig.suptitle(f"navbox-sim fly --mission {plot['mission']} (seed {run['seed']}, observer "
                 f"{'on' if run['observer'] else 'off'})", fontsize=14)
    lines = (("p_true", "truth", "tab:blue", "-"), ("p_est", "estimate", "tab:green", "--"),
             ("p_ref", "reference", "tab:orange", ":"))
    for key, label, color, style in lines:
        ax[0].plot(s[f"{key}_x_m"], s[f"{key}_y_m"], color=color, linestyle=style, label=label)
    ax[0].set(title="top view", xlabel="x [m]", ylabel="y [m]", aspect="equal")
    for i, axis in enumerate("xyz", 1):
        for key, label, color, style in lines:
            ax[i].plot(t, s[f"{key}_{axis}_m"], color=color, linestyle=style, label=label)
        ax[i].set(title=f"{axis}: truth, estimate and reference", xlabel="t [s]", ylabel=f"{axis} [m]")
    ax[4].plot(t, s["tracking_error_m"], color="tab:blue", label="tracking |reference − estimate| (flying)")
    ax[4].plot(t, s["estimate_error_m"], color="tab:orange", label="estimate |estimate − truth|")
    if math.isfinite(report_data.finite_or_nan(plot.get("min_clearance_m"))):
        near = [c if c < 0.5 else float("nan") for c in s["clearance_m"]]
        ax[4].plot(t, near, color="tab:red", label="true clearance < 0.5 m")
    ax[4].set(title="errors", xlabel="t [s]", ylabel="error [m]")
    names = plot["state_names"]
    ax[5].step(t, s["state"], where="post", color="tab:blue", label="state")
    ax[5].set_yticks(range(len(names)), names, fontsize=8)
    ax[5].set(title="state machine and thrust", xlabel="t [s]", ylabel="state", ylim=(-0.5, len(names) - 0.5))
    thrust = ax[5].twinx()
    thrust.plot(t, s["thrust_fraction"], color="tab:orange", linewidth=0.8, label="thrust")
    thrust.set(ylabel="thrust [fraction of max]", ylim=(0, 1))
    thrust.legend(loc="lower right", fontsize=8)
    for a in ax:
        a.grid(True, alpha=0.3)
        a.legend(loc="upper right", fontsize=8)
    report_data.save(fig, args.png)


if __name__ == "__main__":
    main()
