"""Run the printer system (CoarseStage, FineStage, Sensors, Controller) in three masters that share
nothing but the FMUs and the project's SSP file, and read every result into the same shape:

- the orchestrator (`orchestrator run --ssp ... --algorithm jacobi|gauss-seidel`), from its CSV;
- libcosim (libcosimpy), which reads the same SystemStructure.ssd itself;
- `run_fmpy_master` (with its `Slave`), a master written here over fmpy's low-level `FMU2Slave`.

Results are dicts {"time": seconds, "Comp.var": array}, one row per communication point
(t = 0 after initialization, then the end of every step), so any two can be compared column by
column. Used by test_printer_crosscheck.py and bench_masters.py.
"""

import csv
import ctypes
import os
import pathlib
import re
import shutil
import subprocess
import time as _time
import xml.etree.ElementTree as ET
import zipfile

import numpy as np
from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave

ROOT = pathlib.Path(__file__).resolve().parents[2]
FMU_DIR = pathlib.Path(os.environ.get("FMU_DIR", ROOT / "target" / "fmu"))
SSP = FMU_DIR / "printer.ssp"
H = 0.005  # the system's communication step (the SSD's OSP annotation says the same)
COMPONENTS = ["Coarse", "Fine", "Sensors", "Controller"]  # declaration order in the SSD

# The spiral at 0.3 m/s with the seeded turbulence, H-infinity off, every other controller at
# its default (on), the realistic instruments and drives (the FMUs' defaults). Given to every
# tool explicitly: the orchestrator's scenarios exist only in the orchestrator.
PARAMS = {
    "Controller": {"trajectory": "spiral", "speed": 0.3, "enable_hinf": False},
    # Every anchor misaligned, so the Controller's anchor identification (identify_anchors, on
    # by default) has something to find and its outputs are signals, not rounding noise.
    "Coarse": {"wind_mode": "model", "anchor_dx_1": 0.2, "anchor_dy_2": 0.1, "anchor_dy_3": -0.15,
               "anchor_dx_4": -0.1},
    # The encoders' quantization is the loop's one discontinuity: with 8192 counts the last-bit
    # differences of the masters' step sizes flip a count (0.77 mrad) now and then, and the
    # loop carries that on, far above rounding. At 2^30 counts a flip is a few nrad.
    "Sensors": {"encoder_counts": 1 << 30},
}

NS = {
    "ssd": "http://ssp-standard.org/SSP1/SystemStructureDescription",
    "ssc": "http://ssp-standard.org/SSP1/SystemStructureCommon",
    "ssv": "http://ssp-standard.org/SSP1/SystemStructureParameterValues",
}


# ------------------------------------------------------------------------------- the SSP


def ssv_type(value):
    if isinstance(value, bool):
        return "Boolean", str(value).lower()
    if isinstance(value, int):
        return "Integer", str(value)
    if isinstance(value, float):
        return "Real", repr(value)
    return "String", value


def write_system(directory, params=PARAMS, ssp=SSP):
    """Unzips the shipped printer.ssp into `directory` and writes `params` into its
    SystemStructure.ssd as inline SSP ParameterBindings (one per component, after its
    Connectors, as SSP 1.0 orders them). Returns the path of the .ssd, which both libcosim and
    the orchestrator read: the same file, the same parameter values."""
    directory = pathlib.Path(directory)
    with zipfile.ZipFile(ssp) as z:
        z.extractall(directory)
    path = directory / "SystemStructure.ssd"
    text = path.read_text()
    if 'xmlns:ssv=' not in text:
        text = text.replace('xmlns:ssc=', f'xmlns:ssv="{NS["ssv"]}"\n    xmlns:ssc=', 1)
    for comp, values in params.items():
        body = "".join(
            f'<ssv:Parameter name="{name}"><ssv:{t} value="{v}"/></ssv:Parameter>'
            for name, (t, v) in ((n, ssv_type(x)) for n, x in values.items()))
        binding = (f"\n        <ssd:ParameterBindings><ssd:ParameterBinding><ssd:ParameterValues>"
                   f'<ssv:ParameterSet version="1.0" name="{comp}-parameters"><ssv:Parameters>{body}'
                   f"</ssv:Parameters></ssv:ParameterSet></ssd:ParameterValues></ssd:ParameterBinding>"
                   f"</ssd:ParameterBindings>")
        text, n = re.subn(f'(<ssd:Component name="{comp}"[^>]*>.*?</ssd:Connectors>)',
                          lambda m: m.group(1) + binding, text, count=1, flags=re.S)
        assert n == 1, f"component {comp} not found in {ssp}"
    path.write_text(text)
    return path


def scenario_params(name):
    """A shipped scenario, systems/scenarios/NAME.ssv, as {component: {variable: value}} with the
    values typed as the file declares them (for write_system and the orchestrator's --param)."""
    root = ET.parse(ROOT / "systems" / "scenarios" / f"{name}.ssv").getroot()
    out = {}
    for p in root.iter(f"{{{NS['ssv']}}}Parameter"):
        comp, var = p.get("name").split(".", 1)
        (value,) = list(p)
        kind, text = value.tag.split("}")[1], value.get("value")
        out.setdefault(comp, {})[var] = {"Real": float, "Integer": int, "Boolean": lambda x: x == "true",
                                         "String": str}[kind](text)
    return out


def nozzle_error(run):
    """The true nozzle error |(x_B - x_ref, y_B - y_ref)| of a run at every point (m)."""
    return np.hypot(run["Fine.x_B"] - run["Controller.x_ref"], run["Fine.y_B"] - run["Controller.y_ref"])


def coarse_error(run):
    """The true coarse error |(x_A - x_ref, y_A - y_ref)| at every point (m)."""
    return np.hypot(run["Coarse.x_A"] - run["Controller.x_ref"], run["Coarse.y_A"] - run["Controller.y_ref"])


def read_system(ssd):
    """Components (name -> FMU path) and connections ((from comp, var), (to comp, var)) of an SSD."""
    ssd = pathlib.Path(ssd)
    root = ET.parse(ssd).getroot()
    system = root.find("ssd:System", NS)
    comps = {c.get("name"): str(ssd.parent / c.get("source"))
             for c in system.find("ssd:Elements", NS).findall("ssd:Component", NS)}
    conns = [((c.get("startElement"), c.get("startConnector")), (c.get("endElement"), c.get("endConnector")))
             for c in system.find("ssd:Connections", NS).findall("ssd:Connection", NS)]
    return comps, conns


# ------------------------------------------------------------------------ the orchestrator


def orchestrator_binary():
    if os.environ.get("ORCHESTRATOR"):
        return os.path.abspath(os.environ["ORCHESTRATOR"])
    exe = ROOT / "target" / "release" / "orchestrator"
    if not exe.exists():
        subprocess.run(["cargo", "build", "--quiet", "--release", "-p", "orchestrator"], cwd=ROOT, check=True)
    return str(exe)


def run_orchestrator(system, out, stop, algorithm="jacobi", params=None):
    """`orchestrator run --ssp system --scenario none` (the file's own values, plus `params` as
    --param flags); returns (results, wall seconds of the whole process)."""
    args = [orchestrator_binary(), "run", "--ssp", str(system), "--scenario", "none", "--algorithm", algorithm,
            "--stop", str(stop), "--out", str(out)]
    for comp, values in (params or {}).items():
        for name, v in values.items():
            args += ["--param", f"{comp}.{name}={str(v).lower() if isinstance(v, bool) else v}"]
    t0 = _time.perf_counter()
    p = subprocess.run(args, capture_output=True, text=True, timeout=300)
    wall = _time.perf_counter() - t0
    assert p.returncode == 0, f"{' '.join(args)} -> {p.returncode}\n{p.stdout}\n{p.stderr}"
    return read_csv(pathlib.Path(out) / "results.csv"), wall


def read_csv(path):
    """results.csv as {column: float array} (Booleans as 0/1)."""
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    data = np.array([[float(v) for v in r] for r in rows[1:]])
    return {name: data[:, i] for i, name in enumerate(rows[0])}


# ------------------------------------------------------------------------------- libcosim


def run_libcosim(ssd, stop, initial_values=None):
    """libcosim's own reading of the SSD (step from the OSP annotation, parameter bindings, its
    fixed-step Jacobi algorithm). Every Real output at every communication point, plus
    "time_ns" (libcosim's integer nanoseconds) and "time"; Boolean outputs (libcosim's time
    series holds only Reals and Integers) at the last point, as "Comp.var@end".
    `initial_values` ({component: {variable: value}}) are set through libcosim's API
    (real/integer/boolean/string_initial_value) instead of, or on top of, the SSD's bindings.
    Returns (results, wall seconds: {"load": from_ssp_file and observers, "run": simulate_until,
    "read": reading the samples out through libcosimpy})."""
    from libcosimpy.CosimEnums import CosimVariableCausality, CosimVariableType
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
    from libcosimpy.CosimObserver import CosimObserver

    log_output_level(CosimLogLevel.WARNING)
    t_load = _time.perf_counter()
    ex = CosimExecution.from_ssp_file(str(ssd))
    n = round(stop / H)
    # Without a buffer size libcosim keeps only the last 10 000 samples per variable.
    series = CosimObserver.create_time_series(buffer_size=n + 1)
    last = CosimObserver.create_last_value()
    ex.add_observer(observer=series)
    ex.add_observer(observer=last)
    index = {i.name.decode(): i.index for i in ex.slave_infos()}
    for comp, values in (initial_values or {}).items():
        refs = {v.name.decode(): v for v in ex.slave_variables(slave_index=index[comp])}
        for name, value in values.items():
            setter = {CosimVariableType.REAL.value: ex.real_initial_value,
                      CosimVariableType.INTEGER.value: ex.integer_initial_value,
                      CosimVariableType.BOOLEAN.value: ex.boolean_initial_value,
                      CosimVariableType.STRING.value: ex.string_initial_value}[refs[name].type]
            assert setter(slave_index=index[comp], variable_reference=refs[name].reference, value=value), (comp, name)
    reals, bools = [], []
    for comp, i in index.items():
        for v in ex.slave_variables(slave_index=i):
            if v.causality != CosimVariableCausality.OUTPUT.value:
                continue
            if v.type == CosimVariableType.REAL.value:
                reals.append((comp, i, v.name.decode(), v.reference))
                assert series.start_time_series(i, v.reference, CosimVariableType.REAL)
            elif v.type == CosimVariableType.BOOLEAN.value:
                bools.append((comp, i, v.name.decode(), v.reference))
    t0 = _time.perf_counter()
    assert ex.simulate_until(target_time=round(stop * 1e9))
    t1 = _time.perf_counter()
    out = {}
    for comp, i, name, ref in reals:
        # libcosimpy 0.0.6 drops as many samples from the end as there are step numbers equal
        # to 0 (meant for unfilled slots), which loses one whenever step 0 is included: read
        # step 0 with one spare slot, then steps 1..n (as test_orchestrator_crosscheck does).
        t_0, s_0, x_0 = series.time_series_real_samples(i, ref, from_step=0, sample_count=2)
        t, s, x = series.time_series_real_samples(i, ref, from_step=1, sample_count=n)
        assert list(s_0) == [0] and len(s) == n and s[0] == 1 and s[-1] == n, (comp, name, len(s))
        out["time_ns"] = np.array([*t_0, *t], dtype=np.int64)
        out[f"{comp}.{name}"] = np.array([*x_0, *x])
    out["time"] = out["time_ns"] / 1e9
    for comp, i, name, ref in bools:
        out[f"{comp}.{name}@end"] = float(last.last_boolean_values(slave_index=i, variable_references=[ref])[0])
    return out, {"load": t0 - t_load, "run": t1 - t0, "read": _time.perf_counter() - t1}


# --------------------------------------------------------------------- a master over fmpy


class Slave:
    """One FMU2Slave with preallocated ctypes arrays for its connected inputs and its outputs,
    so the master's per-step cost is the FMI calls, not Python list building."""

    def __init__(self, name, fmu):
        self.name = name
        self.md = read_model_description(fmu)
        self.dir = extract(fmu)
        self.vars = {v.name: v for v in self.md.modelVariables}
        self.fmu = FMU2Slave(guid=self.md.guid, unzipDirectory=self.dir,
                             modelIdentifier=self.md.coSimulation.modelIdentifier, instanceName=name)
        self.fmu.instantiate()
        outs = [v for v in self.md.modelVariables if v.causality == "output"]
        self.real_out = [v.name for v in outs if v.type == "Real"]
        self.bool_out = [v.name for v in outs if v.type == "Boolean"]
        self.rvr = (ctypes.c_uint * len(self.real_out))(*(self.vars[n].valueReference for n in self.real_out))
        self.bvr = (ctypes.c_uint * len(self.bool_out))(*(self.vars[n].valueReference for n in self.bool_out))
        self.rval = (ctypes.c_double * len(self.real_out))()
        self.bval = (ctypes.c_int * len(self.bool_out))()
        self.wire([])

    def wire(self, inputs):
        """inputs: [(input name, source Slave, index in the source's real_out)], Reals only."""
        self.inputs = inputs
        self.ivr = (ctypes.c_uint * len(inputs))(*(self.vars[n].valueReference for n, _, _ in inputs))
        self.ival = (ctypes.c_double * len(inputs))()

    def set_parameters(self, values):
        for name, v in values.items():
            vr, t = [self.vars[name].valueReference], self.vars[name].type
            {"Real": self.fmu.setReal, "Integer": self.fmu.setInteger, "Boolean": self.fmu.setBoolean,
             "String": self.fmu.setString}[t](vr, [v])

    def get_outputs(self):
        f = self.fmu
        if self.real_out:
            f.fmi2GetReal(f.component, self.rvr, len(self.rvr), self.rval)
        if self.bool_out:
            f.fmi2GetBoolean(f.component, self.bvr, len(self.bvr), self.bval)

    def transfer_and_set(self):
        """Copies the linked outputs (as last read) into the inputs and sets them."""
        for k, (_, src, j) in enumerate(self.inputs):
            self.ival[k] = src.rval[j]
        if self.inputs:
            self.fmu.fmi2SetReal(self.fmu.component, self.ivr, len(self.ivr), self.ival)

    def close(self):
        try:
            self.fmu.terminate()
        finally:
            self.fmu.freeInstance()
            shutil.rmtree(self.dir, ignore_errors=True)


def run_fmpy_master(ssd, stop, params=PARAMS, step=H, times=None):
    """The printer system stepped by a Jacobi master written on fmpy's FMU2Slave, wired from the
    SSD's connections: the orchestrator's Jacobi algorithm step for step.

    Initialization (as the orchestrator): setupExperiment, parameters, enterInitializationMode;
    then as many passes as there are slaves over (set inputs from the outputs last read, read
    outputs) in evaluation order, which carries values along the feedthrough chain; then
    exitInitializationMode and one more (read outputs, set inputs) in order. The row at t = 0
    holds the outputs read after exitInitializationMode.

    Each step (Jacobi, libcosim's fixed-step algorithm): every slave steps from the inputs set at
    the last communication point; then every output is read (the row at t + h: a feedthrough
    output such as the Sensors' readings is the one computed with the step's own inputs); then
    the inputs are set from them for the next step. Communication points t_k = k / (1/h), the
    step h exactly, as the orchestrator computes them; or `times` (0, t_1, ..., t_n) with the
    step sizes their differences, which with libcosim's times replays libcosim's run.

    Returns (results, wall seconds of initialization and stepping)."""
    comps, conns = read_system(ssd)
    slaves = {}
    try:
        for name in COMPONENTS:
            slaves[name] = Slave(name, comps[name])
        for name, s in slaves.items():
            s.wire([(dv, slaves[sc], slaves[sc].real_out.index(sv)) for (sc, sv), (dc, dv) in conns if dc == name])
        # The SSD's order: the plants (no feedthrough), the instruments (whose readings feed
        # through), the Controller (none).
        order = [slaves[n] for n in COMPONENTS]
        n_steps = round(stop / step)
        rate = round(1 / step)
        if times is None:  # the orchestrator's grid: t_k = k / (1/h), every step h exactly
            points = [k / rate for k in range(n_steps + 1)]
            sizes = [step] * n_steps
        else:
            points = [float(t) for t in times]
            sizes = [b - a for a, b in zip(points, points[1:])]
        assert len(points) == n_steps + 1 and points[0] == 0.0
        columns = [f"{s.name}.{v}" for s in order for v in s.real_out + s.bool_out]
        rows = np.empty((n_steps + 1, len(columns)))

        def record(k):
            rows[k] = [x for s in order for x in (*s.rval, *s.bval)]

        t0 = _time.perf_counter()
        for s in order:
            s.fmu.setupExperiment(startTime=0.0, stopTime=float(stop))
            s.set_parameters(params.get(s.name, {}))
            s.fmu.enterInitializationMode()
        for _ in order:
            for s in order:
                s.transfer_and_set()
                s.get_outputs()
        for s in order:
            s.fmu.exitInitializationMode()
        for s in order:
            s.get_outputs()
            s.transfer_and_set()
        record(0)
        for k in range(n_steps):
            t, h = points[k], sizes[k]
            for s in order:
                s.fmu.doStep(currentCommunicationPoint=t, communicationStepSize=h)
            for s in order:
                s.get_outputs()
            for s in order:
                s.transfer_and_set()
            record(k + 1)
        wall = _time.perf_counter() - t0
        out = {"time": np.asarray(points)}
        out.update({c: rows[:, i] for i, c in enumerate(columns)})
        return out, wall
    finally:
        for s in slaves.values():
            s.close()


# ------------------------------------------------------------------------------ comparing


def common_columns(a, b):
    return [c for c in a if c in b and c != "time" and "." in c]


# ------------------------------------------------------- FMI cross-check folders (fmi-cross-check)

# The printer system's components and their FMUs, from the one file that lists them.
SYSTEM = ROOT / "systems" / "printer.ssd"
FMU_OF = {comp: pathlib.Path(source).stem for comp, source in read_system(SYSTEM)[0].items()}
# The rules cap every file but the FMU at 1 MB, so the references hold the outputs a user
# checks first (pose, tensions, commands, errors) over 5 s (1001 rows, full double precision).
CROSS_CHECK_STOP = 5.0
REFERENCE_OUTPUTS = {
    "Coarse": ["x_A", "y_A", "z_A", "phi_A", "theta_A", "psi_A", "tension_1", "tension_2", "tension_3", "tension_4",
               "omega_m_1", "F_wind_x", "F_wind_y"],
    "Fine": ["x_B", "y_B", "z_B", "alpha_B", "beta_B", "zeta_B", *(f"leg_length_{i}" for i in range(1, 7))],
    "Sensors": ["x_A_meas", "y_A_meas", "psi_A_meas", "tracker_A_stamp", "x_B_meas", "y_B_meas", "zeta_B_meas",
                "tracker_B_stamp", "phi_m_1_meas", "encoder_stamp", "tension_1_meas", "loadcell_stamp", "frame_time"],
    "Controller": [*(f"tau_{i}" for i in range(1, 5)), *(f"f_{i}" for i in range(1, 7)), "x_ref", "y_ref", "e_A",
                   "e_B"],
}


def jacobi_input_table(run, component, ssd, rows=None):
    """The inputs `component` got at each step of an orchestrator Jacobi run, as an fmpy input
    table: in Jacobi every slave steps from the inputs set at t_k, the sources' row k, and
    fmpy's CS loop applies the table's value at t_k before the step from t_k (exactly, when
    the table's times are fmpy's own points k * h). Unconnected inputs (Coarse's external
    wind) hold their start values. Every input of the FMU is a column."""
    comps, conns = read_system(ssd)
    md = read_model_description(comps[component])
    inputs = [v for v in md.modelVariables if v.causality == "input"]
    source = {dv: (sc, sv) for (sc, sv), (dc, dv) in conns if dc == component}
    n = len(run["time"]) if rows is None else rows
    table = np.zeros(n, dtype=[("time", np.float64)] + [(v.name, np.float64) for v in inputs])
    table["time"] = np.arange(n) * H
    for v in inputs:
        table[v.name] = run[f"{source[v.name][0]}.{source[v.name][1]}"][:n] if v.name in source else float(v.start)
    return table


def write_csv(path, names, columns):
    """A cross-check CSV: header `time,name,...`, shortest round-trip doubles (repr)."""
    with open(path, "w", newline="") as f:
        f.write(",".join(names) + "\n")
        for row in zip(*columns):
            f.write(",".join(repr(float(x)) for x in row) + "\n")


def write_cross_check_repo(dest, run, ssd, stop=CROSS_CHECK_STOP):
    """A vendor tree in the modelica/fmi-cross-check layout for the four FMUs, from an
    orchestrator Jacobi run of the printer system (`run`, at least `stop` s long):

        fmus/2.0/cs/linux64/fmi-export/0.1.0/<Model>/
            <Model>.fmu, <Model>_ref.opt (StartTime, StopTime, StepSize, RelTol),
            <Model>_in.csv (every input, as the orchestrator gave it at each step),
            <Model>_ref.csv (REFERENCE_OUTPUTS as the orchestrator recorded them), ReadMe.md
        results/2.0/cs/linux64/FMPy/<version>/fmi-export/0.1.0/<Model>/
            <Model>_out.csv (fmpy's simulate_fmu of the FMU alone with <Model>_in.csv),
            passed (fmpy.cross_check.validate_result found no problem), ReadMe.md

    Returns {model: (the _ref table, the _out table)} for a stricter comparison than the
    rules' 10 % band."""
    import fmpy
    from fmpy.cross_check import validate_result
    from fmpy.util import read_csv as read_cc_csv

    dest = pathlib.Path(dest)
    rows = round(stop / H) + 1
    assert len(run["time"]) >= rows
    out = {}
    for comp, names in REFERENCE_OUTPUTS.items():
        model = FMU_OF[comp]
        fmu = FMU_DIR / f"{model}.fmu"
        md = read_model_description(str(fmu))
        tool, version = md.generationTool.split()
        d = dest / "fmus" / "2.0" / "cs" / "linux64" / tool / version / model
        d.mkdir(parents=True, exist_ok=True)
        shutil.copy(fmu, d / f"{model}.fmu")
        (d / f"{model}_ref.opt").write_text(f"StartTime,0.0\nStopTime,{stop!r}\nStepSize,{H!r}\nRelTol,1e-06\n")
        table = jacobi_input_table(run, comp, ssd, rows)
        write_csv(d / f"{model}_in.csv", table.dtype.names, [table[n] for n in table.dtype.names])
        write_csv(d / f"{model}_ref.csv", ["time", *names],
                  [np.arange(rows) * H] + [run[f"{comp}.{n}"][:rows] for n in names])
        params = PARAMS.get(comp, {})
        settings = ", ".join(f"{k} = {v!r}" for k, v in params.items()) or "none (every start value)"
        (d / "ReadMe.md").write_text(
            f"# {model}.fmu\n\n{md.description}\n\n"
            f"FMI 2.0 co-simulation, linux64, exported by {md.generationTool} (dual-stage 3D concrete printer).\n\n"
            f"- `{model}_in.csv`: every input, as the orchestrator gave it to this FMU at each 5 ms step of the\n"
            f"  printer system (spiral at 0.3 m/s, turbulent wind, H-infinity off; Jacobi exchange, so the row at\n"
            f"  t is the input of the step that starts at t).\n"
            f"- `{model}_ref.csv`: the outputs the orchestrator recorded for this FMU in that run.\n"
            f"- `{model}_ref.opt`: start 0 s, stop {stop:g} s, communication step {H:g} s.\n"
            f"- Parameters to set before initialization: {settings}.\n\n"
            f"Generated by `tests/python/printer_tools.py cross-check`; do not edit.\n")

        # The importing side: fmpy, the FMU alone, inputs from _in.csv, as the rules prescribe.
        inputs = read_cc_csv(str(d / f"{model}_in.csv"))
        res = simulate_fmu_alone(fmu, stop, inputs, names, params)
        r = dest / "results" / "2.0" / "cs" / "linux64" / "FMPy" / fmpy.__version__ / tool / version / model
        r.mkdir(parents=True, exist_ok=True)
        write_csv(r / f"{model}_out.csv", ["time", *names], [res[n] for n in ["time", *names]])
        reference = read_cc_csv(str(d / f"{model}_ref.csv"))
        result = read_cc_csv(str(r / f"{model}_out.csv"))
        problem = validate_result(result=result, reference=reference, t_start=0.0, t_stop=stop)
        (r / ("passed" if problem is None else "failed")).write_text("" if problem is None else problem + "\n")
        (r / "ReadMe.md").write_text(
            f"# {model}.fmu imported by FMPy {fmpy.__version__}\n\n"
            f"`fmpy.simulate_fmu` (its co-simulation loop), output interval {H:g} s, stop {stop:g} s, inputs\n"
            f"from `{model}_in.csv`, start values: {settings}.\n")
        out[model] = (reference, result)
    return out


def simulate_fmu_alone(fmu, stop, inputs, outputs, params):
    from fmpy import simulate_fmu
    return simulate_fmu(str(fmu), stop_time=stop, output_interval=H, start_values=params, input=inputs,
                        output=list(outputs))


if __name__ == "__main__":
    # python tests/python/printer_tools.py cross-check [DIR]: the fmi-cross-check tree, from a
    # fresh orchestrator Jacobi run (default DIR: target/fmi-cross-check).
    import sys
    import tempfile

    if len(sys.argv) < 2 or sys.argv[1] != "cross-check":
        sys.exit("usage: printer_tools.py cross-check [DIR]")
    dest = pathlib.Path(sys.argv[2] if len(sys.argv) > 2 else ROOT / "target" / "fmi-cross-check")
    with tempfile.TemporaryDirectory() as tmp:
        system = write_system(pathlib.Path(tmp) / "system")
        run, _ = run_orchestrator(system, pathlib.Path(tmp) / "run", CROSS_CHECK_STOP)
        shutil.rmtree(dest, ignore_errors=True)
        for model, (ref, res) in write_cross_check_repo(dest, run, system).items():
            print(f"{model}: {len(ref.dtype.names) - 1} outputs x {len(ref)} rows, fmpy vs reference max |diff| "
                  f"{max(float(np.max(np.abs(res[n] - ref[n]))) for n in ref.dtype.names[1:]):.2e}")
    print(f"written {dest}; check with: python -m fmpy.cross_check.validate_vendor_repo {dest}")
