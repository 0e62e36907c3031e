"""The measurements behind the table-driven powerplant (docs/powerplant.md).

    python bench/turboprop_pitfalls.py

On JSBSim's shipped PC-7 (a `<turboprop_engine>` with a governed propeller) it prints
the shaft power JSBSim reports in flight and at dt = 0, whether `do_simple_trim`
converges, and N1 after the trim; then the same dt = 0 check on the C208B's powerplant.
"""

from __future__ import annotations

from common import shipped_model

from pyicing.flight.trim import trim
from pyicing.jsbsim import properties as P
from pyicing.jsbsim.model import C208B
from pyicing.paper import conditions


def pc7() -> None:
    fdm = shipped_model("pc7", 10000.0, 150.0)
    fdm["propulsion/set-running"] = -1
    fdm["fcs/throttle-cmd-norm"] = 0.8
    fdm["fcs/mixture-cmd-norm"] = 1.0
    for _ in range(2000):
        fdm.run()
    print(
        f"PC-7 after 2000 steps : {fdm['propulsion/engine/power-hp']:8.1f} hp, "
        f"thrust {fdm['propulsion/engine/thrust-lbs']:7.1f} lbf"
    )
    fdm.suspend_integration()
    fdm.run()
    fdm.resume_integration()
    print(f"PC-7 same state, dt=0 : {fdm['propulsion/engine/power-hp']:8.1f} hp (FGTurboProp reports 0 at dt = 0)")
    try:
        fdm["simulation/do_simple_trim"] = 1
        print("PC-7 do_simple_trim  : converged")
    except Exception as exc:  # JSBSim raises TrimFailureError
        print(f"PC-7 do_simple_trim  : failed ({type(exc).__name__})")
    fdm.run()
    print(f"PC-7 N1 after trim    : {fdm['propulsion/engine/n1']:8.1f} % (reset towards idle)")


def c208b() -> None:
    model = C208B()
    trim(model, conditions.condition("table3"))
    at_trim = model.get(P.THRUST)
    model.run()
    print(f"C208B thrust at dt=0  : {at_trim:8.1f} lbf; after one step {model.get(P.THRUST):8.1f} lbf")


if __name__ == "__main__":
    pc7()
    c208b()
