"""Shared helpers of the paper reproduction: reading pamsim CSVs, forward kinematics, trial splitting."""
import csv
import math

import numpy as np

# Table 2 D-H rows (theta offset, d, a, alpha) and the frame convention of pam-kinematics/src/lib.rs:
# theta_DH = offset + JOINT_SIGN * q, p_world = (x0, z0, -y0).
DH = [(-math.pi / 2, 0.0, 0.0, math.pi / 2), (math.pi / 2, 0.0, 0.0, -math.pi / 2),
      (0.0, 0.29, 0.0, math.pi / 2), (math.pi / 2, 0.0, 0.27, 0.0)]
JOINT_SIGN = -1.0
LIMITS_DEG = [(-5.0, 45.0), (-10.0, 100.0), (-10.0, 20.0), (0.0, 100.0)]   # Table 1
TABLE9_DEG = [11.0, 33.0, 17.5, 79.0]


def forward_kinematics(q):
    """Tip in the world frame (m) for joint angles q (rad), q of shape (4,) or (n, 4); returns (n, 3)."""
    q = np.atleast_2d(np.asarray(q, dtype=float))
    n = q.shape[0]
    t = np.tile(np.eye(4), (n, 1, 1))
    for i, (off, d, a, alpha) in enumerate(DH):
        th = off + JOINT_SIGN * q[:, i]
        ct, st = np.cos(th), np.sin(th)
        ca, sa = math.cos(alpha), math.sin(alpha)
        m = np.zeros((n, 4, 4))
        m[:, 0, 0], m[:, 0, 1], m[:, 0, 2], m[:, 0, 3] = ct, -st * ca, st * sa, a * ct
        m[:, 1, 0], m[:, 1, 1], m[:, 1, 2], m[:, 1, 3] = st, ct * ca, -ct * sa, a * st
        m[:, 2, 1], m[:, 2, 2], m[:, 2, 3] = sa, ca, d
        m[:, 3, 3] = 1.0
        t = t @ m
    p0 = t[:, :3, 3]
    return np.stack([p0[:, 0], p0[:, 2], -p0[:, 1]], axis=1)


class Results:
    """A pamsim results CSV: columns by name, as numpy arrays."""

    def __init__(self, path):
        self.path = str(path)
        with open(path, newline="") as f:
            self.names = next(csv.reader(f))
        data = np.loadtxt(path, delimiter=",", skiprows=1, ndmin=2)
        self.columns = {name: data[:, i] for i, name in enumerate(self.names)}

    def __getitem__(self, name):
        return self.columns[name]

    def __contains__(self, name):
        return name in self.columns

    @property
    def time(self):
        return self.columns["time"]

    def trial_rmse_deg(self, axis):
        """RMSE (deg) of every finished trial, from the controller's rmse[axis] output (held in the next trial)."""
        trial = self["controller.trial"].astype(int)
        rmse = self[f"controller.rmse[{axis}]"]
        out = []
        for k in range(1, trial.max()):
            rows = np.nonzero(trial == k + 1)[0]
            out.append(math.degrees(rmse[rows[-1]]))
        return np.array(out)

    def trial_rows(self, k):
        """Row indices recorded during trial k (1-based), without the initial row 0."""
        trial = self["controller.trial"].astype(int)
        rows = np.nonzero(trial == k)[0]
        return rows[rows > 0]


def first_row(path):
    with open(path, newline="") as f:
        reader = csv.reader(f)
        names = next(reader)
        values = [float(v) for v in next(reader)]
    return dict(zip(names, values))


def last_row(path):
    with open(path, newline="") as f:
        reader = csv.reader(f)
        names = next(reader)
        last = None
        for last in reader:
            pass
    return dict(zip(names, [float(v) for v in last]))


def trial_stats(res, trials=None):
    """Per axis 1-4: (initial RMSE, smallest RMSE, its trial from 1, every trial's RMSE) in degrees,
    over the first `trials` ILC trials (all when None)."""
    out = {}
    for axis in range(1, 5):
        rm = np.asarray(res.trial_rmse_deg(axis))[:trials]
        i = int(np.argmin(rm))
        out[axis] = (rm[0], rm[i], i + 1, rm)
    return out


def tip_rmse_m(res):
    """Cartesian end-point RMSE (m) per finished trial: plant.tip against FK(controller.reference)."""
    q_ref = np.stack([res[f"controller.reference[{i}].angle"] for i in range(1, 5)], axis=1)
    p_ref = forward_kinematics(q_ref)
    p = np.stack([res[f"plant.tip.{c}"] for c in "xyz"], axis=1)
    d2 = np.sum((p - p_ref) ** 2, axis=1)
    return np.array([math.sqrt(np.mean(d2[res.trial_rows(k)]))
                     for k in range(1, int(res["controller.trial"].max()))])
