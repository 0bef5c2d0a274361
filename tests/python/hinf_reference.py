"""Reference side of the H-infinity cross-check (SPEC section 5).

Generates random generalized plants with a fixed seed (2-30 states; stable, open-loop unstable,
lightly damped and badly scaled ones), writes them in the JSON format of `robust_design::ss`,
runs the routine behind python-control's `hinfsyn`, slycot SB10AD, on each (started at gamma =
1e6 instead of hinfsyn's 1e100, see `_slycot_worker`), and computes every closed loop's
H-infinity norm independently of both synthesis codes (slycot AB13DD through `control.norm`,
confirmed from below by a dense frequency sweep). Optionally also the project's generalized
plant (5-21), written by `target/release/coarse_design --plant-out`.

Run as a script to print the agreement table:
    .venv/bin/python tests/python/hinf_reference.py
"""

import json
import multiprocessing as mp
import pathlib
import subprocess
import sys
import time

import numpy as np

ROOT = pathlib.Path(__file__).resolve().parents[2]
BINARY = ROOT / "target" / "release" / "hinfsyn"
KINDS = ("stable", "unstable", "lightly_damped", "badly_scaled")


def _modal_a(rng, n, kind):
    """A block-diagonal modal matrix with poles chosen by kind, rotated by a random orthogonal
    similarity (keeps the conditioning of the eigenvectors moderate)."""
    blocks = []
    k = n
    n_unstable = 2 if kind == "unstable" else 0
    while k > 0:
        if k >= 2 and rng.random() < 0.6:
            wn = 10 ** rng.uniform(-0.5, 2)
            zeta = rng.uniform(0.002, 0.02) if kind == "lightly_damped" else rng.uniform(0.1, 0.8)
            if n_unstable >= 2:
                zeta, n_unstable = -rng.uniform(0.05, 0.3), n_unstable - 2
            sr, si = -zeta * wn, wn * np.sqrt(max(1 - zeta**2, 1e-6))
            blocks.append(np.array([[sr, si], [-si, sr]]))
            k -= 2
        else:
            p = -(10 ** rng.uniform(-1, 1.5))
            if n_unstable > 0:
                p, n_unstable = rng.uniform(0.1, 2.0), n_unstable - 1
            blocks.append(np.array([[p]]))
            k -= 1
    a = np.zeros((n, n))
    i = 0
    for b in blocks:
        m = b.shape[0]
        a[i:i + m, i:i + m] = b
        i += m
    q, _ = np.linalg.qr(rng.standard_normal((n, n)))
    return q @ a @ q.T


def random_plants(seed=6, count=24):
    """`count` random plants as (name, kind, dict in the JSON plant format)."""
    rng = np.random.default_rng(seed)
    sizes = np.linspace(2, 30, count).round().astype(int)
    plants = []
    for idx, n in enumerate(sizes):
        kind = KINDS[idx % len(KINDS)]
        nw, nu = int(rng.integers(2, 4)), int(rng.integers(1, 3))
        nz, ny = int(rng.integers(nu, 4)), int(rng.integers(1, min(nw, 2) + 1))
        a = _modal_a(rng, int(n), kind)
        b = rng.standard_normal((n, nw + nu))
        c = rng.standard_normal((nz + ny, n))
        d = np.zeros((nz + ny, nw + nu))
        d[:nz, nw:] = rng.standard_normal((nz, nu))           # D12
        d[nz:, :nw] = rng.standard_normal((ny, nw))           # D21
        if idx % 3 == 1:
            d[:nz, :nw] = 0.2 * rng.standard_normal((nz, nw))  # D11
        if idx % 3 == 2:
            d[nz:, nw:] = 0.2 * rng.standard_normal((ny, nu))  # D22
        if kind == "badly_scaled":
            # States spanning 1e-3 .. 1e3 and control inputs in other units (x 1e-3).
            t = 10 ** rng.uniform(-3, 3, n)
            a = a * t[None, :] / t[:, None]
            b = b / t[:, None]
            c = c * t[None, :]
            b[:, nw:] *= 1e3
            d[:, nw:] *= 1e3
        plant = {"a": a.tolist(), "b": b.tolist(), "c": c.tolist(), "d": d.tolist(),
                 "nw": nw, "nu": nu, "nz": nz, "ny": ny}
        plants.append((f"p{idx:02d}_{kind}_n{n}", kind, plant))
    return plants


def matrices(p):
    """(A, B, C, D) of a plant or controller dict, with empty matrices shaped correctly."""
    n = len(p["a"])
    m = p["nw"] + p["nu"] if "nw" in p else p["ny"]
    q = p["nz"] + p["ny"] if "nz" in p else p["nu"]
    return (np.array(p["a"], dtype=float).reshape(n, n), np.array(p["b"], dtype=float).reshape(n, m),
            np.array(p["c"], dtype=float).reshape(q, n), np.array(p["d"], dtype=float).reshape(q, m))


def lft_lower(p, k):
    """Closed loop F_l(P, K) with u = K y (positive feedback), as (A, B, C, D)."""
    a, b, c, d = matrices(p)
    nw, nu, nz, ny = p["nw"], p["nu"], p["nz"], p["ny"]
    ak, bk, ck, dk = k
    b1, b2, c1, c2 = b[:, :nw], b[:, nw:], c[:nz], c[nz:]
    d11, d12, d21, d22 = d[:nz, :nw], d[:nz, nw:], d[nz:, :nw], d[nz:, nw:]
    m = np.linalg.inv(np.eye(nu) - dk @ d22)
    uxp, uxk, uw = m @ dk @ c2, m @ ck, m @ dk @ d21
    yxp, yxk, yw = c2 + d22 @ uxp, d22 @ uxk, d21 + d22 @ uw
    acl = np.block([[a + b2 @ uxp, b2 @ uxk], [bk @ yxp, ak + bk @ yxk]])
    bcl = np.vstack([b1 + b2 @ uw, bk @ yw])
    ccl = np.hstack([c1 + d12 @ uxp, d12 @ uxk])
    return acl, bcl, ccl, d11 + d12 @ uw


def closed_loop_norm(cl):
    """(max real part of the poles, H-infinity norm) of a closed loop; the norm by slycot AB13DD
    (python-control `norm`), checked from below by a 2000-point sweep; inf if unstable."""
    import control

    a, b, c, d = cl
    abscissa = float(np.max(np.linalg.eigvals(a).real)) if a.size else -np.inf
    if abscissa >= 0:
        return abscissa, np.inf
    sys_ = control.ss(a, b, c, d)
    norm = float(control.norm(sys_, p="inf", tol=1e-9, print_warning=False))
    ws = np.logspace(-3, 5, 2000)
    sweep = max(np.linalg.svd(c @ np.linalg.solve(1j * w * np.eye(a.shape[0]) - a, b) + d,
                              compute_uv=False)[0] for w in ws)
    if sweep > norm * (1 + 1e-6):
        raise AssertionError(f"AB13DD norm {norm} below a sweep point {sweep}")
    return abscissa, norm


def _slycot_worker(plant, queue):
    # SB10AD is the routine behind python-control's `hinfsyn`, called with the same arguments
    # (job=3: bisection, then scan) except the starting gamma: 1e6 instead of hinfsyn's 1e100,
    # which costs ~330 extra bisection steps (10x the time) and changes no result here.
    from slycot import sb10ad

    a, b, c, d = matrices(plant)
    try:
        t0 = time.perf_counter()
        gam, ak, bk, ck, dk, *_ = sb10ad(a.shape[0], b.shape[1], c.shape[0], plant["nu"], plant["ny"],
                                         1e6, a, b, c, d)
        queue.put({"gamma": float(gam), "k": [ak.tolist(), bk.tolist(), ck.tolist(), dk.tolist()],
                   "elapsed_s": time.perf_counter() - t0})
    except Exception as e:  # slycot raises several exception types (SlycotArithmeticError, ...)
        queue.put({"error": f"{type(e).__name__}: {e}"})


def slycot_designs(plants, timeouts, workers=2):
    """SB10AD (python-control hinfsyn's routine) on every plant, each in a child process (two at
    a time) so that a hang is a reported failure after its timeout instead of a stuck test."""
    ctx = mp.get_context("fork")
    results = [None] * len(plants)
    pending = list(range(len(plants)))
    running = {}
    while pending or running:
        while pending and len(running) < workers:
            i = pending.pop(0)
            queue = ctx.Queue()
            proc = ctx.Process(target=_slycot_worker, args=(plants[i], queue))
            proc.start()
            running[i] = (proc, queue, time.perf_counter())
        for i, (proc, queue, t0) in list(running.items()):
            if not queue.empty():
                results[i] = queue.get()
                proc.join()
            elif not proc.is_alive() and queue.empty():
                results[i] = {"error": f"exit code {proc.exitcode}"}
            elif time.perf_counter() - t0 > timeouts[i]:
                proc.kill()
                proc.join()
                results[i] = {"error": f"timed out after {timeouts[i]} s"}
            else:
                continue
            del running[i]
        time.sleep(0.005)
    return results


def run_rust_batch(directory):
    """Runs the Rust `hinfsyn` binary on every plant of `directory`; returns wall time."""
    if not BINARY.exists():
        raise FileNotFoundError(f"{BINARY} missing: run `cargo build --release -p robust-design`")
    t0 = time.perf_counter()
    subprocess.run([str(BINARY), "--batch", str(directory)], check=False, timeout=120)
    return time.perf_counter() - t0


COARSE_BINARY = ROOT / "target" / "release" / "coarse_design"


def coarse_plant(directory):
    """The project's generalized plant (5-21) at the origin, written by `coarse_design`."""
    path = pathlib.Path(directory) / "coarse.plant"
    subprocess.run([str(COARSE_BINARY), "--no-grid", "--no-nonlinear", "--plant-out", str(path)],
                   check=True, timeout=120, stdout=subprocess.DEVNULL)
    return json.loads(path.read_text())


def compare(directory, with_coarse=False):
    """Designs every plant with both tools and returns one row of figures per plant
    (the project's coarse-stage plant first if `with_coarse`)."""
    plants = [("coarse_origin_5-21", "project", coarse_plant(directory))] if with_coarse else []
    plants += random_plants()
    for name, _kind, plant in plants:
        (pathlib.Path(directory) / f"{name}.json").write_text(json.dumps(plant))
    rust_wall = run_rust_batch(directory)
    refs = slycot_designs([p for _, _, p in plants],
                          [60.0 if kind == "project" else 8.0 for _, kind, _ in plants])
    rows = []
    for (name, kind, plant), ref in zip(plants, refs):
        ours = json.loads((pathlib.Path(directory) / f"{name}.ctrl.json").read_text())
        row = {"name": name, "kind": kind, "n": len(plant["a"])}
        if "error" in ours:
            row["ours_error"] = ours["error"]
        else:
            kk = tuple(np.array(ours[x], dtype=float).reshape(s) for x, s in zip(
                "abcd", [(len(ours["a"]),) * 2, (len(ours["a"]), ours["ny"]),
                         (ours["nu"], len(ours["a"])), (ours["nu"], ours["ny"])]))
            row["ours_gamma_opt"], row["ours_gamma"] = ours["gamma_opt"], ours["gamma"]
            row["ours_gamma_lower"] = ours["gamma_lower"]
            row["ours_abscissa"], row["ours_norm"] = closed_loop_norm(lft_lower(plant, kk))
            row["ours_s"] = ours["elapsed_s"]
        if "error" in ref:
            row["slycot_error"] = ref["error"]
        else:
            kk = tuple(np.array(x, dtype=float) for x in ref["k"])
            row["slycot_gamma"], row["slycot_s"] = ref["gamma"], ref["elapsed_s"]
            row["slycot_abscissa"], row["slycot_norm"] = closed_loop_norm(lft_lower(plant, kk))
        rows.append(row)
    return rows, rust_wall


def slycot_consistent(row, tol=0.01):
    """slycot's answer is self-consistent: a stable loop whose norm matches its gamma."""
    return ("slycot_gamma" in row and row["slycot_abscissa"] < 0
            and abs(row["slycot_norm"] - row["slycot_gamma"]) <= tol * row["slycot_gamma"])


def verdict(row, tol=0.01):
    """'agree' (both self-consistent, gammas within tol), 'ours' (slycot failed or is
    inconsistent, and no slycot controller beats the lower end of our bracket, which we claim
    infeasible), or 'SLYCOT' (slycot's controller achieves a norm below that claim)."""
    if "ours_error" in row:
        return "SLYCOT" if "slycot_gamma" in row else "both failed"
    diff = abs(row["ours_gamma_opt"] - row.get("slycot_gamma", np.inf)) / row.get("slycot_gamma", 1.0)
    if slycot_consistent(row, tol) and diff <= tol:
        return "agree"
    if row.get("slycot_norm", np.inf) < row["ours_gamma_lower"] * (1 - 1e-6):
        return "SLYCOT"
    return "ours"


def table(rows):
    """Text table of the comparison: gamma_opt of both tools and the closed-loop norm each
    controller achieves (ours is designed at 1.01 gamma_opt)."""
    lines = [f"{'plant':26s} {'ours g_opt':>10s} {'ours ||CL||':>11s} {'slycot g':>10s} "
             f"{'slycot ||CL||':>13s} {'rel diff':>8s}  verdict (note)"]
    for r in rows:
        og, sg = r.get("ours_gamma_opt", np.nan), r.get("slycot_gamma", np.nan)
        note = r.get("ours_error", "") + r.get("slycot_error", "")[:40]
        if not note and not slycot_consistent(r):
            note = "slycot loop unstable" if r["slycot_abscissa"] >= 0 else "slycot norm != its gamma"
        lines.append(f"{r['name']:26s} {og:10.5g} {r.get('ours_norm', np.nan):11.5g} {sg:10.5g} "
                     f"{r.get('slycot_norm', np.nan):13.5g} {abs(og - sg) / sg:8.1e}  {verdict(r)} ({note})")
    return "\n".join(lines)


if __name__ == "__main__":
    import tempfile

    with tempfile.TemporaryDirectory() as tmp:
        t0 = time.perf_counter()
        rows, wall = compare(tmp, with_coarse=True)
        print(table(rows))
        print(f"Rust batch wall time {wall:.2f} s, whole comparison {time.perf_counter() - t0:.1f} s",
              file=sys.stderr)
