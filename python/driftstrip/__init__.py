# SPDX-License-Identifier: GPL-3.0-or-later
"""driftstrip: ship motions in waves at a drift angle (the Alternative Strip Method), from Python.

The library, not the command line: load and check a hull, its hydrostatics, cut it at a drift angle, solve one
section, read a case from TOML and solve it; the results as numpy arrays viewing the solver's table, and as an
xarray Dataset with the dimension names Capytaine uses (to_xarray), written to NetCDF (to_netcdf).
Axes, units, signs and phases: docs/conventions.md.
"""
from ._driftstrip import (Case, InputError, Mesh, OffsetTable, Results, UnusableInputError, cut, hydrostatics, load_mesh,
                          solve, solve_section)
from .labelled import DOFS, to_netcdf, to_xarray

__all__ = ["Case", "InputError", "Mesh", "OffsetTable", "Results", "UnusableInputError", "cut", "hydrostatics", "load_mesh",
           "solve", "solve_section", "DOFS", "to_xarray", "to_netcdf"]
