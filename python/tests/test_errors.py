"""Bad input raises an acmlab error that is also the builtin a Python user catches, with the
command line's one-line message (the flag named as the keyword argument)."""

from __future__ import annotations

import numpy as np
import pytest

import acmlab
from conftest import cli_error_line

FLAGS = {"--frequency": "frequency=", "--voltage": "voltage=", "--cycles": "cycles=", "--width": "width"}


def as_python(message: str) -> str:
    for flag, name in FLAGS.items():
        message = message.replace(f"({flag})", f"({name})").replace(f"{flag} =", f"{name} =")
    # A study's keys are the keys of its `vary` mapping.
    return message.replace("--vary ", "vary: ")


CASES = [
    (lambda: acmlab.simulate(frequency=0.0), acmlab.PresetError, ValueError, ["simulate", "--frequency", "0"]),
    (lambda: acmlab.simulate(frequency=float("nan")), acmlab.PresetError, ValueError, ["simulate", "--frequency", "nan"]),
    (lambda: acmlab.simulate(voltage=2000.0), acmlab.PresetError, ValueError, ["simulate", "--voltage", "2000"]),
    (lambda: acmlab.simulate(set={"actuator.passive_youngs_modulus_pa": -1e9}), acmlab.PresetError, ValueError,
     ["simulate", "--set", "actuator.passive_youngs_modulus_pa=-1e9"]),
    (lambda: acmlab.simulate(set={"flap.counterweight_masss_kg": 0.05}), acmlab.UnknownKeyError, KeyError,
     ["simulate", "--set", "flap.counterweight_masss_kg=0.05"]),
    (lambda: acmlab.Preset.load("/no/such/preset.toml"), acmlab.OutputError, OSError,
     ["simulate", "--preset", "/no/such/preset.toml"]),
    (lambda: acmlab.study({"flap.counterweight_masss_kg": [0.04, 0.05]}), acmlab.SpecError, ValueError,
     ["study", "--vary", "flap.counterweight_masss_kg=0.04,0.05", "--out", "/tmp/acmlab-never.csv"]),
    (lambda: acmlab.study({"excitation.frequency_hz": [1.0]}, out="/no/such/folder/s.csv"), acmlab.OutputError, OSError,
     ["study", "--vary", "excitation.frequency_hz=1", "--out", "/no/such/folder/s.csv"]),
    (lambda: acmlab.fit("/no/such/m.csv", ["actuator.passive_damping_grade"]), acmlab.MeasurementError, ValueError,
     ["fit", "--measured", "/no/such/m.csv", "--free", "actuator.passive_damping_grade"]),
    (lambda: acmlab.render(time=1.0, width=5), acmlab.PresetError, ValueError,
     ["render", "--still", "1", "--width", "5", "--out", "/tmp/acmlab-never.png"]),
]


@pytest.mark.parametrize("call,cls,builtin,args", CASES, ids=[" ".join(c[3][:3]) for c in CASES])
def test_bad_input_raises_with_the_cli_message(cli, call, cls, builtin, args):
    with pytest.raises(cls) as raised:
        call()
    assert isinstance(raised.value, acmlab.AcmlabError) and isinstance(raised.value, builtin)
    done = cli(*args, check=False)
    assert done.returncode == 2, done.stderr
    assert str(raised.value) == as_python(cli_error_line(done))
    assert "\n" not in str(raised.value)


def test_a_preset_refuses_a_bad_value_and_keeps_the_old_one():
    p = acmlab.Preset()
    before = p["flap.counterweight_mass_kg"]
    with pytest.raises(acmlab.PresetError, match=r"flap.counterweight_mass_kg = -1: must be"):
        p["flap.counterweight_mass_kg"] = -1
    with pytest.raises(acmlab.PresetError, match="flap.counterweight_mass_kg"):
        p["flap.counterweight_mass_kg"] = "heavy"
    with pytest.raises(acmlab.UnknownKeyError) as e:
        p["flap.counterweight_masss_kg"]
    assert str(e.value).startswith("flap.counterweight_masss_kg: unknown key")
    assert p["flap.counterweight_mass_kg"] == before
    with pytest.raises(acmlab.PresetError, match="excitation.cycles"):
        p["excitation.cycles"] = 2.5
    p["excitation.cycles"] = 3.0  # an integral float is the integer key's value
    assert p["excitation.cycles"] == 3 and isinstance(p["excitation.cycles"], int)


def test_wrong_types_from_python():
    with pytest.raises(acmlab.PresetError, match="frequency"):
        acmlab.simulate(frequency="fast")  # type: ignore[arg-type]
    with pytest.raises(acmlab.MeasurementError, match="measured"):
        acmlab.fit((["a", "b"], [1, 2]), ["actuator.passive_damping_grade"])
    with pytest.raises(acmlab.MeasurementError, match="equally long"):
        acmlab.fit((np.arange(5.0), np.arange(4.0)), ["actuator.passive_damping_grade"])
    with pytest.raises(acmlab.MeasurementError, match="does not increase"):
        acmlab.fit((np.array([0, 1, 1, 2, 3.0]), np.zeros(5)), ["actuator.passive_damping_grade"])
    with pytest.raises(acmlab.PresetError, match="beta = 2"):
        acmlab.simulate(beta=2.0)
    with pytest.raises(acmlab.PresetError, match="dt= and tolerance="):
        acmlab.simulate(dt=0.002, tolerance=0.01)
    with pytest.raises(acmlab.SpecError, match="not a numeric preset key"):
        acmlab.fit((np.arange(5.0), np.zeros(5)), ["simulation.cells"])
