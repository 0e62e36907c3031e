"""The report's notes: what each group of rows means, and why some targets are missed.
The drag-against-climb argument is not here but in :data:`drag_climb.SECTION`."""

from __future__ import annotations

from .drag_climb import TITLE as DRAG_TITLE

NOTES = f"""\
* **The LTI reference** is the paper's perturbation model at Table 3, built by the paper's
  procedure from the nondimensional derivatives its Appendix implies, iced by Eq. (16)-(17)
  with the paper's 20 % tail proportion. Applied to the derivatives alone, Eq. (16)-(17)
  change nothing until the airplane is perturbed (an iced LTI model at the clean trim
  stays there); the reference therefore also carries the lift and moment changes the
  iced derivatives make at the trim point, as constant inputs, each lift slope acting on
  its surface's own angle (the wing's alpha + i_W of Eq. 19). How it carries the +15 %
  drag, and what that does to its climb: "{DRAG_TITLE}". Its initial rate-of-climb
  losses are read at 30-60 s, while its iced airplane settles from the clean trim;
  settled, it loses more (the notes of those rows), the induced drag of its higher alpha.
* **Altitude shortfall.** The paper's clean and iced climbs both slow to under 10 ft/min
  by 690 s (1,250 ft gained from 210 ft/min at first): its losses shrink with its climb
  rate. Ours do not: the JSBSim airplane's PT6 lapses slowly with height, the LTI has no
  altitude in its states. Rows "initial loss shrinking like the paper's climb rate"
  show what each model's initial loss would give in the paper's decaying climb.
* **Case 3.** Table 1 takes the same 10 % off the elevator's power as off the static
  stability, so from its own trim the iced airplane answers the same pull with the same
  alpha and, with 10 % less lift slope, a smaller flight-path change: no reading of
  Table 1 we tried makes the iced pitch response the larger. The LTI's iced airplane
  starts at the clean trim with 9 % less lift than its weight: it sinks, its alpha
  rises and its stability pitches the nose down, against the pull. The climb pilot
  holds airspeed only after the 4 s overshoot.
* **Singlet theta and u.** They part from the Appendix model within the phugoid, which
  the Appendix's M_u = -0.0031 slows by 22 %; no physical source of this airplane gives
  a tenth of it. With that one entry put into the JSBSim model's linearization, all four
  NRMS differences fall under 2 % (tests/test_lti.py).
* **Verification (Fig. 4)**: the paper compares its simulation with a flight test that is
  not public; the rows hold the same measures of JSBSim against the LTI reference.
* "Initial rate of climb" is the mean over 30-60 s of each run; the JSBSim iced cases
  start trimmed iced at the clean power lever, the LTI iced cases at the clean trim.
"""
