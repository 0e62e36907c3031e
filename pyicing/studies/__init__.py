"""Icing studies at scale: a resumable store and runner, the case-1 climb severity map and
the overcontrol envelope (:mod:`.climb`, :mod:`.overshoot`), their figures and commands."""

from .climb import CLIMB_MAP, ClimbPoint, climb_point, grid, run_climb_map
from .overshoot import OVERSHOOT, OvershootPoint, largest_safe_overshoot, overshoot_grid, overshoot_point, run_overshoot
from .runner import Study, StudyRun, run_study

__all__ = [
    "CLIMB_MAP",
    "OVERSHOOT",
    "ClimbPoint",
    "OvershootPoint",
    "Study",
    "StudyRun",
    "climb_point",
    "grid",
    "largest_safe_overshoot",
    "overshoot_grid",
    "overshoot_point",
    "run_climb_map",
    "run_overshoot",
    "run_study",
]
