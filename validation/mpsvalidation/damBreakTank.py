"""Koshizuka & Oka's dam break (tutorials/*/damBreak): geometry and what is
measured in it, for both solvers.

Column a = 0.146 m wide, 2a high, tank 4a.  The surge front is scaled the
way Martin & Moyce (1952) did, Z = x/a against T = t sqrt(2g/a); the wall
pressure as p/(rho g H) against t sqrt(g/H) with H = 2a the column height.

    t, T, Z, l0 = mps_front(case)    # rightmost fluid particle near the floor
    t, T, Z = vof_front(case)        # floor probes (floorAlpha), alpha > 0.5
    point, t, p = wall_pressure(case)  # the lowest far-wall probe
    mean, worst = front_errors(T, Z)   # % against Martin & Moyce
"""

import os

import numpy as np

from mpsvalidation import foamio, metrics, reference

A = 0.146  # m, initial water column width (height 2a)
G = 9.81   # m/s^2
H = 2*A    # 0.292 m column height: pressure scale
T_RANGE = (0.4, 3.1)  # front still clear of the far wall (Z = 4 at x = 0.584)
MA_WIDTH = 1e-3       # s, moving-average width for the filtered peak


def density(case, solver):
    """The water density of a case: mpsProperties density (MPS), the first
    rho of transportProperties (VOF: phases (water air))."""
    if solver == "mpsFoam":
        path, key = os.path.join(case, "constant", "mpsProperties"), "density"
    else:
        path, key = (os.path.join(case, "constant", "transportProperties"),
                     "rho")
    return float(foamio.read_entry(path, key, 1000.0))


def mps_front(case):
    """(t, T, Z, l0) of the MPS surge front at every written time: the
    rightmost fluid particle with y < 2 l0, plus l0/2."""
    props = os.path.join(case, "constant", "mpsProperties")
    l0 = float(foamio.read_entry(props, "particleSpacing"))
    cloud = foamio.cloud_name(case)
    ts, xs = [], []
    for name in foamio.list_times(case, cloud):
        c = foamio.read_cloud(case, name, cloud, fields=("kind",))
        x, y = c["positions"][:, 0], c["positions"][:, 1]
        sel = (c["kind"] == 0) & (y < 2*l0)
        ts.append(float(name))
        xs.append(x[sel].max() + 0.5*l0 if sel.any() else np.nan)
    t = np.array(ts)
    return t, t*np.sqrt(2*G/A), np.array(xs)/A, l0


def vof_front(case, threshold=0.5):
    """(t, T, Z) of the VOF surge front: the last probe of
    postProcessing/floorAlpha (alpha.water along the floor) with alpha >
    threshold."""
    path = os.path.join(case, "postProcessing", "floorAlpha", "0",
                        "alpha.water")
    loc, t, alpha = foamio.read_probes(path)
    x = metrics.front_position(loc[:, 0], alpha, threshold)
    return t, t*np.sqrt(2*G/A), x/A


def wall_pressure(case):
    """(probe point, t, p) of the lowest far-wall probe."""
    path = os.path.join(case, "postProcessing", "wallPressure", "0", "p")
    pts, t, v = foamio.read_probes(path)
    i = int(np.argmin(pts[:, 1]))
    return pts[i], t, v[:, i]


def front_errors(T, Z, data_dir=reference.DATA_DIR, t_range=T_RANGE):
    """Signed mean and worst relative error (%) of Z against Martin &
    Moyce over t_range."""
    Td, Zd = reference.martin_moyce(data_dir)
    return metrics.front_errors(T, Z, Td, Zd, t_range)


def front_mean_abs(T, Z, data_dir=reference.DATA_DIR, t_range=T_RANGE):
    """Mean |relative error| (%) of Z against Martin & Moyce."""
    Td, Zd = reference.martin_moyce(data_dir)
    return 100*np.abs(metrics.relative_errors(T, Z, Td, Zd, t_range)).mean()
