"""The seawater ballast system FMU through fmpy (issue 4): commands in, flows and mass
properties out, checked against the pump and orifice laws of SPEC section 6 computed here
from the FMU's own parameters; bad commands refused or clamped as fmu-sbs/README.md
documents; libcosimpy as a second importer. (fmpy's validation of every FMU is
test_moc_fmu.py's.)

Output timing (fmu-sbs/README.md): volumes, levels, actuator positions, mass properties and
the static head are end-of-step values; flows, rates and the wrench are means over the step.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from fmu_support import assert_refused
from plant_support import (
    G,
    initialized,
    libcosimpy_run_like_fmpy,
    run_steps,
)

STEP_S = 0.01
TANKS = ("front", "middle", "rear")
VOLUMES = tuple(f"volume_{t}" for t in TANKS)
FILLS = tuple(f"fill_flow_{t}" for t in TANKS)
DRAINS = tuple(f"drain_flow_{t}" for t in TANKS)
COMMANDS = ("pump_speed_cmd", "valve_front_cmd", "valve_middle_cmd", "valve_rear_cmd", "fill_split")
INERTIA = ("xx", "yy", "zz", "xy", "xz", "yz")
MASS_PROPERTIES = (
    "ballast_mass",
    *(f"ballast_first_moment_{a}" for a in "xyz"),
    *(f"ballast_inertia_{e}" for e in INERTIA),
)
MASS_RATES = (
    "ballast_mass_rate",
    *(f"ballast_first_moment_rate_{a}" for a in "xyz"),
    *(f"ballast_inertia_rate_{e}" for e in INERTIA),
)


@pytest.fixture(scope="module")
def sbs(open_fmu):
    return open_fmu("sbs")


class Hydraulics:
    """SPEC 6's pump, pipe and orifice laws, with the parameters read from an instance."""

    def __init__(self, instance):
        (self.h0, self.h_rated, self.q_rated, self.n_rated, length, diameter, friction,
         self.c_d, self.a_v, self.a_w) = instance.get(
            "pump_max_head", "pump_rated_head", "pump_rated_flow", "pump_rated_speed",
            "pipe_length", "pipe_diameter", "pipe_friction_factor",
            "discharge_coefficient", "valve_area", "tank_floor_area",
        )
        area = math.pi * diameter**2 / 4
        self.b = (self.h0 - self.h_rated) / self.q_rated**2  # pump curve H0 (N/N_R)^2 - b Q^2
        self.c = friction * length / (2 * G * diameter * area**2)  # system curve H_static + c Q^2

    def speed_for_flow(self, flow_m3_s: float, static_head_m: float) -> float:
        return self.n_rated * math.sqrt((static_head_m + (self.b + self.c) * flow_m3_s**2) / self.h0)

    def pump_flow(self, speed_rad_s: float, static_head_m: float) -> float:
        """Where the curves meet, zero if the pump cannot lift the head, capped at Q_R."""
        lift = self.h0 * (speed_rad_s / self.n_rated) ** 2 - static_head_m
        return min(math.sqrt(lift / (self.b + self.c)), self.q_rated) if lift > 0 else 0.0

    def drain_flow(self, opening: float, level_m: float) -> float:
        return self.c_d * self.a_v * opening * math.sqrt(2 * G * level_m)


def run(instance, start_s: float, seconds: float, *names: str) -> np.ndarray:
    """Steps `seconds` at STEP_S from `start_s`; the outputs at the end of every step."""
    return run_steps(instance, STEP_S, start_s, seconds, *names)


# --- the pump -------------------------------------------------------------------------------


def test_the_pump_at_the_speed_for_q_r_at_3_m_delivers_q_r_into_the_middle_tank(sbs):
    instance = initialized(sbs, "pump", {"altitude": 3.0})
    law = Hydraulics(instance)
    assert law.b == pytest.approx(25000.0, rel=1e-12)  # SPEC 6
    assert law.c == pytest.approx(258.3, abs=0.05)
    (static_head,) = instance.get("static_head")
    # Altitude minus the middle tank floor's 0.4 m below O_b, empty tank (fmu-sbs README).
    assert static_head == pytest.approx(2.6, abs=1e-12)
    speed = law.speed_for_flow(law.q_rated, static_head)
    print(f"speed for Q_R at 3 m: {speed / law.n_rated:.4f} N_R")
    assert speed / law.n_rated == pytest.approx(0.33, abs=0.01)

    instance.set({"pump_speed_cmd": speed})
    names = ("pump_speed", "static_head", "pump_flow", *FILLS, *DRAINS, "net_flow", "volume_middle")
    out = dict(zip(names, run(instance, 0.0, 5.0, *names).T))
    instance.free()
    settled = slice(round(2.0 / STEP_S), None)  # twenty pump time constants
    assert out["pump_speed"][settled] == pytest.approx(speed, rel=1e-6)
    # Q_R while the middle tank is low; its rising level then adds to the head.
    assert out["pump_flow"][settled] == pytest.approx(law.q_rated, rel=0.01)
    operating_point = [law.pump_flow(n, h) for n, h in zip(out["pump_speed"], out["static_head"])]
    assert out["pump_flow"][settled] == pytest.approx(operating_point[settled], rel=1e-4)
    # The head is the receiving surface's height: 3 m - 0.4 m + the middle tank's level.
    np.testing.assert_allclose(out["static_head"], static_head + out["volume_middle"] / law.a_w, rtol=1e-12)
    # All of it goes to the middle tank; nothing drains.
    np.testing.assert_array_equal(out["fill_flow_middle"], out["pump_flow"])
    for name in ("fill_flow_front", "fill_flow_rear", *DRAINS):
        assert np.all(out[name] == 0.0), name
    np.testing.assert_array_equal(out["net_flow"], out["pump_flow"])
    assert out["volume_middle"][-1] == pytest.approx(STEP_S * out["pump_flow"].sum(), rel=1e-12)


@pytest.mark.parametrize(
    "speed_fraction, altitude_m, expected",
    [
        (1.0, 3.0, "capped at Q_R"),
        (0.14, 3.0, "shut: cannot lift the head"),  # lift speed sqrt(2.6 / 120) = 0.147 N_R
        (5e-4, -2.0, "shut: check valve"),  # below 1e-3 N_R even with a siphoning head
        (0.6, 45.0, "shut: cannot lift the head"),  # 120 m x 0.36 < 44.6 m
        (0.5, 60.0, "shut: inlet out of the sea"),  # the 50 m suction pipe hangs from 0.4 m below O_b
    ],
)
def test_the_check_valve_and_the_rated_flow_cap(sbs, speed_fraction, altitude_m, expected):
    instance = initialized(sbs, "pump", {"altitude": altitude_m})
    law = Hydraulics(instance)
    instance.set({"pump_speed_cmd": speed_fraction * law.n_rated})
    out = run(instance, 0.0, 2.0, "pump_speed", "static_head", "pump_flow")
    (submerged,) = instance.slave.getBoolean([sbs.vr["suction_inlet_submerged"]])
    instance.free()
    speed, head, flow = out[-1]
    assert speed == pytest.approx(speed_fraction * law.n_rated, rel=1e-6)
    if expected == "capped at Q_R":
        assert law.h0 * speed_fraction**2 > head + (law.b + law.c) * law.q_rated**2  # could give more
        assert flow == pytest.approx(law.q_rated, rel=1e-12)
    else:
        assert flow == 0.0
        assert submerged == (expected != "shut: inlet out of the sea")


# --- mass bookkeeping -----------------------------------------------------------------------


def test_the_ballast_mass_is_rho_times_the_integral_of_net_flow(sbs):
    """300 s of seeded random commands changing every 5 s: first 75 s of full-speed intake
    with the drains shut (the tanks fill and overflow), then pump, drains, split and
    altitude at random (tanks drain, some to empty)."""
    instance = initialized(sbs, "bookkeeping", {"tank_front_initial_volume": 0.1, "altitude": 3.0})
    rho, n_rated = instance.get("water_density", "pump_rated_speed")
    positions = np.array([instance.get(*(f"tank_{t}_{a}" for a in "xyz")) for t in TANKS])
    capacities = np.array(instance.get(*(f"tank_{t}_capacity" for t in TANKS)))
    initial = dict(zip(MASS_PROPERTIES, instance.get(*MASS_PROPERTIES)))
    mass_0 = initial["ballast_mass"]
    assert mass_0 == pytest.approx(rho * 0.1, rel=1e-15)

    rng = np.random.default_rng(20261213)
    names = (*VOLUMES, "pump_flow", *FILLS, *DRAINS, "overflow_flow", "net_flow", *MASS_PROPERTIES,
             *MASS_RATES)
    chunks = []
    for k in range(60):
        filling = k < 15
        instance.set(dict(
            pump_speed_cmd=n_rated if filling else rng.choice([0.0, rng.uniform(0.3, 1.0)]) * n_rated,
            valve_front_cmd=0.0 if filling else rng.choice([0.0, rng.uniform(0, 1)]),
            valve_middle_cmd=0.0 if filling else rng.choice([0.0, rng.uniform(0, 1)]),
            valve_rear_cmd=0.0 if filling else rng.choice([0.0, rng.uniform(0, 1)]),
            fill_split=rng.uniform(0, 1),
            altitude=rng.uniform(0.0, 40.0),
        ))
        chunks.append(run(instance, 5.0 * k, 5.0, *names))
    instance.free()
    out = dict(zip(names, np.concatenate(chunks).T))
    volumes = np.stack([out[v] for v in VOLUMES], axis=1)
    mass = out["ballast_mass"]

    # The run exercised the bounds: every tank full at some time, water spilled, a tank empty.
    assert np.all(volumes.max(axis=0) == capacities) and out["overflow_flow"].max() > 0
    assert volumes.min() == 0.0
    assert np.all(volumes >= 0.0) and np.all(volumes <= capacities)
    # Flows: what the pump delivers is stored or spilled; net = fills - drains.
    fills = sum(out[f] for f in FILLS)
    drains = sum(out[d] for d in DRAINS)
    np.testing.assert_allclose(fills + out["overflow_flow"], out["pump_flow"], rtol=0, atol=1e-15)
    np.testing.assert_allclose(out["net_flow"], fills - drains, rtol=0, atol=1e-15)
    # Mass: rho times the integral of net flow, to 1e-9 of the largest ballast mass.
    integral = mass_0 + rho * STEP_S * np.cumsum(out["net_flow"])
    error = np.abs(mass - integral).max() / mass.max()
    print(f"largest ballast mass {mass.max():.1f} kg, relative error of rho * integral(net flow) {error:.1e}")
    assert error < 1e-9
    # Mass properties: point masses at the tank floors, parallel-axis about O_b.
    masses = rho * volumes
    np.testing.assert_allclose(mass, masses.sum(axis=1), rtol=1e-12)
    for axis, a in enumerate("xyz"):
        expected = masses @ positions[:, axis]
        np.testing.assert_allclose(out[f"ballast_first_moment_{a}"], expected, rtol=1e-12, atol=1e-9)
    r2 = (positions**2).sum(axis=1)
    for element in INERTIA:
        i, j = "xyz".index(element[0]), "xyz".index(element[1])
        per_tank = (r2 if i == j else 0.0) - positions[:, i] * positions[:, j]
        expected = masses @ per_tank
        np.testing.assert_allclose(out[f"ballast_inertia_{element}"], expected, rtol=1e-12, atol=1e-9)
    # Rates: the backward differences of the mass properties (means over the step), to the
    # rounding of a difference of values up to 1.3e5 kg m^2.
    for value, rate in zip(MASS_PROPERTIES, MASS_RATES):
        series = np.concatenate([[initial[value]], out[value]])
        rounding = 1e-12 * np.abs(series).max() / STEP_S
        np.testing.assert_allclose(out[rate], np.diff(series) / STEP_S, rtol=1e-9, atol=rounding)


# --- the drains -----------------------------------------------------------------------------


def test_a_full_tank_drains_at_the_orifice_law_in_the_torricelli_time(sbs):
    instance = initialized(sbs, "drain", {"tank_rear_initial_volume": 0.3, "altitude": 3.0})
    law = Hydraulics(instance)
    (valve_time_constant, gamma, level_0) = instance.get("valve_time_constant", "gamma", "level_rear")
    assert level_0 == pytest.approx(0.3 / law.a_w)
    instance.set({"valve_rear_cmd": 1.0})
    names = ("valve_rear", "level_rear", "volume_rear", "drain_flow_rear", "net_flow")
    out = dict(zip(names, run(instance, 0.0, 30.0, *names).T))
    instance.free()
    # Mean over each step of C_d A_v tau sqrt(2 g h), by the trapezoidal rule on its values
    # at the step ends, while the level is well above the floor.
    opening = np.concatenate([[0.0], out["valve_rear"]])
    level = np.concatenate([[level_0], out["level_rear"]])
    law_flow = np.array([law.drain_flow(tau, h) for tau, h in zip(opening, level)])
    trapezoid = (law_flow[:-1] + law_flow[1:]) / 2
    window = (np.arange(len(trapezoid)) * STEP_S > 1.0) & (out["volume_rear"] > 0.01)
    assert window.sum() > 1500
    np.testing.assert_allclose(out["drain_flow_rear"][window], trapezoid[window], rtol=1e-4)
    np.testing.assert_array_equal(out["net_flow"], -out["drain_flow_rear"])
    # Torricelli: 2 A_w sqrt(h0) / (C_d A_v sqrt(2 g)) for tau = 1, delayed by the valve
    # servo's lag gamma T_c,v (the lag only delays the integral of tau; fmu-sbs README).
    torricelli_s = 2 * law.a_w * math.sqrt(level_0) / (law.c_d * law.a_v * math.sqrt(2 * G))
    expected_s = torricelli_s + gamma * valve_time_constant
    empty_s = STEP_S * (1 + np.argmax(out["volume_rear"] == 0.0))
    print(f"Torricelli {torricelli_s:.4f} s + servo lag = {expected_s:.4f} s; empty at {empty_s:.2f} s")
    assert torricelli_s == pytest.approx(23.5086, abs=1e-4)
    assert abs(empty_s - expected_s) <= STEP_S
    assert np.all(out["volume_rear"][round(empty_s / STEP_S) :] == 0.0)


# --- bad commands ---------------------------------------------------------------------------


HALF_FULL = {
    "altitude": 3.0,
    "tank_front_initial_volume": 0.15,
    "tank_middle_initial_volume": 0.6,
    "tank_rear_initial_volume": 0.15,
}
OBSERVED = (*VOLUMES, "pump_speed", "valve_front", "valve_middle", "valve_rear", "pump_flow", *FILLS, *DRAINS,
            "ballast_mass", "force_z", "moment_y")


def working(sbs, name: str):
    """Half-full side tanks, full middle tank, pump and valves half on: every command acts."""
    instance = initialized(sbs, name, HALF_FULL)
    (n_rated,) = instance.get("pump_rated_speed")
    instance.set(dict(pump_speed_cmd=0.5 * n_rated, valve_front_cmd=0.5, valve_middle_cmd=0.5,
                      valve_rear_cmd=0.5, fill_split=0.5))
    run(instance, 0.0, 1.0)
    instance.messages.clear()
    return instance


def shown(value: float) -> str:
    """A float as the FMU's messages print it (Rust's shortest round-trip form)."""
    return repr(float(value)).removesuffix(".0")


@pytest.mark.parametrize(
    "name, bad, applied",
    [
        ("valve_rear_cmd", 1.4, 1.0),
        ("valve_front_cmd", -0.3, 0.0),
        ("pump_speed_cmd", -50.0, 0.0),
        ("pump_speed_cmd", 1000.0, "rated"),
        ("fill_split", 1.7, 1.0),
    ],
)
def test_an_out_of_range_command_is_clamped_with_one_warning_per_episode(sbs, name, bad, applied):
    reference = working(sbs, "reference")
    clamped = working(sbs, "clamped")
    if applied == "rated":
        (applied,) = reference.get("pump_rated_speed")
    clamped.set({name: bad})
    reference.set({name: applied})
    # Every step returns fmi2OK (checked by run); the outputs are those of the clamped value.
    got, expected = run(clamped, 1.0, 2.0, *OBSERVED), run(reference, 1.0, 2.0, *OBSERVED)
    assert got.tobytes() == expected.tobytes()
    # The clamped command acts (it is not ignored): the actuator went to the applied value.
    final = dict(zip(OBSERVED, got[-1]))
    if name == "fill_split":  # all of the side fill to the front tank
        fill = {side: got[:, OBSERVED.index(f"fill_flow_{side}")] for side in ("front", "rear")}
        assert fill["front"].min() > 1e-3 and np.all(fill["rear"] == 0.0)
    else:
        actuator = name.removesuffix("_cmd")
        assert final[actuator] == pytest.approx(applied, abs=1e-4 * max(applied, 1.0))
    # One warning for the 200 steps, naming the input and the value applied instead.
    (message,) = clamped.warnings()
    assert message.startswith(f"input '{name}' = {shown(bad)} is outside [0, ")
    assert message.endswith(f"]: clamped to {shown(applied)}")
    assert clamped.errors() == [] and reference.messages == []
    assert clamped.slave.getInteger([sbs.vr["command_corrections"]]) == [1]
    # A valid value ends the episode; the next bad one is reported again.
    clamped.set({name: applied})
    run(clamped, 3.0, 0.1)
    clamped.set({name: bad})
    run(clamped, 3.1, 0.1)
    assert len(clamped.warnings()) == 2
    assert clamped.slave.getInteger([sbs.vr["command_corrections"]]) == [2]
    clamped.free()
    reference.free()


@pytest.mark.parametrize("name, value", [("valve_rear_cmd", math.nan), ("pump_speed_cmd", math.inf),
                                         ("fill_split", -math.inf)])
def test_a_non_finite_command_is_refused_and_the_previous_command_held(sbs, name, value):
    reference = working(sbs, "reference")
    probed = working(sbs, "probed")
    assert_refused(probed, lambda: probed.set({name: value}), f"'{name}'", "not finite")
    assert reference.messages == []
    assert probed.get(name) == reference.get(name)
    got, expected = run(probed, 1.0, 1.0, *OBSERVED), run(reference, 1.0, 1.0, *OBSERVED)
    assert got.tobytes() == expected.tobytes()
    probed.free()
    reference.free()


# --- a second importer ----------------------------------------------------------------------


def test_libcosimpy_steps_the_sbs_like_fmpy(sbs):
    n_rated = 151.84364492350667  # the start value of pump_rated_speed (1450 rpm)
    start = {**HALF_FULL, "pump_speed_cmd": 0.4 * n_rated, "valve_rear_cmd": 0.7, "fill_split": 0.2}
    outputs = [*VOLUMES, "pump_flow", "drain_flow_rear", "ballast_mass", "ballast_inertia_yy", "force_z",
               "moment_y", "pump_rated_speed"]
    checkpoints_s = [0.5, 5.0, 20.0]
    cosim = libcosimpy_run_like_fmpy(sbs, STEP_S, checkpoints_s, outputs, start)
    assert np.all(cosim[:, -1] == n_rated)  # both importers ran with the speed assumed here
    # The run did something: the pump filled the side tanks, the rear drain emptied its tank.
    assert cosim[-1, 0] > 0.15 and cosim[1, 3] > 0 and cosim[1, 4] > 0
