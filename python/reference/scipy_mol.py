#!/usr/bin/env python3
"""Reference method-of-lines integration of the sigma-w model with scipy's solve_ivp (BDF).

    d/dt gdot = d^2 sigma/dy^2,  gdot = a sigma^1/2 + c sigma^2 - w,  d/dt w = -(|gdot|/Gamma)(w - b sigma)

written as a straightforward user would: the stress sigma itself is the unknown,

    (a/(2 sqrt|sigma|) + 2 c |sigma|) d/dt sigma - d/dt w = (sigma_{i-1} - 2 sigma_i + sigma_{i+1})/h^2,

with the same second-order finite differences as rheochaos' fd2 scheme: nodes y_i = i h,
h = L/(points-1), sigma = sigma0 fixed at both walls (unknowns i = 1..n-1), w at every node,
sigma^1/2 extended as an odd function for sigma < 0. Parameters follow the package default
a(phi) law (power law through phi_c = 0.795, phi_sigma = 0.8003, phi_eta = 0.819, b = c = 1).

It exists to measure rheochaos' speed-up (notes/pde-benchmark.md). By default scipy estimates a
dense Jacobian by finite differences, as a naive user would get (--jacobian plain); --jacobian
sparsity passes the banded sparsity pattern (the first thing a more careful user adds);
--jacobian analytic passes the analytic sparse Jacobian (what a careful user ends with;
--check-jacobian compares it with difference quotients first). --sparsity and
--analytic-jacobian are the older spellings of the last two.

    /usr/bin/python3 python/reference/scipy_mol.py --length 10 --points 200 --t-end 300 --jacobian analytic
"""
import argparse
import json
import math
import time

import numpy as np
import scipy.sparse as sp
from scipy.integrate import solve_ivp


def packing_a(phi, b=1.0, c=1.0):
    phi_c, phi_sigma, phi_eta = 0.795, 0.8003, 0.819
    a_c = 4.0 / 3.0 * b * math.sqrt(b / (6.0 * c))
    beta = math.log(1 / math.sqrt(2)) / math.log((phi_eta - phi_sigma) / (phi_eta - phi_c))
    return a_c * ((phi_eta - phi) / (phi_eta - phi_c)) ** beta if phi < phi_eta else 0.0


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--phi", type=float, default=0.7975)
    p.add_argument("--sigma", type=float, default=0.17)
    p.add_argument("--gamma", type=float, default=1e-3)
    p.add_argument("--length", type=float, default=10.0)
    p.add_argument("--points", type=int, default=200)
    p.add_argument("--t-end", type=float, default=300.0)
    p.add_argument("--rtol", type=float, default=1e-6)
    p.add_argument("--atol", type=float, default=1e-9)
    p.add_argument("--seed", type=int, default=1)
    p.add_argument("--amplitude", type=float, default=1e-3)
    p.add_argument("--jacobian", choices=("plain", "sparsity", "analytic"), default="plain",
                   help="plain: scipy's dense difference quotients; sparsity: with the sparsity pattern; "
                        "analytic: the analytic sparse Jacobian (default: plain)")
    p.add_argument("--sparsity", action="store_true", help="same as --jacobian sparsity")
    p.add_argument("--analytic-jacobian", action="store_true", help="same as --jacobian analytic")
    p.add_argument("--check-jacobian", action="store_true",
                   help="compare the analytic Jacobian with central differences at the initial state and exit")
    args = p.parse_args()
    if args.sparsity and args.analytic_jacobian:
        p.error("--sparsity and --analytic-jacobian exclude each other")
    if args.sparsity:
        args.jacobian = "sparsity"
    if args.analytic_jacobian:
        args.jacobian = "analytic"

    a, b, c, Gamma = packing_a(args.phi), 1.0, 1.0, args.gamma
    sigma0, L, npts = args.sigma, args.length, args.points
    n = npts - 1                      # intervals
    h = L / n
    y = np.linspace(0.0, L, npts)
    m = n - 1                         # interior stresses

    def unpack(u):
        sigma = np.empty(npts)
        sigma[0] = sigma[-1] = sigma0
        sigma[1:-1] = u[:m]
        return sigma, u[m:]

    def rhs(t, u):
        sigma, w = unpack(u)
        root = np.sign(sigma) * np.sqrt(np.abs(sigma))
        gdot = a * root + c * sigma * np.abs(sigma) - w
        wdot = -(np.abs(gdot) / Gamma) * (w - b * sigma)
        lap = (sigma[:-2] - 2 * sigma[1:-1] + sigma[2:]) / h**2
        mass = a / (2 * np.sqrt(np.abs(sigma[1:-1]))) + 2 * c * np.abs(sigma[1:-1])
        return np.concatenate([(lap + wdot[1:-1]) / mass, wdot])

    rng = np.random.default_rng(args.seed)
    sigma_init = np.full(m, sigma0) + args.amplitude * rng.standard_normal(m)
    w_init = np.full(npts, b * sigma0)
    u0 = np.concatenate([sigma_init, w_init])

    def jacobian(t, u):
        """Analytic sparse df/du: f_sigma = (lap + wdot)/mass, f_w = wdot, in CSC form."""
        sigma, w = unpack(u)
        s_abs = np.abs(sigma)
        root = np.sign(sigma) * np.sqrt(s_abs)
        gdot = a * root + c * sigma * s_abs - w
        excess = w - b * sigma
        rate = np.abs(gdot) / Gamma
        wdot = -rate * excess
        g_sigma = a / (2 * np.sqrt(s_abs)) + 2 * c * s_abs        # d gdot / d sigma (= mass)
        sign_g = np.sign(gdot) / Gamma
        wdot_sigma = -sign_g * g_sigma * excess + rate * b          # d wdot / d sigma
        wdot_w = sign_g * excess - rate                             # d wdot / d w
        inner = slice(1, npts - 1)
        mass = g_sigma[inner]
        mass_sigma = np.sign(sigma[inner]) * (-a / (4 * s_abs[inner] ** 1.5) + 2 * c)
        lap = (sigma[:-2] - 2 * sigma[1:-1] + sigma[2:]) / h**2
        numerator = lap + wdot[inner]
        rows, cols, vals = [], [], []
        idx = np.arange(m)
        rows.append(idx); cols.append(idx)                          # d f_sigma_i / d sigma_i
        vals.append((-2 / h**2 + wdot_sigma[inner]) / mass - numerator * mass_sigma / mass**2)
        rows.append(idx[1:]); cols.append(idx[:-1]); vals.append(1 / (h**2 * mass[1:]))
        rows.append(idx[:-1]); cols.append(idx[1:]); vals.append(1 / (h**2 * mass[:-1]))
        rows.append(idx); cols.append(m + idx + 1); vals.append(wdot_w[inner] / mass)
        rows.append(m + idx + 1); cols.append(idx); vals.append(wdot_sigma[inner])   # d wdot_k / d sigma_k
        k = np.arange(npts)
        rows.append(m + k); cols.append(m + k); vals.append(wdot_w)
        return sp.csc_matrix((np.concatenate(vals), (np.concatenate(rows), np.concatenate(cols))),
                             shape=(m + npts, m + npts))

    if args.check_jacobian:
        u = u0 + 1e-2 * rng.standard_normal(u0.size)
        J = jacobian(0.0, u).toarray()
        dq = np.empty_like(J)
        for j in range(u.size):
            e = np.zeros_like(u)
            e[j] = 1e-6 * max(1.0, abs(u[j]))
            dq[:, j] = (rhs(0.0, u + e) - rhs(0.0, u - e)) / (2 * e[j])
        error = float(np.max(np.abs(J - dq)) / np.max(np.abs(dq)))
        print(json.dumps({"jacobian_relative_error": error}))
        return

    options = {}
    if args.jacobian == "analytic":
        options["jac"] = jacobian
    elif args.jacobian == "sparsity":
        pattern = sp.lil_matrix((m + npts, m + npts))
        for i in range(m):
            for j in (i - 1, i, i + 1):
                if 0 <= j < m:
                    pattern[i, j] = 1
            pattern[i, m + i + 1] = 1          # d sigma_i / d w_i
            pattern[m + i + 1, i] = 1          # d w_i / d sigma_i
        for k in range(npts):
            pattern[m + k, m + k] = 1
        options["jac_sparsity"] = pattern.tocsr()

    t_eval = np.arange(0.0, args.t_end + 1e-9, 1.0)
    start = time.perf_counter()
    sol = solve_ivp(rhs, (0.0, args.t_end), u0, method="BDF", t_eval=t_eval, rtol=args.rtol,
                    atol=args.atol, **options)
    elapsed = time.perf_counter() - start

    weights = np.full(npts, h)
    weights[0] = weights[-1] = 0.5 * h
    means = []
    for k in range(sol.y.shape[1]):
        sigma, w = unpack(sol.y[:, k])
        gdot = a * np.sign(sigma) * np.sqrt(np.abs(sigma)) + c * sigma * np.abs(sigma) - w
        means.append(float(weights @ gdot) / L)
    t_reached = float(sol.t[-1]) if sol.t.size else 0.0
    second = [g for t, g in zip(sol.t, means) if t >= 0.5 * args.t_end]
    print(json.dumps({
        "success": bool(sol.success), "message": sol.message, "t_reached": t_reached,
        "wall_seconds": elapsed, "nfev": int(sol.nfev), "njev": int(sol.njev), "nlu": int(sol.nlu),
        "mean_gdot": float(np.mean(second)) if second else None,
        "std_gdot": float(np.std(second)) if second else None,
        "min_sigma": float(np.min(sol.y[:m])) if sol.y.size else None,
        "jacobian": args.jacobian, "length": L, "points": npts, "t_end": args.t_end,
    }))


if __name__ == "__main__":
    main()
