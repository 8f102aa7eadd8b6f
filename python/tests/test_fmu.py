"""The FMU (`acmlab fmu`) as a system simulator drives it, through FMPy (a test dependency):
its model description validates; with the preset's own excitation it equals `acmlab simulate`
bit for bit at the same steps; a constant input equals the CLI's voltage step within the
estimates; two instances in one process (alternately and from two threads) each equal their
own CLI run; FMU state restores to identical outputs, also serialised into a fresh process; bad
calls are refused with a logged message, never a crash."""

from __future__ import annotations

import os
import subprocess
import sys
import tempfile
import threading
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

fmpy = pytest.importorskip("fmpy")
from fmpy import read_model_description, simulate_fmu  # noqa: E402
from fmpy.fmi1 import FMICallException  # noqa: E402
from fmpy.fmi2 import FMU2Slave  # noqa: E402
from fmpy.validation import validate_fmu  # noqa: E402

from conftest import REPO  # noqa: E402


@pytest.fixture(scope="module")
def fmu(cli, tmp_path_factory) -> Path:
    out = tmp_path_factory.mktemp("fmu") / "flap.fmu"
    cli("fmu", "--out", str(out))
    return out


def cli_flap(cli, *args: str) -> pd.DataFrame:
    with tempfile.TemporaryDirectory() as tmp:
        path = Path(tmp) / "run.csv"
        cli("simulate", "--csv", str(path), *args)
        return pd.read_csv(path)


def test_the_model_description_validates_for_the_default_and_the_hysteresis_preset(cli, fmu, tmp_path):
    assert validate_fmu(str(fmu)) == []
    hysteresis = tmp_path / "hysteresis.fmu"
    cli("fmu", "--preset", str(REPO / "assets" / "demonstrator-hysteresis.toml"), "--out", str(hysteresis))
    assert validate_fmu(str(hysteresis)) == []
    md = read_model_description(str(fmu))
    names = {v.name: v for v in md.modelVariables}
    assert names["voltage"].causality == "input" and names["voltage"].unit == "V"
    assert names["flap_angle"].unit == "rad" and names["flap_angle"].displayUnit == "deg"
    assert md.coSimulation.canHandleVariableCommunicationStepSize


def test_with_its_own_excitation_it_is_the_cli_run_bit_for_bit(cli, fmu):
    result = simulate_fmu(str(fmu), stop_time=4.0, output_interval=0.01,
                          start_values={"internal_excitation": True})
    # The FMU's step for the tolerance is the CLI's for this run (2 ms; the CLI prints it).
    reference = cli_flap(cli, "--duration", "4", "--dt", "0.002")
    ref = reference.set_index(reference["t_s"].round(6))["flap_deg"]
    for t, angle in zip(result["time"][1:], result["flap_angle"][1:]):
        assert np.degrees(angle) == ref[round(float(t), 6)], t


def test_the_papers_case_inside_the_fmu_is_the_cli_run_bit_for_bit(cli, tmp_path):
    paper = tmp_path / "paper.fmu"
    case = ["--set", "excitation.frequency_hz=0.5", "--set", "excitation.cycles=10",
            "--set", "excitation.voltage_amplitude_v=750"]
    cli("fmu", "--out", str(paper), *case)
    # The tolerance picks 4 ms here (the CLI says so); 20-ms communication steps are five of them.
    done = cli("simulate", *case, "--duration", "26")
    assert "runs at 0.004 s" in done.stdout, done.stdout
    result = simulate_fmu(str(paper), stop_time=26.0, output_interval=0.02,
                          start_values={"internal_excitation": True})
    reference = cli_flap(cli, *case, "--duration", "26", "--dt", "0.004")
    ref = reference.set_index(reference["t_s"].round(6))["flap_deg"]
    got = [np.degrees(a) for a in result["flap_angle"][1:]]
    assert got == [ref[round(float(t), 6)] for t in result["time"][1:]]


def test_a_constant_input_is_the_clis_voltage_step_within_the_estimates(cli, fmu):
    result = simulate_fmu(str(fmu), stop_time=5.0, output_interval=0.01,
                          input=np.array([(0.0, 750.0)], dtype=[("time", float), ("voltage", float)]))
    reference = cli_flap(cli, "--waveform", "step", "--voltage", "750", "--duration", "5", "--dt", "0.002")
    ref = reference.set_index(reference["t_s"].round(6))["flap_deg"]
    apart = max(abs(np.degrees(a) - ref[round(float(t), 6)]) for t, a in zip(result["time"][1:], result["flap_angle"][1:]))
    estimates = float(np.degrees(result["error_estimate"]).max())
    done = cli("simulate", "--waveform", "step", "--voltage", "750", "--duration", "5", "--dt", "0.002")
    cli_estimate = float(done.stdout.split("error estimate of the flap angle: ")[1].split("° RMS, ")[1].split("° max")[0])
    assert apart <= 2 * (estimates + cli_estimate), (apart, estimates, cli_estimate)
    assert np.degrees(result["flap_angle"][-1]) > 5.0


def slave(fmu: Path, name: str, tmp: Path) -> tuple[FMU2Slave, dict[str, int]]:
    md = read_model_description(str(fmu))
    folder = fmpy.extract(str(fmu), unzipdir=str(tmp / name))
    s = FMU2Slave(guid=md.guid, unzipDirectory=folder, modelIdentifier=md.coSimulation.modelIdentifier,
                  instanceName=name)
    refs = {v.name: v.valueReference for v in md.modelVariables}
    return s, refs


def start(s: FMU2Slave, refs: dict[str, int], counterweight: float) -> None:
    s.instantiate()
    s.setupExperiment(startTime=0.0)
    s.setReal([refs["counterweight_mass"]], [counterweight])
    s.setBoolean([refs["internal_excitation"]], [True])
    s.enterInitializationMode()
    s.exitInitializationMode()


def test_two_instances_alternately_and_from_two_threads_each_equal_their_cli_run(cli, fmu, tmp_path):
    masses = {"light": 0.046, "heavy": 0.050}
    refs_by = {}
    slaves = {}
    for name, mass in masses.items():
        slaves[name], refs_by[name] = slave(fmu, name, tmp_path)
        start(slaves[name], refs_by[name], mass)
    expected = {}
    for name, mass in masses.items():
        run = cli_flap(cli, "--duration", "2", "--dt", "0.002", "--set", f"flap.counterweight_mass_kg={mass}")
        expected[name] = run.set_index(run["t_s"].round(6))["flap_deg"]
    angles = {name: [] for name in masses}
    t = 0.0
    for _ in range(100):  # alternately, 20-ms steps
        for name, s in slaves.items():
            s.doStep(currentCommunicationPoint=t, communicationStepSize=0.02)
            angles[name].append(np.degrees(s.getReal([refs_by[name]["flap_angle"]])[0]))
        t = round(t + 0.02, 9)
    for name in masses:
        assert angles[name] == [expected[name][round(0.02 * (k + 1), 6)] for k in range(100)], name
    assert angles["light"] != angles["heavy"]
    # From two threads at once: fresh instances, the same numbers.
    for s in slaves.values():
        s.terminate()
        s.freeInstance()
    threaded: dict[str, list[float]] = {}

    def run(name: str) -> None:
        s, refs = slave(fmu, name + "-t", tmp_path)
        start(s, refs, masses[name])
        out = []
        for k in range(100):
            s.doStep(currentCommunicationPoint=round(0.02 * k, 9), communicationStepSize=0.02)
            out.append(np.degrees(s.getReal([refs["flap_angle"]])[0]))
        s.terminate()
        s.freeInstance()
        threaded[name] = out

    workers = [threading.Thread(target=run, args=(n,)) for n in masses]
    for w in workers:
        w.start()
    for w in workers:
        w.join()
    assert threaded == angles


def test_bad_calls_are_refused_with_a_message_and_the_host_goes_on(fmu, tmp_path):
    md = read_model_description(str(fmu))
    folder = fmpy.extract(str(fmu), unzipdir=str(tmp_path / "bad"))
    s = FMU2Slave(guid=md.guid, unzipDirectory=folder, modelIdentifier=md.coSimulation.modelIdentifier,
                  instanceName="bad")
    refs = {v.name: v.valueReference for v in md.modelVariables}
    s.instantiate(loggingOn=True)
    s.setupExperiment(startTime=0.0)
    s.enterInitializationMode()
    s.exitInitializationMode()
    for value in [float("nan"), 1e6]:
        with pytest.raises(FMICallException):
            s.setReal([refs["voltage"]], [value])
    with pytest.raises(FMICallException):
        s.getReal([999])
    with pytest.raises(FMICallException):
        s.doStep(currentCommunicationPoint=1.0, communicationStepSize=0.01)
    with pytest.raises(FMICallException):
        s.doStep(currentCommunicationPoint=0.0, communicationStepSize=-0.01)
    with pytest.raises(FMICallException):
        s.setReal([refs["counterweight_mass"]], [0.05])
    with pytest.raises(FMICallException):
        s.deSerializeFMUstate(b"not an acmlab state")
    # Still alive: a good step goes through.
    s.doStep(currentCommunicationPoint=0.0, communicationStepSize=0.01)
    assert s.getReal([refs["flap_angle"]])[0] == pytest.approx(0.0, abs=0.01)
    s.terminate()
    s.freeInstance()
    wrong = FMU2Slave(guid="{00000000-0000-0000-0000-000000000000}", unzipDirectory=folder,
                      modelIdentifier=md.coSimulation.modelIdentifier, instanceName="wrong")
    with pytest.raises(Exception):
        wrong.instantiate()


def advance(s: FMU2Slave, refs: dict[str, int], t0: float, until: float, voltage=None) -> list[float]:
    out = []
    k = 0
    while round(t0 + 0.01 * k, 9) < until - 1e-9:
        t = round(t0 + 0.01 * k, 9)
        if voltage is not None:
            s.setReal([refs["voltage"]], [voltage(t)])
        s.doStep(currentCommunicationPoint=t, communicationStepSize=0.01)
        out.append(s.getReal([refs["flap_angle"], refs["error_estimate"]]))
        k += 1
    return out


CONTINUE = """
import sys, fmpy
from fmpy import read_model_description
from fmpy.fmi2 import FMU2Slave
fmu, folder, state_file, out_file = sys.argv[1:5]
md = read_model_description(fmu)
s = FMU2Slave(guid=md.guid, unzipDirectory=folder, modelIdentifier=md.coSimulation.modelIdentifier, instanceName="fresh")
refs = {v.name: v.valueReference for v in md.modelVariables}
s.instantiate()
state = s.deSerializeFMUstate(open(state_file, "rb").read())
s.setFMUState(state)
s.freeFMUState(state)
rows = []
for k in range(500):
    t = round(5.0 + 0.01 * k, 9)
    s.setReal([refs["voltage"]], [100.0 * (t > 7.0)])
    s.doStep(currentCommunicationPoint=t, communicationStepSize=0.01)
    rows.append(repr(s.getReal([refs["flap_angle"], refs["error_estimate"]])))
open(out_file, "w").write("\\n".join(rows))
"""


def test_fmu_state_restores_to_identical_outputs_and_travels_to_a_fresh_process(fmu, tmp_path):
    import subprocess
    import sys

    s, refs = slave(fmu, "state", tmp_path)
    start(s, refs, 0.048)
    step_input = lambda t: 100.0 * (t > 7.0)  # noqa: E731 - an input change after the state too
    advance(s, refs, 0.0, 5.0, step_input)
    state = s.getFMUState()
    first = advance(s, refs, 5.0, 10.0, step_input)
    s.setFMUState(state)
    again = advance(s, refs, 5.0, 10.0, step_input)
    assert again == first
    blob = s.serializeFMUState(state)
    s.freeFMUState(state)
    # In this process the state put back its copy of the run; deserialised it is the record
    # alone, and the run is built again and replayed: the same outputs either way.
    replayed = s.deSerializeFMUstate(bytes(blob))
    s.setFMUState(replayed)
    s.freeFMUState(replayed)
    assert advance(s, refs, 5.0, 10.0, step_input) == first
    # Cut off or altered bytes are refused with a message, the instance goes on.
    with pytest.raises(FMICallException):
        s.deSerializeFMUstate(bytes(blob[: len(blob) // 2]))
    state_file = tmp_path / "state.bin"
    state_file.write_bytes(bytes(blob))
    out_file = tmp_path / "continued.txt"
    folder = str(tmp_path / "state")
    done = subprocess.run([sys.executable, "-c", CONTINUE, str(fmu), folder, str(state_file), str(out_file)],
                          capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    continued = [eval(line) for line in out_file.read_text().splitlines()]  # noqa: S307 - our own reprs
    assert continued == [list(map(float, row)) for row in first]
    s.terminate()
    s.freeInstance()


def test_export_fmu_writes_the_fmu_of_a_changed_preset(tmp_path):
    import acmlab
    from conftest import _cli_binary

    library = _cli_binary().parent / "libacmlab_fmu.so"
    out = tmp_path / "heavy.fmu"
    guid = acmlab.export_fmu(out, set={"flap.counterweight_mass_kg": 0.05}, library=library)
    assert validate_fmu(str(out)) == []
    md = read_model_description(str(out))
    assert md.guid == guid
    start = {v.name: v.start for v in md.modelVariables}
    assert float(start["counterweight_mass"]) == 0.05
    with pytest.raises(acmlab.OutputError, match="library"):
        acmlab.export_fmu(tmp_path / "x.fmu", library=tmp_path / "missing.so")
    # Without library= the one beside the command line is found (cargo builds both into one
    # folder); with neither it and the CLI the call says what to pass.
    env = {k: v for k, v in os.environ.items() if k != "ACMLAB_FMU_LIBRARY"}
    env["PATH"] = f"{_cli_binary().parent}{os.pathsep}{env.get('PATH', '')}"
    code = f"import acmlab; print(acmlab.export_fmu({str(tmp_path / 'found.fmu')!r}))"
    found = subprocess.run([sys.executable, "-c", code], env=env, capture_output=True, text=True, cwd=tmp_path)
    assert found.returncode == 0, found.stderr
    assert (tmp_path / "found.fmu").is_file() and found.stdout.strip() == acmlab.export_fmu(tmp_path / "again.fmu", library=library)
    env.pop("ACMLAB_BIN", None)
    env["PATH"] = "/usr/bin:/bin"
    missing = subprocess.run([sys.executable, "-c", code], env=env, capture_output=True, text=True, cwd=tmp_path)
    assert missing.returncode != 0 and "library" in missing.stderr
    with pytest.raises(acmlab.UnknownKeyError):
        acmlab.export_fmu(tmp_path / "y.fmu", set={"flap.counterweight_masss_kg": 0.05}, library=library)


def test_the_cross_check_layout_reproduces_in_fmpy(cli, tmp_path):
    from fmpy.util import read_csv

    folder = tmp_path / "cross-check"
    cli("fmu", "--cross-check", str(folder), "--stop", "3")
    names = sorted(p.name for p in folder.iterdir())
    assert names == ["acmlab_flap.fmu", "acmlab_flap_in.csv", "acmlab_flap_ref.csv", "acmlab_flap_ref.opt"]
    inputs = read_csv(str(folder / "acmlab_flap_in.csv"))
    reference = read_csv(str(folder / "acmlab_flap_ref.csv"))
    assert reference.dtype.names[0] == "time" and len(reference.dtype.names) <= 11
    result = simulate_fmu(str(folder / "acmlab_flap.fmu"), stop_time=3.0, output_interval=0.01, input=inputs)
    for name in reference.dtype.names[1:]:
        np.testing.assert_array_equal(result[name], reference[name], err_msg=name)
    # The input drives the flap: it opened.
    assert np.degrees(reference["flap_angle"]).max() > 10.0


def test_the_fmpy_example_runs_and_plots(fmu, tmp_path):
    import os
    import subprocess
    import sys

    png = tmp_path / "fmu.png"
    done = subprocess.run([sys.executable, str(REPO / "examples" / "python" / "fmu_fmpy.py"), str(fmu), str(png)],
                          capture_output=True, text=True, env=dict(os.environ, MPLBACKEND="Agg"), timeout=600)
    assert done.returncode == 0, done.stdout + done.stderr
    assert "largest error estimate" in done.stdout and png.stat().st_size > 1000


def test_a_fixed_communication_step_the_runs_step_does_not_divide_is_met_at_the_first_step(cli, tmp_path):
    slow = tmp_path / "slow.fmu"
    # At 0.5 Hz the tolerance's step is 4 ms, which 10 ms is not a whole number of.
    cli("fmu", "--out", str(slow), "--set", "excitation.frequency_hz=0.5")
    result = simulate_fmu(str(slow), stop_time=2.0, output_interval=0.01, start_values={"internal_excitation": True})
    assert len(result) == 201 and np.isfinite(result["flap_angle"]).all()
    # Once stepping, a step that does not fit the run's is refused, not taken wrongly.
    s, refs = slave(slow, "fixed", tmp_path)
    start(s, refs, 0.048)
    s.doStep(currentCommunicationPoint=0.0, communicationStepSize=0.01)
    with pytest.raises(FMICallException):
        s.doStep(currentCommunicationPoint=0.01, communicationStepSize=0.0045)
    s.doStep(currentCommunicationPoint=0.01, communicationStepSize=0.02)
    s.terminate()
    s.freeInstance()
