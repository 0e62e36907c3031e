"""The XML's longitudinal numbers are the derivation's (pyicing/paper/derivation.py), and the
derivation is consistent with the paper where the paper gives an independent figure."""

from __future__ import annotations

import math

import pytest
from conftest import REPO
from lxml import etree

from pyicing.flight.trim import trim
from pyicing.jsbsim.model import C208B
from pyicing.paper import conditions
from pyicing.paper.derivation import Geometry, adopt, appendix_conditions, empty_inertias, implied_derivatives

AIRCRAFT = REPO / "aircraft" / "c208b" / "c208b.xml"


@pytest.fixture(scope="module")
def xml():
    return etree.parse(str(AIRCRAFT))


@pytest.fixture(scope="module")
def adopted():
    return adopt()


def _values(xml, function_name: str) -> list[float]:
    nodes = xml.xpath(f"//function[@name='{function_name}']")
    assert len(nodes) == 1, function_name
    return [float(v.text) for v in nodes[0].iter("value")]


def _sig4(x: float) -> float:
    return float(f"{x:.4g}")


@pytest.mark.parametrize(
    ("function", "attribute"),
    [
        ("aero/coefficient/CL0_wf", "CL0_wf_wing_angle"),
        ("aero/coefficient/CLalpha_wf", "CLalpha_wf"),
        ("aero/coefficient/CLq_wf", "CLq_wf"),
        ("aero/coefficient/CL0_ht", "CL0_h"),
        ("aero/coefficient/CLalpha_ht", "CLalpha_h"),
        ("aero/coefficient/CLq_ht", "CLq_h"),
        ("aero/coefficient/CLadot_ht", "CLadot_h"),
        ("aero/coefficient/CLde_ht", "CLde_h"),
        ("aero/coefficient/Cmalpha_wf", "Cmalpha_wf"),
        ("aero/coefficient/CDde_ht", "CDde_h"),
    ],
)
def test_xml_lift_and_moment_terms_are_the_derivations(xml, adopted, function, attribute):
    (value,) = _values(xml, function)
    assert value == pytest.approx(_sig4(getattr(adopted, attribute)), rel=1e-9)


@pytest.mark.parametrize(
    ("function", "attribute"),
    [
        ("aero/coefficient/Cm0_ht", "CL0_h"),
        ("aero/coefficient/Cmalpha_ht", "CLalpha_h"),
        ("aero/coefficient/Cmq_ht", "CLq_h"),
        ("aero/coefficient/Cmadot_ht", "CLadot_h"),
        ("aero/coefficient/Cmde_ht", "CLde_h"),
    ],
)
def test_tail_moments_are_tail_lift_times_tail_arm(xml, adopted, function, attribute):
    lift, arm = _values(xml, function)
    assert lift == pytest.approx(_sig4(getattr(adopted, attribute)), rel=1e-9)
    assert arm == pytest.approx(_sig4(-adopted.geometry.tail_arm_chords), rel=1e-9)


def test_wing_lift_slope_acts_on_the_wing_angle_of_eq_19(xml, adopted):
    # Paper Eq. (19): CL_WF = CL0_WF + CLalpha_WF (alpha + i_W), i_W = 2.62 deg.
    (i_w,) = _values(xml, "aero/wf/alpha-wing-rad")
    assert i_w == pytest.approx(_sig4(math.radians(2.62)), rel=1e-9)
    # At zero body alpha the wing-fuselage lift is the derivation's CL0_wf.
    assert adopted.CL0_wf_wing_angle + adopted.CLalpha_wf * math.radians(2.62) == pytest.approx(adopted.CL0_wf)


def test_tail_setting_is_the_derivations(xml, adopted):
    nodes = xml.xpath("//function[@name='aero/ht/alpha-rad']/sum/value")
    assert float(nodes[0].text) == pytest.approx(_sig4(adopted.tail_setting_rad), rel=1e-9)


def test_zero_angle_terms_fly_table_3_at_the_papers_alpha():
    """The anchor: the JSBSim model trimmed at Table 3 flies the paper's alpha_1 = 4.66
    and theta_1 = 5.48 deg. The 0.1 deg covers the thrust's share of the lift, which the
    derivation neglects (T sin alpha, about 0.8 % of the weight)."""
    t = trim(C208B(), conditions.condition("table3"))
    assert t.alpha_deg == pytest.approx(4.66, abs=0.1)
    assert t.theta_deg == pytest.approx(5.48, abs=0.1)


def test_xml_drag_terms_are_the_derivations(xml, adopted):
    (cd0_wf,) = _values(xml, "aero/coefficient/CD0_wf")
    (cd0_ht,) = _values(xml, "aero/coefficient/CD0_ht")
    # Paper Eq. (21): the tail has 7 % of the zero-lift drag.
    assert cd0_wf + cd0_ht == pytest.approx(adopted.CD0, rel=1e-3)
    assert cd0_ht / (cd0_wf + cd0_ht) == pytest.approx(0.07, rel=1e-3)
    (k,) = _values(xml, "aero/coefficient/CDi_wf")
    assert k == pytest.approx(_sig4(adopted.induced_drag_factor), rel=1e-9)


def test_xml_pod_drag_is_the_buildup(xml):
    """The cargo pod's zero-lift drag in the XML is pyicing.paper.pod's buildup, to its printed
    five decimals (tests/test_pod.py checks the buildup's formulas)."""
    from pyicing.paper.pod import pod_drag

    (cd0_pod,) = _values(xml, "aero/coefficient/CD0_pod_wf")
    assert cd0_pod == pytest.approx(round(pod_drag().delta_cd0, 5), abs=1e-12)


def test_xml_mass_properties_are_the_derivations(xml, adopted):
    inertias = empty_inertias(adopted)
    for tag, key in (("ixx", "ixx"), ("iyy", "iyy"), ("izz", "izz")):
        assert float(xml.findtext(f"mass_balance/{tag}")) == pytest.approx(inertias[key], abs=0.1)
    assert float(xml.findtext("mass_balance/pointmass/weight")) == pytest.approx(inertias["payload_weight_fc1"])


def test_geometry_in_xml_matches_the_papers(xml):
    assert float(xml.findtext("metrics/wingarea")) == 279.4  # Eq. (18)
    assert float(xml.findtext("metrics/htailarea")) == 70.04  # Eq. (18)
    span = float(xml.findtext("metrics/wingspan"))
    assert float(xml.findtext("metrics/chord")) == pytest.approx(279.4 / span, abs=1e-4)


def test_fc1_implies_the_papers_wing_fuselage_lift_slope():
    """An independent check of the tail arm and buildup: the FC1 Appendix model, split
    by our buildup, gives the paper's CLalpha_WF = 4.779 /rad (Eq. 19) within 1 %."""
    fc1, _ = appendix_conditions()
    implied = implied_derivatives(fc1, Geometry(), thrust_speed_exponent=0.7)
    assert implied.CLalpha_wf == pytest.approx(4.779, rel=0.01)


def test_implied_inertia_is_plausible():
    # Nondimensional pitch radius of gyration of propeller airplanes, 0.3-0.4 (Roskam Part V).
    fc1, _ = appendix_conditions()
    iyy = implied_derivatives(fc1, Geometry(), 0.7).Iyy_slugft2
    length_ft = 41.58  # 208B overall length, 41 ft 7 in
    ry = math.sqrt(iyy * 4 * 32.174 / (fc1.weight_lbs * length_ft**2))
    assert 0.30 < ry < 0.40
