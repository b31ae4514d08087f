# SPDX-License-Identifier: GPL-3.0-or-later
"""A drift-angle sweep of the SR108 from Python: roll in beam seas and head seas against the wave length, one curve
per drift angle, from the bundled case (examples/sr108_drift.toml). Run after scripts/setup.sh (which makes
`import driftstrip` work with Debian's python3):

    python3 examples/drift_sweep.py [out.png]
"""
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

import driftstrip

here = os.path.dirname(os.path.abspath(__file__))
case = driftstrip.Case.from_toml(os.path.join(here, "sr108_drift.toml"))
case.drift_deg = [0.0, 2.5, 5.0, 7.5, 10.0]        # a finer sweep than the case file's
case.speed_m_s = [0.15 * np.sqrt(9.81 * case.lpp_m)]  # Fn 0.15
results = driftstrip.solve(case, progress=None)
ds = driftstrip.to_xarray(results, case)            # labelled: drift_angle, forward_speed, wave_direction, omega, ...

lam_over_l = 2 * np.pi * 9.81 / ds.omega.values ** 2 / case.lpp_m
fig, axes = plt.subplots(1, 2, figsize=(10, 4), sharex=True)
for ax, direction, title in zip(axes, [np.pi / 2, np.pi], ["beam seas", "head seas"]):
    sel = ds.RAO.sel(frame="hull", radiating_dof="Roll", wave_direction=direction, forward_speed=case.speed_m_s[0])
    k = ds.omega.values ** 2 / 9.81
    for beta, style in zip(ds.drift_angle.values, ["-", "--", ":", "-.", "-"]):
        ax.plot(lam_over_l, np.abs(sel.sel(drift_angle=beta).values) / k, style, marker="o", markersize=3, label=f"beta = {beta:g} deg")
    ax.set_title(f"roll, {title}, Fn 0.15 (hull frame)")
    ax.set_xlabel("wave length / Lpp")
    ax.set_ylabel("roll / kA")
    ax.grid(True, alpha=0.3)
axes[0].legend()
fig.tight_layout()
out = sys.argv[1] if len(sys.argv) > 1 else "drift_sweep.png"
fig.savefig(out, dpi=100)
print("wrote", out)
