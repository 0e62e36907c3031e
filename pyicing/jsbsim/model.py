"""Loading the C208B into JSBSim, and checked access to its properties."""

from __future__ import annotations

import functools
import math
from array import array
from collections.abc import Mapping, Sequence
from operator import call
from pathlib import Path

import jsbsim
import numpy as np

from ..core.errors import LoadingError, ModelLoadError, OutOfBoundsError, ReadOnlyPropertyError, UnknownPropertyError
from ..core.paths import AIRCRAFT_NAME, jsbsim_root
from . import properties as P

DEFAULT_DT_S = 1.0 / 120.0  # JSBSim's default rate, as in its shipped scripts
# What C208B.state_evaluator compares between two dt = 0 passes (with the outputs asked):
# the six body accelerations and the rates of alpha and beta, all the state one pass hands
# the next in JSBSim's iteration (the alpha-dot and beta-dot terms of the aerodynamics).
_PASS_STATE = (
    "accelerations/udot-ft_sec2",
    "accelerations/vdot-ft_sec2",
    "accelerations/wdot-ft_sec2",
    "accelerations/pdot-rad_sec2",
    "accelerations/qdot-rad_sec2",
    "accelerations/rdot-rad_sec2",
    "aero/alphadot-rad_sec",
    "aero/betadot-rad_sec",
)

# Loading limits: the airplane's maximum ramp weight (8,785 lb, 208B POH) and a CG range
# wider than the certified one (the paper's cases lie inside it) but one the model's
# linear aerodynamics still cover.
MAX_WEIGHT_LBS = 8785.0
CG_RANGE = (0.10, 0.50)


class C208B:
    """One JSBSim instance of the C208B.

    Reading or writing goes through :meth:`get` and :meth:`set` (or ``model[name]``),
    which refuse names the loaded model does not define: JSBSim would otherwise
    create a new property silently and the write would do nothing.

    Parameters
    ----------
    root : Path or str, optional
        The JSBSim root directory holding ``aircraft/c208b/c208b.xml`` (and the
        ``engine``, ``systems`` and ``scripts`` directories). Default: the model shipped
        with pyicing (:func:`pyicing.core.paths.jsbsim_root`: the installed wheel's copy,
        or the checkout's).
    dt_s : float, optional
        JSBSim's time step, seconds; default :data:`DEFAULT_DT_S` (1/120 s, JSBSim's
        default rate). It is set before the model is loaded, since each flight-control
        component takes its channel's time step when it is read.

    Raises
    ------
    ModelLoadError
        JSBSim could not load the aircraft from ``root``.
    """

    def __init__(self, root: Path | str | None = None, dt_s: float = DEFAULT_DT_S):
        self.root = Path(root) if root is not None else jsbsim_root()
        jsbsim.FGJSBBase().debug_lvl = 0  # no banner on stdout
        self.fdm = jsbsim.FGFDMExec(str(self.root))
        self.fdm.set_debug_level(0)
        # Before loading: JSBSim gives each flight-control component its channel's time step
        # when it is read (FGFCSComponent), so the powerplant's lags and rate limits run at
        # the rate they were loaded with (docs/powerplant.md, "Dynamics").
        self.fdm.set_dt(dt_s)
        try:
            loaded = self.fdm.load_model(AIRCRAFT_NAME)
        except Exception as exc:  # jsbsim raises its own BaseError subclasses
            raise ModelLoadError(f"JSBSim failed to load {AIRCRAFT_NAME} from {self.root}: {exc}") from exc
        if not loaded:
            raise ModelLoadError(f"JSBSim failed to load {AIRCRAFT_NAME} from {self.root}")
        self._pm = self.fdm.get_property_manager()
        self._inputs: dict[str, P.Prop | None] = {}  # names found writable, with their catalog entry
        self._nodes: dict[str, object] = {}  # property nodes read or written in a batch

    # --- properties ----------------------------------------------------------
    @property
    def aircraft_xml(self) -> Path:
        """The aircraft file loaded, ``<root>/aircraft/c208b/c208b.xml``."""
        return self.root / "aircraft" / AIRCRAFT_NAME / f"{AIRCRAFT_NAME}.xml"

    def has(self, name: str | P.Prop) -> bool:
        """Whether the loaded model defines the property ``name``.

        Parameters
        ----------
        name : str or Prop
            A JSBSim property name (``"velocities/vt-fps"``), or its catalog entry
            (:mod:`pyicing.jsbsim.properties`).

        Returns
        -------
        bool
            True if the property exists in the model (nothing is created by asking).
        """
        return bool(self._pm.hasNode(str(name)))

    def _check(self, name: str | P.Prop) -> str:
        key = str(name)
        if not self._pm.hasNode(key):
            raise UnknownPropertyError(
                f"property {key!r} is not defined by the {AIRCRAFT_NAME} model "
                "(JSBSim would create it silently; check the spelling against pyicing.jsbsim.properties)"
            )
        return key

    def _node(self, name: str | P.Prop):
        """The property node of a name the model defines (looked up once)."""
        key = str(name)
        node = self._nodes.get(key)
        if node is None:
            node = self._nodes[key] = self._pm.get_node(self._check(key))
        return node

    def get(self, name: str | P.Prop) -> float:
        """The current value of a property the model defines (also ``model[name]``).

        Parameters
        ----------
        name : str or Prop
            A JSBSim property name, or its catalog entry (:mod:`pyicing.jsbsim.properties`).

        Returns
        -------
        float
            The value, in the unit the property's name gives (JSBSim's own).

        Raises
        ------
        UnknownPropertyError
            The model does not define ``name`` (JSBSim would create it silently).
        """
        # The node, looked up once per name (_node): the value fdm[name] reads, which looks
        # the path up in the property tree at every read.
        return self._node(name).get_double_value()

    def check_write(self, name: str | P.Prop, value: float) -> float:
        """The value a write of ``value`` to ``name`` would store, or an error.

        Nothing is written. :meth:`set` and :meth:`evaluate_states` check with it, and
        the scripts' runs with the same check (:func:`check_write`): the name must be an
        input of the loaded model, the value a finite number within the input's bounds
        (:mod:`pyicing.jsbsim.properties`) and, for the gross weight and the CG, within the
        loading limits (:func:`check_loading`).

        Parameters
        ----------
        name : str or Prop
            A property name, or its catalog entry.
        value : float
            The value to write, in the property's unit (a number; a string that
            parses as one is accepted, a bool is not).

        Returns
        -------
        float
            ``value`` as the float that would be stored.

        Raises
        ------
        UnknownPropertyError
            The model does not define ``name``.
        ReadOnlyPropertyError
            ``name`` is computed by the model or JSBSim, or is a directory of properties
            (a write would be overwritten or ignored).
        OutOfBoundsError
            ``value`` is not a number, not finite, outside the input's bounds, or not
            whole for a switch or enumeration.
        LoadingError
            A gross weight or CG the airplane cannot be loaded to.
        """
        key = str(name)
        try:
            prop = self._inputs[key]
        except KeyError:
            prop = self._inputs[key] = writable_input(self.fdm, self._check(key), self.aircraft_xml)
        return check_value(self.fdm, key, prop, value)

    def set(self, name: str | P.Prop, value: float) -> None:
        """Write ``value`` to the input ``name``, checked first (also ``model[name] = value``).

        Parameters
        ----------
        name : str or Prop
            A property name, or its catalog entry.
        value : float
            The value, in the property's unit.

        Raises
        ------
        UnknownPropertyError, ReadOnlyPropertyError, OutOfBoundsError, LoadingError
            As :meth:`check_write`; nothing is written.
        """
        key = str(name)
        # Through the node (looked up once per name): what fdm[key] = value writes, without
        # its look-up of the path at every write.
        self._node(key).set_double_value(self.check_write(key, value))

    __getitem__ = get
    __setitem__ = set

    # --- loading ---------------------------------------------------------------
    def set_loading(self, weight_lbs: float, cg_fraction: float) -> None:
        """Load the airplane to ``weight_lbs`` at ``cg_fraction`` of the reference chord.

        The payload point mass absorbs the difference from the empty airplane and fuel
        (systems/c208b-loading.xml); the check below refuses what it cannot do.

        Parameters
        ----------
        weight_lbs : float
            Gross weight, pounds: from the empty airplane plus its fuel (plus 1 lb) up
            to the maximum ramp weight, :data:`MAX_WEIGHT_LBS` (8,785 lb).
        cg_fraction : float
            CG position, a fraction of the mean aerodynamic chord, within
            :data:`CG_RANGE` (0.10 .. 0.50).

        Raises
        ------
        LoadingError
            A weight or CG outside those limits, or not finite; nothing is written.
        """
        check_loading(self.fdm, weight_lbs=weight_lbs, cg_fraction=cg_fraction)
        self.set(P.GROSS_WEIGHT, weight_lbs)
        self.set(P.CG_FRACTION, cg_fraction)

    # --- evaluation ----------------------------------------------------------------
    def evaluate(self, alphadot_iterations: int = 8) -> None:
        """Evaluate every model once at the current state with dt = 0 (no time step).

        The state is the initial condition (``ic/...``) and the inputs as set; JSBSim
        computes the accelerations, which are then read with :meth:`get`. The alpha-dot
        terms use JSBSim's previous accelerations, so the evaluation is repeated until
        alpha-dot and the accelerations agree (a contraction: the alpha-dot lift changes
        w-dot by only Z_alphadot/U ~ 1 % of itself).

        Parameters
        ----------
        alphadot_iterations : int, optional
            How many times the dt = 0 step is run (default 8).
        """
        # Trim status makes JSBSim run every flight-control channel at this evaluation,
        # whatever its execrate, and keeps output files quiet.
        self.fdm.set_trim_status(True)
        try:
            self.fdm.run_ic()
            self.fdm.suspend_integration()
            try:
                for _ in range(alphadot_iterations):
                    self.fdm.run()
            finally:
                self.fdm.resume_integration()
        finally:
            self.fdm.set_trim_status(False)

    def evaluate_states(
        self,
        states: Mapping[str | P.Prop, Sequence[float] | np.ndarray],
        outputs: Sequence[str | P.Prop],
        alphadot_iterations: int = 8,
    ) -> np.ndarray:
        """:meth:`evaluate` at each of N states, reading ``outputs`` after each.

        Every write is checked as :meth:`set` checks it, once per column before any work
        (the checks are intervals: the column's extremes and its finiteness decide; an
        integer input's every value is checked whole); the loop then writes the property
        nodes directly. The same states give the same outputs as :meth:`set` and
        :meth:`evaluate` state by state, bit for bit (a test holds it). The model is left
        at the last state.

        Parameters
        ----------
        states : mapping of str or Prop to sequence of float
            Each input and its N values (all columns of one length N >= 1), written in
            the mapping's order before each evaluation.
        outputs : sequence of str or Prop
            The properties read after each evaluation.
        alphadot_iterations : int, optional
            As :meth:`evaluate` (default 8).

        Returns
        -------
        numpy.ndarray
            Shape (N, len(outputs)): row k holds ``outputs`` at state k.

        Raises
        ------
        ValueError
            No column, a column that is not a non-empty one-dimensional sequence, or
            columns of different lengths.
        UnknownPropertyError, ReadOnlyPropertyError, OutOfBoundsError, LoadingError
            A write :meth:`check_write` refuses (nothing is evaluated).
        """
        columns = []
        length = None
        for name, values in states.items():
            key = str(name)
            array = np.asarray(values, dtype=float)
            if array.ndim != 1 or array.size == 0:
                raise ValueError(f"{key}: a state column must be a non-empty sequence of numbers")
            if length is None:
                length = array.size
            elif array.size != length:
                raise ValueError(f"{key} has {array.size} values, the first column {length}")
            if array.size == 1:  # one state (the recursive estimator's): one check
                self.check_write(key, float(array[0]))
            else:
                if not np.isfinite(array).all():
                    self.check_write(key, float(array[~np.isfinite(array)][0]))  # raises, naming it
                self.check_write(key, float(array.min()))
                self.check_write(key, float(array.max()))
                prop = self._inputs[key]
                if prop is not None and prop.integer and not np.array_equal(array, np.round(array)):
                    self.check_write(key, float(array[array != np.round(array)][0]))  # raises
            columns.append((self._node(key), array))
        readers = [self._node(name) for name in outputs]
        if length is None:
            raise ValueError("no state columns given")
        result = np.empty((length, len(readers)))
        fdm = self.fdm
        fdm.set_trim_status(True)  # as in evaluate
        try:
            for k in range(length):
                for node, array in columns:
                    node.set_double_value(float(array[k]))
                fdm.run_ic()
                fdm.suspend_integration()
                try:
                    for _ in range(alphadot_iterations):
                        fdm.run()
                finally:
                    fdm.resume_integration()
                result[k] = [node.get_double_value() for node in readers]
        finally:
            fdm.set_trim_status(False)
        return result

    def state_evaluator(
        self, inputs: Sequence[str | P.Prop], outputs: Sequence[str | P.Prop], alphadot_iterations: int = 8
    ):
        """:meth:`evaluate_states` for one state at a time, its per-call overhead removed (the
        recursive estimator's three evaluations per update, the wings-level trim's residuals): the inputs are resolved
        once, and each call's values checked against each input's bounds by two comparisons (what
        :meth:`check_write` checks for a continuous input without loading limits: finite and
        within the bounds; a value that fails is handed to the full check, which raises), then
        written in ``inputs``' order and evaluated as :meth:`evaluate_states` does, bit for bit.

        The dt = 0 passes stop early once one repeats the one before it exactly (bit for bit,
        -0.0 apart from 0.0: the outputs, the six body accelerations and the rates of alpha
        and beta): a pass
        is a function of the state the one before left, so from a repetition on every
        further pass gives the same state, and the outputs are those of all
        ``alphadot_iterations`` passes (``tests/test_risk_speed.py`` holds them equal to
        :meth:`evaluate_states`'; measured on 2,900 trim evaluations of the risk phases:
        every one of the model's 896 properties equal, the passes stopping after 3 to 8 of
        8, mostly 4 or 5).

        Parameters
        ----------
        inputs : sequence of str or Prop
            The inputs written per state, in order: each an input of the model, not an integer
            input, not the weight or the CG.
        outputs : sequence of str or Prop
            The properties read after each evaluation.
        alphadot_iterations : int, optional
            As :meth:`evaluate` (default 8).

        Returns
        -------
        callable
            ``evaluate(values) -> tuple of float``: ``values`` one number per input, the
            outputs' values. Nothing is written when a value is refused.

        Raises
        ------
        UnknownPropertyError, ReadOnlyPropertyError
            An input the model does not define or computes.
        ValueError
            An integer input, or the weight or the CG (their checks are not intervals alone).
        """
        checked = []
        for name in inputs:
            key = str(name)
            if key not in self._inputs:
                self._inputs[key] = writable_input(self.fdm, self._check(key), self.aircraft_xml)
            prop = self._inputs[key]
            if (prop is not None and prop.integer) or key in (P.GROSS_WEIGHT.name, P.CG_FRACTION.name):
                raise ValueError(f"{key}: state_evaluator takes continuous inputs without loading limits")
            lo, hi = prop.bounds if prop is not None else (-math.inf, math.inf)
            checked.append((key, prop, self._node(key), lo, hi))
        readers = [self._node(name) for name in outputs]
        watched = [node.get_double_value for node in readers]
        watched += [self._node(name).get_double_value for name in _PASS_STATE if self.has(name)]
        fdm = self.fdm

        def evaluate(values: Sequence[float]) -> tuple[float, ...]:
            for (key, prop, _, lo, hi), value in zip(checked, values, strict=True):
                if not (lo <= value <= hi and -math.inf < value < math.inf):
                    check_value(fdm, key, prop, value)  # raises, naming it
            fdm.set_trim_status(True)  # as in evaluate_states
            try:
                for (_, _, node, _, _), value in zip(checked, values, strict=True):
                    node.set_double_value(float(value))
                fdm.run_ic()
                fdm.suspend_integration()
                try:
                    previous = b""
                    for _ in range(alphadot_iterations):
                        fdm.run()
                        state = array("d", map(call, watched)).tobytes()  # the bits, -0.0 apart from 0.0
                        if state == previous:
                            break  # a fixed point: every further pass repeats this one (docstring)
                        previous = state
                finally:
                    fdm.resume_integration()
                return tuple(node.get_double_value() for node in readers)
            finally:
                fdm.set_trim_status(False)

        return evaluate

    def run(self) -> bool:
        """Advance JSBSim by one time step (``FGFDMExec.run``).

        Returns
        -------
        bool
            JSBSim's answer: False once the run should stop (a script's end, or a
            termination).
        """
        return bool(self.fdm.run())


def check_loading(fdm: jsbsim.FGFDMExec, weight_lbs: float | None = None, cg_fraction: float | None = None) -> None:
    """Raise :class:`LoadingError` for a weight or CG the airplane cannot be loaded to (the
    payload point mass absorbs the difference from the empty airplane and fuel,
    systems/c208b-loading.xml; it cannot be negative).

    Parameters
    ----------
    fdm : jsbsim.FGFDMExec
        The loaded model: its empty weight and the fuel in its tanks are read.
    weight_lbs : float or None, optional
        Gross weight, pounds, from the empty airplane plus fuel plus 1 lb to
        :data:`MAX_WEIGHT_LBS` (8,785 lb, the maximum ramp weight); default None: not
        checked.
    cg_fraction : float or None, optional
        CG position, a fraction of the mean aerodynamic chord, within :data:`CG_RANGE`
        (0.10 .. 0.50); default None: not checked.

    Raises
    ------
    LoadingError
        A value not finite or outside its range.
    """
    for label, v in (("weight_lbs", weight_lbs), ("cg_fraction", cg_fraction)):
        if v is not None and not math.isfinite(v):
            raise LoadingError(f"{label} must be finite, got {v!r}")
    if weight_lbs is not None:
        fuel = sum(float(fdm[tank.name]) for tank in P.TANK_CONTENTS)
        minimum = float(fdm[P.EMPTY_WEIGHT.name]) + fuel + 1.0
        if not minimum <= weight_lbs <= MAX_WEIGHT_LBS:
            raise LoadingError(
                f"weight_lbs={weight_lbs} outside [{minimum:.0f}, {MAX_WEIGHT_LBS:.0f}] "
                "(empty airplane plus fuel, maximum ramp weight)"
            )
    if cg_fraction is not None and not CG_RANGE[0] <= cg_fraction <= CG_RANGE[1]:
        raise LoadingError(f"cg_fraction={cg_fraction} outside {CG_RANGE}")


def _is_directory(fdm: jsbsim.FGFDMExec, name: str) -> bool:
    prefix = name.rstrip("/") + "/"
    return any(line.startswith(prefix) for line in fdm.query_property_catalog(prefix).splitlines())


@functools.lru_cache(maxsize=64)
def _interface(aircraft_xml: str) -> P.ModelInterface:
    """:func:`pyicing.jsbsim.properties.model_interface` of the path as given, resolved once
    per path (a resolution is a few system calls, and every new model's first write of each
    input asks for it: hundreds per identification flight)."""
    return P.model_interface(Path(aircraft_xml).resolve())


def _number(name: str, value) -> float:
    if isinstance(value, bool) or not isinstance(value, int | float):
        try:
            value = float(value)
        except (TypeError, ValueError):
            raise OutOfBoundsError(f"{name} takes a number, got {value!r}") from None
    value = float(value)
    if not math.isfinite(value):
        raise OutOfBoundsError(f"refusing to write non-finite value {value!r} to {name!r}")
    return value


def writable_input(
    fdm: jsbsim.FGFDMExec, name: str, aircraft_xml: Path, script_inputs: frozenset[str] = frozenset()
) -> P.Prop | None:
    """The catalog entry of an input ``name`` (None for an input without one: a model
    parameter the XML declares, one of JSBSim's initial conditions, or a variable a loaded
    script declares); raises :class:`ReadOnlyPropertyError` for anything the model computes.

    ``name`` must exist in ``fdm``. Everything not listed above is computed by the model or
    JSBSim, and a write would be overwritten or ignored.

    Parameters
    ----------
    fdm : jsbsim.FGFDMExec
        The loaded model.
    name : str
        The property's name, existing in ``fdm``.
    aircraft_xml : pathlib.Path
        The aircraft file, whose declared inputs (the model's parameters) are writable.
    script_inputs : frozenset of str, optional
        The variables a loaded script declares (default none).

    Returns
    -------
    Prop or None
        The input's entry in :mod:`pyicing.jsbsim.properties`, or None for a writable
        input without one.

    Raises
    ------
    ReadOnlyPropertyError
        ``name`` is a directory of properties, a JSBSim command the model does not
        serve, or computed by the model (the message names the input controlling it,
        if any).
    """
    if _is_directory(fdm, name):
        raise ReadOnlyPropertyError(f"{name!r} is a directory of properties, not a value")
    if name in P.UNSERVED_JSBSIM_COMMANDS:
        raise ReadOnlyPropertyError(f"{name!r}: {P.UNSERVED_JSBSIM_COMMANDS[name]}")
    interface = _interface(str(aircraft_xml))
    prop = P.BY_NAME.get(name)
    writable = fdm.get_property_manager().get_node(name).get_attribute(jsbsim.Attribute.WRITE)
    if prop is not None and prop.writable and writable:
        return prop
    if prop is None and writable and (name in interface.declared_inputs or name.startswith("ic/")):
        return None
    if name in script_inputs:
        return None
    control = P.controlled_by(name)
    hint = f"; set {control} instead" if control else ""
    raise ReadOnlyPropertyError(
        f"{name!r} is computed by the model, not an input (a write would be overwritten or ignored){hint}"
    )


def check_value(fdm: jsbsim.FGFDMExec, name: str, prop: P.Prop | None, value) -> float:
    """``value`` checked against the input's bounds (and the loading limits).

    Parameters
    ----------
    fdm : jsbsim.FGFDMExec
        The loaded model (read for the loading limits, :func:`check_loading`).
    name : str
        The property's name.
    prop : Prop or None
        Its catalog entry, whose bounds are checked; None: only a finite number is
        required.
    value : float
        The value to write (anything ``float`` takes; a bool is refused).

    Returns
    -------
    float
        ``value`` as a float, within the bounds.

    Raises
    ------
    OutOfBoundsError
        Not a number, not finite, or outside the input's bounds.
    LoadingError
        A gross weight or CG the airplane cannot be loaded to.
    """
    value = _number(name, value)
    if prop is not None:
        value = prop.check(value)
    if name == P.GROSS_WEIGHT.name:
        check_loading(fdm, weight_lbs=value)
    elif name == P.CG_FRACTION.name:
        check_loading(fdm, cg_fraction=value)
    return value


def check_write(
    fdm: jsbsim.FGFDMExec, name: str, value: float, aircraft_xml: Path, script_inputs: frozenset[str] = frozenset()
) -> float:
    """The one check every write goes through (see :meth:`C208B.check_write`): the value to
    store, or an error saying why the write would do nothing or is out of bounds.

    :func:`writable_input`, then :func:`check_value`.

    Parameters
    ----------
    fdm : jsbsim.FGFDMExec
        The loaded model written to.
    name : str
        The property written, which ``fdm`` must have.
    value : float
        The value to write.
    aircraft_xml : pathlib.Path
        The aircraft file, whose declared inputs are writable.
    script_inputs : frozenset of str, optional
        The variables a loaded script declares, also writable (default none).

    Returns
    -------
    float
        What to store: :func:`check_value`'s result.

    Raises
    ------
    ReadOnlyPropertyError
        ``name`` is not an input (:func:`writable_input`).
    OutOfBoundsError
        A value that is no finite number or is out of the input's bounds.
    LoadingError
        A gross weight or CG the airplane cannot be loaded to.
    """
    value = _number(name, value)
    return check_value(fdm, name, writable_input(fdm, name, aircraft_xml, script_inputs), value)
