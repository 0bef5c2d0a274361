"""The four printer FMUs seen from outside: fmpy validates and simulates each one alone, and
the orchestrator runs them together from the shipped SSP file.
"""

import csv
import os
import pathlib
import subprocess

import numpy as np
import pytest
from fmpy import read_model_description, simulate_fmu
from fmpy.validation import validate_fmu

from conftest import FMU_DIR, ROOT, fmu_path
from printer_tools import FMU_OF
from test_fixture import FMI2_FUNCTIONS

# Every FMU of the printer system, so that one added to systems/printer.ssd is checked too.
PRINTER = list(FMU_OF.values())


@pytest.mark.parametrize("name", PRINTER)
def test_fmpy_validate_finds_no_problem(name):
    assert validate_fmu(fmu_path(name)) == []


@pytest.mark.parametrize("name", PRINTER)
def test_exports_exactly_the_34_fmi2_functions(name, tmp_path):
    subprocess.run(["unzip", "-q", fmu_path(name), "-d", str(tmp_path)], check=True)
    so = tmp_path / "binaries" / "linux64" / f"{name}.so"
    out = subprocess.run(["nm", "-D", "--defined-only", str(so)], capture_output=True, text=True, check=True)
    assert sorted(line.split()[-1] for line in out.stdout.splitlines() if line.strip()) == FMI2_FUNCTIONS


def test_coarse_stage_rests_under_its_default_torques():
    # SPEC 2.6: constant 2000 N m on each drum keep the unit at the origin.
    res = simulate_fmu(fmu_path("CoarseStage"), stop_time=10.0, output_interval=0.005)
    assert np.max(np.abs(res["x_A"])) < 1e-6 and np.max(np.abs(res["y_A"])) < 1e-6
    assert abs(res["tension_1"][-1] - 2.0e4) < 10.0, res["tension_1"][-1]
    assert 1e-4 < res["sag_1"][-1] < 1e-2, "sag of millimetres"


def test_fine_stage_rests_under_its_default_leg_forces():
    res = simulate_fmu(fmu_path("FineStage"), stop_time=5.0, output_interval=0.005)
    assert np.ptp(res["z_B"]) < 1e-9 and not res["stroke_exceeded"].any()


def test_ideal_sensors_pass_their_inputs_through():
    # With ideal instruments each reading is its input, at once: alone, the start values.
    res = simulate_fmu(fmu_path("Sensors"), stop_time=1.0, output_interval=0.005,
                       start_values={"ideal": True})
    md = read_model_description(fmu_path("Sensors"))
    start = {v.name: float(v.start) for v in md.modelVariables if v.causality == "input"}
    for name in ("x_A", "z_A", "z_B", "phi_m_2", "tension_4"):
        assert np.all(res[f"{name}_meas"] == start[name]), name
    assert np.array_equal(res["frame_time"], res["time"])


def test_controller_simulates_with_constant_inputs():
    res = simulate_fmu(fmu_path("Controller"), stop_time=2.0, output_interval=0.005,
                       start_values={"trajectory": "circle", "speed": 0.1})
    # The reference starts at rest at the origin and ramps in along +Y.
    assert abs(res["x_ref"][0]) < 1e-12 and abs(res["y_ref"][0]) < 1e-12
    assert res["y_ref"][-1] > 0.0
    assert np.all(np.isfinite(res["tau_1"]))


def orchestrator():
    exe = os.environ.get("ORCHESTRATOR") or str(ROOT / "target" / "release" / "orchestrator")
    if not pathlib.Path(exe).exists():
        subprocess.run(["cargo", "build", "--release", "-p", "orchestrator"], cwd=ROOT, check=True)
    return exe


def test_orchestrator_runs_the_printer_system_from_the_shipped_ssp(tmp_path):
    out = tmp_path / "run"
    cmd = [orchestrator(), "run", "--ssp", str(FMU_DIR / "printer.ssp"), "--stop", "20",
           "--param", "Controller.enable_hinf=false", "--out", str(out)]
    subprocess.run(cmd, check=True, capture_output=True)
    rows = list(csv.DictReader(open(out / "results.csv")))
    assert len(rows) == 4001
    col = {c: np.array([float(r[c]) for r in rows]) for c in ("Coarse.x_A", "Coarse.y_A", "Controller.x_ref",
                                                              "Controller.y_ref")}
    e_a = np.hypot(col["Coarse.x_A"] - col["Controller.x_ref"], col["Coarse.y_A"] - col["Controller.y_ref"])
    # Spiral at 0.3 m/s with wind, through the instruments: PI + feed-forward hold the unit
    # within millimetres.
    assert e_a.max() < 5e-3, e_a.max()
    assert (out / "summary.md").read_text().count("nozzle error") >= 1


SCENARIOS = sorted((ROOT / "systems" / "scenarios").glob("*.ssv"))


@pytest.mark.parametrize("path", SCENARIOS, ids=lambda p: p.stem)
def test_every_scenario_is_an_ssp_parameter_set_of_the_printers_variables(path):
    # Read with a strict XML parser (another SSP tool's), each value names a variable of the
    # component's FMU, with its type.
    import xml.etree.ElementTree as ET

    ssv = "{http://ssp-standard.org/SSP1/SystemStructureParameterValues}"
    root = ET.parse(path).getroot()
    assert root.tag == f"{ssv}ParameterSet" and root.get("name") == path.stem
    fmus = {"Coarse": "CoarseStage", "Fine": "FineStage", "Sensors": "Sensors", "Controller": "Controller"}
    types = {c: {v.name: v.type for v in read_model_description(fmu_path(m)).modelVariables}
             for c, m in fmus.items()}
    for p in root.iter(f"{ssv}Parameter"):
        comp, var = p.get("name").split(".", 1)
        (value,) = list(p)
        assert types[comp].get(var) == value.tag.removeprefix(ssv), p.get("name")
