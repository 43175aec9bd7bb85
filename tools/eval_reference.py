#!/usr/bin/python3
"""Independent numpy/scipy reference of the eval module's metrics, and its test fixtures.

Written from the public definitions (Gopalakrishnan et al.'s NPSS, DanceNet3D's PFD/VFD/PVar/BC,
the AIST++ API / FACT beat alignment, Bailando's beat alignment, features and FID, EDGE's PFC)
with the numpy/scipy building blocks those codes use (np.fft.fft, scipy.signal.argrelextrema,
scipy.ndimage.gaussian_filter1d, scipy.linalg.sqrtm, np.cov), so that the C++ in src/eval/ is
checked against a second implementation that does not share its structure.

Usage (Debian's /usr/bin/python3 with python3-numpy and python3-scipy):
  tools/eval_reference.py generate OUT_DIR   # writes OUT_DIR/motions.json and OUT_DIR/expected.json
  tools/eval_reference.py score MOTIONS.json # prints the expected values for a motions file
The committed fixtures are tests/fixtures/eval/{motions,expected}.json (made with `generate`).
"""
import json
import os
import sys

import numpy as np
from scipy import linalg
from scipy.ndimage import gaussian_filter1d
from scipy.signal import argrelextrema

SMPL_PARENTS = [-1, 0, 0, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 9, 9, 12, 13, 14, 16, 17, 18, 19, 20, 21]
NAMES = ["root", "lhip", "rhip", "belly", "lknee", "rknee", "spine", "lankle", "rankle", "chest",
         "ltoes", "rtoes", "neck", "linshoulder", "rinshoulder", "head", "lshoulder", "rshoulder",
         "lelbow", "relbow", "lwrist", "rwrist", "lhand", "rhand"]


# ---------------------------------------------------------------------------- NPSS
def npss(gen, gt, real_part=False):
    """Power-weighted mean EMD of normalised power spectra; gen/gt: lists of T×D arrays."""
    emds, weights = [], []
    for p, g in zip(gen, gt):
        fp, fg = np.fft.fft(p, axis=0), np.fft.fft(g, axis=0)
        if real_part:
            pp, pg = np.real(fp) ** 2, np.real(fg) ** 2
        else:
            pp, pg = np.abs(fp) ** 2, np.abs(fg) ** 2
        tp, tg = pp.sum(axis=0), pg.sum(axis=0)
        cp = np.cumsum(np.divide(pp, tp, out=np.zeros_like(pp), where=tp != 0), axis=0)
        cg = np.cumsum(np.divide(pg, tg, out=np.zeros_like(pg), where=tg != 0), axis=0)
        emds.append(np.abs(cp - cg).sum(axis=0))
        weights.append(tg)
    return float(np.average(np.concatenate(emds), weights=np.concatenate(weights)))


# ---------------------------------------------------------------------------- Fréchet
def frechet(a, b):
    """Fréchet distance of Gaussian fits of the rows of a and b, Bailando/FID style (sqrtm of the product)."""
    mu1, mu2 = a.mean(axis=0), b.mean(axis=0)
    s1, s2 = np.atleast_2d(np.cov(a, rowvar=False)), np.atleast_2d(np.cov(b, rowvar=False))
    covmean = linalg.sqrtm(s1.dot(s2))
    if not np.isfinite(covmean).all():
        # Singular product: the trace of the principal square root is Σ sqrt(eigenvalues).
        tr = np.sqrt(np.clip(np.real(np.linalg.eigvals(s1.dot(s2))), 0, None)).sum()
    else:
        tr = np.trace(np.real(covmean))
    d = mu1 - mu2
    return float(d.dot(d) + np.trace(s1) + np.trace(s2) - 2 * tr)


def pfd(gen, gt):
    return frechet(np.concatenate([m["pos"].reshape(len(m["pos"]), -1) for m in gen]),
                   np.concatenate([m["pos"].reshape(len(m["pos"]), -1) for m in gt]))


def velocities(m):
    return (np.diff(m["pos"], axis=0) * m["fps"]).reshape(len(m["pos"]) - 1, -1)


def vfd(gen, gt):
    return frechet(np.concatenate([velocities(m) for m in gen]), np.concatenate([velocities(m) for m in gt]))


def pvar(dances):
    t = min(len(m["pos"]) for m in dances)
    x = np.stack([m["pos"][:t] for m in dances])  # K×T×J×3
    return float(((x - x.mean(axis=0)) ** 2).sum(axis=-1).mean())


# ---------------------------------------------------------------------------- beats
def envelope(pos):
    e = np.zeros(len(pos))
    e[1:] = np.linalg.norm(pos[1:] - pos[:-1], axis=2).sum(axis=1)
    return e


def bc(m, sigma=3.0):
    t = len(m["pos"])
    music = np.array([b * m["fps"] for b in m["beats"] if 0 <= b * m["fps"] <= t - 1])
    kin = argrelextrema(envelope(m["pos"]), np.less, order=1)[0]
    if len(kin) == 0:
        return 0.0
    return float(np.mean([np.exp(-np.min((kin - b) ** 2) / (2 * sigma ** 2)) for b in music]))


def ba_fact(m, sigma=3.0):
    t = len(m["pos"])
    order = max(1, int(round(10 * m["fps"] / 60)))
    kin = argrelextrema(envelope(m["pos"]), np.less, axis=0, order=order)[0]
    music = np.array([f for f in np.round(np.array(m["beats"]) * m["fps"]) if 0 <= f <= t - 1])
    if len(kin) == 0:
        return 0.0
    return float(np.mean([np.exp(-np.min((music - k) ** 2) / (2 * sigma ** 2)) for k in kin]))


def ba_bailando(m, sigma=3.0):
    pos = m["pos"]
    vel = np.mean(np.sqrt(np.sum((pos[1:] - pos[:-1]) ** 2, axis=2)), axis=1)
    vel = gaussian_filter1d(vel, 5)
    kin = argrelextrema(vel, np.less)[0]
    music = np.array([f for f in np.round(np.array(m["beats"]) * m["fps"]) if 0 <= f <= len(vel) - 1])
    if len(kin) == 0:
        return 0.0
    return float(np.mean([np.exp(-np.min((kin - b) ** 2) / (2 * sigma ** 2)) for b in music]))


# ---------------------------------------------------------------------------- features
def prepare(pos, max_frames=1200):
    pos = pos[:max_frames].copy()
    return pos - pos[:1, :1, :]


def kinetic(pos, h=1.0 / 30, w=2, slip=False):
    """72 features: per joint [horizontal KE, vertical KE, energy expenditure]."""
    t = len(pos)
    hor, ver, en = np.zeros(pos.shape[1]), np.zeros(pos.shape[1]), np.zeros(pos.shape[1])
    for i in range(1, t):
        ks = [i + o for o in range(-w, w + 1) if i + o - 1 >= 0 and i + o < t]
        v = sum(pos[k] - pos[k - 1] for k in ks) / (len(ks) * h)  # J×3
        hor += v[:, 0] ** 2 + v[:, 2] ** 2
        ver += v[:, 1] ** 2
        ka = [k for k in ks if k + 1 < t]
        acc = np.zeros_like(pos[0])
        for k in ka:
            v2 = (pos[k + 1] - pos[k]) / h
            v1 = pos[k] - pos[k - 1] / h if slip else (pos[k] - pos[k - 1]) / h
            acc += (v2 - v1) / h
        en += np.linalg.norm(acc / len(ka), axis=1)
    return np.stack([hor, ver, en], axis=1).reshape(-1) / (t - 1)


HL = np.linalg.norm(np.array([1.99113488e-01, 2.36807942e-01, -1.80702247e-02]) -
                    np.array([4.54445392e-01, 2.21158922e-01, -4.10167128e-02]))
SW = np.linalg.norm(np.array([1.99113488e-01, 2.36807942e-01, -1.80702247e-02]) -
                    np.array([-1.91692337e-01, 2.36928746e-01, -1.23055102e-02]))
HW = np.linalg.norm(np.array([5.64076714e-02, -3.23069185e-01, 1.09197125e-02]) -
                    np.array([-6.24834076e-02, -3.31302464e-01, 1.50412619e-02]))

# (kind, j1, j2, j3, j4, threshold or angle range), manual.py's order.
RELATIONS = [
    ("nmove", "neck", "rhip", "lhip", "rwrist", 1.8 * HL), ("nmove", "neck", "lhip", "rhip", "lwrist", 1.8 * HL),
    ("nplane", "chest", "neck", "neck", "rwrist", 0.2 * HL), ("nplane", "chest", "neck", "neck", "lwrist", 0.2 * HL),
    ("move", "belly", "chest", "chest", "rwrist", 1.8 * HL), ("move", "belly", "chest", "chest", "lwrist", 1.8 * HL),
    ("angle", "relbow", "rshoulder", "relbow", "rwrist", (0, 110)),
    ("angle", "lelbow", "lshoulder", "lelbow", "lwrist", (0, 110)),
    ("nplane", "lshoulder", "rshoulder", "lwrist", "rwrist", 2.5 * SW),
    ("move", "lwrist", "rwrist", "rwrist", "lwrist", 1.4 * HL),
    ("move", "rwrist", "root", "lwrist", "root", 1.4 * HL), ("move", "lwrist", "root", "rwrist", "root", 1.4 * HL),
    ("fast", "rwrist", None, None, None, 2.5 * HL), ("fast", "lwrist", None, None, None, 2.5 * HL),
    ("plane", "root", "lhip", "ltoes", "rankle", 0.38 * HL), ("plane", "root", "rhip", "rtoes", "lankle", 0.38 * HL),
    ("nplane", "zero", "y_unit", "y_min", "rankle", 1.2 * HL), ("nplane", "zero", "y_unit", "y_min", "lankle", 1.2 * HL),
    ("nplane", "lhip", "rhip", "lankle", "rankle", 2.1 * HW),
    ("angle", "rknee", "rhip", "rknee", "rankle", (0, 110)), ("angle", "lknee", "lhip", "lknee", "lankle", (0, 110)),
    ("fast", "rankle", None, None, None, 2.5 * HL), ("fast", "lankle", None, None, None, 2.5 * HL),
    ("angle", "neck", "root", "rshoulder", "relbow", (25, 180)), ("angle", "neck", "root", "lshoulder", "lelbow", (25, 180)),
    ("angle", "neck", "root", "rhip", "rknee", (50, 180)), ("angle", "neck", "root", "lhip", "lknee", (50, 180)),
    ("plane", "rankle", "neck", "lankle", "root", 0.5 * HL), ("angle", "neck", "root", "zero", "y_unit", (70, 110)),
    ("nplane", "zero", "minus_y_unit", "y_min", "rwrist", -1.2 * HL),
    ("nplane", "zero", "minus_y_unit", "y_min", "lwrist", -1.2 * HL),
    ("fast", "root", None, None, None, 2.3 * HL),
]


def geometric(pos):
    """32 relational booleans averaged over frames 1..T-1."""
    def at(frame, name):
        special = {"zero": [0, 0, 0], "y_unit": [0, 1, 0], "minus_y_unit": [0, -1, 0]}
        if name in special:
            return np.array(special[name], dtype=float)
        if name == "y_min":
            return np.array([0, pos[frame][:, 1].min(), 0])
        return pos[frame][NAMES.index(name)]

    rate = 120.0
    out = []
    with np.errstate(invalid="ignore", divide="ignore"):
        for t in range(1, len(pos)):
            row = []
            for kind, a, b, c, d, thr in RELATIONS:
                if kind == "fast":
                    row.append(np.linalg.norm(at(t, a) - at(t - 1, a)) * rate > thr)
                    continue
                A, B, C, D = at(t, a), at(t, b), at(t, c), at(t, d)
                if kind == "move":
                    vel = (C - A) - (at(t - 1, c) - at(t - 1, a))
                    direction = B - A
                    row.append(np.dot(vel, direction) / np.linalg.norm(direction) * rate > thr)
                elif kind == "nmove":
                    vel = (D - A) - (at(t - 1, d) - at(t - 1, a))
                    direction = np.cross(C - A, B - A)
                    row.append(np.dot(vel, direction) / np.linalg.norm(direction) * rate > thr)
                elif kind == "plane":
                    n = np.cross(C - A, B - A)
                    row.append(np.dot(n, D - A) / np.linalg.norm(n) > thr)
                elif kind == "nplane":
                    n = B - A
                    row.append(np.dot(n, D - C) / np.linalg.norm(n) > thr)
                else:
                    u, v = B - A, D - C
                    ang = np.degrees(np.arccos(np.dot(u, v) / (np.linalg.norm(u) * np.linalg.norm(v))))
                    row.append(thr[0] < ang < thr[1])
            out.append(row)
    return np.array(out, dtype=float).mean(axis=0)


def feature_scores(gen, gt):
    mean, std = gt.mean(axis=0), gt.std(axis=0)
    gt_n, gen_n = (gt - mean) / (std + 1e-10), (gen - mean) / (std + 1e-10)

    def div(x):
        n = len(x)
        return float(sum(np.linalg.norm(x[i] - x[j]) for i in range(n) for j in range(i + 1, n)) / (n * (n - 1) / 2))

    return {"fid": frechet(gen_n, gt_n), "div": div(gen_n), "div_gt": div(gt_n)}


# ---------------------------------------------------------------------------- PFC
def pfc_score(m):
    pos, dt = m["pos"], 1.0 / m["fps"]
    root_v = (pos[1:, 0] - pos[:-1, 0]) / dt
    root_a = (root_v[1:] - root_v[:-1]) / dt
    root_a[:, 1] = np.maximum(root_a[:, 1], 0)
    root_a = np.linalg.norm(root_a, axis=-1)
    if root_a.max() == 0:
        return 0.0
    root_a = root_a / root_a.max()
    feet = pos[:, [7, 10, 8, 11]][:, :, [0, 2]]
    fv = np.linalg.norm(feet[2:] - feet[1:-1], axis=-1)
    left, right = np.minimum(fv[:, 0], fv[:, 1]), np.minimum(fv[:, 2], fv[:, 3])
    return float((left * right * root_a).mean())


# ---------------------------------------------------------------------------- scoring a file
def load(path):
    with open(path) as f:
        data = json.load(f)
    sets = {}
    for key in ("generated", "ground_truth"):
        sets[key] = [{"name": d["name"], "fps": float(d["fps"]),
                      "pos": np.array(d["positions"], dtype=float).reshape(len(d["positions"]), -1, 3),
                      "par": np.array(d["parameters"], dtype=float), "beats": list(d["beats"])} for d in data[key]]
    return sets


def row(gen, gt, ba_variant="fact"):
    pairs = [(p["par"][:min(len(p["par"]), len(g["par"]))], g["par"][:min(len(p["par"]), len(g["par"]))])
             for p, g in zip(gen, gt)]
    kin = feature_scores(np.stack([kinetic(prepare(m["pos"])) for m in gen]),
                         np.stack([kinetic(prepare(m["pos"])) for m in gt]))
    geo = feature_scores(np.stack([geometric(prepare(m["pos"])) for m in gen]),
                         np.stack([geometric(prepare(m["pos"])) for m in gt]))
    ba = ba_fact if ba_variant == "fact" else ba_bailando
    return {"NPSS": npss([a for a, _ in pairs], [b for _, b in pairs]), "PFD": pfd(gen, gt), "VFD": vfd(gen, gt),
            "PVar": pvar(gen), "BC": float(np.mean([bc(m) for m in gen])), "BA": float(np.mean([ba(m) for m in gen])),
            "FID_k": kin["fid"], "FID_g": geo["fid"], "Div_k": kin["div"], "Div_g": geo["div"],
            "PFC": 10000 * float(np.mean([pfc_score(m) for m in gen]))}


def score(path):
    sets = load(path)
    gen, gt = sets["generated"], sets["ground_truth"]
    per_dance = {}
    for key, m in [("generated", m) for m in gen] + [("ground_truth", m) for m in gt]:
        p = prepare(m["pos"])
        per_dance[key + "/" + m["name"]] = {
            "BC": bc(m), "BA_fact": ba_fact(m), "BA_bailando": ba_bailando(m), "PFC_score": pfc_score(m),
            "kinetic": kinetic(p).tolist(), "kinetic_slip": kinetic(p, slip=True).tolist(),
            "geometric": geometric(p).tolist()}
    pairs = [(p["par"], g["par"]) for p, g in zip(gen, gt)]
    n = [min(len(a), len(b)) for a, b in pairs]
    return {
        "per_dance": per_dance,
        "npss_power": npss([a[:k] for (a, _), k in zip(pairs, n)], [b[:k] for (_, b), k in zip(pairs, n)]),
        "npss_real_part": npss([a[:k] for (a, _), k in zip(pairs, n)], [b[:k] for (_, b), k in zip(pairs, n)], True),
        "table": {"generated": row(gen, gt), "ground_truth": row(gt, gt)},
        "table_bailando_ba": row(gen, gt, "bailando")["BA"],
    }


# ---------------------------------------------------------------------------- fixtures
def rest_positions():
    here = os.path.dirname(os.path.abspath(__file__))
    with open(os.path.join(here, "..", "data", "smpl_skeleton.json")) as f:
        sk = json.load(f)
    off = np.array(sk["offsets"], dtype=float)
    pos = np.zeros_like(off)
    for j, p in enumerate(sk["parents"]):
        pos[j] = off[j] if p < 0 else pos[p] + off[j]
    return pos


def make_dance(rng, name, frames, fps, period, phase):
    """A dance whose joint speed dips every `period` frames (near the music beats)."""
    rest = rest_positions()
    rest = rest - [0, rest[:, 1].min(), 0]  # feet on the floor
    t = np.arange(frames, dtype=float)
    # Time warp u(t): speed 1 − 0.8 cos(2π(t − phase)/period), minimal at t = phase + k·period.
    u = t - 0.8 * period / (2 * np.pi) * np.sin(2 * np.pi * (t - phase) / period)
    depth = np.array([0 if p < 0 else 1 for p in SMPL_PARENTS], dtype=float)
    for j, p in enumerate(SMPL_PARENTS):
        if p >= 0:
            depth[j] = depth[p] + 1
    amp = 0.03 * depth[None, :, None] * rng.uniform(0.5, 1.5, (1, 24, 3))
    freq = rng.uniform(0.5, 2.0, (1, 24, 3)) / period
    ph = rng.uniform(0, 2 * np.pi, (1, 24, 3))
    pos = rest[None] + amp * np.sin(2 * np.pi * freq * u[:, None, None] + ph)
    root = np.stack([0.3 * np.sin(2 * np.pi * u / (4 * period)), 0.04 * np.cos(2 * np.pi * u / period),
                     0.2 * np.sin(2 * np.pi * u / (6 * period) + phase)], axis=1)
    pos = pos + root[:, None, :] + rng.normal(0, 0.002, pos.shape)
    par = (np.sin(2 * np.pi * rng.uniform(0.2, 3, 14) * u[:, None] / period + rng.uniform(0, 6, 14))
           * rng.uniform(0.1, 1, 14) + rng.uniform(-1, 1, 14))
    beats = [round((phase + k * period + rng.normal(0, 0.7)) / fps, 4) for k in range(int(frames / period) + 2)]
    return {"name": name, "fps": fps, "positions": np.round(pos.reshape(frames, -1), 3).tolist(),
            "parameters": np.round(par, 4).tolist(), "beats": [b for b in beats if b >= 0]}


def generate(out_dir):
    rng = np.random.default_rng(20260613)
    fps = 30.0
    gt = [make_dance(rng, f"song{i}", int(rng.integers(84, 97)), fps, 15.0, float(rng.uniform(0, 5))) for i in range(5)]
    gen = []
    for i, g in enumerate(gt):
        frames = len(g["positions"]) - int(rng.integers(0, 4))
        gen.append(make_dance(rng, f"song{i}", frames, fps, 15.0 + rng.uniform(-2, 2), float(rng.uniform(0, 8))))
        gen[-1]["beats"] = g["beats"]  # same song, same music beats
    os.makedirs(out_dir, exist_ok=True)
    motions = os.path.join(out_dir, "motions.json")
    with open(motions, "w") as f:
        json.dump({"comment": "made by tools/eval_reference.py generate; positions T x 72 (24 SMPL joints, m), "
                              "parameters T x 14 (2 joints x 7), beats in s",
                   "generated": gen, "ground_truth": gt}, f, separators=(",", ":"))
    with open(os.path.join(out_dir, "expected.json"), "w") as f:
        json.dump(score(motions), f, indent=1)


if __name__ == "__main__":
    if len(sys.argv) == 3 and sys.argv[1] == "generate":
        generate(sys.argv[2])
    elif len(sys.argv) == 3 and sys.argv[1] == "score":
        json.dump(score(sys.argv[2]), sys.stdout, indent=1)
    else:
        sys.exit(__doc__)
