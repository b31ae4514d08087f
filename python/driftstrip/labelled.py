# SPDX-License-Identifier: GPL-3.0-or-later
"""Results as labelled arrays: an xarray Dataset with the dimension names Capytaine uses where they mean the same
(omega, wave_direction, radiating_dof, influenced_dof), plus drift_angle, forward_speed and frame; and NetCDF files
that xarray.open_dataset reads (complex values split along a dimension 'complex' = ['re', 'im'], as Capytaine does).
"""
import numpy as np

DOFS = ["Sway", "Heave", "Roll", "Pitch", "Yaw"]
FRAMES = ["travel", "hull"]
CONVENTIONS = ("driftstrip docs/conventions.md: SI units; x forward, y to port, z up; travel frame along the track, hull "
               "frame the ship's own axes; origin at midship on the calm waterline; complex amplitudes Re(x exp(i omega_e t)), "
               "phase a lead on the wave crest at the origin; wave_direction the direction the waves travel from the "
               "direction of travel (pi: head seas); overtaken waves (omega_e < 0) at |omega_e| with conjugated amplitudes")


def to_xarray(results, case=None):
    """The results of driftstrip.solve as an xarray.Dataset.

    Dimensions: drift_angle (deg), forward_speed (m/s), wave_direction (rad), omega (rad/s), radiating_dof,
    influenced_dof, frame. Variables: added_mass, radiation_damping (travel axes, about the origin, at the encounter
    frequency of each wave), excitation_force (per wave amplitude, about the origin), RAO (motions at the centre of
    gravity per wave amplitude; rotations in rad/m), omega_e, solved; hydrostatic_stiffness and inertia_matrix
    (hull axes, about the origin).
    """
    import xarray as xr

    coords = {
        "drift_angle": ("drift_angle", np.asarray(results.drift_deg), {"units": "deg", "long_name": "drift angle beta (MMG sign)"}),
        "forward_speed": ("forward_speed", np.asarray(results.speed_m_s), {"units": "m/s"}),
        "wave_direction": ("wave_direction", np.radians(results.heading_deg), {"units": "rad"}),
        "omega": ("omega", np.asarray(results.omega), {"units": "rad/s", "long_name": "wave frequency"}),
        "radiating_dof": DOFS,
        "influenced_dof": DOFS,
        "frame": FRAMES,
    }
    wave = ("drift_angle", "forward_speed", "wave_direction", "omega")
    # the solver's (i, j) is the force on i by the motion j: influenced i, radiating j (Capytaine's order of the dims)
    am = np.swapaxes(np.asarray(results.added_mass), -1, -2)
    bd = np.swapaxes(np.asarray(results.damping), -1, -2)
    force = np.stack([np.asarray(results.force_travel), np.asarray(results.force_hull)], axis=-2)
    rao = np.stack([np.asarray(results.motion_travel), np.asarray(results.motion_hull)], axis=-2)
    data = {
        "added_mass": (wave + ("radiating_dof", "influenced_dof"), am, {"units": "SI (kg, kg m, kg m^2)", "frame": "travel"}),
        "radiation_damping": (wave + ("radiating_dof", "influenced_dof"), bd, {"units": "SI (kg/s, ...)", "frame": "travel"}),
        "excitation_force": (wave + ("frame", "influenced_dof"), force, {"units": "N/m, N m/m per wave amplitude"}),
        "RAO": (wave + ("frame", "radiating_dof"), rao, {"units": "m/m, rad/m", "point": "centre of gravity"}),
        "omega_e": (wave, np.asarray(results.omega_e), {"units": "rad/s", "long_name": "|encounter frequency|"}),
        "encounter_reversed": (wave, np.asarray(results.encounter_reversed)),
        "solved": (wave, np.asarray(results.solved)),
        "hydrostatic_stiffness": (("influenced_dof", "radiating_dof"), np.asarray(results.restoring_matrix_hull),
                                  {"units": "SI", "frame": "hull"}),
        "inertia_matrix": (("influenced_dof", "radiating_dof"), np.asarray(results.mass_matrix_hull), {"units": "SI", "frame": "hull"}),
    }
    attrs = {"conventions": CONVENTIONS, "source": "driftstrip", "natural_period_s": str(results.natural_period_s)}
    if case is not None:
        attrs["lpp_m"] = case.lpp_m
        attrs["rho_kg_m3"] = case.rho_kg_m3
        attrs["g_m_s2"] = case.g_m_s2
    return xr.Dataset(data, coords=coords, attrs=attrs)


def separate_complex_values(ds):
    """Complex variables split along a new dimension 'complex' = ['re', 'im'] (NetCDF has no complex type)."""
    ds = ds.copy()
    for name in list(ds.data_vars):
        if np.iscomplexobj(ds[name].values):
            attrs = ds[name].attrs
            ds[name] = (ds[name].dims + ("complex",), np.stack([ds[name].values.real, ds[name].values.imag], axis=-1), attrs)
    ds.coords["complex"] = ["re", "im"]
    for name in list(ds.data_vars):
        if ds[name].dtype == bool:
            ds[name] = ds[name].astype("i1")
    return ds


def merge_complex_values(ds):
    """The inverse of separate_complex_values."""
    if "complex" not in ds.dims:
        return ds
    ds = ds.copy()
    for name in list(ds.data_vars):
        if "complex" in ds[name].dims:
            attrs = ds[name].attrs
            v = ds[name].sel(complex="re") + 1j * ds[name].sel(complex="im")
            v.attrs = attrs
            ds[name] = v
    return ds.drop_vars("complex")


def to_netcdf(ds, path):
    """Write a to_xarray Dataset to NetCDF (complex values split as Capytaine does); xarray.open_dataset reads it."""
    separate_complex_values(ds).to_netcdf(path)
