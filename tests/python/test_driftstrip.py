# SPDX-License-Identifier: GPL-3.0-or-later
"""The Python module against the command line: the same SR108 example gives the CLI's CSV to the last digit
written, input errors arrive as driftstrip.InputError with the CLI's message, and the NetCDF round-trips through
xarray.open_dataset with the documented dimension names. Run by ctest (tests/CMakeLists.txt)."""
import csv
import math
import os
import subprocess
import sys

import numpy as np
import pytest

import driftstrip

SOURCE = os.environ["DRIFTSTRIP_SOURCE_DIR"]
EXE = os.environ["DRIFTSTRIP_EXE"]
EXAMPLE = os.path.join(SOURCE, "examples", "sr108_drift.toml")
MODES = ["sway", "heave", "roll", "pitch", "yaw"]


def g10(v):
    """The CSV's number format (%.10g)."""
    return "%.10g" % v


@pytest.fixture(scope="module")
def example(tmp_path_factory):
    out = tmp_path_factory.mktemp("cli") / "sr108"
    subprocess.run([EXE, "solve", EXAMPLE, "-o", str(out), "--threads", "2"], check=True, capture_output=True)
    case = driftstrip.Case.from_toml(EXAMPLE)
    return out, case, driftstrip.solve(case, threads=2)


def test_results_equal_the_cli_csv_to_the_last_digit(example):
    out, case, r = example
    index = {(g10(b), g10(h), g10(u), g10(w)): (d, s, k, i) for d, b in enumerate(r.drift_deg) for s, u in enumerate(r.speed_m_s)
             for k, h in enumerate(r.heading_deg) for i, w in enumerate(r.omega)}
    rows = 0
    with open(out / "raos.csv", newline="") as f:
        for row in csv.DictReader(f):
            d, s, k, i = index[(row["drift_deg"], row["heading_deg"], row["speed_m_s"], row["omega_rad_s"])]
            m = (r.motion_travel if row["frame"] == "travel" else r.motion_hull)[d, s, k, i, MODES.index(row["mode"])]
            assert g10(abs(m)) == row["amplitude"]
            assert g10(r.omega_e[d, s, k, i]) == row["omega_e_rad_s"]
            rows += 1
    assert rows == r.motion_travel.size * 2
    with open(out / "coefficients.csv", newline="") as f:
        row = next(csv.DictReader(f))
    a = r.added_mass[0, 0, 0, 0, MODES.index(row["mode_i"]), MODES.index(row["mode_j"])]
    assert g10(a) == row["added_mass"]


def test_views_share_the_solvers_table(example):
    _, _, r = example
    a = r.motion_travel
    assert a.base is not None and not a.flags.writeable  # a view of the C++ table, not a copy
    assert a.dtype == np.complex128 and a.shape == (3, 2, 2, 48, 5)


def test_bad_mesh_raises_the_typed_exception_with_the_cli_message(tmp_path):
    bad = tmp_path / "words.stl"
    bad.write_text("this is not a mesh\n")
    with pytest.raises(driftstrip.InputError) as e:
        driftstrip.load_mesh(str(bad))
    cli = subprocess.run([EXE, "check", str(bad)], capture_output=True, text=True)
    assert cli.returncode == 2
    assert str(e.value) in cli.stderr
    with pytest.raises(ValueError):  # InputError is a ValueError
        driftstrip.load_mesh(str(tmp_path / "missing.stl"))


def test_unusable_case_raises_the_subclass(tmp_path):
    text = open(EXAMPLE).read().replace("kg_m = 9.55", "kg_m = 12.0").replace('"../meshes/sr108.stl"', '"%s"' % os.path.join(SOURCE, "meshes", "sr108.stl"))
    p = tmp_path / "unstable.toml"
    p.write_text(text)
    with pytest.raises(driftstrip.UnusableInputError, match=r"unstable.toml:\d+: \[mass\] kg_m = 12"):
        driftstrip.Case.from_toml(str(p))


def test_mesh_hydrostatics_and_cut():
    m = driftstrip.load_mesh(os.path.join(SOURCE, "meshes", "sr108.stl"), waterline_z=9.5)
    h = driftstrip.hydrostatics(m, 9.5, lpp=175.0)
    assert abs(h["volume_m3"] / 24009.0 - 1) < 0.005  # VERES data check (meshes/README.md)
    assert m.vertices.shape[1] == 3 and m.faces.shape[1] == 3
    t = driftstrip.cut(m, 9.5, 10.0, stations=12)
    assert len(t) == 12 and t.drift_deg == 10.0
    y, z = t.pieces(6)[0].T
    assert z[0] == 0 and z[-1] == 0 and y[0] < y[-1]  # starboard waterline first


def test_section_equals_the_cli_section_command(tmp_path):
    # the same contour through `driftstrip section --contour` and through solve_section: the same a and b to the
    # digits the CLI writes (the semicircle's values against Ursell 1949 are tests/solver/section/section_bem_test.cpp)
    t = np.linspace(0, np.pi, 41)
    contour = np.column_stack([-np.cos(t), -np.sin(t)])
    f = tmp_path / "semicircle.csv"
    f.write_text("y_m,z_m\n" + "".join("%.17g,%.17g\n" % (y, z) for y, z in contour))
    omegas = [0.8, math.sqrt(9.81), 4.0]
    cli = subprocess.run([EXE, "section", "--contour", str(f), "--omega", ",".join("%.17g" % w for w in omegas), "--rho", "1000",
                          "--panels", "40"], capture_output=True, text=True, check=True)
    r = driftstrip.solve_section(contour, omegas, rho=1000.0, panels=40)
    assert r["dofs"] == ["Sway", "Heave", "Roll"]
    names = ["sway", "heave", "roll"]
    rows = list(csv.DictReader(cli.stdout.splitlines()))
    assert len(rows) == 3 * 9
    for row in rows:
        k = [g10(w) for w in omegas].index(row["omega_rad_s"])
        i, j = names.index(row["mode_i"]), names.index(row["mode_j"])
        assert g10(r["added_mass"][k, i, j]) == row["added_mass"]
        assert g10(r["radiation_damping"][k, i, j]) == row["damping"]


def test_netcdf_round_trip(example, tmp_path):
    import xarray as xr
    _, case, r = example
    ds = driftstrip.to_xarray(r, case)
    path = tmp_path / "sr108.nc"
    driftstrip.to_netcdf(ds, str(path))
    back = xr.open_dataset(path)
    for dim in ["omega", "wave_direction", "radiating_dof", "influenced_dof", "drift_angle", "forward_speed", "frame", "complex"]:
        assert dim in back.dims
    rao = back["RAO"].sel(complex="re") + 1j * back["RAO"].sel(complex="im")
    np.testing.assert_array_equal(rao.values, ds["RAO"].values)
    np.testing.assert_array_equal(back["added_mass"].values, ds["added_mass"].values)
    assert back["added_mass"].sel(radiating_dof="Heave", influenced_dof="Heave").dims == ("drift_angle", "forward_speed", "wave_direction", "omega")


def test_cli_netcdf_is_the_python_dataset(example, tmp_path):
    # `driftstrip solve --netcdf` writes the same Dataset as to_xarray + to_netcdf (its own classic-format writer)
    import xarray as xr
    _, case, r = example
    nc = tmp_path / "cli.nc"
    subprocess.run([EXE, "solve", EXAMPLE, "-o", str(tmp_path / "out"), "--netcdf", str(nc)], check=True, capture_output=True)
    cli = xr.open_dataset(nc)
    ours = driftstrip.labelled.separate_complex_values(driftstrip.to_xarray(r, case))
    assert set(cli.data_vars) == set(ours.data_vars)
    for name in ours.data_vars:
        assert cli[name].dims == ours[name].dims, name
        np.testing.assert_array_equal(cli[name].values.astype(float), ours[name].values.astype(float), err_msg=name)
    assert list(cli.radiating_dof.values) == driftstrip.DOFS


def test_a_case_built_in_code_equals_the_case_file():
    # Case.build with the fields of examples/sr108_drift.toml gives the same results as Case.from_toml
    toml = driftstrip.Case.from_toml(EXAMPLE)
    toml.omega = [0.5, 0.7]
    toml.drift_deg = [5.0]
    code = driftstrip.Case.build(os.path.join(SOURCE, "meshes", "sr108.stl"), draft_m=9.5, lpp_m=175.0, kg_m=9.55,
                                 radius_of_gyration_m=(8.331, 42.0, 42.0), froude=[0.15, 0.275], drift_deg=[5.0],
                                 heading_deg=[180.0, 90.0], omega=[0.5, 0.7], stations=24, panels=60,
                                 damping_model="ikeda", wave_amplitude_m=1.0)
    a, b = driftstrip.solve(toml, threads=1), driftstrip.solve(code, threads=1)
    np.testing.assert_array_equal(a.motion_hull, b.motion_hull)
    with pytest.raises(driftstrip.InputError, match="depends on the roll amplitude"):
        driftstrip.Case.build(os.path.join(SOURCE, "meshes", "sr108.stl"), draft_m=9.5, lpp_m=175.0, kg_m=9.55,
                              radius_of_gyration_m=(8.331, 42.0, 42.0), froude=[0.1], omega=[0.5], damping_model="ikeda")
    with pytest.raises(driftstrip.UnusableInputError, match="unstable"):
        driftstrip.Case.build(os.path.join(SOURCE, "meshes", "sr108.stl"), draft_m=9.5, lpp_m=175.0, kg_m=12.0,
                              radius_of_gyration_m=(8.331, 42.0, 42.0), froude=[0.1], omega=[0.5])


def test_progress_and_a_changed_case():
    case = driftstrip.Case.from_toml(EXAMPLE)
    case.drift_deg = [0.0, -5.0]
    case.heading_deg = [180.0]
    case.omega = [0.5, 0.8]
    calls = []
    r = driftstrip.solve(case, threads=1, progress=lambda done, total: calls.append((done, total)))
    assert calls[-1] == (2 * 2 * 1 * 2, 2 * 2 * 1 * 2)
    assert r.motion_hull.shape == (2, 2, 1, 2, 5)
    with pytest.raises(driftstrip.InputError):
        case.drift_deg = [95.0]
    with pytest.raises(driftstrip.InputError, match="repeated"):
        case.heading_deg = [180.0, 180.0]
    with pytest.raises(driftstrip.InputError):
        case.omega = [0.5, float("nan")]


def test_ctrl_c_stops_a_long_solve():
    # SIGINT during solve: KeyboardInterrupt within a second or two, not at the end of the solve
    import signal
    import time
    code = ("import driftstrip, sys\n"
            "c = driftstrip.Case.from_toml(%r)\n"
            "c.drift_deg = [0.0, 2.0, 4.0, 6.0, 8.0, 10.0]\n"
            "print('ready', flush=True)\n"
            "try:\n"
            "    driftstrip.solve(c, threads=1)\n"
            "except KeyboardInterrupt:\n"
            "    print('interrupted', flush=True)\n"
            "    sys.exit(3)\n" % EXAMPLE)
    p = subprocess.Popen([sys.executable, "-c", code], stdout=subprocess.PIPE, text=True, env=dict(os.environ))
    assert p.stdout.readline().strip() == "ready"
    time.sleep(0.5)
    t = time.time()
    p.send_signal(signal.SIGINT)
    out, _ = p.communicate(timeout=60)
    assert p.returncode == 3, out
    assert "interrupted" in out
    assert time.time() - t < 5


def test_tutorial_example_runs(tmp_path):
    env = dict(os.environ, MPLBACKEND="Agg")
    out = tmp_path / "drift_sweep.png"
    subprocess.run([sys.executable, os.path.join(SOURCE, "examples", "drift_sweep.py"), str(out)], check=True, env=env, cwd=tmp_path)
    assert out.stat().st_size > 10000


def test_mean_forces_and_roll_damping_arrays(example):
    # the mean forces where a method applies (head seas: added resistance; beam seas: the lateral drift force), NaN
    # elsewhere; the roll damping the motions used is the roll_damping.csv's
    out, case, r = example
    h_head, h_beam = list(r.heading_deg).index(180.0), list(r.heading_deg).index(90.0)
    ar, fy = np.asarray(r.added_resistance), np.asarray(r.drift_force_sway)
    assert np.all(np.isfinite(ar[:, :, h_head, :])) and np.all(np.isnan(ar[:, :, h_beam, :]))
    assert np.all(np.isfinite(fy[:, :, h_beam, :])) and np.all(np.isnan(fy[:, :, h_head, :]))
    added = np.asarray(r.roll_damping_added)
    with open(out / "roll_damping.csv", newline="") as f:
        rows = list(csv.DictReader(f))
    index = {(g10(b), g10(h), g10(u), g10(w)): (d, s, k, i) for d, b in enumerate(r.drift_deg) for s, u in enumerate(r.speed_m_s)
             for k, h in enumerate(r.heading_deg) for i, w in enumerate(r.omega)}
    for row in rows[:50]:
        d, s, k, i = index[(row["drift_deg"], row["heading_deg"], row["speed_m_s"], row["omega_rad_s"])]
        assert g10(added[d, s, k, i]) == row["b44_added_n_m_s"]


def test_far_field_mean_forces_at_zero_speed(tmp_path):
    # at zero speed the far field gives the mean force at every heading (docs/theory.md section 9): waves from
    # starboard (beam, bow quartering) push to port, head waves push aft without a lateral part; at speed: NaN
    text = (open(EXAMPLE).read().replace('"../meshes/sr108.stl"', '"%s"' % os.path.join(SOURCE, "meshes", "sr108.stl"))
            .replace("froude = [0.15, 0.275]", "froude = [0.0, 0.15]"))
    p = tmp_path / "zero.toml"
    p.write_text(text)
    r = driftstrip.solve(driftstrip.Case.from_toml(str(p)), threads=2)
    fx, fy = np.asarray(r.far_field_surge), np.asarray(r.far_field_sway)
    h = list(r.heading_deg)
    assert np.all(np.isfinite(fx[:, 0])) and np.all(np.isnan(fx[:, 1]))
    d0 = list(r.drift_deg).index(0.0)
    assert np.all(fy[d0, 0, h.index(90.0), :] > 0)
    assert np.all(fx[d0, 0, h.index(180.0), :] < 0)
    assert np.all(np.abs(fy[d0, 0, h.index(180.0), :]) < 1e-9 * np.abs(fx[d0, 0, h.index(180.0), :]))


def test_the_tau_drift_method(tmp_path):
    # drift_method: the case's first method, or the one given to solve; at beta = 0 both are the ordinary strip method
    text = (open(EXAMPLE).read().replace('"../meshes/sr108.stl"', '"%s"' % os.path.join(SOURCE, "meshes", "sr108.stl"))
            .replace("stations = 24", "stations = 8").replace("panels = 60", "panels = 20")
            .replace("drift_deg = [0.0, 5.0, 10.0]", 'drift_deg = [0.0, 5.0]\ndrift_method = ["tau", "asm"]')
            .replace("count = 48", "count = 4"))
    p = tmp_path / "tau.toml"
    p.write_text(text)
    case = driftstrip.Case.from_toml(str(p))
    t = driftstrip.solve(case, threads=2)
    a = driftstrip.solve(case, threads=2, drift_method="asm")
    assert t.drift_method == "tau" and a.drift_method == "asm"
    mt, ma = np.asarray(t.motion_hull), np.asarray(a.motion_hull)
    d0, d5 = list(t.drift_deg).index(0.0), list(t.drift_deg).index(5.0)
    assert np.array_equal(mt[d0], ma[d0])
    assert np.max(np.abs(mt[d5] - ma[d5])) > 1e-3 * np.max(np.abs(ma[d5]))
    with pytest.raises(driftstrip.InputError, match="drift_method"):
        driftstrip.solve(case, drift_method="strip")
