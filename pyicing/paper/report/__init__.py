"""`pyicing reproduce`: every published number of the paper beside the JSBSim model's and
the LTI reference's, with figures and CSVs.

:func:`run_all` runs the cases, :func:`metrics` turns them into the report's rows (one
module per section of the table), :func:`targets` judges the reproduction's targets on them and
:func:`write_report` writes the report, the CSVs and the figures. Importing this package
selects no matplotlib backend.
"""

from __future__ import annotations

from .rows import Row
from .run import run_all
from .table import metrics
from .targets import Target, targets
from .writers import check_out_dir, write_report

__all__ = ["Row", "Target", "check_out_dir", "metrics", "run_all", "targets", "write_report"]
