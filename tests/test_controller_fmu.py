"""The controller FMUs through fmpy (issue 5) with scripted inputs, one 50 Hz sample per
0.02 s step: every mission-phase transition of docs/controller-interface.md fires on its
condition and only then; inputs the controller rejects give the documented safe command and a
warning; the two variants differ only in the climb's inverse dynamics, by their estimated
pitch inertia and inertia rate; libcosimpy as a second importer. The inputs are the sensors
FMU's measurements (here scripted, as ideal sensors would read them). (fmpy's validation of every FMU is
test_moc_fmu.py's.)
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from fmu_support import assert_refused
from plant_support import (
    G,
    get_boolean,
    get_integer,
    initialized,
    libcosimpy_run_like_fmpy,
    step,
)

SAMPLE_S = 0.02
CARGO_FORCE_N = 996.581 * G  # the load cell with the cargo hanging at rest
RUN_UP_SAMPLES = round(1.5 / SAMPLE_S)  # gains::PUMP_RUN_UP_S: BALANCE releases the cargo once the pump has run this long
FROZEN_INERTIA = 6.674e5  # the frozen variant's I_yy
FLOOR_AREA_M2 = 0.5  # tank level = volume / floor area (sbs default)
P_50_M, T_50_M = 100725.77656192872, 287.825  # the standard atmosphere at 50 m
REALS = (
    "pump_speed_cmd", "valve_front_cmd", "valve_middle_cmd", "valve_rear_cmd", "fill_split", "phase_time",
    "ballast_flow_request", "pitch_moment_request", "drain_front_request", "drain_rear_request",
    "achieved_drain_flow", "achieved_pitch_moment", "allocation_residual",
    "altitude_estimate", "climb_rate_estimate", "pitch_rate_estimate",
)
COMMANDS = ("pump_speed_cmd", "valve_front_cmd", "valve_middle_cmd", "valve_rear_cmd")
BOOLEANS = ("cargo_release", "allocation_saturated", "valve_capacity_saturated", "input_fault")
DESCENT, BALANCE, TRIM, CLIMB = 1, 2, 3, 4
# Settled hover with the cargo still on (the documented band edges: 1.0 m, 0.1 m/s to end
# the descent; 0.5 m, 0.05 m/s, 1 deg, 0.05 deg/s for the settled hover before the climb).
HOVER = {"baro_altitude": 3.0, "gnss_altitude": 3.0, "gnss_climb_rate": 0.0, "ahrs_pitch": 0.0,
         "gyro_q": 0.0, "load_cell_force": CARGO_FORCE_N}


def at(altitude: float, climb_rate: float) -> dict[str, float]:
    """Barometer and GNSS agreeing on the altitude, and the GNSS climb rate."""
    return {"baro_altitude": altitude, "gnss_altitude": altitude, "gnss_climb_rate": climb_rate}


@pytest.fixture(scope="module")
def vpa(open_fmu):
    return open_fmu("controller_vpa")


@pytest.fixture(scope="module")
def frozen(open_fmu):
    return open_fmu("controller_frozen")


class Sampler:
    """A controller instance stepped one sample at a time with the inputs given."""

    def __init__(self, fmu, name: str):
        self.instance = initialized(fmu, name)
        self.samples = 0

    def sample(self, **inputs: float) -> dict:
        s, vr = self.instance.slave, self.instance.fmu.vr
        if inputs:
            s.setReal([vr[n] for n in inputs], list(inputs.values()))
        step(self.instance, self.samples * SAMPLE_S, SAMPLE_S)
        self.samples += 1
        return self.outputs()

    def outputs(self) -> dict:
        out = dict(zip(REALS, self.instance.get(*REALS)))
        out.update({name: get_boolean(self.instance, name) for name in BOOLEANS})
        out["mission_phase"] = get_integer(self.instance, "mission_phase")
        return out

    def phase(self, **inputs: float) -> int:
        return self.sample(**inputs)["mission_phase"]

    def free(self):
        self.instance.free()


@pytest.fixture
def controller(vpa):
    sampler = Sampler(vpa, "controller")
    yield sampler
    sampler.free()


def in_balance(c: Sampler) -> None:
    """BALANCE entered, the pump run up and the cargo released."""
    assert c.phase(**HOVER) == BALANCE
    for _ in range(RUN_UP_SAMPLES):
        out = c.sample(**HOVER)
    assert out["mission_phase"] == BALANCE and out["cargo_release"]


def in_trim(c: Sampler) -> None:
    in_balance(c)
    assert c.phase(load_cell_force=0.0) == TRIM


# --- the phase machine ------------------------------------------------------------------------


def test_the_outputs_after_initialization_are_the_at_rest_command(controller):
    out = controller.outputs()
    assert out["mission_phase"] == DESCENT and not out["cargo_release"]
    assert [out[n] for n in COMMANDS] == [0.0] * 4
    assert out["fill_split"] == 0.5 and out["phase_time"] == 0.0


def descent_to_the_hover(t: float) -> dict[str, float]:
    """Readings of a descent from 50 m: at rest for 10 s, 1 s of acceleration to 0.7 m/s down,
    the descent, and from 4 m a uniform braking to rest at 3 m (baro and GNSS agreeing, the
    accelerometer reading the motion)."""
    v, brake_m = 0.7, 1.0
    a_brake = v * v / (2 * brake_m)
    t_cruise = 11.0 + (50.0 - 0.35 - 4.0) / v  # where the braking starts
    t_rest = t_cruise + v / a_brake
    if t < 10.0:
        h, climb, accel = 50.0, 0.0, 0.0
    elif t < 11.0:
        h, climb, accel = 50.0 - 0.35 * (t - 10.0) ** 2, -0.7 * (t - 10.0), -0.7
    elif t < t_cruise:
        h, climb, accel = 49.65 - v * (t - 11.0), -v, 0.0
    elif t < t_rest:
        dt = t - t_cruise
        h, climb, accel = 4.0 - v * dt + 0.5 * a_brake * dt * dt, -v + a_brake * dt, a_brake
    else:
        h, climb, accel = 3.0, 0.0, 0.0
    return {**at(h, climb), "vertical_acceleration": accel}


def test_descent_ends_on_the_first_sample_inside_both_hover_bands(controller):
    # The condition is on the estimates the sample publishes: |altitude - 3 m| <= 1.0 m and
    # |climb rate| <= 0.1 m/s.
    samples = round(120.0 / SAMPLE_S)
    runs = [(k * SAMPLE_S, controller.sample(**descent_to_the_hover(k * SAMPLE_S))) for k in range(samples)]
    inside = [abs(out["altitude_estimate"] - 3.0) <= 1.0 and abs(out["climb_rate_estimate"]) <= 0.1
              for _, out in runs]
    first = inside.index(True)
    assert all(out["mission_phase"] == DESCENT and not out["cargo_release"] for _, out in runs[:first])
    assert all(out["mission_phase"] == BALANCE for _, out in runs[first:])
    # ... reached once the ship has braked into the band, not on the way down, and the
    # estimates there are the readings' truth within the filter's lag
    t, out = runs[first]
    truth = descent_to_the_hover(t)
    assert truth["baro_altitude"] < 4.0 and abs(truth["gnss_climb_rate"]) < 0.2, t
    assert abs(out["altitude_estimate"] - truth["baro_altitude"]) < 0.05
    assert abs(out["climb_rate_estimate"] - truth["gnss_climb_rate"]) < 0.05
    assert out["phase_time"] == 0.0
    # Along the way the altitude estimate followed the readings within 0.1 m.
    for t, out in runs:
        assert abs(out["altitude_estimate"] - descent_to_the_hover(t)["baro_altitude"]) < 0.1, t
    # BALANCE with the pump running, the release command latched within gains::PUMP_RUN_UP_S
    # (at once here: the pump has been taking water in on the way down) and held from then on.
    balance = [out for _, out in runs[first:]]
    assert balance[0]["pump_speed_cmd"] > 0.0
    released = [out["cargo_release"] for out in balance]
    assert released[RUN_UP_SAMPLES] and released == sorted(released)


def test_balance_ends_only_when_the_load_cell_is_unloaded(controller):
    in_balance(controller)
    # A hover disturbance neither matters nor sends it back to DESCENT.
    for force in (CARGO_FORCE_N, 500 * G, 1.01 * G):
        out = controller.sample(load_cell_force=force, **at(10.0, 0.3))
        assert out["mission_phase"] == BALANCE and out["cargo_release"], force
    # Less than 1 kg of cargo on the load cell.
    out = controller.sample(load_cell_force=0.99 * G)
    assert out["mission_phase"] == TRIM and out["cargo_release"] and out["phase_time"] == 0.0


def test_one_transition_per_sample(controller):
    # Every condition true at once: DESCENT -> BALANCE, then BALANCE -> TRIM on the next sample.
    released = {**HOVER, "load_cell_force": 0.0}
    assert [controller.phase(**released) for _ in range(3)] == [BALANCE, TRIM, TRIM]


def test_trim_ends_after_30_s_in_a_settled_hover(controller):
    in_trim(controller)
    # Just inside every band.
    settled = {**at(3.49, 0.049), "ahrs_pitch": math.radians(0.99), "gyro_q": math.radians(0.049)}
    samples = round(30.0 / SAMPLE_S)
    for k in range(1, samples):
        out = controller.sample(**settled)
        assert out["mission_phase"] == TRIM, k
    assert out["phase_time"] == pytest.approx(30.0 - SAMPLE_S, abs=1e-9)
    out = controller.sample(**settled)
    assert out["mission_phase"] == CLIMB and out["phase_time"] == 0.0
    # The climb drains only: pump stopped, middle valve shut.
    assert out["pump_speed_cmd"] == 0.0 and out["valve_middle_cmd"] == 0.0


@pytest.mark.parametrize(
    "unsettled",
    [
        at(3.51, 0.0),
        {"ahrs_pitch": math.radians(1.01)},
        {"gyro_q": math.radians(-0.051)},
    ],
    ids=["altitude", "pitch", "pitch rate"],
)
def test_each_unsettled_condition_holds_the_climb_back_until_the_120_s_timeout(controller, unsettled):
    # (The climb-rate band is on the baro/accelerometer estimate, which cannot stay outside it
    # for 120 s while the altitude stays inside its band; the descent test checks it.)
    in_trim(controller)
    inputs = {**HOVER, "load_cell_force": 0.0, **unsettled}
    samples = round(120.0 / SAMPLE_S)
    phases = [controller.phase(**inputs) for _ in range(samples)]
    assert phases[:-1] == [TRIM] * (samples - 1) and phases[-1] == CLIMB


def test_climb_is_final(controller):
    in_trim(controller)
    for _ in range(round(30.0 / SAMPLE_S)):
        controller.sample(load_cell_force=0.0)
    assert controller.outputs()["mission_phase"] == CLIMB
    # Back at 50 m with the cargo on, or in a hover: it stays in the climb, cargo released.
    for inputs in ({**at(50.0, -0.7), "load_cell_force": CARGO_FORCE_N}, HOVER):
        for _ in range(50):
            out = controller.sample(**inputs)
            assert out["mission_phase"] == CLIMB and out["cargo_release"]


# --- bad inputs -----------------------------------------------------------------------------


def descent_inputs(k: int) -> dict[str, float]:
    """The readings of the k-th valid sample of a descent from 50 m, sinking at about 0.2 m/s
    (slower than the descent's target) with a varying outside-air temperature (the controller
    keeps its pump running)."""
    t = k * SAMPLE_S
    return {**at(50.0 - 0.2 * t, -0.2 + 0.1 * math.sin(0.5 * t)),
            "static_pressure": P_50_M, "lifting_gas_temperature": T_50_M,
            "outside_air_temperature": T_50_M - 0.5 * math.sin(0.3 * t)}


@pytest.mark.parametrize(
    "name, bad",
    [("static_pressure", 0.0), ("outside_air_temperature", -1.0), ("lifting_gas_temperature", 0.0)],
)
def test_an_impossible_air_data_reading_gives_the_safe_command_and_holds_the_state(vpa, name, bad):
    clean = Sampler(vpa, "clean")
    faulty = Sampler(vpa, "faulty")
    valid = [clean.sample(**descent_inputs(k)) for k in range(200)]
    for k in range(100):
        faulty.sample(**descent_inputs(k))
    # 25 samples with one air-data reading no sensor produces.
    held = faulty.outputs()["phase_time"]
    faulty.instance.messages.clear()
    for _ in range(25):
        out = faulty.sample(**{**descent_inputs(100), name: bad})  # each step fmi2OK (Sampler)
        assert out["input_fault"] and out["mission_phase"] == DESCENT and not out["cargo_release"]
        assert [out[n] for n in COMMANDS] == [0.0] * 4
        assert out["fill_split"] == 0.5 and out["phase_time"] == held
        for diagnostic in ("ballast_flow_request", "pitch_moment_request", "drain_front_request",
                           "drain_rear_request", "allocation_residual"):
            assert out[diagnostic] == 0.0
    # The clean run did command something there: the safe command is a change.
    assert any(valid[100][n] > 0 for n in ("pump_speed_cmd", "valve_middle_cmd"))
    # One warning for the episode, naming the input.
    (message,) = faulty.instance.warnings()
    assert f"input '{name}'" in message and "safe command" in message, message
    assert faulty.instance.errors() == [] and clean.instance.messages == []
    # Control resumes where it stopped: estimator, integrators, filters and phase time held.
    resumed = [faulty.sample(**descent_inputs(k)) for k in range(100, 200)]
    assert resumed == valid[100:]
    clean.free()
    faulty.free()


def test_noisy_levels_just_outside_the_tanks_are_no_fault(controller):
    out = controller.sample(tank_level_middle=1.2 + 2e-3, tank_level_front=-2e-3)
    assert not out["input_fault"] and controller.instance.messages == []


@pytest.mark.parametrize(
    "name, value", [("baro_altitude", math.nan), ("ahrs_pitch", math.inf), ("tank_level_rear", math.nan)]
)
def test_a_non_finite_sensor_value_is_refused_and_the_previous_value_kept(vpa, name, value):
    clean = Sampler(vpa, "clean")
    probed = Sampler(vpa, "probed")
    for k in range(50):
        assert probed.sample(**descent_inputs(k)) == clean.sample(**descent_inputs(k))
    s = probed.instance.slave
    assert_refused(probed.instance, lambda: s.setReal([vpa.vr[name]], [value]), f"'{name}'", "not finite")
    assert clean.instance.messages == []
    # The value set before stays in force: the runs go on identically.
    assert [probed.sample() for _ in range(50)] == [clean.sample() for _ in range(50)]
    clean.free()
    probed.free()


# --- the two variants -----------------------------------------------------------------------


def mission_inputs(t: float) -> dict[str, float]:
    """An open-loop script of the whole mission as ideal sensors read it: descent from 50 m
    to the 3 m hover (67 s), cargo released at 15 kg/s from 70 s while water comes in, a
    settled hover, and from 170 s a climb towards 167 m pitching up to 12 deg while the side
    tanks drain."""
    descent_end, release_start = 47.0 / 0.7, 70.0
    cargo_kg = min(996.581, max(0.0, 996.581 - 15.0 * (t - release_start)))
    middle = min(0.6, max(0.0, 0.0195 * (t - release_start)))
    side = min(0.2, max(0.0, 0.006 * (t - release_start - 31.0)))
    climb = max(0.0, t - 170.0)
    if climb > 0:
        side = max(0.0, 0.2 - 2e-4 * climb)
    pitch, q = 0.0, 0.0
    if climb > 0:
        pitch = math.radians(12.0) * (1 - math.exp(-climb / 40.0)) + math.radians(2.0) * math.sin(0.1 * climb)
        q = math.radians(12.0) / 40.0 * math.exp(-climb / 40.0) + math.radians(0.2) * math.cos(0.1 * climb)
    return {
        **at(max(3.0, 50.0 - 0.7 * t) + 0.6 * climb,
             -0.7 if t < descent_end else 0.6 if climb > 0 else 0.0),
        "ahrs_pitch": pitch,
        "gyro_q": q,
        "static_pressure": P_50_M - 11.9 * (max(3.0, 50.0 - 0.7 * t) + 0.6 * climb - 50.0),
        "load_cell_force": cargo_kg * G,
        "tank_level_front": side / FLOOR_AREA_M2,
        "tank_level_middle": middle / FLOOR_AREA_M2,
        "tank_level_rear": (side * 1.1 if side > 0 else 0.0) / FLOOR_AREA_M2,
        "valve_front_position": 0.01 if climb > 0 else 0.0,
        "valve_rear_position": 0.011 if climb > 0 else 0.0,
    }


ESTIMATES = ("inertia_yy_estimate", "inertia_yy_rate_estimate")


def fly(fmu, seconds: float = 300.0) -> list[dict]:
    controller = Sampler(fmu, fmu.model_description.coSimulation.modelIdentifier)
    samples = round(seconds / SAMPLE_S)
    outputs = []
    for k in range(samples):
        out = controller.sample(**mission_inputs(k * SAMPLE_S))
        out.update(zip(ESTIMATES, controller.instance.get(*ESTIMATES)))
        outputs.append(out)
    controller.free()
    return outputs


def test_the_variants_differ_only_in_the_climb_by_their_pitch_inertia(vpa, frozen):
    vpa_run, frozen_run = fly(vpa), fly(frozen)
    phases = [out["mission_phase"] for out in vpa_run]
    # The script went through every phase, in order, and the climb law worked the drains.
    entered = [p for i, p in enumerate(phases) if i == 0 or p != phases[i - 1]]
    assert entered == [DESCENT, BALANCE, TRIM, CLIMB]
    in_climb = [p == CLIMB for p in phases]
    climb = [out for out, climbing in zip(vpa_run, in_climb) if climbing]
    assert len(climb) > 2500
    assert max(abs(out["pitch_moment_request"]) for out in climb) > 100.0
    assert max(out["drain_front_request"] + out["drain_rear_request"] for out in climb) > 1e-4
    # Same estimates, same phases: identical outside the climb.
    assert all(a == b for a, b, climbing in zip(vpa_run, frozen_run, in_climb) if not climbing)
    assert [out[e] for out in vpa_run for e in ESTIMATES] == [out[e] for out in frozen_run for e in ESTIMATES]
    # In the climb the pitch inverse dynamics M_y,req = I_yy alpha_d + (w x I w)_y - M_ext,y
    # with M_ext,y = -dI_yy/dt q (docs/controller-interface.md) differs by exactly the inertia
    # and the inertia-rate term: alpha_d is the same, and w = [0, q, 0] has no gyroscopic
    # moment, so M_vpa = (I_yy / I_frozen) M_frozen + dI_yy/dt q, with the vpa's estimates
    # of the same sample (q the low-passed gyro's).
    checked = 0
    for k, (a, b, climbing) in enumerate(zip(vpa_run, frozen_run, in_climb)):
        if not climbing:
            continue
        q = a["pitch_rate_estimate"]
        expected = (a["inertia_yy_estimate"] / FROZEN_INERTIA) * b["pitch_moment_request"] \
            + a["inertia_yy_rate_estimate"] * q
        assert a["pitch_moment_request"] == pytest.approx(expected, rel=1e-9, abs=1e-6), k
        checked += a["pitch_moment_request"] != b["pitch_moment_request"]
    assert checked > 2000


# --- a second importer ----------------------------------------------------------------------


def test_libcosimpy_steps_the_controller_like_fmpy(vpa):
    # Sinking towards the hover, the air data 25 kg light and the weigh-off agreeing (the
    # heaviness observer starts there): the controller pumps water in.
    start = {**at(20.0, -0.5), "static_pressure": P_50_M + 900.0, "weigh_off_heaviness": -25.0}
    outputs = ["pump_speed_cmd", "fill_split", "phase_time", "ballast_flow_request", "valve_middle_cmd"]
    checkpoints_s = [0.1, 1.0, 5.0]
    cosim = libcosimpy_run_like_fmpy(vpa, SAMPLE_S, checkpoints_s, outputs, start)
    assert np.all(cosim[:, 0] > 0) and np.all(cosim[:, 3] > 0)
    # Still descending after 250 samples; the phase time counts them (the first one included).
    assert cosim[-1, 2] == pytest.approx(250 * SAMPLE_S, abs=1e-9)
