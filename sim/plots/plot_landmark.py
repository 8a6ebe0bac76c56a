#!/usr/bin/env python3
"""The figure of `navbox-sim lr24h` (Paper 4 Figs. 1-2): x position and yaw error
inside the filter's ±3σ over the flight (1 Hz), the running mean NEES per
degree of freedom, and a zoom window with the PRF augmentations and the
reference switches marked."""

import report_data


def error_panel(a, t, error, sigma, unit):
    a.fill_between(t, report_data.negate(sigma), sigma, color="tab:blue", alpha=0.2, linewidth=0, label="±3σ")
    a.plot(t, error, color="tab:red", linewidth=0.8, label="error (estimate − truth)")
    a.set_ylabel(f"error [{unit}]")


def main():
    args = report_data.command_line(
        __doc__, "the report of `navbox-sim lr24h --json REPORT.json --plot FILE.png` "
                 "(its *_series.csv and *_zoom.csv beside it)")
    plt = report_data.pyplot()
    report = report_data.load_report(args.report)
    plot = report_data.plot_section(report, args.report, "navbox-sim lr24h")
    s = report_data.read_series(args.report, plot["series_csv"])
    z = report_data.read_series(args.report, plot["zoom_csv"])
    fig, ax = plt.subplots(5, 1, figsize=(12, 18), constrained_layout=True)
    fig.suptitle(f"LR-INS landmark flight, {report['sim_hours']:.2f} h, seed {report['seed']}, "
                 f"{report['switches']} switches ({report['switch_rotation']} rotation)", fontsize=14)
    error_panel(ax[0], s["t_h"], s["e_px_m"], s["s3_px_m"], "m")
    ax[0].set_title("x position error and ±3σ (1 Hz samples)")
    error_panel(ax[1], s["t_h"], s["e_yaw_rad"], s["s3_yaw_rad"], "rad")
    ax[1].set_title("yaw error and ±3σ")
    for name, color in (("position", "tab:blue"), ("velocity", "tab:green"), ("attitude", "tab:orange")):
        ax[2].plot(s["t_h"], s[f"nees_{name}"], color=color, label=name)
    ax[2].axhline(1.0, color="gray", linestyle=":", label="1 (consistent)")
    ax[2].set(title="running mean NEES per degree of freedom", ylabel="NEES per dof")
    for a in ax[:3]:
        a.set_xlabel("t [h]")
    for a, key, unit, what in ((ax[3], "px_m", "m", "x position error"), (ax[4], "yaw_rad", "rad", "yaw error")):
        error_panel(a, z["t_s"], z[f"e_{key}"], z[f"s3_{key}"], unit)
        augment, switch = plot["zoom_augment_t_s"], plot["zoom_switch_t_s"]
        a.plot(augment, [0.0] * len(augment), "o", color="black", markersize=5, label="PRF augmented")
        a.plot(switch, [0.0] * len(switch), "x", color="tab:purple", markersize=8, label="reference switch")
        a.set(title=f"{what}, {plot['zoom_length_s']:.0f} s from t0 = {plot['zoom_start_h']:.2f} h",
              xlabel="t − t0 [s]")
    for a in ax:
        a.grid(True, alpha=0.3)
        a.legend(loc="upper right", fontsize=8, ncol=2)
    report_data.save(fig, args.png)


if __name__ == "__main__":
    main()
