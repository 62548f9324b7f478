#!/usr/bin/python3
"""NumPy yardstick for `radbias estimate --method wls --prune --deg raw`.

Usage: estimate_numpy.py --sites SITES.yaml --plots PLOTS.csv [--phases]

The same job as the C++ estimator's single-pass WLS with pruning, written the
way a competent NumPy programmer would, to time radbias against
(tools/yardstick/compare.sh, docs/performance.md). Whole-array operations
wherever the method allows them; Python loops only where each step needs
the one before:

* Geodesy, measurement -> ECEF, the Jacobians J_i = R_i d rho/d(r, e, a), the
  plots' position covariances J_i Sigma_i J_i^T, the predicted measurements'
  conversion back to polar, H_k, Q_k and the per-observation information
  H_k^T Q_k H_k are batched over all plots / observations with arrays
  (WGS-84 geodetic -> ECEF by the closed formula, ENU rotation of
  method.md section 1).
* Per (radar, target) a constant-velocity Kalman filter in ECEF (white
  acceleration 0.5 m^2/s^3, first plot with a 400 m/s velocity prior,
  two-point differencing on the second plot, Joseph-form updates), batched
  over the tracks: one loop step per plot *rank* within its track (a few
  hundred steps, each on all the tracks at once), not per plot. Each plot of
  radar i is paired with every other radar's track of the same target as it
  stood before that plot in file order (found for all plots at once by a
  sorted search), predicted to the plot's time, if that track has >= 3
  plots and its last plot is at most one scan period of its radar old
  (method.md section 5); the prediction's ECEF covariance replaces
  J_j Sigma_j J_j^T in Q_k = (J_i Sigma_i J_i^T + P_pred)^-1 (method.md
  section 3).
* The manoeuvre gate of radbias's Synchroniser (on unless --no-gate): from a
  track's third plot on, the plot's whitened innovation against the track's
  prediction; when its squared norm, or that of the mean of the last 4,
  exceeds 16.27 (chi-square(3), 1 - 1e-3), the observations predicted from
  the track since its previous plot are discarded and the track restarts.
  Without it the turns of the three-radar scenarios bias the estimate by up
  to tens of percent against radbias's.
* Normal equations A = sum H^T Q H, b = sum H^T Q Z; the greedy pruning pass
  of method.md section 4 steps a-d in arrival order, Deg = min eig / max eig
  of A' by numpy.linalg.eigvalsh (0 when A' is not positive definite); then
  A x = b solved on the kept set (numpy.linalg.solve). The pass is a loop
  over the observations: each decision depends on every one before it.

What it does NOT do (so it is a yardstick, not a second estimator): no
cluster jackknife covariance (no standard deviations are printed), no
elevation offset, no --deg scaled, no input validation beyond what
numpy/yaml raise. Observations are pruned in the order of the plots that
made them, radbias's in the order its tracks release them, so the greedy pass
keeps a slightly different set: without --prune the two agree to rounding
(1e-12), with it within about 1 % of each bias.

Prints the estimate as JSON in SI units with radbias's keys; with --phases,
the CPU and wall time of each phase on stderr (`phase NAME CPU_S WALL_S`),
the interpreter's own start-up and the imports first.
"""
import time

# CPU and wall time at the first line of the script: the interpreter's start
# (its CPU so far; its wall start is not known here, compare.sh has it).
_T_CPU0 = time.process_time()
_T_WALL0 = time.perf_counter()

import argparse  # noqa: E402
import json  # noqa: E402
import sys  # noqa: E402

import numpy as np  # noqa: E402
import yaml  # noqa: E402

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


class Phases:
    """CPU and wall seconds of each phase, printed on stderr with --phases."""

    def __init__(self, enabled):
        self.enabled = enabled
        self.cpu = time.process_time()
        self.wall = time.perf_counter()
        if enabled:
            print(f"phase interpreter {_T_CPU0:.6f} nan", file=sys.stderr)
            print(f"phase imports {self.cpu - _T_CPU0:.6f} {self.wall - _T_WALL0:.6f}",
                  file=sys.stderr)

    def mark(self, name):
        cpu, wall = time.process_time(), time.perf_counter()
        if self.enabled:
            print(f"phase {name} {cpu - self.cpu:.6f} {wall - self.wall:.6f}", file=sys.stderr)
        self.cpu, self.wall = cpu, wall


def start_state(z, c):
    """A track's state after its first plot (n x 6, n x 6 x 6)."""
    x = np.zeros((z.shape[0], 6))
    x[:, 0:3] = z
    p = np.zeros((z.shape[0], 6, 6))
    p[:, 0:3, 0:3] = c
    p[:, 3:6, 3:6] = INIT_SPEED_SIGMA ** 2 * np.eye(3)
    return x, p


def predicted_position_covariance(p, dt):
    """(F P F^T)[0:3, 0:3] + q dt^3 / 3 I for F = [[I, dt I], [0, I]] (n x 3 x 3)."""
    d = dt[:, None, None]
    pp = p[:, 0:3, 0:3] + d * (p[:, 0:3, 3:6] + p[:, 3:6, 0:3]) + d * d * p[:, 3:6, 3:6]
    return pp + (ACCEL_PSD * dt ** 3 / 3.0)[:, None, None] * np.eye(3)


def track_plots(ridx, tgt, t, pos, cov, gate):
    """The Kalman tracks over all plots, batched over the tracks.

    Returns per plot (file order) the state of its track after it (x, P, the
    track's plot count and last time), whether it was accepted (not older
    than its track's last plot) and whether it tripped the gate, and the
    track of each plot with the tracks' plot indices grouped by track (each
    group in file order)."""
    n_plots = t.size
    keys = ridx.astype(np.int64) * (1 << 32) + tgt
    _, track = np.unique(keys, return_inverse=True)
    n_tracks = int(track.max()) + 1 if n_plots else 0
    order = np.argsort(track, kind="stable")              # grouped by track, file order within
    length = np.bincount(track, minlength=n_tracks)
    start = np.concatenate([[0], np.cumsum(length)[:-1]])
    rank = np.empty(n_plots, dtype=np.int64)
    rank[order] = np.arange(n_plots) - np.repeat(start, length)

    x_after = np.empty((n_plots, 6))
    p_after = np.empty((n_plots, 6, 6))
    count_after = np.empty(n_plots, dtype=np.int64)
    last_after = np.empty(n_plots)
    accepted = np.zeros(n_plots, dtype=bool)
    tripped = np.zeros(n_plots, dtype=bool)
    # The tracks' current states.
    x = np.zeros((n_tracks, 6))
    p = np.zeros((n_tracks, 6, 6))
    count = np.zeros(n_tracks, dtype=np.int64)
    last = np.full(n_tracks, -np.inf)
    window = np.zeros((n_tracks, GATE_WINDOW, 3))          # the last whitened innovations
    window_n = np.zeros(n_tracks, dtype=np.int64)
    eye3 = np.eye(3)
    for step in range(int(length.max()) if n_plots else 0):
        tr = np.nonzero(length > step)[0]
        n = order[start[tr] + step]                        # each track's plot of this rank
        tn, z, c = t[n], pos[n], cov[n]
        dt = tn - last[tr]
        ok = ~(dt < 0.0)                                   # an older plot is ignored
        tr, n, tn, z, c, dt = tr[ok], n[ok], tn[ok], z[ok], c[ok], dt[ok]
        accepted[n] = True
        first = count[tr] == 0
        restart = first.copy()
        if gate:
            g = np.nonzero(count[tr] >= 2)[0]
            if g.size:
                gt = tr[g]
                s_cov = predicted_position_covariance(p[gt], dt[g]) + c[g]
                low = np.linalg.cholesky(s_cov)
                innov = z[g] - x[gt, 0:3] - dt[g][:, None] * x[gt, 3:6]
                w = np.linalg.solve(low, innov[:, :, None])[:, :, 0]
                full = window_n[gt] == GATE_WINDOW
                window[gt[full], :-1] = window[gt[full], 1:]
                slot = np.minimum(window_n[gt], GATE_WINDOW - 1)
                window[gt, slot] = w
                window_n[gt] = np.minimum(window_n[gt] + 1, GATE_WINDOW)
                mean = window[gt].sum(axis=1)
                trip = ((w * w).sum(axis=1) > GATE_CHI2) | \
                    ((mean * mean).sum(axis=1) / window_n[gt] > GATE_CHI2)
                tripped[n[g[trip]]] = True
                restart[g[trip]] = True
        # New and restarted tracks start from this plot.
        r = np.nonzero(restart)[0]
        if r.size:
            x[tr[r]], p[tr[r]] = start_state(z[r], c[r])
            count[tr[r]] = 1
            window[tr[r]] = 0.0
            window_n[tr[r]] = 0
        # The second plot by two-point differencing, the others by a Kalman update.
        two = ~restart & (count[tr] == 1) & (dt > MIN_DIFF_DT)
        k2 = np.nonzero(two)[0]
        if k2.size:
            tt, d = tr[k2], dt[k2][:, None, None]
            x0, c0, cz = x[tt, 0:3], p[tt, 0:3, 0:3], c[k2]
            p2 = np.empty((k2.size, 6, 6))
            p2[:, 0:3, 0:3] = cz
            p2[:, 0:3, 3:6] = cz / d
            p2[:, 3:6, 0:3] = cz / d
            p2[:, 3:6, 3:6] = (cz + c0) / (d * d)
            x[tt, 0:3], x[tt, 3:6] = z[k2], (z[k2] - x0) / dt[k2][:, None]
            p[tt] = p2
        ku = np.nonzero(~restart & ~two)[0]
        if ku.size:
            tt, d, cz = tr[ku], dt[ku], c[ku]
            f = np.broadcast_to(np.eye(6), (ku.size, 6, 6)).copy()
            f[:, 0:3, 3:6] = d[:, None, None] * eye3
            qq = ACCEL_PSD * d
            noise = np.zeros((ku.size, 6, 6))
            noise[:, 0:3, 0:3] = (qq * d * d / 3.0)[:, None, None] * eye3
            noise[:, 0:3, 3:6] = noise[:, 3:6, 0:3] = (qq * d / 2.0)[:, None, None] * eye3
            noise[:, 3:6, 3:6] = qq[:, None, None] * eye3
            xp = np.einsum("nij,nj->ni", f, x[tt])
            pp = f @ p[tt] @ f.transpose(0, 2, 1) + noise
            gain = pp[:, :, 0:3] @ np.linalg.inv(pp[:, 0:3, 0:3] + cz)
            xp = xp + np.einsum("nij,nj->ni", gain, z[ku] - xp[:, 0:3])
            ikh = np.broadcast_to(np.eye(6), (ku.size, 6, 6)).copy()
            ikh[:, :, 0:3] -= gain
            pp = ikh @ pp @ ikh.transpose(0, 2, 1) + gain @ cz @ gain.transpose(0, 2, 1)
            x[tt] = xp
            p[tt] = 0.5 * (pp + pp.transpose(0, 2, 1))
        keep_count = ~restart
        count[tr[keep_count]] += 1
        last[tr] = tn
        x_after[n], p_after[n], count_after[n], last_after[n] = x[tr], p[tr], count[tr], last[tr]
        # Ignored plots leave their track's state as it was.
        skipped = order[start[length > step][~ok] + step] if (~ok).any() else None
        if skipped is not None:
            st = track[skipped]
            x_after[skipped], p_after[skipped] = x[st], p[st]
            count_after[skipped], last_after[skipped] = count[st], last[st]
    return (track, order, start, length, x_after, p_after, count_after, last_after, accepted,
            tripped)


def pair_plots(ridx, tgt, t, scan, tracks, gate):
    """Every plot against every other radar's track of its target, as that
    track stood before the plot: the observations' plot, predicting radar,
    predicted position and covariance, in the order the sequential loop
    makes them (by plot, then by the tracks' creation)."""
    (track, order, start, length, x_after, p_after, count_after, last_after, accepted,
     tripped) = tracks
    n_plots = t.size
    n_tracks = length.size
    track_radar = np.empty(n_tracks, dtype=np.int64)
    track_target = np.empty(n_tracks, dtype=np.int64)
    track_radar[track] = ridx
    track_target[track] = tgt
    first_plot = order[start]
    # Candidates (plot, track of the same target), then other radars only.
    by_target = np.lexsort((first_plot, track_target))
    targets, target_start, target_count = np.unique(track_target[by_target], return_index=True,
                                                    return_counts=True)
    slot = np.searchsorted(targets, tgt)
    reps = target_count[slot]
    cand_plot = np.repeat(np.arange(n_plots), reps)
    offset = np.arange(cand_plot.size) - np.repeat(np.cumsum(reps) - reps, reps)
    cand_track = by_target[np.repeat(target_start[slot], reps) + offset]
    other = track_radar[cand_track] != ridx[cand_plot]
    cand_plot, cand_track = cand_plot[other], cand_track[other]
    # The track's last plot before this one in file order.
    grouped_key = track[order] * np.int64(n_plots) + order
    pos = np.searchsorted(grouped_key, cand_track * np.int64(n_plots) + cand_plot) - 1
    exists = pos >= 0
    exists[exists] = track[order[pos[exists]]] == cand_track[exists]
    cand_plot, cand_track, pos = cand_plot[exists], cand_track[exists], pos[exists]
    m = order[pos]
    dt = t[cand_plot] - last_after[m]
    usable = (count_after[m] >= MIN_TRACK_PLOTS) & (dt >= 0.0) & \
        (dt <= scan[track_radar[cand_track]])
    cand_plot, cand_track, pos, m, dt = (v[usable] for v in (cand_plot, cand_track, pos, m, dt))
    if gate:
        # Discarded when the track's next accepted plot tripped the gate.
        accepted_pos = np.nonzero(accepted[order])[0]
        k = np.searchsorted(accepted_pos, pos, side="right")
        has_next = k < accepted_pos.size
        nxt = np.where(has_next, accepted_pos[np.minimum(k, accepted_pos.size - 1)], 0)
        has_next &= track[order[nxt]] == cand_track
        dropped = has_next & tripped[order[nxt]]
        cand_plot, cand_track, m, dt = (v[~dropped] for v in (cand_plot, cand_track, m, dt))
    made = np.lexsort((first_plot[cand_track], cand_plot))
    cand_plot, cand_track, m, dt = (v[made] for v in (cand_plot, cand_track, m, dt))
    pred = x_after[m, 0:3] + dt[:, None] * x_after[m, 3:6]
    pcov = predicted_position_covariance(p_after[m], dt)
    return cand_plot, track_radar[cand_track], pred, pcov


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--sites", required=True)
    ap.add_argument("--plots", required=True)
    ap.add_argument("--no-gate", action="store_true",
                    help="no manoeuvre gate on the tracks")
    ap.add_argument("--no-prune", action="store_true",
                    help="skip the pruning pass (for checking against radbias without --prune)")
    ap.add_argument("--phases", action="store_true",
                    help="the CPU and wall time of each phase on stderr")
    args = ap.parse_args()
    phases = Phases(args.phases)

    with open(args.sites) as f:
        radars = yaml.safe_load(f)["radars"]
    nr = len(radars)
    ids = np.array([int(r["id"]) for r in radars])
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
    by_id = np.argsort(ids)
    ridx = by_id[np.searchsorted(ids, data[:, 1].astype(np.int64), sorter=by_id)]
    tgt = data[:, 2].astype(np.int64)
    r, e, a = data[:, 3], data[:, 4], data[:, 5]
    phases.mark("read")

    # Batched: ECEF positions, Jacobians, position covariances of all plots.
    rot = rots[ridx]
    rho, jac = polar_jacobians(rot, r, e, a)
    pos = sites[ridx] + np.einsum("nij,nj->ni", rot, rho)
    cov = (jac * sigma2[ridx][:, None, :]) @ jac.transpose(0, 2, 1)

    # The Kalman tracks (batched over the tracks) and the pairing (batched).
    gate = not args.no_gate
    tracks = track_plots(ridx, tgt, t, pos, cov, gate)
    oi, oj, pred, pcov = pair_plots(ridx, tgt, t, scan, tracks, gate)
    phases.mark("sync")

    # Batched: observations Z, H, Q and their information.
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
    amat = info.sum(axis=0)
    bvec = score.sum(axis=0)
    phases.mark("linearise")

    # Sequential: the greedy pruning pass (method.md section 4, a-d).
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
    phases.mark("prune")
    x = np.linalg.solve(amat, bvec)
    phases.mark("solve")

    out = {"method": "wls", "deg_kind": "raw", "pruned": not args.no_prune,
           "observations_total": int(m), "observations_used": int(keep.sum()),
           "deg": float(deg_k), "deg_all_observations": float(deg_all),
           "radars": [{"id": int(ids[i]), "range_offset_m": float(x[3 * i]),
                       "range_gain": float(x[3 * i + 1]),
                       "azimuth_offset_rad": float(x[3 * i + 2])} for i in range(nr)]}
    print(json.dumps(out, indent=2))
    sys.stdout.flush()
    phases.mark("write")


if __name__ == "__main__":
    main()
