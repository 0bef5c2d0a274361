"""The printer system in third-party tools: libcosim and fmpy run the project's four
FMUs (the plants, the instruments, the controller) and its SSP file, and give the
orchestrator's results.

Settings, the same in every tool: the spiral at 0.3 m/s with the seeded turbulence
(Controller.trajectory = "spiral", Controller.speed = 0.3, Coarse.wind_mode = "model"),
misaligned anchors, H-infinity off, the other controllers at their default (on), the realistic
instruments and drives, 5 ms, 60 s (12 000 steps). They are written into the shipped
SystemStructure.ssd as SSP ParameterBindings, so libcosim and the orchestrator read the same
file.

1. libcosim (`CosimExecution.from_ssp_file`) runs that SSD; every common output agrees with
   `orchestrator run --algorithm jacobi` at every communication point. (The shipped SSD with the
   values set through libcosim's *_initial_value API gives the same run bit for bit.)
2. A Jacobi master written here over fmpy's FMU2Slave (printer_tools.run_fmpy_master) gives the
   orchestrator's Jacobi results bit for bit, and libcosim's bit for bit when given libcosim's
   step sizes: that is what the residual between libcosim and the orchestrator is.
3. fmpy's simulate_fmu runs each FMU alone with its inputs recorded from an orchestrator run
   (Jacobi and Gauss-Seidel) and gives that run's outputs.
4. Negative checks: a one-step lag (Gauss-Seidel against Jacobi) and a missed parameter (no wind
   binding) are far outside the tolerance. And a positive one: the Controller, a sampled
   controller, gives the same outputs bit for bit whether its inputs arrive as a Gauss-Seidel or
   as a Jacobi master hands them over.
5. FMI cross-check folders (modelica/fmi-cross-check layout) generated from the Jacobi run pass
   `python -m fmpy.cross_check.validate_vendor_repo`, which also fails a broken one.
6. The issue's master check: on the default scenario the nozzle stays within 1 mm under the
   orchestrator's Gauss-Seidel and Jacobi masters and in libcosim.

Every system run is the full 60 s; the cross-check folders hold 5 s. What each comparison
measures is printed (`pytest -s`) and recorded in docs/third-party-tools.md, section 4.
"""

import functools

import numpy as np
import pytest
from fmpy import read_model_description, simulate_fmu

import printer_tools as pt

STOP = 60.0
N = round(STOP / pt.H) + 1  # rows: t = 0 and the end of each of the 12 000 steps

# Tolerance, per output column, as a fraction of the largest change of that column over one
# communication step in the orchestrator's run: |other - orchestrator| <= TOL * max_k |y(k+1) - y(k)|.
#
# Why this scale: the bugs a cross-check must catch (a row recorded one step early or late, an
# input from the wrong step, a connection lagging by one step, a parameter not applied) move a
# signal by about one step's change or more, whatever its unit; measured below, Gauss-Seidel
# against Jacobi (which differ only in which connections lag one step) is at least 0.023 of a
# step's change on every closed-loop output of the plants and the Controller. What the masters
# may differ by is rounding: libcosim and fmpy step by t(n+1) - t(n) (integer nanoseconds, resp.
# (n+1) h - n h), up to 7e-15 s off the orchestrator's exact h. Measured over the 60 s: the worst
# columns are those that barely move, z_A (1e-9 m per step) and through the stiff crane cable
# (3.8 MN/m: one ulp of z_A is 8e-10 N) crane_tension and vz_A: 8.8e-6, 8.5e-6, 6.5e-6 of their
# step change; every other column stays below 4.8e-6, the instruments' readings below 1.7e-6.
# (The encoders are set to 2^30 counts in pt.PARAMS: at their 8192 the rounding flips a count
# now and then, a discontinuity the loop carries on to some tenths of a step's change.)
# 1e-4 is 11 times the worst measured residual and over 100 times below the smallest lag.
# A column that never changes (H-infinity off, deflection off) must agree exactly.
TOL = 1e-4


def step_scale(ref, columns):
    return {c: float(np.max(np.abs(np.diff(ref[c])))) for c in columns}


def lag_fractions(ref, other, columns):
    """max |other - ref| per column, in units of the column's largest one-step change in ref
    (inf for a difference in a column that never changes, 0 for none)."""
    scale = step_scale(ref, columns)
    out = {}
    for c in columns:
        d = float(np.max(np.abs(np.asarray(other[c], float) - ref[c])))
        out[c] = d / scale[c] if scale[c] else (np.inf if d else 0.0)
    return out


def assert_agree(ref, other, columns, label):
    fr = lag_fractions(ref, other, columns)
    worst = sorted(fr, key=fr.get, reverse=True)[:4]
    print(f"{label}: {len(columns)} columns, worst |diff| / one-step change:",
          ", ".join(f"{c} {fr[c]:.2e}" for c in worst))
    bad = {c: fr[c] for c in columns if fr[c] > TOL}
    assert not bad, f"{label}: outside {TOL} of a step's change: {bad}"
    return fr


@functools.cache
def outputs_of(kind):
    """Every output of FMI type `kind` ("Real", "Boolean") of the printer's FMUs, as Comp.var."""
    cols = []
    for comp, model in pt.FMU_OF.items():
        md = read_model_description(str(pt.FMU_DIR / f"{model}.fmu"))
        cols += [f"{comp}.{v.name}" for v in md.modelVariables if v.causality == "output" and v.type == kind]
    return tuple(cols)


# ------------------------------------------------------------------------------ fixtures


@pytest.fixture(scope="module")
def work(tmp_path_factory):
    return tmp_path_factory.mktemp("printer-crosscheck")


@pytest.fixture(scope="module")
def ssd(work):
    return pt.write_system(work / "system")


@pytest.fixture(scope="module")
def jacobi(ssd, work):
    return pt.run_orchestrator(ssd, work / "jacobi", STOP, algorithm="jacobi")[0]


@pytest.fixture(scope="module")
def gauss_seidel(ssd, work):
    return pt.run_orchestrator(ssd, work / "gauss-seidel", STOP, algorithm="gauss-seidel")[0]


@pytest.fixture(scope="module")
def libcosim(ssd):
    return pt.run_libcosim(ssd, STOP)[0]


# ----------------------------------------------------------------- the system, the settings


def test_the_bindings_written_for_libcosim_are_the_orchestrators_param_flags(ssd, jacobi, work):
    # The shipped printer.ssp with the settings as --param flags gives the run on the SSD with
    # the settings as ParameterBindings bit for bit: the file libcosim reads says what we mean.
    flags, _ = pt.run_orchestrator(pt.SSP, work / "flags", STOP, algorithm="jacobi", params=pt.PARAMS)
    assert list(flags) == list(jacobi)
    assert all(np.array_equal(flags[c], jacobi[c]) for c in jacobi)
    # and every setting took effect: the spiral at 0.3 m/s (path length 0.3 m/s x 60 s less the
    # ramp-in; the default 0.1 m/s would give a third), the turbulence (zero when off),
    # H-infinity off, the PI and feed-forward on, the unit tracking within 5 mm on the misaligned
    # anchors (its largest error is in the first seconds, while the identification converges).
    path = np.sum(np.hypot(np.diff(jacobi["Controller.x_ref"]), np.diff(jacobi["Controller.y_ref"])))
    assert 17.5 < path < 18.0, path
    assert np.max(np.hypot(jacobi["Coarse.F_wind_x"], jacobi["Coarse.F_wind_y"])) > 50.0
    for i in range(1, 5):
        assert not jacobi[f"Controller.tau_hinf_{i}"].any()
        assert np.ptp(jacobi[f"Controller.tau_pi_{i}"]) > 1.0 and np.ptp(jacobi[f"Controller.tau_ff_{i}"]) > 1.0
    assert pt.coarse_error(jacobi).max() < 5e-3


# -------------------------------------------------------------------- 1. libcosim vs Jacobi


def test_libcosim_runs_the_projects_ssp_and_matches_orchestrator_jacobi(jacobi, libcosim):
    # Same communication points: libcosim's integer nanoseconds are the orchestrator's k / 200.
    assert len(libcosim["time_ns"]) == N and len(jacobi["time"]) == N
    assert np.array_equal(np.round(jacobi["time"] * 1e9).astype(np.int64), libcosim["time_ns"])
    cols = pt.common_columns(jacobi, libcosim)
    # Every Real output of the four FMUs (libcosim's time series holds Reals only).
    assert sorted(cols) == sorted(outputs_of("Real")), len(cols)
    fr = assert_agree(jacobi, libcosim, cols, "libcosim vs orchestrator jacobi")
    assert 0 < max(fr.values())  # not the same run twice: the step-size rounding shows
    # The Booleans at the last point; no cable went slack, the legs stayed in stroke.
    for b in outputs_of("Boolean"):
        assert libcosim[f"{b}@end"] == jacobi[b][-1], b
    for b in ("Coarse.slack", "Fine.stroke_exceeded"):
        assert jacobi[b][-1] == 0.0, b


def test_libcosim_initial_values_on_the_shipped_ssd_equal_the_bindings(libcosim, work):
    # The other way to give libcosim the settings: the shipped SystemStructure.ssd unchanged,
    # the values through its API (string/real/boolean_initial_value). Same run, bit for bit.
    plain = pt.write_system(work / "plain", params={})
    res, _ = pt.run_libcosim(plain, STOP, initial_values=pt.PARAMS)
    cols = pt.common_columns(libcosim, res)
    assert len(cols) == len(outputs_of("Real")) + len(outputs_of("Boolean"))  # the Booleans at the end
    assert all(np.array_equal(res[c], libcosim[c]) for c in cols)


def test_the_libcosim_residual_is_its_step_sizes(ssd, jacobi, libcosim):
    # libcosim steps by t(n+1) - t(n) from integer nanoseconds, which is 0.005 only to within
    # an ulp of t. The Jacobi master over fmpy, given those step sizes, reproduces libcosim bit
    # for bit; given 0.005 exactly, the orchestrator (next test). So the residual of the
    # previous test is rounding of the step size, amplified by the stiff plants, and nothing else.
    h = np.diff(libcosim["time"])
    assert np.any(h != pt.H) and np.max(np.abs(h - pt.H)) < 1e-14
    replay, _ = pt.run_fmpy_master(ssd, STOP, times=libcosim["time"])
    cols = pt.common_columns(libcosim, replay)
    assert len(cols) == len(outputs_of("Real"))
    diff = {c: float(np.max(np.abs(replay[c] - libcosim[c]))) for c in cols}
    assert max(diff.values()) == 0.0, {c: d for c, d in diff.items() if d}


# ------------------------------------------------------- 2. the fmpy master vs the orchestrator


def test_fmpy_master_gives_orchestrator_jacobi_bit_for_bit(ssd, jacobi):
    # A third master, wired from the SSD's connections, sharing nothing with the orchestrator
    # but the FMUs: same initialization, same exchange, same grid -> the same doubles.
    mine, _ = pt.run_fmpy_master(ssd, STOP)
    assert np.array_equal(mine["time"], jacobi["time"])
    cols = pt.common_columns(jacobi, mine)
    assert sorted(cols) == sorted(outputs_of("Real") + outputs_of("Boolean"))
    diff = {c: float(np.max(np.abs(mine[c] - jacobi[c]))) for c in cols}
    print("fmpy master vs orchestrator jacobi: max |diff| over all columns", max(diff.values()))
    assert max(diff.values()) == 0.0, {c: d for c, d in diff.items() if d}


# ---------------------------------------------------------------------- negative checks


def test_a_one_step_lag_is_far_outside_the_tolerance(jacobi, gauss_seidel):
    # Gauss-Seidel is Jacobi with the plants' outputs reaching the Fine stage and the
    # instruments one step earlier: the size of a one-step-lag bug in the plants' coupling.
    # (The Controller samples the frame of each step's start, so it reads the same frames under
    # both, but for the encoders' and load cells' samples, 4 ms older under Jacobi.) On every
    # output of the plants and the Controller that the loop closes through it is at least 0.01
    # of a step's change (100 TOL); the open-loop ones (reference, the extruder's printing,
    # wind, H-infinity off, deflection off, the clocks and the trackers' stamps, flags that
    # never rose) are identical.
    # The identified anchor offsets, and the pre-tension computed on them, jump by the
    # misalignment in the first step (the identification's calibration at rest), and that jump
    # is their one-step scale: a lag of the slow refinement after it is small against it, so
    # they sit in neither group (libcosim and fmpy must still agree on them, above). Neither do
    # the instruments' readings: their one-step change is their noise (50 um on a tracker),
    # against which a lag of the signal under it is small.
    cols = [c for c in pt.common_columns(jacobi, gauss_seidel)
            if not c.split(".")[1].startswith(("anchor_d", "tau_pre")) and not c.endswith("_meas")]
    fr = lag_fractions(jacobi, gauss_seidel, cols)
    open_loop = {c for c in cols if c.split(".")[1].startswith(
        ("x_ref", "y_ref", "printing", "tau_hinf", "deflection", "F_wind", "wind_speed", "slack", "stroke", "time_",
         "frame_time", "tracker_")) or c.endswith("_limited")}
    print("gauss-seidel vs jacobi, smallest closed-loop |diff| / one-step change:",
          sorted((fr[c], c) for c in cols if c not in open_loop)[:3])
    assert all(fr[c] == 0.0 for c in open_loop), {c: fr[c] for c in open_loop if fr[c]}
    assert all(fr[c] > 100 * TOL for c in cols if c not in open_loop), \
        {c: fr[c] for c in cols if c not in open_loop and fr[c] <= 100 * TOL}


def test_a_missed_parameter_is_far_outside_the_tolerance(jacobi, work):
    # libcosim on the SSD without the Coarse binding (wind_mode stays "off"): the check fails
    # on the wind and on everything the wind moves, even where the controllers compensate it
    # well, as on the nozzle x_B, which the fine stage holds on the track. (Without the Coarse
    # binding the anchors are also aligned, so the identification finds other anchors as well.)
    calm = dict(pt.PARAMS)
    del calm["Coarse"]
    res, _ = pt.run_libcosim(pt.write_system(work / "no-wind", calm), STOP)
    fr = lag_fractions(jacobi, res, pt.common_columns(jacobi, res))
    print("no wind binding, |diff| / one-step change:",
          {c: f"{fr[c]:.3g}" for c in ("Coarse.F_wind_x", "Controller.tau_ff_1", "Coarse.x_A", "Fine.x_B")})
    assert fr["Coarse.F_wind_x"] > 1.0
    for c in ("Controller.tau_ff_1", "Controller.tau_1", "Coarse.x_A", "Coarse.tension_1", "Fine.x_B"):
        assert fr[c] > 10 * TOL, (c, fr[c])
    assert fr["Controller.x_ref"] < TOL  # the reference does not depend on the wind


# ------------------------------------------------------------ 3. each FMU alone in fmpy

FMU_OF = pt.FMU_OF


def recorded_inputs(run, component, ssd, gauss_seidel_order):
    """The inputs `component` got from the orchestrator at each step of `run`, as fmpy's input
    table (one row per time, one column per input, every input of the FMU).

    fmpy's CS loop (fmpy.simulation.simulateCS) calls Input.apply(t) and then doStep(t, h) and
    records the outputs at t + h; Input.apply interpolates linearly between the rows around t,
    which gives a row's value exactly when t is one of the table's times (weight 0 on the row
    before). The table's times are therefore fmpy's own points, k * 0.005 (not k / 200, which
    can differ in the last bit).

    Which row feeds step k (from t_k to t_k+1): in Jacobi every slave steps from the inputs set
    at t_k, i.e. the source's row k. In Gauss-Seidel (order Coarse, Fine, Sensors, Controller) an input
    whose source steps earlier gets the source's row k+1. Initialization always sees row 0, so a
    Gauss-Seidel table needs a time event at t = 0 (two rows at t = 0: fmpy applies the first
    during initialization and the second, after_event=True, before the first step); the leading
    row at -h keeps t = 0 from being the first time, for which Input.interpolate holds the first
    row without looking for an event."""
    if not gauss_seidel_order:
        return pt.jacobi_input_table(run, component, ssd)
    comps, conns = pt.read_system(ssd)
    md = read_model_description(comps[component])
    inputs = [v for v in md.modelVariables if v.causality == "input"]
    source = {dv: (sc, sv) for (sc, sv), (dc, dv) in conns if dc == component}
    order = pt.COMPONENTS
    n = len(run["time"])
    table = np.zeros(n + 2, dtype=[("time", np.float64)] + [(v.name, np.float64) for v in inputs])
    table["time"] = np.concatenate([[-pt.H, 0.0], np.arange(n) * pt.H])
    for v in inputs:
        if v.name not in source:  # not connected (Coarse's external wind): its start value
            table[v.name] = float(v.start)
            continue
        sc, sv = source[v.name]
        col = run[f"{sc}.{sv}"]
        if order.index(sc) < order.index(component):  # stepped before: step k got row k+1
            table[v.name] = np.concatenate([col[:1], col[:1], col[1:], col[-1:]])
        else:  # steps after: step k got row k
            table[v.name] = np.concatenate([col[:1], col[:1], col])
    return table


def simulate_alone(component, table):
    md = read_model_description(pt.FMU_DIR / f"{FMU_OF[component]}.fmu")
    outputs = [v.name for v in md.modelVariables if v.causality == "output"]
    res = simulate_fmu(str(pt.FMU_DIR / f"{FMU_OF[component]}.fmu"), stop_time=STOP, output_interval=pt.H,
                       start_values=pt.PARAMS.get(component, {}), input=table, output=outputs)
    return {"time": res["time"], **{f"{component}.{o}": res[o].astype(float) for o in outputs}}, outputs


@pytest.mark.parametrize("algorithm", ["jacobi", "gauss-seidel"])
@pytest.mark.parametrize("component", pt.COMPONENTS)
def test_each_fmu_alone_in_fmpy_with_recorded_inputs(component, algorithm, ssd, jacobi, gauss_seidel):
    run = jacobi if algorithm == "jacobi" else gauss_seidel
    table = recorded_inputs(run, component, ssd, gauss_seidel_order=algorithm == "gauss-seidel")
    res, outputs = simulate_alone(component, table)
    assert len(res["time"]) == N
    # fmpy's times n * 0.005 and the orchestrator's n / 200 differ by at most a few ulps.
    assert np.max(np.abs(res["time"] - run["time"])) < 1e-13
    cols = [f"{component}.{o}" for o in outputs]
    # Every output, the Sensors' feedthrough readings included: fmpy records them after the
    # step, computed with the inputs applied at the step's start, which is what the
    # orchestrator recorded too (the input table says which inputs those were).
    # Residual: fmpy's step sizes (n+1) h - n h, as for libcosim (measured up to 7.0e-6, again
    # Coarse's crane_tension, z_A, vz_A; below 4e-10 for Fine, 1.5e-12 for the Sensors and
    # 6e-12 for the Controller).
    assert_agree(run, res, cols, f"fmpy alone vs orchestrator {algorithm}, {component}")


def test_the_controller_fed_its_inputs_one_step_late_gives_the_same_outputs_bit_for_bit(ssd, gauss_seidel):
    # In Gauss-Seidel the Controller steps after the instruments and is handed their frame of
    # the end of the step, t_k+1; a Jacobi master hands it the frame of t_k, the start. A
    # sampled controller reads at do_step(t_k) the frame shown at t_k whichever came, so the
    # Controller alone in fmpy, given the Gauss-Seidel run's frames either way, computes the
    # same outputs to the last bit (fmpy's own step sizes in both).
    on_time, outputs = simulate_alone("Controller",
                                      recorded_inputs(gauss_seidel, "Controller", ssd, gauss_seidel_order=True))
    late, _ = simulate_alone("Controller", recorded_inputs(gauss_seidel, "Controller", ssd, gauss_seidel_order=False))
    for o in outputs:
        c = f"Controller.{o}"
        assert np.array_equal(on_time[c], late[c]), c
    # Not the same run twice: the two input tables differ by a step on every frame.
    assert np.ptp(gauss_seidel["Sensors.x_B_meas"]) > 0.1


# ------------------------------------------------------------ 5. FMI cross-check folders


@pytest.mark.filterwarnings("ignore:Please import:DeprecationWarning")  # fmpy's scipy.ndimage.filters import
def test_cross_check_folders_are_accepted_by_fmpys_vendor_repo_validator(ssd, jacobi, work):
    import shutil
    import subprocess
    import sys

    import fmpy

    repo = work / "fmi-cross-check"
    pairs = pt.write_cross_check_repo(repo, jacobi, ssd)
    # The validator (python -m fmpy.cross_check.validate_vendor_repo) checks the layout, the
    # model descriptions, _ref.opt, the CSV headers against the FMUs' variables, every file's
    # size (FMU 10 MB, others 1 MB), and each result against its reference (fmpy's band test).
    p = subprocess.run([sys.executable, "-m", "fmpy.cross_check.validate_vendor_repo", str(repo)],
                       capture_output=True, text=True, timeout=120)
    print(p.stdout)
    assert p.returncode == 0, p.stdout + p.stderr
    assert "0 problems found" in p.stdout and "Validated 4 FMUs and 4 results" in p.stdout
    for model in pt.FMU_OF.values():
        result = repo / "results/2.0/cs/linux64/FMPy" / fmpy.__version__ / "fmi-export/0.1.0" / model
        assert (result / "passed").exists() and (result / f"{model}_out.csv").exists()
    # The band test lets 10 % of the samples out of a 10 % band; ours is the tolerance above.
    for model, (ref, res) in pairs.items():
        cols = list(ref.dtype.names[1:])
        assert np.array_equal(ref["time"], res["time"])
        assert_agree({c: ref[c] for c in cols}, {c: res[c] for c in cols}, cols, f"cross-check {model}")

    # The validator can fail: a reference column naming no variable of the FMU is two problems
    # (the CSV check, and the result missing the reference's signal).
    broken = work / "fmi-cross-check-broken"
    shutil.copytree(repo, broken)
    ref_csv = broken / "fmus/2.0/cs/linux64/fmi-export/0.1.0/Controller/Controller_ref.csv"
    text = ref_csv.read_text()
    ref_csv.write_text(text.replace("tau_1,", "tau_0,", 1))
    p = subprocess.run([sys.executable, "-m", "fmpy.cross_check.validate_vendor_repo", str(broken)],
                       capture_output=True, text=True, timeout=120)
    assert p.returncode == 2 and "2 problems found" in p.stdout and "tau_0" in p.stdout, p.stdout


# ------------------------------------------------------ 6. the nozzle within 1 mm under any master


def test_the_nozzle_stays_within_1_mm_under_gauss_seidel_jacobi_and_libcosim(work):
    # The default scenario (what `orchestrator run` runs: the spiral at 0.3 m/s in turbulent
    # wind, every controller term on, H-infinity included, realistic instruments and drives),
    # written into the SSD for every tool. The Controller samples the instruments' frame of
    # each step's start, so a master's order changes only the plants' own coupling (the fine
    # plant's base pose, exchanged at t + h or at t) and what a 1 ms instrument can be handed.
    system = pt.write_system(work / "default", pt.scenario_params("spiral-wind"))
    runs = {alg: pt.run_orchestrator(system, work / f"default-{alg}", STOP, algorithm=alg)[0]
            for alg in ("gauss-seidel", "jacobi")}
    runs["libcosim"] = pt.run_libcosim(system, STOP)[0]
    worst = {k: float(pt.nozzle_error(r).max()) for k, r in runs.items()}
    print("default scenario, nozzle error max:", {k: f"{w * 1e3:.3f} mm" for k, w in worst.items()})
    assert all(w <= 1e-3 for w in worst.values()), worst
    # libcosim is a Jacobi master: the same run but for its step sizes' rounding (which an
    # encoder count may now and then turn into a reading 0.77 mrad apart).
    assert abs(worst["libcosim"] - worst["jacobi"]) < 0.05e-3, worst
    # Gauss-Seidel and Jacobi: the nozzle's trajectories apart by less than a third of the
    # 1.5 mm the base moves in the one step by which the coupling's exchange differs.
    gs, jacobi = runs["gauss-seidel"], runs["jacobi"]
    apart = np.max(np.hypot(gs["Fine.x_B"] - jacobi["Fine.x_B"], gs["Fine.y_B"] - jacobi["Fine.y_B"]))
    assert apart < 0.5e-3, apart
