#!/usr/bin/env python3
"""The figure of `navbox-sim flight` (Paper 3 Figs. 13-14): the delta-pose noise
factor; position, velocity and attitude, truth against estimate; their errors
inside the filter's ±3σ; the velocity error of the slow square, zoomed."""

import report_data

AXES = ("x", "y", "z")
ANGLES = ("roll", "pitch", "yaw")
COLORS = ("tab:blue", "tab:green", "tab:orange")


def main():
    args = report_data.command_line(
        __doc__, "the report of `navbox-sim flight --json REPORT.json --plot FILE.png` "
                 "(its series, *_series.csv, beside it)")
    plt = report_data.pyplot()
    report = report_data.load_report(args.report)
    s = report_data.read_series(args.report, report_data.plot_section(report, args.report,
                                                                      "navbox-sim flight")["series_csv"])
    t = s["t_s"]
    fig, ax = plt.subplots(8, 1, figsize=(12, 26), constrained_layout=True)
    fig.suptitle(f"LR-INS flight: f = {report['f_hz']:.1f} Hz, delay = {report['delay_s'] * 1e3:.0f} ms, "
                 f"seed {report['seed']}", fontsize=14)
    ax[0].plot(t, s["noise_factor"], label="s(t)")
    ax[0].set(title="delta-pose noise factor", ylabel="factor")
    for panel, (key, name, unit, labels) in enumerate(
            (("p", "position", "m", AXES), ("v", "velocity", "m/s", AXES), ("att", "attitude", "rad", ANGLES)), 1):
        a = ax[panel]
        for axis, color in zip(labels, COLORS):
            a.plot(t, s[f"{key}_true_{axis}"], color=color, label=f"{axis} truth")
            a.plot(t, s[f"{key}_est_{axis}"], color=color, linestyle="--", label=f"{axis} estimate")
        a.set(title=f"{name}: truth (solid), estimate (dashed)", ylabel=f"{name} [{unit}]")
        a = ax[panel + 3]
        for axis, color in zip(labels, COLORS):
            sigma = s[f"s3_{key}_{axis}"]
            a.fill_between(t, report_data.negate(sigma), sigma, color=color, alpha=0.15, linewidth=0,
                           label=f"{axis} ±3σ")
            a.plot(t, s[f"e_{key}_{axis}"], color=color, linewidth=0.8, label=f"{axis} error")
        a.set(title=f"{name} error (estimate − truth) and the filter's ±3σ", ylabel=f"error [{unit}]")
    zoom = ax[7]
    for axis, color in zip(AXES, COLORS):
        zoom.plot(t, s[f"e_v_{axis}"], color=color, linewidth=0.8, label=axis)
    zoom.set(title="velocity error, 16-150 s (zoom, Fig. 14's scale)", xlabel="t [s]", ylabel="error [m/s]",
             ylim=(-0.1, 0.1))
    if t and t[-1] > 16:
        zoom.set_xlim(16, min(150, t[-1]))
    for a in ax:
        a.grid(True, alpha=0.3)
        a.legend(loc="upper right", fontsize=8, ncol=3)
    for a in ax[:7]:
        a.set_xlabel("t [s]")
    report_data.save(fig, args.png)


if __name__ == "__main__":
    main()
