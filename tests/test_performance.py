"""The model against the 208B's published performance (cargo version with pod, 8750 lb, ISA).

Each figure is measured on the JSBSim model through trims (pyicing.performance.measure) and
compared with the published value of pyicing/data/poh_reference.toml, within a tolerance
built from the publication's rounding and the conditions the model cannot reproduce
exactly (each tolerance's parts are written beside it). A figure the model misses today is
a strict xfail whose reason gives the measured value: the test fails if the gap closes
unnoticed. docs/performance.md explains each figure and each gap.
"""

from __future__ import annotations

import argparse
import json
import math

import pytest

from pyicing.core.errors import TrimError
from pyicing.flight.icing import Icing
from pyicing.flight.trim import TrimRequest, trim
from pyicing.jsbsim import properties as P
from pyicing.jsbsim.model import C208B
from pyicing.performance import commands, published
from pyicing.performance import measure as perf

POH = published.poh()

# Tolerances, in the figure's unit. Each is half the publication's resolution (its rounding)
# plus what the model's measurement cannot pin to the published condition:
#
# * stall speeds, 1.5 kn: 0.5 rounding; 0.5 for the CG (the POH's is its most forward, the
#   model is measured at 0.29 cbar, the forward end of the range its loading documents; the
#   model's stall speed moves 0.09 kn per 0.01 cbar, so +/-0.05 cbar is +/-0.45 kn); 0.5 for
#   the stall itself (the POH's is the flight-test minimum speed of a 1 kn/s deceleration,
#   the model's the 1 g trim at CLmax; the model's idle power moves it by 0.05 kn).
# * maximum rate of climb, 25 ft/min: 2.5 rounding; 8 for the CG (the climb charts state
#   none: 0.29 to 0.40 cbar moves the model by -7/+9 ft/min); 7 for JSBSim's rotating round
#   Earth at latitude 0 (0.35 % less effective gravity, about 0.7 % of the climb rate); 5 for
#   the climb speed (the POH flies its schedule, the model its best speed: the optimum is flat
#   within a few ft/min for +/-5 kn).
# * maximum cruise speed: 0.5 rounding; 0.5 for the CG and the Earth; the maximum cruise
#   power, not published in the sources here, is taken as the model's one power rating
#   (cruise_power_fraction 1.0 in poh_reference.toml, docs/performance.md "Maximum cruise
#   power"): at 10,000 ft that is the 1865 ft-lbf torque limit either way (the POH's cruise
#   torque is set to its gauge's 10-20 ft-lbf, about 0.5 kn), 1.5 kn in all; at 20,000 ft
#   the ITT limits it, and the POH's 25 C lower cruise ITT could make it up to 7 % less
#   (4.5 kn on the model): 2.5 kn is kept for it, 3.5 kn in all.
# * service ceiling, 500 ft: 50 rounding; the climb's 25 ft/min carried up to the ceiling,
#   where the model's best climb rate falls 0.057 ft/min per ft (252 ft/min at 22,000 ft,
#   138 at 24,000): 440 ft.
TOLERANCE = {
    "stall_flaps_up": 1.5,
    "stall_flaps_full": 1.5,
    "max_rate_of_climb_sea_level": 25.0,
    "max_cruise_10000_ft": 1.5,
    "max_cruise_20000_ft": 3.5,
    "service_ceiling": 500.0,
}

# The gaps of the model as it is (measured 2026-12, docs/performance.md "The model against
# the published figures"). The reasons give the measured value and the cause found.
MISSES = {
    "stall_flaps_full": "measured 63.0 KCAS against 61: the flap lift increment (an estimate, CLflap_wf 0.85 at "
    "30 deg) gives CLmax 2.32 with full flap; 61 KCAS needs 2.47 (+0.15)",
}
# The climb, the two cruise speeds and the ceiling are met by a fit of two powerplant constants
# (pyicing/performance/fit.py: the installed efficiency and the ITT-limited power) with the drag
# fixed beforehand (the Appendix's polar and the pod's buildup): four figures, two parameters,
# so these tests can fail; the stall speeds and the Appendix comparison are not fitted at all.

# Bounds of a test where a search must land (the model's own, not the POH's): a stall at
# the XML's clean stall angle within the bisection's resolution.
STALL_MARGIN_DEG = perf.STALL_MARGIN_REACHED_DEG


@pytest.fixture(scope="module")
def rows() -> dict[str, perf.Row]:
    """Every figure measured once on a fresh model (about 1.5 s)."""
    return {row.figure.key: row for row in perf.measure()}


def _figure_param(key: str):
    marks = [pytest.mark.xfail(strict=True, reason=MISSES[key])] if key in MISSES else []
    return pytest.param(key, marks=marks, id=key)


@pytest.mark.parametrize("key", [_figure_param(k) for k in published.FIGURES])
def test_the_model_meets_the_published_figure(rows, key):
    row = rows[key]
    published = POH.figure(key).value  # the POH's number, from the TOML
    assert abs(row.model - published) <= TOLERANCE[key], (
        f"{row.figure.label}: model {row.model:.1f} {row.figure.unit}, published {published:g} "
        f"(tolerance {TOLERANCE[key]:g}); {row.detail}"
    )


def test_every_figure_has_a_tolerance_and_every_miss_a_figure():
    assert set(TOLERANCE) == set(published.FIGURES)
    assert set(MISSES) <= set(published.FIGURES)


# --- the published data ---------------------------------------------------------------------
def test_the_published_figures_carry_their_source_and_condition():
    assert [f.key for f in POH.figures] == list(published.FIGURES)
    for f in POH.figures:
        assert f.value > 0.0 and f.resolution > 0.0, f.key
        assert f.source.startswith(("IM", "POH5")), f.key  # a source the TOML's header names
        assert "8750 lb" in f.condition, f.key  # every figure is at the maximum weight
    c = POH.conditions
    assert c.weight_lbs == 8750.0 and c.delta_t_isa_r == 0.0
    # The ratings the cruise power is built from: TCDS A37CE's ITT limits, cruise below climb.
    assert c.max_cruise_itt_c < c.max_climb_itt_c
    assert 0.0 < c.cruise_power_fraction <= 1.0


@pytest.mark.parametrize(
    ("edit", "message"),
    [
        (lambda t: t.replace("value = 78.0", "value = 78.0\nvalu = 1.0"), "unknown keys ['valu']"),
        (lambda t: t.replace('unit = "KCAS"\n', "", 1), "missing keys ['unit']"),
        (lambda t: t.replace("value = 925.0", 'value = "925"'), "must be a number"),
        (lambda t: t.replace("[service_ceiling]", "[ceiling]"), "tables"),
    ],
)
def test_a_bad_reference_file_fails_at_load_naming_the_table(edit, message):
    with pytest.raises(ValueError, match=message.replace("[", r"\[").replace("]", r"\]")):
        published.parse_poh(edit(published.reference_text()))


# --- the measurements: each is what it says, read from JSBSim --------------------------------
@pytest.mark.parametrize("flaps_norm", [0.0, 1.0])
def test_the_stall_speed_is_where_the_wing_reaches_its_stall_angle(flaps_norm):
    model = C208B()
    stall = perf.stall_speed(model, flaps_norm=flaps_norm)
    assert stall.limited_by == "wing stall"
    assert 0.0 <= stall.stall_margin_deg < STALL_MARGIN_DEG
    # The XML's clean stall angle (aero/wf/alpha-stall-clean-deg), reached at the trim.
    assert stall.trim.alpha_deg == pytest.approx(model.get("aero/wf/alpha-stall-clean-deg"), abs=STALL_MARGIN_DEG)
    assert stall.flaps_deg == pytest.approx(30.0 * flaps_norm)
    # Idle power, wings level, 1 g: the flight path descends.
    assert stall.trim.throttle_norm == 0.0 and stall.trim.gamma_deg < 0.0
    # Slower by the bisection's step, the model does not trim below the stall angle.
    slower = stall.calibrated_airspeed_kts - 2.0 * perf.STALL_TOLERANCE_KTS
    with pytest.raises(TrimError):
        trim(
            model,
            TrimRequest(
                altitude_ft=perf.SEA_LEVEL_FT,
                airspeed_kts=slower,
                airspeed_type="calibrated",
                weight_lbs=POH.conditions.weight_lbs,
                cg_fraction=POH.conditions.stall_cg_fraction_mac,
                throttle=0.0,
            ),
        )


def test_ice_raises_the_stall_speed_by_the_lift_it_takes():
    """The fully iced wing stalls 4 deg earlier at CLmax 1.04 (docs/icing.md): the stall
    speed rises as sqrt(CLmax ratio), read from the two trims' own lift coefficients."""
    clean = perf.stall_speed(C208B(), flaps_norm=0.0)
    model = C208B()
    Icing.preset("full").apply(model)
    iced = perf.stall_speed(model, flaps_norm=0.0)
    assert iced.limited_by == "wing stall"
    ratio = iced.calibrated_airspeed_kts / clean.calibrated_airspeed_kts
    assert ratio == pytest.approx(math.sqrt(clean.trim.CL / iced.trim.CL), rel=0.01)
    assert ratio > 1.15


def test_the_best_climb_is_a_maximum_over_airspeed():
    model = C208B()
    best = perf.max_rate_of_climb(model)
    assert best.trim.throttle_norm == 1.0 and model.get(P.SHAFT_POWER) > 674.0  # the flat rating
    for step in (-5.0, 5.0):
        other = trim(
            model,
            TrimRequest(
                altitude_ft=perf.SEA_LEVEL_FT,
                airspeed_kts=best.calibrated_airspeed_kts + step,
                airspeed_type="calibrated",
                weight_lbs=POH.conditions.weight_lbs,
                cg_fraction=POH.conditions.performance_cg_fraction_mac,
                throttle=1.0,
            ),
        )
        assert other.rate_of_climb_fpm < best.rate_of_climb_fpm


@pytest.mark.parametrize("altitude_ft", [10_000.0, 20_000.0])
def test_the_cruise_is_level_at_the_maximum_cruise_power(altitude_ft):
    model = C208B()
    cruise = perf.max_cruise_speed(model, altitude_ft=altitude_ft)
    # Level: at full power the speed is where the climb rate crosses zero, found to 0.01 kn;
    # at about 50 ft/min per kn that is 0.5 ft/min, 0.002 deg of flight path at 175 KTAS.
    assert cruise.trim.gamma_deg == pytest.approx(0.0, abs=0.005)
    # Its power is the cruise rating at that state, read back from the powerplant.
    assert cruise.power_hp == pytest.approx(perf.cruise_power_hp(model), abs=0.5)
    assert cruise.power_hp <= model.get(P.SHAFT_POWER_AVAILABLE) + 0.5
    # With the cruise rating equal to the model's power rating (the TOML's 1.0), the maximum
    # level speed at full power is the same speed; a lower rating is slower.
    full = perf.max_level_speed(model, altitude_ft=altitude_ft)
    assert full.trim.throttle_norm == 1.0 and abs(full.trim.rate_of_climb_fpm) < 1.0
    assert full.true_airspeed_kts == pytest.approx(cruise.true_airspeed_kts, abs=2 * perf.CRUISE_TOLERANCE_KTS)
    lower = perf.max_cruise_speed(model, altitude_ft=altitude_ft, power_fraction=0.85)
    assert lower.power_hp < cruise.power_hp and lower.true_airspeed_kts < cruise.true_airspeed_kts


def test_a_cruise_power_too_low_for_level_flight_is_one_clear_error():
    # 0.3 of the ITT-limited power at 20,000 ft is about 145 shp. Level flight needs at least
    # the minimum power: with the polar CD = 0.039 + 0.043 CL^2 at CL = sqrt(3 CD0/K) = 1.6,
    # 8750 lb and 20,000 ft ISA (0.001267 slug/ft^3) that is 176 ft/s and 817 lbf of drag,
    # 261 thrust hp: more than 145 shp gives at any propeller efficiency.
    with pytest.raises(TrimError, match=r"no level flight at 0\.3 of the ITT-limited power at 20000 ft"):
        perf.max_cruise_speed(C208B(), altitude_ft=20_000.0, power_fraction=0.3)


_NAN = math.nan


@pytest.mark.parametrize(
    ("function", "kwargs", "named"),
    [
        # Issue 20: returned 175.85 KTAS (min() with a NaN power kept the available power).
        (perf.max_cruise_speed, {"altitude_ft": 10_000.0, "power_fraction": _NAN}, "power_fraction must be finite"),
        (perf.max_cruise_speed, {"altitude_ft": 10_000.0, "power_fraction": math.inf}, "power_fraction"),
        # A fraction of the ITT-limited power: 0 flies nothing, above 1 is more than full power.
        (perf.max_cruise_speed, {"altitude_ft": 10_000.0, "power_fraction": 0.0}, "power_fraction must be > 0"),
        (
            perf.max_cruise_speed,
            {"altitude_ft": 10_000.0, "power_fraction": 1.2},
            r"power_fraction must lie in \[0, 1\]",
        ),
        (perf.max_cruise_speed, {"altitude_ft": _NAN}, "altitude_ft"),
        (perf.max_level_speed, {"altitude_ft": 40_000.0}, "altitude_ft"),  # above the model's 30,000 ft
        (perf.stall_speed, {"flaps_norm": _NAN}, "flaps_norm"),
        (perf.stall_speed, {"flaps_norm": 1.5}, "flaps_norm"),  # the lever's travel is 0 .. 1
        (perf.stall_speed, {"flaps_norm": 0.0, "weight_lbs": 20_000.0}, "weight_lbs"),  # above the ramp weight
        (perf.max_rate_of_climb, {"min_kcas": _NAN}, "min_kcas"),
        (perf.max_rate_of_climb, {"cg_fraction": _NAN}, "cg_fraction"),
        (perf.service_ceiling, {"rate_of_climb_fpm": _NAN}, "rate_of_climb_fpm"),
        (perf.service_ceiling, {"rate_of_climb_fpm": -100.0}, "rate_of_climb_fpm"),  # a ceiling still climbs
    ],
)
def test_a_bad_argument_is_refused_naming_it_before_any_trim(monkeypatch, function, kwargs, named):
    def no_trim(*args, **kwargs):
        raise AssertionError("a trim was started")

    monkeypatch.setattr(perf, "trim", no_trim)
    with pytest.raises(ValueError, match=named):
        function(C208B(), **kwargs)
    with pytest.raises(ValueError, match="power_fraction"):
        perf.cruise_power_hp(C208B(), power_fraction=_NAN)


def test_the_service_ceiling_is_where_the_best_climb_is_100_ft_per_min():
    model = C208B()
    ceiling = perf.service_ceiling(model)
    assert ceiling.rate_of_climb_fpm == pytest.approx(POH.conditions.service_ceiling_rate_fpm, abs=1.0)
    higher = perf.max_rate_of_climb(model, altitude_ft=ceiling.altitude_ft + 1000.0)
    assert higher.rate_of_climb_fpm < ceiling.rate_of_climb_fpm


def test_a_ceiling_outside_the_search_is_one_clear_error():
    with pytest.raises(ValueError, match="is not between 10000 and 29000 ft"):
        perf.service_ceiling(C208B(), rate_of_climb_fpm=5000.0)  # more than the airplane climbs anywhere


# --- the command --------------------------------------------------------------------------------
def _run_command(argv, capsys, monkeypatch, rows) -> str:
    """``pyicing performance`` on the module's measurement (measured once, in ``rows``)."""
    monkeypatch.setattr(commands, "measure", lambda model=None: tuple(rows.values()))
    parser = argparse.ArgumentParser(prog="pyicing")
    commands.register(parser.add_subparsers(dest="command", required=True))
    args = parser.parse_args(argv)
    assert args.func(args) == 0
    return capsys.readouterr().out


def test_the_command_prints_published_model_and_difference(capsys, monkeypatch, rows):
    out = _run_command(["performance"], capsys, monkeypatch, rows)
    for f in POH.figures:
        assert f.label in out
    assert "published" in out and "diff" in out


def test_the_command_json_holds_each_figure_and_its_source(capsys, monkeypatch, rows):
    document = json.loads(_run_command(["performance", "--json"], capsys, monkeypatch, rows))
    figures = {f["key"]: f for f in document["figures"]}
    assert list(figures) == list(published.FIGURES)
    for f in POH.figures:
        entry = figures[f.key]
        assert entry["published"] == f.value and entry["source"] == f.source
        assert entry["difference"] == pytest.approx(entry["model"] - f.value)
    assert document["provenance"]["model_sha256"]


# The acceptance targets of the real-Super-Cargomaster work (at 8750 lb, ISA): stall speeds
# within 3 KCAS, the sea-level maximum climb within 5 %, maximum cruise within 4 KTAS,
# the service ceiling within 1,000 ft. Looser than TOLERANCE above (which is built from
# the POH's rounding); the model meets all of them.
ACCEPTANCE = {
    "stall_flaps_up": lambda published: 3.0,
    "stall_flaps_full": lambda published: 3.0,
    "max_rate_of_climb_sea_level": lambda published: 0.05 * published,
    "max_cruise_10000_ft": lambda published: 4.0,
    "max_cruise_20000_ft": lambda published: 4.0,
    "service_ceiling": lambda published: 1000.0,
}
ACCEPTANCE_MISSES: tuple[str, ...] = ()


def _acceptance_param(key: str):
    marks = [pytest.mark.xfail(strict=True, reason=MISSES[key])] if key in ACCEPTANCE_MISSES else []
    return pytest.param(key, marks=marks, id=key)


@pytest.mark.parametrize("key", [_acceptance_param(k) for k in published.FIGURES])
def test_the_model_meets_the_acceptance_target(rows, key):
    row = rows[key]
    published = POH.figure(key).value
    bound = ACCEPTANCE[key](published)
    assert abs(row.model - published) <= bound, (
        f"{row.figure.label}: model {row.model:.1f} {row.figure.unit}, published {published:g} (target +/-{bound:g})"
    )
