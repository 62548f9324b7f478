#!/usr/bin/python3
"""NumPy yardstick for `radbias estimate --method wls --prune --deg raw`.

Usage: estimate_numpy.py --sites SITES.yaml --plots PLOTS.csv

The same job as the C++ estimator's single-pass WLS with pruning, written the
way a competent NumPy programmer would, to time radbias against
(tools/yardstick/compare.sh, docs/performance.md):

* Geodesy, measurement -> ECEF, the Jacobians J_i = R_i d rho/d(r, e, a), the
  plots' position covariances J_i Sigma_i J_i^T, the predicted measurements'
  conversion back to polar, H_k, Q_k and the per-observation information
  H_k^T Q_k H_k are batched over all plots / observations with arrays
  (WGS-84 geodetic -> ECEF by the closed formula, ENU rotation of
  method.md section 1).
* Per (radar, target) a constant-velocity Kalman filter in ECEF (white
  acceleration 0.5 m^2/s^3, first plot with a 400 m/s velocity prior,
  two-point differencing on the second plot, Joseph-form updates), run as a
  tight loop over the plots in file order: each plot of radar i is paired with
  every other radar's track of the same target predicted to the plot's time,
  if that track has >= 3 plots and its last plot is at most one scan period of
  its radar old (method.md section 5); the prediction's ECEF covariance
  replaces J_j Sigma_j J_j^T in Q_k = (J_i Sigma_i J_i^T + P_pred)^-1
  (method.md section 3).
* Normal equations A = sum H^T Q H, b = sum H^T Q Z; the greedy pruning pass
  of method.md section 4 steps a-d in arrival order, Deg = min eig / max eig
  of A' by numpy.linalg.eigvalsh (0 when A' is not positive definite); then
  A x = b solved on the kept set (numpy.linalg.solve).

* The manoeuvre gate of radbias's Synchroniser (on unless --no-gate): from a
  track's third plot on, the plot's whitened innovation against the track's
  prediction; when its squared norm, or that of the mean of the last 4,
  exceeds 16.27 (chi-square(3), 1 - 1e-3), the observations predicted from
  the track since its previous plot are discarded and the track restarts.
  Without it the turns of the three-radar scenarios bias the estimate by up
  to tens of percent against radbias's.

What it does NOT do (so it is a yardstick, not a second estimator): no
cluster jackknife covariance (no standard deviations are printed), no
elevation offset, no --deg scaled, no input validation beyond what
numpy/yaml raise. Observations are pruned in the order of the plots that
made them, radbias's in the order its tracks release them, so the greedy pass
keeps a slightly different set: without --prune the two agree to rounding
(1e-12), with it within about 1 % of each bias.

Prints the estimate as JSON in SI units with radbias's keys.
"""
import argparse
import json

import numpy as np
import yaml

WGS84_A = 6378137.0
WGS84_F = 1.0 / 298.257223563
WGS84_E2 = WGS84_F * (2.0 - WGS84_F)
ACCEL_PSD = 0.5          # m^2/s^3
INIT_SPEED_SIGMA = 400.0  # m/s
MIN_DIFF_DT = 1e-3        # s
MIN_TRACK_PLOTS = 3
GATE_CHI2 = 16.27         # chi-square(3) quantile of 1 - 1e-3
GATE_WINDOW = 4


def geodetic_to_ecef(lat, lon, h):
    sb, cb = np.sin(lat), np.cos(lat)
    n = WGS84_A / np.sqrt(1.0 - WGS84_E2 * sb * sb)
    return np.array([(n + h) * cb * np.cos(lon), (n + h) * cb * np.sin(lon),
                     (n * (1.0 - WGS84_E2) + h) * sb])


def enu_to_ecef_rotation(lat, lon):
    sb, cb, sl, cl = np.sin(lat), np.cos(lat), np.sin(lon), np.cos(lon)
    return np.array([[-sl, -sb * cl, cb * cl],
                     [cl, -sb * sl, cb * sl],
                     [0.0, cb, sb]])


def polar_jacobians(rot, r, e, a):
    """rho(m) (ENU, n x 3) and J = R d rho / d(r, e, a) (n x 3 x 3), batched;
    rot is n x 3 x 3 (each row's site rotation)."""
    ce, se, ca, sa = np.cos(e), np.sin(e), np.cos(a), np.sin(a)
    d = np.empty((r.size, 3, 3))
    d[:, 0, 0], d[:, 1, 0], d[:, 2, 0] = ce * sa, ce * ca, se
    d[:, 0, 1], d[:, 1, 1], d[:, 2, 1] = -r * se * sa, -r * se * ca, r * ce
    d[:, 0, 2], d[:, 1, 2], d[:, 2, 2] = r * ce * ca, -r * ce * sa, 0.0
    rho = d[:, :, 0] * r[:, None]
    return rho, rot @ d


def bias_h(jac, r):
    """J G with G = [[1, r, 0], [0, 0, 0], [0, 0, 1]] (n x 3 x 3)."""
    h = np.empty_like(jac)
    h[:, :, 0] = jac[:, :, 0]
    h[:, :, 1] = jac[:, :, 0] * r[:, None]
    h[:, :, 2] = jac[:, :, 2]
    return h


def deg_of(a):
    lam = np.linalg.eigvalsh(a)
    return lam[0] / lam[-1] if lam[0] > 0.0 else 0.0


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--sites", required=True)
    ap.add_argument("--plots", required=True)
    ap.add_argument("--no-gate", action="store_true",
                    help="no manoeuvre gate on the tracks")
    ap.add_argument("--no-prune", action="store_true",
                    help="skip the pruning pass (for checking against radbias without --prune)")
    args = ap.parse_args()

    with open(args.sites) as f:
        radars = yaml.safe_load(f)["radars"]
    nr = len(radars)
    ids = [int(r["id"]) for r in radars]
    index_of = {rid: k for k, rid in enumerate(ids)}
    lat = np.radians([r["lat_deg"] for r in radars])
    lon = np.radians([r["lon_deg"] for r in radars])
    hgt = np.array([r["height_m"] for r in radars], dtype=float)
    sites = geodetic_to_ecef(lat, lon, hgt).T                      # nr x 3
    rots = np.stack([enu_to_ecef_rotation(b, l) for b, l in zip(lat, lon)])
    sigma2 = np.array([[r["sigma_range_m"] ** 2, r["sigma_elevation_rad"] ** 2,
                        r["sigma_azimuth_rad"] ** 2] for r in radars])
    scan = np.array([r["scan_period_s"] for r in radars], dtype=float)

    data = np.loadtxt(args.plots, delimiter=",", skiprows=1, usecols=range(6), ndmin=2)
    t = data[:, 0]
    ridx = np.array([index_of[int(v)] for v in data[:, 1]])
    tgt = data[:, 2].astype(np.int64)
    r, e, a = data[:, 3], data[:, 4], data[:, 5]

    # Batched: ECEF positions, Jacobians, position covariances of all plots.
    rot = rots[ridx]
    rho, jac = polar_jacobians(rot, r, e, a)
    pos = sites[ridx] + np.einsum("nij,nj->ni", rot, rho)
    cov = (jac * sigma2[ridx][:, None, :]) @ jac.transpose(0, 2, 1)

    # Sequential: the Kalman tracks and the pairing.
    eye3 = np.eye(3)
    tracks = {}   # (radar index, target) -> [count, last_time, x(6), P(6x6)]
    by_target = {}  # target -> list of (radar index, track)
    obs_plot, obs_radar, obs_pred, obs_pcov = [], [], [], []
    gate = not args.no_gate
    dropped = {}
    tl = t.tolist()
    rl = ridx.tolist()
    gl = tgt.tolist()
    f = np.eye(6)
    for n in range(t.size):
        tn, ri, g = tl[n], rl[n], gl[n]
        for rj, tr in by_target.get(g, ()):
            if rj == ri or tr[0] < MIN_TRACK_PLOTS:
                continue
            dt = tn - tr[1]
            if dt < 0.0 or dt > scan[rj]:
                continue
            x, p = tr[2], tr[3]
            f[0:3, 3:6] = dt * eye3
            qq = ACCEL_PSD * dt
            pp = (f @ p @ f.T)[0:3, 0:3] + (qq * dt * dt / 3.0) * eye3
            tr[4].append(len(obs_plot))
            obs_plot.append(n)
            obs_radar.append(rj)
            obs_pred.append(x[0:3] + dt * x[3:6])
            obs_pcov.append(pp)
        key = (ri, g)
        tr = tracks.get(key)
        z, c = pos[n], cov[n]
        if tr is None:
            p = np.zeros((6, 6))
            p[0:3, 0:3] = c
            p[3:6, 3:6] = INIT_SPEED_SIGMA ** 2 * eye3
            tr = [1, tn, np.concatenate([z, np.zeros(3)]), p, [], []]
            tracks[key] = tr
            by_target.setdefault(g, []).append((ri, tr))
            continue
        dt = tn - tr[1]
        if dt < 0.0:
            continue  # out of order
        if gate and tr[0] >= 2:
            # Manoeuvre gate as radbias's Synchroniser: whitened innovation
            # of the plot against the track's prediction, newest and the mean
            # of the last GATE_WINDOW; a trip discards the observations
            # predicted from this track since its last plot and restarts it.
            f[0:3, 3:6] = dt * eye3
            pp = (f @ tr[3] @ f.T)[0:3, 0:3] + (ACCEL_PSD * dt ** 3 / 3.0) * eye3
            low = np.linalg.cholesky(pp + c)
            w = np.linalg.solve(low, z - tr[2][0:3] - dt * tr[2][3:6])
            win = tr[5]
            win.append(w)
            if len(win) > GATE_WINDOW:
                del win[0]
            mean = sum(win)
            if w @ w > GATE_CHI2 or (mean @ mean) / len(win) > GATE_CHI2:
                for o in tr[4]:
                    dropped[o] = True
                tr[4] = []
                tr[5] = []
                p = np.zeros((6, 6))
                p[0:3, 0:3] = c
                p[3:6, 3:6] = INIT_SPEED_SIGMA ** 2 * eye3
                tr[0:4] = [1, tn, np.concatenate([z, np.zeros(3)]), p]
                continue
        tr[4] = []
        if tr[0] == 1 and dt > MIN_DIFF_DT:
            x0, c0 = tr[2][0:3], tr[3][0:3, 0:3]
            p = np.empty((6, 6))
            p[0:3, 0:3] = c
            p[0:3, 3:6] = c / dt
            p[3:6, 0:3] = c / dt
            p[3:6, 3:6] = (c + c0) / (dt * dt)
            tr[2] = np.concatenate([z, (z - x0) / dt])
            tr[3] = p
        else:
            f[0:3, 3:6] = dt * eye3
            qq = ACCEL_PSD * dt
            noise = np.zeros((6, 6))
            noise[0:3, 0:3] = (qq * dt * dt / 3.0) * eye3
            noise[0:3, 3:6] = noise[3:6, 0:3] = (qq * dt / 2.0) * eye3
            noise[3:6, 3:6] = qq * eye3
            x = f @ tr[2]
            p = f @ tr[3] @ f.T + noise
            k = p[:, 0:3] @ np.linalg.inv(p[0:3, 0:3] + c)
            x = x + k @ (z - x[0:3])
            ikh = np.eye(6)
            ikh[:, 0:3] -= k
            p = ikh @ p @ ikh.T + k @ c @ k.T
            tr[2] = x
            tr[3] = 0.5 * (p + p.T)
        tr[0] += 1
        tr[1] = tn

    # Batched: observations Z, H, Q and their information.
    sel = np.ones(len(obs_plot), dtype=bool)
    sel[list(dropped)] = False
    oi = np.array(obs_plot, dtype=np.int64)[sel]
    oj = np.array(obs_radar, dtype=np.int64)[sel]
    pred = np.array(obs_pred).reshape(-1, 3)[sel]
    pcov = np.array(obs_pcov).reshape(-1, 3, 3)[sel]
    m = oi.size
    enu = np.einsum("nji,nj->ni", rots[oj], pred - sites[oj])        # R^T (p - s)
    rj_ = np.linalg.norm(enu, axis=1)
    ej_ = np.arcsin(enu[:, 2] / rj_)
    aj_ = np.mod(np.arctan2(enu[:, 0], enu[:, 1]), 2.0 * np.pi)
    _, jac_j = polar_jacobians(rots[oj], rj_, ej_, aj_)
    ha = bias_h(jac[oi], r[oi])
    hb = bias_h(jac_j, rj_)
    zk = pos[oi] - pred
    qk = np.linalg.inv(cov[oi] + pcov)
    qk = 0.5 * (qk + qk.transpose(0, 2, 1))
    npar = 3 * nr
    hfull = np.zeros((m, 3, npar))
    cols = np.arange(3)
    ia = ridx[oi]
    hfull[np.arange(m)[:, None, None], np.arange(3)[None, :, None],
          (3 * ia)[:, None, None] + cols[None, None, :]] = ha
    hfull[np.arange(m)[:, None, None], np.arange(3)[None, :, None],
          (3 * oj)[:, None, None] + cols[None, None, :]] = -hb
    htq = hfull.transpose(0, 2, 1) @ qk                               # m x p x 3
    info = htq @ hfull                                                 # m x p x p
    score = np.einsum("kpi,ki->kp", htq, zk)                           # m x p

    # Sequential: the greedy pruning pass (method.md section 4, a-d).
    amat = info.sum(axis=0)
    bvec = score.sum(axis=0)
    deg_all = deg_of(amat)
    deg_k = deg_all
    keep = np.ones(m, dtype=bool)
    eigvalsh = np.linalg.eigvalsh
    for k in range(0 if args.no_prune else m):
        a_new = amat - info[k]
        lam = eigvalsh(a_new)
        d_new = lam[0] / lam[-1] if lam[0] > 0.0 else 0.0
        if d_new > deg_k:
            amat, deg_k = a_new, d_new
            bvec = bvec - score[k]
            keep[k] = False
    x = np.linalg.solve(amat, bvec)

    out = {"method": "wls", "deg_kind": "raw", "pruned": not args.no_prune,
           "observations_total": int(m), "observations_used": int(keep.sum()),
           "deg": float(deg_k), "deg_all_observations": float(deg_all),
           "radars": [{"id": ids[i], "range_offset_m": float(x[3 * i]),
                       "range_gain": float(x[3 * i + 1]),
                       "azimuth_offset_rad": float(x[3 * i + 2])} for i in range(nr)]}
    print(json.dumps(out, indent=2))


if __name__ == "__main__":
    main()
