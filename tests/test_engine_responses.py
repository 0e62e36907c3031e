"""pyicing.performance.engine_flights and engine_glide: the engine's step, the feathered glide
and reverse, flown short; and the command writing their figures (engine_responses).

Each test runs the modules' own functions for a few seconds of flight and holds the
result to a bound from the regulation or from physics, not to the command's output:

* 14 CFR 33.73(b): from flight idle (not more than 15 % of rated takeoff power) to 95 %
  of rated takeoff power in not over 5 s; a gas generator with inertia does not do it
  at once (more than 1 s);
* a glide without power descends, and a feathered propeller (blades edge-on, nearly
  stopped) drags less than the same propeller windmilling at governed speed;
* reverse thrust points aft (negative), and no propeller gives more static thrust, either
  way, than the ideal actuator disk, (2 rho A P^2)^(1/3), for the power it absorbs.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from pyicing.core.units import RHO_SL_SLUG_FT3
from pyicing.performance import engine_responses
from pyicing.performance.engine_flights import reverse_on_ground, step_response, step_times
from pyicing.performance.engine_glide import glide

DISK_AREA_FT2 = math.pi / 4.0 * (106.0 / 12.0) ** 2  # McCauley three-blade, 106 in (208B)
FT_LBF_S_PER_HP = 550.0


@pytest.mark.parametrize("altitude_ft, kcas", [(15000.0, 113.0), (0.0, 100.0)])
def test_step_reaches_95_percent_of_takeoff_power_within_5_s_not_at_once(altitude_ft, kcas):
    """14 CFR 33.73(b): from flight idle, 95 % of the takeoff power available within 5 s; and
    not in less than 1 s.  Flight idle is at most 15 % of it (the rule's starting point)."""
    frame = step_response(altitude_ft, kcas, lead_s=0.5, duration_s=6.0)
    takeoff = (frame["engine_power_hp"] / frame["power_available_hp"]).to_numpy()
    t = frame["time_sec"].to_numpy()
    assert takeoff[t < 0.0].max() <= 0.15
    reached = (t >= 0.0) & (takeoff >= 0.95)
    assert reached.any(), "95 % of takeoff power never reached"
    t95 = t[np.argmax(reached)]
    assert 1.0 < t95 <= 5.0, t95
    # The stricter measure the figure plots (the change from idle) gives a later time.
    assert step_times(frame)["t95_s"] >= t95


def test_feathered_glide_descends_with_less_drag_than_windmilling():
    """Power to idle from level flight at 10,000 ft, 100 KCAS held: the airplane descends; once
    the blades are feathered (5 s of travel) the propeller nearly stops and its thrust is a
    drag (negative) smaller in size than the windmilling propeller's at the same moment."""
    feathered = glide(100.0, feather=True, duration_s=20.0)
    windmilling = glide(100.0, feather=False, duration_s=20.0)
    assert (feathered["time_sec"].to_numpy() == windmilling["time_sec"].to_numpy()).all()
    late = feathered["time_sec"].to_numpy() >= 8.0
    assert (feathered["climb_rate_fpm"].to_numpy()[late] < 0.0).all()
    assert feathered["altitude_ft"].iloc[-1] < feathered["altitude_ft"].iloc[0]
    assert (feathered["feather_blade"].to_numpy()[late] == 1.0).all()
    thrust_f = feathered["thrust_lbs"].to_numpy()[late]
    thrust_w = windmilling["thrust_lbs"].to_numpy()[late]
    assert (thrust_f < 0.0).all() and (thrust_w < 0.0).all()
    assert (np.abs(thrust_f) < np.abs(thrust_w)).all()
    assert (feathered["rpm"].to_numpy()[late] < 0.5 * windmilling["rpm"].to_numpy()[late]).all()


def test_reverse_thrust_on_the_ground_is_negative_and_within_momentum_theory():
    """Rolling at 60 kn on the gear, the power lever into full reverse: the thrust turns
    negative and the airplane decelerates faster than before, wheels on the ground.  The
    reverse thrust is no larger than an ideal actuator disk's static thrust for the shaft
    power absorbed, (2 rho A P^2)^(1/3) (momentum theory; the airspeed only lowers it
    further for a disk pushing against the stream)."""
    frame = reverse_on_ground(duration_s=5.0)
    t = frame["time_sec"].to_numpy()
    thrust = frame["thrust_lbs"].to_numpy()
    assert thrust[-1] < 0.0
    assert (frame["wow"].to_numpy()[t >= 0.0] == 1.0).all()
    speed = frame["ground_speed_kts"].to_numpy()
    before = (speed[t < 0.0][0] - speed[t < 0.0][-1]) / (t[t < 0.0][-1] - t[t < 0.0][0])
    late = t >= 3.0
    after = (speed[late][0] - speed[late][-1]) / (t[late][-1] - t[late][0])
    assert after > 2.0 * before > 0.0
    power = frame["shaft_power_hp"].iloc[-1] * FT_LBF_S_PER_HP
    ideal = (2.0 * RHO_SL_SLUG_FT3 * DISK_AREA_FT2 * power**2) ** (1.0 / 3.0)
    assert -thrust[-1] < ideal


@pytest.mark.slow
def test_command_writes_the_three_figures_with_provenance(tmp_path, capsys):
    """The command writes its three PNGs, each below 250 KB, with the run's provenance (JSON)
    in the PNG's Description, and prints the numbers."""
    import json

    from PIL import Image

    assert engine_responses.main(["--out", str(tmp_path), "--dpi", "150"]) == 0
    printed = capsys.readouterr().out
    assert "best glide" in printed and "reverse" in printed
    for name in ("engine-step.png", "engine-feathered-glide.png", "engine-reverse.png"):
        path = tmp_path / name
        assert path.is_file() and path.stat().st_size < 250_000, name
        with Image.open(path) as image:
            record = json.loads(image.info["Description"])
        assert record["parameters"]["script"] == "pyicing/performance/engine_responses.py"
