# C208B (pyicing) for FlightGear: the engine levers and instruments joined to the model's
# powerplant system and the airframe-ice commands of the dialog.
#
# Copyright (C) the pyicing developers. License: LGPL-2.1-or-later (LICENSE in the
# aircraft folder).
#
# GENERATED FILE: do not edit. Written by `pyicing flightgear` (pyicing ${version}) from
# pyicing/templates/flightgear/Nasal/c208b.nas and the tables of pyicing/flightgear/bindings.py.

var JSBSIM = "/fdm/jsbsim/";

# FlightGear copies its engine levers only to JSBSim <engine> objects, and the model has
# none: each model input below is an alias of the FlightGear control, so the model reads
# the lever itself. The set file makes these aliases before the FDM loads; they are made
# again here once it is up (after a reset, or for a candidate the set file did not name).
# [FlightGear control, [model input candidates]]
var ENGINE_CONTROLS = [
${engine_controls}
];

# FlightGear fills /engines/engine[n]/* only from JSBSim engine objects: each instrument
# node below becomes an alias of the first model output that exists.
# [FlightGear instrument, [model output candidates]]
var ENGINE_INSTRUMENTS = [
${engine_instruments}
];

var first_existing = func(candidates) {
    foreach (var name; candidates) {
        var node = props.globals.getNode(JSBSIM ~ name);
        if (node != nil) return node;
    }
    return nil;
}

# What was bound to what, for the property browser and the tests: /c208b/bindings/*.
var bind = func(table, kind, to_model) {
    forindex (var i; table) {
        var row = table[i];
        var status = props.globals.getNode("/c208b/bindings", 1).getChild(kind, i, 1);
        status.setValue("flightgear", row[0]);
        var model = first_existing(row[1]);
        if (model == nil) {
            status.setValue("model", "");
            print("c208b: the model has no ", row[1][0], " for ", row[0], "; left unbound");
            continue;
        }
        status.setValue("model", model.getPath());
        var flightgear = props.globals.getNode(row[0], 1);
        if (to_model) {
            model.unalias();
            status.setBoolValue("ok", model.alias(flightgear));
        } else {
            flightgear.unalias();
            status.setBoolValue("ok", flightgear.alias(model));
        }
    }
}

var now = func {
    return getprop(JSBSIM ~ "simulation/sim-time-sec");
}

# One surface's ice from now: its severity grows from 0 to final over transient_sec
# (0: at once), the ramp of systems/c208b-icing.xml started now.
var ice_surface = func(surface, final, transient_sec = 0) {
    var path = JSBSIM ~ "icing/" ~ surface ~ "/";
    setprop(path ~ "onset-time-sec", now());
    setprop(path ~ "transient-time-sec", transient_sec);
    setprop(path ~ "severity-final", final);
}

# Symmetric ice from now on the wing and the horizontal tail: both half-wings follow the
# wing (icing/wing/asymmetric 0), the fin keeps its own.
var ice = func(wing, tail, transient_sec = 0) {
    setprop(JSBSIM ~ "icing/wing/asymmetric", 0);
    ice_surface("wing", wing, transient_sec);
    ice_surface("tail", tail, transient_sec);
}

# Unequal ice on the half-wings (one boot failed, ice shed on one side): each half its own
# severity from now (icing/wing/asymmetric 1); the wing's own terms see their mean.
var ice_halves = func(left, right, transient_sec = 0) {
    ice_surface("left-wing", left, transient_sec);
    ice_surface("right-wing", right, transient_sec);
    setprop(JSBSIM ~ "icing/wing/asymmetric", 1);
}

# Every surface clean at once, the half-wings back to following the wing.
var ice_off = func {
    ice(0, 0, 0);
    foreach (var surface; ["left-wing", "right-wing", "vertical-tail"]) ice_surface(surface, 0, 0);
}

# The dialog's "Ice on": its severities and build-up time, the half-wings' own when its
# "Asymmetric wing" box is ticked.
var encounter = func {
    var transient_sec = getprop("/c208b/icing/transient-time-sec");
    ice(getprop("/c208b/icing/wing-severity"), getprop("/c208b/icing/tail-severity"), transient_sec);
    ice_surface("vertical-tail", getprop("/c208b/icing/vertical-tail-severity"), transient_sec);
    if (getprop("/c208b/icing/asymmetric"))
        ice_halves(getprop("/c208b/icing/left-wing-severity"), getprop("/c208b/icing/right-wing-severity"),
                   transient_sec);
}

# One boot cycle of a surface ("wing", "tail", "left-wing", "right-wing" or
# "vertical-tail") now: it keeps its boot-residual of the
# ice, which builds up again over its reaccretion-time-sec.
var boot_cycle = func(surface) {
    var path = JSBSIM ~ "icing/" ~ surface ~ "/";
    setprop(path ~ "boot-period-sec", 0);
    setprop(path ~ "boot-time-sec", now());
}

# Boots cycling every period_sec from now (0: off).
var boots_every = func(surface, period_sec) {
    var path = JSBSIM ~ "icing/" ~ surface ~ "/";
    if (period_sec > 0) {
        setprop(path ~ "boot-period-sec", period_sec);
        setprop(path ~ "boot-time-sec", now());
    } else {
        setprop(path ~ "boot-time-sec", -1);
        setprop(path ~ "boot-period-sec", 0);
    }
}

${pushover_nasal}setlistener("/sim/signals/fdm-initialized", func(node) {
    if (!node.getBoolValue()) return;
    bind(ENGINE_CONTROLS, "control", 1);
    bind(ENGINE_INSTRUMENTS, "instrument", 0);
    setprop("/c208b/ready", 1);
}, 1, 0);
