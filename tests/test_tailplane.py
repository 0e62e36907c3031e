"""The reversible elevator (systems/c208b-elevator.xml, pyicing/paper/hinge.py, issue 24):
its numbers, the trim tab, the stick force per g and the 0-g pushover, clean and with tail
ice (docs/tailplane-stall.md)."""

from __future__ import annotations

import math
import shutil

import pytest
from conftest import REPO, assert_identical, run_script
from lxml import etree

from pyicing.flight.icing import Icing
from pyicing.flight.tailplane import force_pushover, pushover, stick_force_per_g
from pyicing.flight.trim import TrimRequest, trim
from pyicing.jsbsim import properties as P
from pyicing.jsbsim.model import C208B
from pyicing.paper.conditions import condition
from pyicing.paper.hinge import ElevatorGeometry, flap_lift_and_moment, glauert_flap, hinge_model

ELEVATOR_XML = REPO / "systems" / "c208b-elevator.xml"
FLAPS_DEG = (0.0, 10.0, 20.0, 30.0)


@pytest.mark.parametrize("flap_chord_ratio", [0.1, 0.25, 0.4])
def test_the_thin_airfoil_load_integrates_to_glauerts_closed_forms(flap_chord_ratio):
    # Glauert's lift and quarter-chord moment of a plain flap (an independent closed form):
    # the load the hinge moments integrate is right. Quadrature error is below 1e-9.
    cl, cm = flap_lift_and_moment(flap_chord_ratio)
    cl_ref, cm_ref = glauert_flap(flap_chord_ratio)
    assert cl == pytest.approx(cl_ref, rel=1e-9)
    assert cm == pytest.approx(cm_ref, rel=1e-9)


def test_the_hinge_moments_have_the_signs_of_a_conventional_elevator():
    # Physics: an upward load aft of the hinge moves the trailing edge up (Chalpha < 0,
    # Chdelta < 0: the elevator floats against its deflection; trailing edge down positive),
    # a tab down moves the elevator up (Chtab < 0, the tab's lever arm). An unbalanced
    # elevator's hinge moments are larger than the set-back balanced one's.
    m = hinge_model()
    assert m.Ch_alpha < 0 and m.Ch_delta < 0 and m.Ch_tab < 0
    unbalanced = hinge_model(ElevatorGeometry(balance_ratio=0.0))
    assert abs(unbalanced.Ch_delta) > abs(m.Ch_delta) and abs(unbalanced.Ch_alpha) > abs(m.Ch_alpha)


def test_the_xml_holds_the_derivations_numbers():
    m = hinge_model()
    values = {
        float(v.text)
        for v in etree.parse(str(ELEVATOR_XML)).iter("value")
        if v.getparent() is not None and v.getparent().tag == "product"
    }
    for number in (m.Ch_alpha, m.Ch_delta, m.Ch_tab, m.elevator_area_ft2, m.elevator_chord_ft, m.qbar_ratio):
        assert float(f"{number:.4g}") in values, number
    assert float(f"{-m.gearing_rad_per_ft:.4g}") in values
    assert float(f"{-m.Ch_tab:.4g}") in values  # the zero-force tab's divisor


def _twenty_trims():
    # 20 trims, five at each flap setting, level: at a low speed (about 1.4 times the model's
    # stall speed at the setting) clean and with full tail ice, at a high one (about the most
    # its power holds level) clean, with half and with full tail ice. (Before, the first 20 of
    # 24 left full flaps with only its low speed, clean and half iced: no full tail ice at
    # full flaps, the ICTS trim.)
    speeds = {0.0: (100, 145), 10.0: (95, 140), 20.0: (90, 110), 30.0: (85, 100)}
    points = []
    for flaps, (low, high) in speeds.items():
        points += [(flaps, float(low), ice) for ice in (0.0, 1.0)]
        points += [(flaps, float(high), ice) for ice in (0.0, 0.5, 1.0)]
    return points


def test_twenty_trims_cover_the_settings():
    points = _twenty_trims()
    assert len(points) == 20 and {p[0] for p in points} == set(FLAPS_DEG)
    assert all({p[2] for p in points if p[0] == f} == {0.0, 0.5, 1.0} for f in FLAPS_DEG)


@pytest.mark.parametrize(("flaps_deg", "kcas", "tail"), _twenty_trims())
def test_the_trim_sets_the_tab_for_zero_column_force(flaps_deg, kcas, tail):
    # The tab is solved in closed form from the hinge moment it cancels (the XML's
    # fcs/elevator-tab-zero-force-deg): the force left is rounding, far below 1e-6 lbf, unless
    # the tab runs out of its travel, which this test would catch.
    model = C208B()
    Icing(tail=tail).apply(model)
    model.set(P.FLAP_CMD, flaps_deg / 30.0)
    trim(model, TrimRequest(5000.0, kcas, 8000.0, 0.25, airspeed_type="calibrated", gamma_deg=0.0))
    assert abs(model.get(P.ELEVATOR_TAB_POS)) < 25.0
    assert abs(model.get(P.COLUMN_FORCE)) < 1e-6


def test_the_tab_moves_the_hinge_moment_only():
    # The tab has no aerodynamic term: at the trimmed state, any tab leaves JSBSim's
    # accelerations exactly as they are (so every trim and flight is the same with it),
    # while the column force moves.
    model = C208B()
    trim(model, condition("FC1"))
    before = [model.get(p) for p in (P.UDOT, P.WDOT, P.QDOT)]
    force = model.get(P.COLUMN_FORCE)
    model.set(P.ELEVATOR_TAB_CMD, 10.0)
    model.evaluate()
    assert [model.get(p) for p in (P.UDOT, P.WDOT, P.QDOT)] == before
    assert abs(model.get(P.COLUMN_FORCE) - force) > 10.0


# 14 CFR 23.155(a)(1): a wheel control's force to reach the positive limit load factor is
# at least W/100 or 20 lb, but need not exceed 50 lb: at 8,750 lb (W/100 = 87.5) 50 lb over
# the 2.8 g from 1 g to the 3.8 g limit (23.337), 17.9 lb/g at least. 14 CFR 23.143(c): 75 lb
# is the most for a temporary two-handed pull, 26.8 lb/g over the same 2.8 g.
MIN_PULL_PER_G_LBS = 50.0 / 2.8
MAX_PULL_PER_G_LBS = 75.0 / 2.8


@pytest.mark.parametrize("name", ["FC1", "FC2"])
@pytest.mark.parametrize("ice", [0.0, 1.0])
def test_the_stick_force_per_g_is_a_certified_airplanes(name, ice):
    # The elevator's balance was set so that FC1's clean value lies in the range (the one
    # number set to a target, docs/tailplane-stall.md); FC2 (135 kn, 15,000 ft) and the ice
    # are not set. A pull (negative) per g of pull-up.
    per_g = stick_force_per_g(condition(name), Icing(wing=ice, tail=ice))
    assert -MAX_PULL_PER_G_LBS <= per_g <= -MIN_PULL_PER_G_LBS


@pytest.fixture(scope="module")
def clean_pushovers():
    return {f: pushover(f, 0.0) for f in FLAPS_DEG}


@pytest.mark.parametrize("flaps_deg", FLAPS_DEG)
def test_clean_the_pushover_needs_a_push_all_the_way_to_zero_g(clean_pushovers, flaps_deg):
    # AC 23.1419-2's pushover criterion: no force reversal before 0 g.
    p = clean_pushovers[flaps_deg]
    assert p.reached_zero_g
    assert abs(p.trim_column_force_lbs) < 1e-6
    assert p.reversal is None
    assert (p.until_zero_g["column_force_lbs"] > 0.0).all()


def test_with_full_tail_ice_and_full_flaps_the_force_reverses_at_the_tail_stall():
    # The model's iced tail stall angle is 16 - 6 = 10 deg (docs/icing.md); the reversal is
    # the separation's, so it comes at that tail angle of attack, within the 1 deg over which
    # the separated hinge moment builds up, before 0 g.
    p = pushover(30.0, 1.0)
    assert p.tail_stall_deg == pytest.approx(10.0, abs=1e-9)
    assert p.reached_zero_g
    r = p.reversal
    assert r is not None
    assert r["load_factor_g"] > 0.0
    assert abs(r["tail_alpha_deg"] + p.tail_stall_deg) <= 1.0


def test_a_bad_flap_setting_is_refused_before_any_work():
    with pytest.raises(ValueError, match="flaps_deg"):
        pushover(40.0)
    with pytest.raises(ValueError, match="flaps_deg"):
        pushover(math.nan)


# The force pilot: the same gentle push (15 lb, a fifth of 14 CFR 23.143's two-handed
# temporary force) at full flaps. Clean, the column and the airplane settle (about 0.33 g
# by the position pilot's force per g at this trim, well short of the stops); with full tail
# ice the tail stalls, the hinge moment reverses and the air carries the column to its
# nose-down stop and the airplane past 0 g while the pilot never pushes harder.
def test_the_force_pilot_clean_settles_on_a_gentle_push():
    p = force_pushover(30.0, 0.0, 15.0)
    assert p.run["elevator_deg"].max() < 19.0
    assert p.run["load_factor_g"].min() > 0.0
    assert p.run["tail_alpha_deg"].min() > -p.tail_stall_deg


def test_the_force_pilot_iced_tail_pulls_the_column_to_its_stop():
    p = force_pushover(30.0, 1.0, 15.0)
    assert p.run["elevator_deg"].max() >= 20.0 - 1e-9
    assert p.run["load_factor_g"].min() < 0.0
    # The air holds the column forward: the force the hinge moment asks is a pull.
    assert p.run["column_force_lbs"].min() < -15.0


def test_the_force_pilot_is_off_by_default_and_adds_exactly_nothing():
    # Off, its channel does not run and its elevator is exactly 0 (the pilot's offset sum
    # adds 0 * 0): the position pilot's flights are unchanged.
    model = C208B()
    assert model.get(P.FORCE_PILOT_ENGAGE) == 0.0
    trim(model, condition("FC1"))
    assert model.get(P.FORCE_PILOT_ELEVATOR) == 0.0
    assert model.get(P.PILOT_ELEVATOR) == 0.0


# --- the "What it must show", the lines the tests above do not hold yet ------------


@pytest.mark.parametrize("tail", [0.5, 0.75])
def test_with_partial_tail_ice_and_full_flaps_the_force_reverses_at_that_ices_stall(tail):
    # "Tail ice of several severities": the model's iced tail stall angle falls linearly with
    # the severity, 16 deg clean less 6 deg at full ice (docs/icing.md, "Iced stall"): 13 deg
    # at 0.5, 11.5 at 0.75. With full flaps the reversal comes at that angle, within the 1 deg
    # the separated hinge moment builds up over, before 0 g.
    p = pushover(30.0, tail)
    assert p.tail_stall_deg == pytest.approx(16.0 - 6.0 * tail, abs=1e-9)
    r = p.reversal
    assert r is not None and r["load_factor_g"] > 0.0
    assert abs(r["tail_alpha_deg"] + p.tail_stall_deg) <= 1.0


def _without_the_elevator_system(directory):
    """A JSBSim root holding the C208B without its reversible elevator: the elevator system
    not loaded, and the force pilot's term of the pilot's elevator (engage x elevator) made
    the 0 x 0 it is when off (and its engage, in the pilot's gate and idle test, the 0 it
    is). What every flight was before the hinge moment was added."""
    for sub in ("aircraft", "engine", "systems", "scripts"):
        shutil.copytree(REPO / sub, directory / sub)
    aircraft = directory / "aircraft" / "c208b" / "c208b.xml"
    tree = etree.parse(str(aircraft))
    (system,) = tree.xpath("//system[@file='c208b-elevator']")
    system.getparent().remove(system)
    tree.write(str(aircraft))
    pilot = directory / "systems" / "c208b-pilot.xml"
    pilot_tree = etree.parse(str(pilot))
    replaced = 0
    for node in pilot_tree.iter("property"):
        if (node.text or "").strip() in ("pilot/force/engage", "pilot/force/elevator-deg"):
            node.tag, node.text = "value", " 0 "
            replaced += 1
    assert replaced == 3  # the offset's engage x elevator, the idle test's engage
    for test in pilot_tree.iter("test"):
        lines = test.text.splitlines()
        test.text = "\n".join(line for line in lines if "pilot/force/engage" not in line)
        assert len(test.text.splitlines()) == len(lines) - 1
    pilot_tree.write(str(pilot))
    return directory


@pytest.mark.parametrize("script", ["scripts/c208b-table3-doublet.xml", "scripts/case1-iced.xml"])
def test_the_hinge_moment_changes_no_flight_bit_for_bit(tmp_path, script):
    # Symmetric-clean regression: with the position pilot (the default) the elevator system
    # only publishes; flown without it, every column the flights had before it (all but the
    # three it adds) is identical, bit for bit, for the Table 3 doublet (clean) and case 1
    # (iced; its script outputs the force). The tab the scripts set is then a property JSBSim
    # creates and nothing reads.
    root = _without_the_elevator_system(tmp_path / "root")
    (tmp_path / "with").mkdir()
    (tmp_path / "without").mkdir()
    with_hinge = run_script(tmp_path / "with", script)
    without = run_script(tmp_path / "without", script, root=root)
    added = [c for c in with_hinge.columns if c not in without.columns]
    assert set(added) <= {"column_force_lbs", "tail_alpha_deg", "elevator_tab_deg"}
    assert len(with_hinge) == len(without) > 100
    assert_identical(without, with_hinge[list(without.columns)])
