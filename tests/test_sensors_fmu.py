"""The sensors FMU from outside (issue 12): fmpy simulates it (its validation is
test_moc_fmu.py's, for every FMU), ideal sensors pass their inputs through bit for bit
through the C API, measured ones are reproducible per seed, restore bit-identically from an
FMU state and have the noise fmu-sensors/README.md declares, and no output depends directly
on an input (the one macro step of delay the connection adds). libcosimpy, whose clock is
integer nanoseconds (steps of 0.010000000000000009 s), reads the same noise bit for bit.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from fmpy import read_model_description, simulate_fmu

from plant_support import initialized, libcosimpy_run_like_fmpy, run_steps

STEP_S = 0.01
# (output, truth input) of every channel but the vertical accelerometer.
PASS_THROUGH = {
    "baro_altitude": "altitude",
    "gnss_altitude": "altitude",
    "gnss_climb_rate": "vertical_speed",
    "ahrs_roll": "roll",
    "ahrs_pitch": "pitch",
    "gyro_p": "p",
    "gyro_q": "q",
    "gyro_r": "r",
    "tank_level_front": "level_front",
    "tank_level_middle": "level_middle",
    "tank_level_rear": "level_rear",
    "load_cell_force": "cargo_connection_force",
    "pump_speed_measured": "pump_speed",
    "intake_flow": "pump_flow",
    "valve_front_position": "valve_front",
    "valve_middle_position": "valve_middle",
    "valve_rear_position": "valve_rear",
    "static_pressure": "air_pressure",
    "outside_air_temperature": "air_temperature",
    "lifting_gas_temperature": "gas_temperature",
}
OUTPUTS = (*PASS_THROUGH, "vertical_acceleration", "gnss_velocity_forward", "gnss_velocity_right")


@pytest.fixture(scope="module")
def sensors(open_fmu):
    return open_fmu("sensors")


def test_every_output_is_declared_without_direct_feedthrough(sensors):
    md = read_model_description(str(sensors.path))
    outputs = {u.variable.name: u for u in md.outputs}
    assert set(outputs) == set(OUTPUTS)
    assert all(u.dependencies == [] for u in outputs.values())


def test_fmpy_simulates_ideal_sensors_reading_a_climb(sensors):
    # A 1 m/s climb from 50 m read by ideal sensors: baro and GNSS altitude are the altitude
    # fmpy set before each step, so they trail the input by exactly one step.
    time = np.arange(0.0, 10.0 + STEP_S / 2, STEP_S)
    signals = np.array(
        [(t, 50.0 + t, 1.0) for t in time],
        dtype=[("time", np.float64), ("altitude", np.float64), ("vertical_speed", np.float64)],
    )
    result = simulate_fmu(
        str(sensors.path), fmi_type="CoSimulation", stop_time=10.0, step_size=STEP_S,
        output_interval=STEP_S, start_values={"ideal": True}, input=signals,
        output=["baro_altitude", "gnss_altitude", "gnss_climb_rate"],
    )
    t = result["time"]
    assert t[-1] == pytest.approx(10.0)
    after = t >= STEP_S - 1e-9
    for name in ("baro_altitude", "gnss_altitude"):
        np.testing.assert_allclose(result[name][after], 50.0 + t[after] - STEP_S, rtol=0, atol=1e-9)
    assert np.all(result["gnss_climb_rate"][after] == 1.0)


def test_ideal_sensors_pass_random_inputs_through_bit_for_bit(sensors):
    instance = initialized(sensors, "ideal", {"ideal": True})
    inputs = [v.name for v in sensors.model_description.modelVariables if v.causality == "input"]
    rng = np.random.default_rng(4)
    for k in range(200):
        instance.set({name: rng.uniform(-2.0, 2.0) * 10.0 ** rng.integers(-6, 6) for name in inputs})
        instance.slave.doStep(k * STEP_S, STEP_S)
        read = instance.get(*PASS_THROUGH)
        truth = instance.get(*PASS_THROUGH.values())
        assert read == truth
    instance.free()


def test_a_seed_repeats_bit_for_bit_and_restores_from_an_fmu_state(sensors):
    def readings(seed: int) -> np.ndarray:
        instance = initialized(sensors, f"seed {seed}", {"seed": seed})
        rows = run_steps(instance, STEP_S, 0.0, 2.0, *OUTPUTS)
        state = instance.slave.getFMUstate()
        later = run_steps(instance, STEP_S, 2.0, 1.0, *OUTPUTS)
        instance.slave.setFMUstate(state)
        again = run_steps(instance, STEP_S, 2.0, 1.0, *OUTPUTS)
        instance.slave.freeFMUstate(state)
        instance.free()
        assert np.array_equal(later, again)
        return np.vstack([rows, later])

    first, repeat, other = readings(3), readings(3), readings(4)
    assert np.array_equal(first, repeat)
    assert np.all(np.any(first != other, axis=0)), "every channel's noise depends on the seed"


def test_gnss_altitude_noise_has_the_declared_spread(sensors):
    # 5 Hz fixes with sigma 2.0 m and no bias (README.md): over 2000 fixes the sample standard
    # deviation is within 5 sigma / sqrt(2 (n - 1)) of sigma.
    instance = initialized(sensors, "gnss")
    altitude = run_steps(instance, 0.2, 0.0, 400.0, "gnss_altitude")[:, 0]
    instance.free()
    n, sigma = altitude.size, 2.0
    assert abs(altitude.mean() - 50.0) < 5 * sigma / math.sqrt(n)
    assert abs(altitude.std(ddof=1) - sigma) < 5 * sigma / math.sqrt(2 * (n - 1))


def test_libcosimpy_reads_the_same_noise_as_fmpy(sensors):
    # The sample instants are on each channel's own clock, so libcosim's nanosecond grid
    # takes the same samples as fmpy's: the noise is bit-identical.
    checkpoints_s = [0.5, 3.0, 10.0]
    start = {"baro_noise": 0.5}
    rows = libcosimpy_run_like_fmpy(sensors, STEP_S, checkpoints_s, list(OUTPUTS), start)
    # Channels neither quantised nor at a range limit (tanks, pump, intake flow and valves
    # start at 0) read new noise between the checkpoints.
    continuous = [OUTPUTS.index(n) for n in OUTPUTS if not n.startswith(("tank", "pump", "intake", "valve", "static"))]
    assert len(continuous) == 14 and np.all(rows[0, continuous] != rows[1, continuous])
    # fmpy on the decimal grid t = k * 0.01 s takes the same samples too.
    instance = initialized(sensors, "decimal grid", start)
    decimal = run_steps(instance, STEP_S, 0.0, checkpoints_s[-1], *OUTPUTS)
    instance.free()
    at = [round(t / STEP_S) - 1 for t in checkpoints_s]
    np.testing.assert_array_equal(decimal[at], rows)
