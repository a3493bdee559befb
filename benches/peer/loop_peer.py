"""NumPy peer of squeal's frequency loop on a 1 Hz grid (what it computes: README.md).

    python loop_peer.py INPUTS.json OUT.json [--processes P]

INPUTS.json is written by `cargo run --release -p squeal-loop --example peer_inputs`: per
case the Hertz stiffness, K and H of each active contact and the wheel's modes at the
contacts. OUT.json gets the crossings of every case and the wall time of the loop (the
inputs' reading excluded).
"""

import argparse
import json
import os
import time

# One BLAS thread per process: the parallelism is over cases, as in the project.
os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")
os.environ.setdefault("OMP_NUM_THREADS", "1")
os.environ.setdefault("MKL_NUM_THREADS", "1")

import numpy as np  # noqa: E402

TANGENTIAL = (0, 1, 3)  # x, y, spin within a contact's [x y z s]
NORMAL = 2


def open_loop(case, w):
    """G(w) at every angular frequency of `w` (rad/s): array (F, 3 nc, 3 nc).

    Y = sum_m h_m(w) psi_m psi_m^T + i w / k_H (normal DOFs), h_m = i w / (w_m^2 - w^2 +
    2 i zeta_m w_m w); B = -Y_nn^-1 Y_nt, E = Y_tt + Y_tn B, G = K E + H B (squeal-loop's
    open_loop.rs, the paper's Eq. 3.1-3.9), rigid rail.
    """
    contacts = case["contacts"]
    nc = len(contacts)
    d = 4 * nc
    omega = np.asarray(case["omega_rad_s"])
    zeta = np.asarray(case["damping_ratio"])
    psi = np.asarray(case["shape"])[:, :d]
    wc = w[:, None]
    h = 1j * wc / (omega**2 - wc**2 + 2j * zeta * omega * wc)  # (F, M)
    products = (psi[:, :, None] * psi[:, None, :]).reshape(len(omega), d * d)
    y = (h @ products).reshape(len(w), d, d)
    for k, c in enumerate(contacts):
        n = 4 * k + NORMAL
        y[:, n, n] += 1j * w / c["hertz_stiffness_n_per_m"]
    t = [4 * (i // 3) + TANGENTIAL[i % 3] for i in range(3 * nc)]
    nn = [4 * k + NORMAL for k in range(nc)]
    y_nn = y[:, nn][:, :, nn]
    y_nt = y[:, nn][:, :, t]
    y_tn = y[:, t][:, :, nn]
    y_tt = y[:, t][:, :, t]
    b = -np.linalg.solve(y_nn, y_nt)
    e = y_tt + y_tn @ b
    kk = np.zeros((3 * nc, 3 * nc))
    hh = np.zeros((3 * nc, nc))
    for k, c in enumerate(contacts):
        kk[3 * k : 3 * k + 3, 3 * k : 3 * k + 3] = c["k"]
        hh[3 * k : 3 * k + 3, k] = c["h"]
    return kk @ e + hh @ b


def crossings(f, lam):
    """Crossings of the real axis beyond +1 between neighbouring grid points.

    Each eigenvalue of a sample is matched to the nearest of the next sample; where the
    imaginary parts of a matched pair have opposite signs, the crossing frequency and Re lam
    are interpolated linearly in Im lam; kept if Re lam > 1. Returns (f, Re lam, sense)
    with sense +1 when Im lam falls through zero.
    """
    a, b = lam[:-1], lam[1:]  # (F-1, n)
    dist = np.abs(a[:, :, None] - b[:, None, :])
    j = np.argmin(dist, axis=2)  # (F-1, n)
    bm = np.take_along_axis(b, j, axis=1)
    change = (a.imag > 0) != (bm.imag > 0)
    out = []
    for k, i in zip(*np.nonzero(change)):
        la, lb = a[k, i], bm[k, i]
        t = la.imag / (la.imag - lb.imag) if la.imag != lb.imag else 0.5
        re = la.real + t * (lb.real - la.real)
        if re > 1.0:
            sense = 1 if lb.imag < la.imag else -1
            out.append((float(f[k] + t * (f[k + 1] - f[k])), float(re), sense))
    return out


def analyse(args):
    case, f_min, f_max = args
    if "error" in case:
        return {"index": case["index"], "error": case["error"]}
    f = np.arange(f_min, f_max + 0.5, 1.0)
    lam = np.linalg.eigvals(open_loop(case, 2.0 * np.pi * f))
    return {"index": case["index"], "crossings": crossings(f, lam)}


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("inputs")
    p.add_argument("out")
    p.add_argument("--processes", type=int, default=2)
    a = p.parse_args()
    with open(a.inputs) as fh:
        doc = json.load(fh)
    work = [(c, doc["f_min_hz"], doc["f_max_hz"]) for c in doc["cases"]]
    start = time.perf_counter()
    if a.processes > 1:
        import multiprocessing

        with multiprocessing.Pool(a.processes) as pool:
            results = pool.map(analyse, work, chunksize=8)
    else:
        results = [analyse(w) for w in work]
    wall = time.perf_counter() - start
    with open(a.out, "w") as fh:
        json.dump(
            {
                "wall_s": wall,
                "processes": a.processes,
                "grid_hz": 1.0,
                "numpy": np.__version__,
                "cases": results,
            },
            fh,
        )


if __name__ == "__main__":
    main()
