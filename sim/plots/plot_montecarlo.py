#!/usr/bin/env python3
"""The figure of `navbox-sim montecarlo` (Paper 3 Fig. 15): mean position and
velocity RMSE over the runs of each cell, against the delta-pose delay (one
line per frequency) and against the frequency at the shortest delay."""

import report_data


def main():
    args = report_data.command_line(__doc__, "the report of `navbox-sim montecarlo --json REPORT.json`")
    plt = report_data.pyplot()
    report = report_data.load_report(args.report)
    cells = report["cells"]
    freqs = sorted({c["f_hz"] for c in cells}, reverse=True)
    fig, ax = plt.subplots(2, 2, figsize=(14, 10), constrained_layout=True)
    fig.suptitle(f"Monte Carlo: mean RMSE over {report['runs_per_cell']} runs per cell, "
                 f"{report['duration_s']:.0f} s flights (Paper 3 Fig. 15)", fontsize=14)
    shortest = []
    for f in freqs:
        row = sorted((c for c in cells if c["f_hz"] == f), key=lambda c: c["delay_s"])
        delay = [c["delay_s"] for c in row]
        ax[0][0].plot(delay, [c["rmse_position_m"] for c in row], "o-", label=f"f = {f:.1f} Hz")
        ax[0][1].plot(delay, [c["rmse_velocity_mps"] for c in row], "o-", label=f"f = {f:.1f} Hz")
        shortest.append(row[0])
    ax[0][0].set(title="a) position RMSE vs delay", xlabel="delay [s]", ylabel="position RMSE [m]")
    ax[0][1].set(title="b) velocity RMSE vs delay (truth rotated by the yaw error)", xlabel="delay [s]",
                 ylabel="velocity RMSE [m/s]")
    f_axis = [c["f_hz"] for c in shortest]
    ax[1][0].plot(f_axis, [c["rmse_position_m"] for c in shortest], "o-", label="position")
    ax[1][0].set(title="c) position RMSE vs frequency (shortest delay)", xlabel="f [Hz]",
                 ylabel="position RMSE [m]")
    ax[1][1].plot(f_axis, [c["rmse_velocity_mps"] for c in shortest], "o-", color="tab:green", label="velocity")
    ax[1][1].set(title="d) velocity RMSE vs frequency (shortest delay)", xlabel="f [Hz]",
                 ylabel="velocity RMSE [m/s]")
    for a in ax.flat:
        a.grid(True, alpha=0.3)
        a.legend(fontsize=8)
    report_data.save(fig, args.png)


if __name__ == "__main__":
    main()
