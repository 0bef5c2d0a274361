"""Third-party cross-checks of the orchestrator: the same FMUs run by fmpy and libcosim.

1. An FMU from another exporter (pythonfmu, built here from tests/python/data/pyfmu_integrator.py)
   runs in the orchestrator with the same Real, Integer and Boolean results as in fmpy.
2. libcosim (libcosimpy) runs the SSD tests/python/data/two_oscillators.ssd unchanged; its results
   equal `orchestrator run --algorithm jacobi` on the same file at every communication point, and
   Gauss-Seidel differs from Jacobi by exactly the one-step lag of the second slave's input.
3. The fixture oscillator with its input and every parameter set gives fmpy's results.

Where two masters are not bit-identical, the residual is explained (not just tolerated): a small
Jacobi / Gauss-Seidel master written here over fmpy's FMU2Slave reproduces each of them bit for
bit from its own step sizes.
"""

import csv
import math
import os
import pathlib
import shutil
import subprocess
import sys
import sysconfig

import numpy as np
import pytest
from fmpy import extract, read_model_description, simulate_fmu
from fmpy.fmi2 import FMU2Slave
from libcosimpy.CosimEnums import CosimVariableType
from libcosimpy.CosimExecution import CosimExecution
from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
from libcosimpy.CosimObserver import CosimObserver

from conftest import ROOT, fmu_path

DATA = pathlib.Path(__file__).resolve().parent / "data"

# Agreement between two masters stepping the same FMU on the same grid. The models are closed
# form, so the only admissible differences are roundings of the communication times and step
# sizes each master computes (fmpy: h_n = (n+1)h - nh; libcosim: h_n = t(n+1) - t(n) from integer
# nanoseconds; the orchestrator: h exactly, t_n = n / (1/h)). Those are below 1e-15 s per step and
# were measured to move the outputs by at most ~1e-13 over 2000 steps; a real semantic difference
# (a row recorded one step early or late, an input from the wrong step, a parameter not applied)
# moves them by 1e-6 or more. 1e-12 sits between the two with margin on both sides.
TOL = 1e-12


# ---------------------------------------------------------------------------------- helpers


def orchestrator_binary():
    """The orchestrator executable: $ORCHESTRATOR, else the newer of release/debug, else built."""
    if os.environ.get("ORCHESTRATOR"):
        return os.path.abspath(os.environ["ORCHESTRATOR"])  # the runs change directory
    found = [p for p in (ROOT / "target" / d / "orchestrator" for d in ("release", "debug")) if p.exists()]
    if not found:
        subprocess.run(["cargo", "build", "--quiet", "--release", "-p", "orchestrator"], cwd=ROOT, check=True)
        found = [ROOT / "target" / "release" / "orchestrator"]
    return str(max(found, key=lambda p: p.stat().st_mtime))


def libpython():
    """The shared libpython of this interpreter (what pythonfmu's binary expects to find loaded)."""
    libdir = sysconfig.get_config_var("LIBDIR")
    for name in (sysconfig.get_config_var("LDLIBRARY"), sysconfig.get_config_var("INSTSONAME")):
        if libdir and name and ".so" in name and (pathlib.Path(libdir) / name).exists():
            return str(pathlib.Path(libdir) / name)
    pytest.fail(f"no shared libpython for {sys.executable} (LIBDIR={libdir}, "
                f"LDLIBRARY={sysconfig.get_config_var('LDLIBRARY')}): a Python built without "
                "--enable-shared cannot host pythonfmu's binary in another process")


def orchestrator(args, cwd, env=None, expect=0):
    out = subprocess.run([orchestrator_binary(), "run", *args], cwd=cwd, env=env,
                         capture_output=True, text=True, timeout=60)
    assert out.returncode == expect, f"orchestrator {' '.join(args)} -> {out.returncode}\n{out.stdout}\n{out.stderr}"
    return out


def read_csv(path):
    """Orchestrator results.csv as {column: float array} (Integers and Booleans as numbers)."""
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    data = np.array([[float(v) for v in r] for r in rows[1:]])
    return {name: data[:, i] for i, name in enumerate(rows[0])}


def max_diff(a, b):
    return float(np.max(np.abs(np.asarray(a, dtype=float) - np.asarray(b, dtype=float))))


# ------------------------------------------------------------------ 1. pythonfmu vs fmpy

PY_PARAMS = {"u": 0.25, "y0": 0.3, "amp": 0.8, "omega": 1.3, "period": 3, "invert": True}
PY_H, PY_STOP = 0.01, 10.0


@pytest.fixture(scope="module")
def pythonfmu_fmu(tmp_path_factory):
    d = tmp_path_factory.mktemp("pythonfmu")
    script = shutil.copy(DATA / "pyfmu_integrator.py", d / "pyfmu_integrator.py")
    subprocess.run([sys.executable, "-m", "pythonfmu", "build", "-f", script, "-d", str(d)], cwd=d, check=True,
                   capture_output=True, env=dict(os.environ, PYTHONDONTWRITEBYTECODE="1"))
    return d / "PyIntegrator.fmu"


def closed_form(t, p):
    y = p["y0"] + p["u"] * t + p["amp"] * np.sin(p["omega"] * t)
    rising = (np.cos(p["omega"] * t) > 0) != p["invert"]
    return y, rising


def test_pythonfmu_fmu_gives_fmpys_results(pythonfmu_fmu, tmp_path):
    md = read_model_description(str(pythonfmu_fmu))
    assert md.generationTool.startswith("PythonFMU")
    outputs = ["y", "steps", "ticks", "rising"]
    types = {v.name: v.type for v in md.modelVariables}
    assert {types[o] for o in outputs} == {"Real", "Integer", "Boolean"}

    ref = simulate_fmu(str(pythonfmu_fmu), stop_time=PY_STOP, output_interval=PY_H, start_values=PY_PARAMS,
                       output=outputs)

    env = dict(os.environ, LD_PRELOAD=" ".join(filter(None, [libpython(), os.environ.get("LD_PRELOAD")])))
    params = [a for k, v in PY_PARAMS.items() for a in ("--param", f"PyIntegrator.{k}={str(v).lower()}")]
    orchestrator(["--fmu", str(pythonfmu_fmu), "--stop", str(PY_STOP), "--step", str(PY_H), "--out", "out",
                  "--columns", ",".join(f"PyIntegrator.{o}" for o in outputs), *params], cwd=tmp_path, env=env)
    res = read_csv(tmp_path / "out" / "results.csv")

    # Same grid, row for row: t = 0 (after initialization) then the end of every step.
    n = round(PY_STOP / PY_H) + 1
    assert len(ref) == n and len(res["time"]) == n
    assert max_diff(res["time"], ref["time"]) < 1e-12
    assert max_diff(res["time"], np.arange(n) * PY_H) < 1e-12

    # Both masters record at t the outputs computed by the step that ends at t: the closed form
    # at the row's own time holds in both (a row recorded one step late is off by u h = 2.5e-3).
    y, rising = closed_form(res["time"], PY_PARAMS)
    assert max_diff(res["PyIntegrator.y"], y) < TOL
    assert max_diff(ref["y"], y) < TOL
    print("orchestrator vs fmpy, pythonfmu y: max |diff|", max_diff(res["PyIntegrator.y"], ref["y"]),
          "time", max_diff(res["time"], ref["time"]))
    assert max_diff(res["PyIntegrator.y"], ref["y"]) < TOL
    # Integers and Booleans exactly; the step counter shows one doStep per row in both.
    assert np.array_equal(res["PyIntegrator.steps"], np.arange(n))
    assert np.array_equal(res["PyIntegrator.steps"], ref["steps"])
    assert np.array_equal(res["PyIntegrator.ticks"], np.arange(n) // PY_PARAMS["period"])
    assert np.array_equal(res["PyIntegrator.ticks"], ref["ticks"])
    assert np.array_equal(res["PyIntegrator.rising"], ref["rising"].astype(float))
    assert np.array_equal(ref["rising"], rising)
    assert 0 < ref["rising"].sum() < n  # the Boolean does switch (invert applied: False at t = 0)
    assert not ref["rising"][0]


def test_pythonfmu_binary_without_libpython_is_a_clean_load_error(pythonfmu_fmu, tmp_path):
    # pythonfmu's export library does not link libpython (it expects a Python host process), so
    # without LD_PRELOAD the dlopen fails: exit code 2, one line naming the binary, no output dir.
    env = {k: v for k, v in os.environ.items() if k != "LD_PRELOAD"}
    out = orchestrator(["--fmu", str(pythonfmu_fmu), "--stop", "0.1", "--out", "out"], cwd=tmp_path, env=env,
                       expect=2)
    msg = out.stderr.strip()
    assert len(msg.splitlines()) == 1, msg
    assert "binaries/linux64/PyIntegrator.so" in msg and "undefined symbol: _Py" in msg, msg
    assert not (tmp_path / "out").exists()


# ---------------------------------------------------------- 2. libcosim vs orchestrator Jacobi

SIG = ["a.x", "a.v", "a.a", "b.x", "b.v", "b.a"]
SSD_H, SSD_STOP = 0.005, 10.0
SSD_PARAMS = {"a": {"x0": 0.1, "v0": 0.2}, "b": {"m": 2.0, "k": 20.0, "c": 0.8, "x0": -0.05}}


@pytest.fixture(scope="module")
def ssd(tmp_path_factory):
    d = tmp_path_factory.mktemp("ssd")
    shutil.copy(fmu_path("Oscillator"), d / "Oscillator.fmu")
    shutil.copy(DATA / "two_oscillators.ssd", d / "SystemStructure.ssd")
    return d / "SystemStructure.ssd"


def run_libcosim(ssd_file):
    """libcosim's own reading of the SSD (step from the OSP annotation): every sample of SIG."""
    log_output_level(CosimLogLevel.WARNING)
    ex = CosimExecution.from_ssp_file(str(ssd_file))
    obs = CosimObserver.create_time_series()
    ex.add_observer(observer=obs)
    index = {i.name.decode(): i.index for i in ex.slave_infos()}
    refs = {s: {v.name.decode(): v.reference for v in ex.slave_variables(slave_index=i)} for s, i in index.items()}
    for name in SIG:
        s, v = name.split(".")
        assert obs.start_time_series(index[s], refs[s][v], CosimVariableType.REAL)
    assert ex.simulate_until(target_time=round(SSD_STOP * 1e9))
    n = round(SSD_STOP / SSD_H)
    out = {}
    for name in SIG:
        s, v = name.split(".")
        # libcosimpy 0.0.6 drops as many samples from the end as there are step numbers equal
        # to 0 (meant for unfilled slots), which loses one whenever step 0 is included: read
        # step 0 with one spare slot, then steps 1..n.
        t0, s0, x0 = obs.time_series_real_samples(index[s], refs[s][v], from_step=0, sample_count=2)
        t, st, x = obs.time_series_real_samples(index[s], refs[s][v], from_step=1, sample_count=n)
        assert list(s0) == [0] and list(st) == list(range(1, n + 1))
        out["time_ns"] = np.array([*t0, *t], dtype=np.int64)
        out[name] = np.array([*x0, *x])
    return out


def reference_master(algorithm, times, steps):
    """Jacobi or Gauss-Seidel (a before b) on fmpy's FMU2Slave: doStep(times[n], steps[n])."""
    path = fmu_path("Oscillator")
    md = read_model_description(path)
    unzipped = extract(path)
    vr = {v.name: v.valueReference for v in md.modelVariables}
    other = {"a": "b", "b": "a"}
    slaves = {}
    try:
        for name, params in SSD_PARAMS.items():
            s = FMU2Slave(guid=md.guid, unzipDirectory=unzipped, modelIdentifier="Oscillator", instanceName=name)
            s.instantiate()
            s.setupExperiment(startTime=0.0, stopTime=SSD_STOP)
            s.setReal([vr[k] for k in params], list(params.values()))
            slaves[name] = s

        def x(name):
            return slaves[name].getReal([vr["x"]])[0]

        for s in slaves.values():
            s.enterInitializationMode()
        for name, s in slaves.items():
            s.setReal([vr["F"]], [x(other[name])])
        for s in slaves.values():
            s.exitInitializationMode()

        def record():
            return [v for n in ("a", "b") for v in slaves[n].getReal([vr["x"], vr["v"], vr["a"]])]

        # Outputs are recorded after the step and before the exchange, as libcosim and the
        # orchestrator do: the feedthrough output a at t is computed with the F of the step.
        rows = [record()]
        for t, h in zip(times, steps):
            if algorithm == "jacobi":  # all step from the inputs of the last point, then exchange
                for s in slaves.values():
                    s.doStep(currentCommunicationPoint=t, communicationStepSize=h)
                rows.append(record())
                new = {n: x(other[n]) for n in slaves}
                for n, s in slaves.items():
                    s.setReal([vr["F"]], [new[n]])
            else:  # a steps, then b steps with a's new x
                for n, s in slaves.items():
                    s.setReal([vr["F"]], [x(other[n])])
                    s.doStep(currentCommunicationPoint=t, communicationStepSize=h)
                rows.append(record())
        return dict(zip(SIG, np.array(rows).T))
    finally:
        for s in slaves.values():
            s.terminate()
            s.freeInstance()
        shutil.rmtree(unzipped, ignore_errors=True)


def orchestrator_grid(n, h=SSD_H):
    """The orchestrator's communication points (k / (1/h)) and its step sizes (h exactly)."""
    return np.arange(n) / round(1 / h), np.full(n, h)


def run_ssd(ssd_file, algorithm, step=None):
    out = f"out-{algorithm}-{step}"
    args = ["--ssp", ssd_file.name, "--algorithm", algorithm, "--out", out]
    orchestrator(args + (["--step", str(step)] if step else []), cwd=ssd_file.parent)
    return read_csv(ssd_file.parent / out / "results.csv")


def test_libcosim_and_orchestrator_jacobi_agree_on_the_same_ssd(ssd):
    lc = run_libcosim(ssd)
    jac = run_ssd(ssd, "jacobi")
    n = round(SSD_STOP / SSD_H)
    assert len(jac["time"]) == n + 1 and len(lc["time_ns"]) == n + 1
    # Same communication points: libcosim's integer nanoseconds, the orchestrator's seconds.
    assert np.array_equal(np.round(jac["time"] * 1e9).astype(np.int64), lc["time_ns"])
    # The SSD's parameter bindings reached both: initial values, then the coupled motion.
    for m in (jac, lc):
        assert (m["a.x"][0], m["a.v"][0], m["b.x"][0], m["b.v"][0]) == (0.1, 0.2, -0.05, 0.0)
    # Every output at every point, including the feedthrough output a, which both record with
    # the force the step was taken with (the new F is set after the outputs are read).
    diffs = {s: max_diff(jac[s], lc[s]) for s in SIG}
    print("orchestrator jacobi vs libcosim, max |diff|:", diffs)
    assert max(diffs.values()) < TOL, diffs

    # The residual is libcosim's step size, t(n+1) - t(n) from integer nanoseconds in doubles,
    # which is 0.005 only up to an ulp of t; the orchestrator steps 0.005 exactly. The same
    # Jacobi master over fmpy reproduces each run bit for bit from its own step sizes.
    t_lc = lc["time_ns"] / 1e9
    ref = reference_master("jacobi", t_lc[:-1], np.diff(t_lc))
    assert all(np.array_equal(ref[s], lc[s]) for s in SIG), {s: max_diff(ref[s], lc[s]) for s in SIG}
    ref = reference_master("jacobi", *orchestrator_grid(n))
    assert all(np.array_equal(ref[s], jac[s]) for s in SIG), {s: max_diff(ref[s], jac[s]) for s in SIG}


def test_gauss_seidel_differs_from_jacobi_by_the_one_step_lag(ssd):
    n = round(SSD_STOP / SSD_H)
    jac, gs = run_ssd(ssd, "jacobi"), run_ssd(ssd, "gauss-seidel")
    # Gauss-Seidel is Jacobi except that b, stepping after a, reads a.x at the end of the step
    # rather than at its start: the same master over fmpy with only that change gives it exactly.
    # (Both x have no feedthrough, so either order is valid; the orchestrator breaks the tie by
    # declaration order, a first.)
    ref = reference_master("gauss-seidel", *orchestrator_grid(n))
    assert all(np.array_equal(ref[s], gs[s]) for s in SIG), {s: max_diff(ref[s], gs[s]) for s in SIG}

    # First step: a steps with the same input in both, so it is identical; b's force differs by
    # dF = a.x(h) - a.x(0), which over one step of length h moves b.v by dF h / m_b (to within the
    # spring and damper's change over the step, c h / m_b and k h^2 / m_b: under 1 %).
    for s in ("a.x", "a.v", "a.a"):
        assert gs[s][1] == jac[s][1]
    dF = jac["a.x"][1] - jac["a.x"][0]
    dv = gs["b.v"][1] - jac["b.v"][1]
    print("first step: dF", dF, "b.v lag", dv, "/ (dF h / m_b) =", dv / (dF * SSD_H / SSD_PARAMS["b"]["m"]))
    assert dF != 0 and dv == pytest.approx(dF * SSD_H / SSD_PARAMS["b"]["m"], rel=0.01), (dv, dF)
    assert gs["b.a"][1] - jac["b.a"][1] == pytest.approx(dF / SSD_PARAMS["b"]["m"], rel=0.01)

    # Over the run the lag is a first-order error in h: nonzero, 1e7 times the rounding, halved
    # with half the step (compared at the common points t = k 0.005).
    lag = {s: max_diff(gs[s], jac[s]) for s in SIG}
    jac2, gs2 = run_ssd(ssd, "jacobi", SSD_H / 2), run_ssd(ssd, "gauss-seidel", SSD_H / 2)
    assert np.array_equal(jac2["time"][::2], jac["time"])
    lag2 = {s: max_diff(gs2[s][::2], jac2[s][::2]) for s in SIG}
    print("gauss-seidel vs jacobi, max |diff| at h:", lag, "at h/2:", lag2)
    for s in SIG:
        assert lag[s] > 1e-6, (s, lag[s])  # measured 1e-5 (a.x) to 3e-3 (b.a)
        assert 1.8 < lag[s] / lag2[s] < 2.2, (s, lag[s], lag2[s])


# ------------------------------------------------------------------ 3. fixture vs fmpy

OSC_SET = {"F": 2.0, "m": 1.5, "k": 30.0, "c": 0.6, "x0": 0.05, "v0": -0.1}
OSC_H, OSC_STOP = 0.005, 10.0


def test_fixture_with_its_input_and_parameters_set_gives_fmpys_results(tmp_path):
    fmu = fmu_path("Oscillator")
    ref = simulate_fmu(fmu, stop_time=OSC_STOP, output_interval=OSC_H, start_values=OSC_SET, output=["x", "v", "a"])
    params = [a for k, v in OSC_SET.items() for a in ("--param", f"Oscillator.{k}={v}")]
    orchestrator(["--fmu", fmu, "--stop", str(OSC_STOP), "--out", "out", *params], cwd=tmp_path)
    res = read_csv(tmp_path / "out" / "results.csv")
    n = round(OSC_STOP / OSC_H) + 1
    assert len(ref) == n and len(res["time"]) == n
    assert max_diff(res["time"], ref["time"]) < 1e-12
    diffs = {s: max_diff(res[f"Oscillator.{s}"], ref[s]) for s in ("x", "v", "a")}
    print("orchestrator vs fmpy, fixture:", diffs)
    assert max(diffs.values()) < TOL, diffs
    # Every setting took effect: the initial state, the input in a(0), the static deflection F/k
    # the damped motion settles to, and the damped period 2 pi / sqrt(k/m - (c/2m)^2).
    F, m, k, c, x0, v0 = (OSC_SET[s] for s in ("F", "m", "k", "c", "x0", "v0"))
    assert (res["Oscillator.x"][0], res["Oscillator.v"][0]) == (x0, v0)
    assert res["Oscillator.a"][0] == pytest.approx((F - c * v0 - k * x0) / m, rel=1e-14)
    sigma, wd = c / (2 * m), math.sqrt(k / m - (c / (2 * m)) ** 2)
    t = res["time"]
    e0 = x0 - F / k
    xa = F / k + np.exp(-sigma * t) * (e0 * np.cos(wd * t) + (v0 + sigma * e0) / wd * np.sin(wd * t))
    assert max_diff(res["Oscillator.x"], xa) < 1e-9
