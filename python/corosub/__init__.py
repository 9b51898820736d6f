# SPDX-License-Identifier: GPL-3.0-or-later
"""corosub: corotational dynamics of thin-walled shell structures reduced by component
mode synthesis, from Python (a ctypes binding of the C library; docs/python.md).

    import corosub
    m = corosub.Model('models/tube.yaml', n_circ=8, n_axial=10)
    print(m.modes().frequencies_hz[:3])
"""
from ._lib import library_path
from .errors import (CorosubError, InputError, Interrupted, SolverError,
                     UnavailableError)
from .lowlevel import FeModel, ReducedModel, csc
from .model import Model
from .results import read_summary, read_table

__all__ = ["Model", "FeModel", "ReducedModel", "CorosubError", "InputError", "SolverError",
           "UnavailableError", "Interrupted", "read_table", "read_summary", "csc",
           "library_path"]
