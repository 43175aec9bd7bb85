#!/usr/bin/python3
"""Builds the small AIST++-like pickles of tests/fixtures/motion/ (run with Debian's
/usr/bin/python3 and python3-numpy; the C++ tests never call Python).

Each fixture is a dict like an AIST++ motion file: smpl_poses (T×72 or T×24×3 axis-angle
radians), smpl_trans (T×3), smpl_scaling (1,), smpl_loss (a numpy float64 scalar). The
values are a deterministic formula, also written to aistpp_expected.json so the tests
compare against numbers, not against themselves.
"""
import json
import os
import pickle

import numpy as np

OUT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "tests", "fixtures", "motion")
T = 6


def motion(dtype):
    t = np.arange(T, dtype=np.float64)[:, None]
    k = np.arange(72, dtype=np.float64)[None, :]
    poses = 0.3 * np.sin(0.7 * t + 0.05 * k) * (1 + (k % 3)) / 3
    trans = np.concatenate([0.1 * t, 1.8 + 0.05 * np.cos(t), -0.2 * t], axis=1)
    return poses.astype(dtype), trans.astype(dtype), np.array([2.0], dtype=dtype)


def main():
    os.makedirs(OUT, exist_ok=True)
    poses, trans, scaling = motion(np.float64)
    cases = [
        ("aistpp_p2.pkl", 2, np.float64, False),
        ("aistpp_p3_f32.pkl", 3, np.float32, False),
        ("aistpp_p4_joints.pkl", 4, np.float64, True),
        ("aistpp_p5.pkl", 5, np.float32, False),  # numpy's _frombuffer with BYTEARRAY8
    ]
    for name, protocol, dtype, joints in cases:
        p, tr, sc = motion(dtype)
        if joints:
            p = p.reshape(T, 24, 3)
        d = {"smpl_loss": np.float64(0.125), "smpl_poses": p, "smpl_scaling": sc, "smpl_trans": tr}
        with open(os.path.join(OUT, name), "wb") as f:
            pickle.dump(d, f, protocol=protocol)
    # A Fortran-ordered array and a big-endian one must read the same.
    d = {"smpl_loss": 0.5, "smpl_poses": np.asfortranarray(poses), "smpl_scaling": scaling,
         "smpl_trans": trans.astype(">f8")}
    with open(os.path.join(OUT, "aistpp_fortran_be.pkl"), "wb") as f:
        pickle.dump(d, f, protocol=4)
    with open(os.path.join(OUT, "aistpp_p5_fortran.pkl"), "wb") as f:
        pickle.dump(d, f, protocol=5)
    with open(os.path.join(OUT, "aistpp_expected.json"), "w") as f:
        json.dump({"frames": T, "poses": poses.tolist(), "positions": (trans / scaling[0]).tolist()}, f)


if __name__ == "__main__":
    main()
