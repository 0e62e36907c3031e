"""The report's figures, in the style of the paper's Figs. 4-7 (matplotlib's object API:
no backend is selected)."""

from __future__ import annotations

from matplotlib.figure import Figure

# (report file, title, the runs it shows)
FIGURES = (
    ("fig4-fc1-singlet.png", "Fig. 4 style: FC1 elevator singlet", ("fc1-singlet",)),
    ("fig5-case1.png", "Fig. 5 style: case 1, clean and fully iced", ("case1-clean", "case1-iced")),
    ("fig6-case2.png", "Fig. 6 style: case 2, clean and distributed ice", ("case1-clean", "case2-iced")),
    ("fig7-case3.png", "Fig. 7 style: case 3, elevator overshoot", ("case3-clean", "case3-iced")),
)
DPI = 110

_PANELS = (
    ("true_airspeed_kts", "Airspeed (kn, true)"),
    ("alpha_deg", "Angle of attack (deg)"),
    ("q_rad_sec", "Pitch rate (rad/s)"),
    ("theta_deg", "Pitch attitude (deg)"),
    ("CL", "Lift coefficient"),
    ("CD", "Drag coefficient"),
    ("pilot_elevator_deg", "Pilot elevator input (deg)"),
    ("altitude_ft", "Altitude (ft)"),
)
_COLORS = {"clean": "tab:blue", "iced": "tab:red"}


def figure(results: dict, runs: tuple[str, ...], title: str) -> Figure:
    """Eight time histories of ``runs``: JSBSim solid, the LTI reference dashed."""
    fig = Figure(figsize=(10, 11))
    axes = fig.subplots(4, 2, sharex=True)
    for name in runs:
        label = "iced" if "iced" in name else "clean"
        js, lt = results["jsbsim"][name], results["lti"][name]
        for ax, (col, ylabel) in zip(axes.flat, _PANELS, strict=True):
            ax.plot(js["time_sec"], js[col], color=_COLORS[label], label=f"{label} JSBSim")
            if col in lt:
                ax.plot(lt["time_sec"], lt[col], color=_COLORS[label], linestyle="--", label=f"{label} LTI")
            ax.set_ylabel(ylabel)
            ax.grid(True, alpha=0.3)
    for ax in axes[-1]:
        ax.set_xlabel("Time (s)")
    axes[0, 0].legend(fontsize=8)
    fig.suptitle(title)
    fig.tight_layout()
    return fig
