"""Per-surface icing (systems/c208b-icing.xml) from JSBSim and from Python.

Expected values: Table 1's f_ice and Section VI's +15 % drag (the paper), the component
buildup's shares (read from c208b.xml's coefficients), and arithmetic on the ramp and
boot timing the script asks for.
"""

from __future__ import annotations

import math

import pytest
from conftest import DOUBLET_SCRIPT, REPO, assert_identical, run_script
from lxml import etree

from pyicing.cli.formatting import derivative_value, format_trim_change
from pyicing.core.errors import TrimError, UnknownPropertyError
from pyicing.flight.icing import Boots, Icing, Ramp
from pyicing.flight.linearize import linearize
from pyicing.flight.trim import TrimRequest, trim
from pyicing.jsbsim import properties as P
from pyicing.jsbsim.model import C208B
from pyicing.paper import conditions
from pyicing.paper.numbers import paper

F_ICE = {"Z_alpha": -0.10, "Z_q": -0.014, "Z_de": -0.095, "M_alpha": -0.099, "M_q": -0.035, "M_de": -0.10}
ENTRIES = {
    "Z_alpha": ("A", (1, 1)),
    "Z_q": ("A", (1, 2)),
    "M_alpha": ("A", (2, 1)),
    "M_q": ("A", (2, 2)),
    "Z_de": ("B", (1, 0)),
    "M_de": ("B", (2, 0)),
}


def _coefficient(name: str) -> float:
    """First number of a coefficient function of c208b.xml."""
    doc = etree.parse(str(REPO / "aircraft" / "c208b" / "c208b.xml"))
    (node,) = doc.xpath(f"//function[@name='aero/coefficient/{name}']")
    return float(next(node.iter("value")).text)


@pytest.fixture(scope="module", params=["FC1", "table3"])
def linear_by_icing(request):
    """Linear models at one flight state (trimmed clean, not re-trimmed) for several icings."""
    model = C208B()
    point = trim(model, conditions.condition(request.param))
    out = {}
    for key, icing in {
        "clean": Icing(),
        "full": Icing(wing=1, tail=1),
        "wing": Icing(wing=1),
        "tail": Icing(tail=1),
    }.items():
        icing.apply(model)
        out[key] = linearize(model, point)
    return out


def _ratio(models, key: str, label: str) -> float:
    matrix, index = ENTRIES[label]
    return derivative_value(models[key], matrix, index, label) / derivative_value(models["clean"], matrix, index, label)


@pytest.mark.parametrize("label", list(ENTRIES))
def test_full_ice_scales_each_derivative_by_table_1(linear_by_icing, label):
    # Eq. (16): the iced derivative is (1 + f_ice) times the clean one; 1 % as the issue
    # asks (alpha-dot coupling and the +15 % drag in CZalpha = -CLalpha - CD move it by <0.5 %).
    assert _ratio(linear_by_icing, "full", label) == pytest.approx(1.0 + F_ICE[label], abs=0.01)


def test_elevator_effectiveness_loss_is_all_on_the_tail(linear_by_icing):
    # The elevator is on the tail: tail-only ice carries Table 1's whole loss, wing-only none.
    for label in ("Z_de", "M_de"):
        assert _ratio(linear_by_icing, "tail", label) == pytest.approx(1.0 + F_ICE[label], abs=1e-3)
        assert _ratio(linear_by_icing, "wing", label) == pytest.approx(1.0, abs=1e-3)


def test_pitch_damping_loss_is_all_on_the_tail(linear_by_icing):
    # The buildup gives the wing-fuselage no pitch damping (docs/model.md).
    assert _ratio(linear_by_icing, "tail", "M_q") == pytest.approx(1.0 + F_ICE["M_q"], abs=1e-3)
    assert _ratio(linear_by_icing, "wing", "M_q") == pytest.approx(1.0, abs=1e-3)


def test_lift_slope_loss_is_shared_by_the_buildup(linear_by_icing):
    # Share of CLalpha on each surface, from the XML's buildup: CLalpha_ht / CLalpha = 0.106.
    wf, ht = _coefficient("CLalpha_wf"), _coefficient("CLalpha_ht")
    tail_share = ht / (wf + ht)
    # 0.2 %: CZalpha also holds CD1 (iced by the drag factor), ~1.5 % of it.
    assert _ratio(linear_by_icing, "tail", "Z_alpha") == pytest.approx(1 + F_ICE["Z_alpha"] * tail_share, abs=2e-3)
    assert _ratio(linear_by_icing, "wing", "Z_alpha") == pytest.approx(
        1 + F_ICE["Z_alpha"] * (1 - tail_share), abs=2e-3
    )


def test_pitch_rate_lift_loss_is_shared_by_the_buildup(linear_by_icing):
    # Lift due to pitch rate and alpha rate: the tail has CLq_ht + CLadot_ht of the total.
    wf, ht, adot = _coefficient("CLq_wf"), _coefficient("CLq_ht"), _coefficient("CLadot_ht")
    tail_share = (ht + adot) / (wf + ht + adot)
    assert _ratio(linear_by_icing, "tail", "Z_q") == pytest.approx(1 + F_ICE["Z_q"] * tail_share, abs=1e-3)
    assert _ratio(linear_by_icing, "wing", "Z_q") == pytest.approx(1 + F_ICE["Z_q"] * (1 - tail_share), abs=1e-3)


def test_static_stability_loss_comes_from_the_tail(linear_by_icing):
    """The tail carries the stabilizing Cmalpha: tail ice makes the airplane less stable.
    The wing-fuselage's lift acts at the reference point, ahead of the CG, and destabilizes, so wing
    ice (less wing lift slope) makes it slightly more stable. The two add up to full ice."""
    tail, wing, full = (_ratio(linear_by_icing, k, "M_alpha") for k in ("tail", "wing", "full"))
    assert tail < 1.0 < wing
    assert (tail - 1.0) + (wing - 1.0) == pytest.approx(full - 1.0, abs=2e-3)


def test_full_ice_leaves_the_alpha_per_elevator_and_lowers_the_flight_path_response(linear_by_icing):
    """Why case 3's iced airplane does not out-pitch the clean one (README): Table 1
    takes 10 % off M_de and 9.9 % off M_alpha, so the quasi-steady alpha per degree of
    elevator, M_de / M_alpha, stays within 1 %, while Z_alpha, which turns that alpha
    into flight-path rate, drops by about 10 %."""
    alpha_per_elevator = {
        key: derivative_value(m, "B", (2, 0), "M_de") / derivative_value(m, "A", (2, 1), "M_alpha")
        for key, m in linear_by_icing.items()
    }
    assert alpha_per_elevator["full"] == pytest.approx(alpha_per_elevator["clean"], rel=0.01)
    assert _ratio(linear_by_icing, "full", "Z_alpha") == pytest.approx(0.90, abs=0.01)


def _drag_components() -> list[str]:
    """The drag axis's functions, read from the XML (so that a new term is covered), by the
    name after aero/coefficient/; each must name its surface (_wf or _ht)."""
    tree = etree.parse(str(REPO / "aircraft" / "c208b" / "c208b.xml"))
    names = [f.get("name").removeprefix("aero/coefficient/") for f in tree.iterfind(".//axis[@name='DRAG']/function")]
    assert names and all(n.endswith(("_wf", "_ht")) for n in names), names
    return names


@pytest.mark.parametrize(("wing", "tail"), [(1.0, 1.0), (1.0, 0.0), (0.0, 1.0), (0.7, 0.4)])
def test_drag_rises_15_percent_shared_by_the_components(model, wing, tail):
    """Section VI: +15 % total drag when fully iced, shared by each component's drag.
    The lift factors are set to zero here so that the lift (and so the induced drag)
    stays the same at the fixed state, isolating the drag increment."""
    trim(model, conditions.condition("table3"))
    model.evaluate()
    components = {name: model.get(f"aero/coefficient/{name}") for name in _drag_components()}
    wing_drag = sum(v for k, v in components.items() if k.endswith("_wf"))
    tail_drag = sum(v for k, v in components.items() if k.endswith("_ht"))
    clean_cd = model.get(P.CD)
    for d in ("CZ0", "CZalpha", "CZq", "CZde", "Cm0", "Cmalpha", "Cmq", "Cmde"):
        model.set(f"icing/f-ice/{d}", 0.0)
    Icing(wing=wing, tail=tail).apply(model)
    model.evaluate()
    expected = clean_cd * (1.0 + 0.15 * (wing * wing_drag + tail * tail_drag) / (wing_drag + tail_drag))
    assert model.get(P.CD) == pytest.approx(expected, rel=1e-9)


@pytest.mark.parametrize("case", ["case1", "case2"])
def test_ice_raises_alpha_and_drag_and_lowers_climb(case, capsys):
    """Trimmed at Table 3 at maximum power. Direction must match the paper; magnitude
    within a factor of 10 (its drag and climb figures cannot both hold in an
    energy-consistent model: README, "How icing is modeled")."""
    ref = paper().case(case)
    icing = Icing(wing=ref.wing_severity, tail=ref.tail_severity)
    clean = trim(C208B(), conditions.condition("table3-max-power"))
    m = C208B()
    icing.apply(m)
    iced = trim(m, conditions.condition("table3-max-power"))
    with capsys.disabled():
        print("\n" + format_trim_change(clean, iced, icing, ref))
    d_alpha, d_cd = iced.alpha_deg - clean.alpha_deg, iced.CD - clean.CD
    d_roc = iced.rate_of_climb_fpm - clean.rate_of_climb_fpm
    paper_roc = ref.initial_climb_rate_iced_fpm - ref.initial_climb_rate_clean_fpm
    assert d_alpha > 0 and d_cd > 0 and d_roc < 0
    assert 0.1 < d_alpha / ref.alpha_increase_deg < 10
    assert 0.1 < d_cd / ref.drag_increase < 10
    assert 0.1 < d_roc / paper_roc < 10


def test_encounter_script_shows_the_ramp_and_the_boot_cycle(tmp_path):
    data = run_script(tmp_path, "scripts/c208b-icing-encounter.xml").set_index("Time")
    at = data.loc
    # Before the onset at 10 s: clean, bit for bit.
    assert (data.loc[:9.95, ["wing_severity", "tail_severity"]] == 0.0).all().all()
    # Ramp: (t - 10) / 60 of full ice.
    for t in (25.0, 40.0, 55.0):
        assert at[t, "wing_severity"] == pytest.approx((t - 10.0) / 60.0, abs=1e-9)
        assert at[t, "tail_severity"] == pytest.approx((t - 10.0) / 60.0, abs=1e-9)
        assert at[t, "wing_k_CZalpha"] == pytest.approx(1.0 - 0.10 * (t - 10.0) / 60.0, abs=1e-9)
    assert at[80.0, "wing_severity"] == 1.0 and at[80.0, "tail_severity"] == 1.0
    # Boot cycle at 90 s sheds the wing's ice to 20 %, which rebuilds at 1/60 per second.
    assert at[90.0, "wing_severity"] == pytest.approx(0.2, abs=1e-9)
    assert at[105.0, "wing_severity"] == pytest.approx(0.2 + 15.0 / 60.0, abs=1e-9)
    assert at[140.0, "wing_severity"] == 1.0
    assert (data.loc[85.0:150.0, "tail_severity"] == 1.0).all()  # no tail boots
    # The ice shows in the flight at fixed controls: drag up, the climb lost (the
    # 15 % drag alone costs about 180 ft/min at this power), the stall margin down by
    # about the 4 deg the ice takes off the stall angle.
    assert at[70.0, "CD"] > at[5.0, "CD"] + 0.003
    clean_roc = data.loc[:9.95, "rate_of_climb_fps"].mean() * 60.0
    iced_roc = data.loc[75.0:89.0, "rate_of_climb_fps"].mean() * 60.0
    assert iced_roc < clean_roc - 100.0
    assert at[70.0, "wing_stall_margin_deg"] < at[5.0, "wing_stall_margin_deg"] - 3.0


def _pull_to_stall(icing: Icing) -> tuple[float, float]:
    """Pull the elevator from trim to full up over 6 s; return (CLmax, alpha at CLmax deg)."""
    m = C208B()
    icing.apply(m)
    start = trim(m, conditions.condition("table3")).elevator_cmd_norm
    best = (-math.inf, 0.0)
    for k in range(12 * 120):
        t = k / 120.0
        m.set(P.ELEVATOR_CMD, max(-1.0, start - (start + 1.0) * t / 6.0))
        m.run()
        # CL from this frame's lift (aero/CL is published at 10 Hz).
        cl = m.get("forces/fwz-aero-lbs") / m.get("aero/qbar-area")
        if cl > best[0]:
            best = (cl, math.degrees(m.get(P.ALPHA)))
    return best


def test_overcontrolled_iced_airplane_stalls_at_lower_alpha():
    clean_clmax, clean_alpha = _pull_to_stall(Icing())
    iced_clmax, iced_alpha = _pull_to_stall(Icing(wing=1, tail=1))
    # The lift curve breaks at the model's stall angle, clean and less 4 deg fully iced.
    stall = C208B().get("aero/wf/alpha-stall-clean-deg")
    assert clean_alpha == pytest.approx(stall, abs=0.3)
    assert iced_alpha == pytest.approx(stall - 4.0, abs=0.3)
    assert iced_clmax < clean_clmax


def test_stall_margins_are_published(model):
    point = trim(model, conditions.condition("table3"))
    stall = model.get("aero/wf/alpha-stall-clean-deg")
    assert model.get("aero/wf/stall-margin-deg") == pytest.approx(stall - point.alpha_deg, abs=1e-9)
    Icing(wing=0.5, tail=1.0).apply(model)
    model.evaluate()
    assert model.get("aero/wf/stall-margin-deg") == pytest.approx(stall - 2.0 - point.alpha_deg, abs=1e-9)
    tail_alpha = math.degrees(model.get("aero/ht/alpha-total-rad"))
    assert model.get("aero/ht/stall-margin-deg") == pytest.approx(16.0 - 6.0 - abs(tail_alpha), abs=1e-9)


def test_clean_icing_applied_reproduces_the_ice_free_model(tmp_path, ice_free_run):
    # Writing an explicitly clean icing changes nothing: bit for bit with the ice-free model.
    assert_identical(ice_free_run, run_script(tmp_path, DOUBLET_SCRIPT, properties=Icing().properties()))


@pytest.mark.parametrize(
    ("make", "field"),
    [
        (lambda: Icing(wing=1.5), "wing"),
        (lambda: Icing(tail=-0.1), "tail"),
        (lambda: Icing(wing=math.nan), "wing"),
        (lambda: Icing(tail=math.inf), "tail"),
        (lambda: Icing(wing="0.5"), "wing"),
        (lambda: Icing.from_surfaces({"wnig": 0.5}), "wnig"),
        (lambda: Icing(ramp=Ramp(onset_time_sec=-1.0)), "ramp.onset_time_sec"),
        (lambda: Icing(ramp=Ramp(transient_time_sec=math.nan)), "ramp.transient_time_sec"),
        (lambda: Boots(first_cycle_time_sec=-5.0), "boots.first_cycle_time_sec"),
        (lambda: Boots(first_cycle_time_sec=5.0, residual=2.0), "boots.residual"),
        (lambda: Icing.preset("moderate"), "moderate"),
    ],
)
def test_bad_icing_raises_value_error_naming_the_field(make, field):
    with pytest.raises(ValueError, match=field):
        make()


def test_failed_apply_writes_nothing(model, monkeypatch):
    before = {name: model.get(name) for name in Icing().properties()}
    real_has = model.has
    monkeypatch.setattr(model, "has", lambda name: False if name == "icing/tail/boot-period-sec" else real_has(name))
    with pytest.raises(UnknownPropertyError):
        Icing(wing=1.0, tail=1.0).apply(model)
    assert {name: model.get(name) for name in before} == before


def test_presets_are_the_papers_cases():
    assert Icing.preset("full") == Icing(wing=1.0, tail=1.0)  # case 1
    assert Icing.preset("distributed") == Icing(wing=0.7, tail=0.4)  # case 2
    assert Icing.preset("clean").is_clean


def test_trim_below_the_iced_stall_speed_says_so(model):
    # CL needed at 90 KCAS and 8,750 lb (1.4) exceeds the fully iced CLmax (about 1.08).
    Icing(wing=1, tail=1).apply(model)
    with pytest.raises(TrimError, match="stall speed"):
        trim(
            model,
            TrimRequest(
                altitude_ft=5000.0,
                airspeed_kts=90.0,
                airspeed_type="calibrated",
                weight_lbs=8750.0,
                cg_fraction=0.30,
                throttle=0.8,
            ),
        )
