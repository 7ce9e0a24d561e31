"""The packaged systems in ecos (ecospy 0.7.2), unchanged: the whole mission with every
parameter set applied by one ``init``, against our master in ecos's coupling order
(docs/master.md, "ecos"), and an .ssv edit that moves both the same way.

ecos 0.7.2's fixed_step_algorithm (its source at tag v.0.7.2) differs from libcosim's, and so
from our masters', in two rules:

- it copies every connection after every base step. So the controller's command computed
  over [t_k, t_k + 0.02] reaches the 100 Hz plant and ballast system at t_k + 0.01, one base
  step earlier than under libcosim's rule (and ours), which transfers a 50 Hz output only when
  both ends are at a common step. That is what our master does with the controller stepped at
  the base step (the controller still samples its law every 0.02 s, SPEC section 7): the
  system without the step-size hint, which is what ``<stem>_omsimulator.ssp`` carries;
- it sums its time in doubles, ``t += h`` (1200.9999999990528 s at the end), and steps a
  component by ``h`` times its decimation factor, where we count integer nanoseconds and
  step by ``t_{k+m} - t_k``: our fmpy master's ``time_grid="summed"``.

Its initialization is libcosim's (N passes of transfers, then one after
fmi2ExitInitializationMode). So the prediction is our fmpy master on the OMSimulator variant
with ``time_grid="summed"``, and ecos must equal it to the last bit: the tolerance is zero.
Our master on the variant with its own time grid splits the difference from our master on
the .ssp into the coupling-order part and the time-grid part; both are measured, none is
stated. (The previous test allowed ecos an unexplained 1 % of the coupling effect against the
variant; that residual is the time-grid part, 0.77 % of the coupling part in the vpa final
altitude, 0.06 to 0.11 % in pitch, total mass and middle-tank volume.)
"""

from __future__ import annotations

from pathlib import Path

import pytest
from ecospy import EcosSimulation

from fmu_support import (BASE_STEP_S, COMPARED, MISSION_STOP_S, existing, fmpy_master_final, rust_final,
                         variant_of, with_ssv_value)

PARAMETER_SET = "nominal"  # the ssv:ParameterSet name of every .ssv
ECOS_COUPLING = {"time_grid": "summed"}  # with the variant: ecos's order in our fmpy master


def ecos_final(ssp: Path) -> dict[str, float]:
    """ecos on `ssp` (archive, unchanged) to the mission's end: every .ssv of the set
    PARAMETER_SET applied by one init; the COMPARED outputs at the end."""
    simulation = EcosSimulation(ssp_path=str(ssp), step_size=BASE_STEP_S)
    try:
        assert simulation.init(parameter_set=PARAMETER_SET)
        simulation.step_until(MISSION_STOP_S)
        final = {name: simulation.get_real(name.replace(".", "::")) for name in COMPARED}
        final["time"] = simulation.get_time()
        simulation.terminate()
    finally:
        simulation.free()
    return final


@pytest.fixture(scope="module")
def runs(tools_exe, tmp_path_factory):
    """Final values per (master, system file), each run once: "ecos", "ours" (the Rust master)
    and "predicted" (our fmpy master in ecos's coupling)."""
    cache = {}
    tmp = tmp_path_factory.mktemp("ecos")

    def final(who: str, ssp: Path) -> dict[str, float]:
        key = (who, ssp)
        if key not in cache:
            if who == "ecos":
                cache[key] = ecos_final(ssp)
            elif who == "predicted":
                cache[key] = fmpy_master_final(ssp, **ECOS_COUPLING)
            else:
                cache[key] = rust_final(tools_exe, ssp, tmp / f"{ssp.stem}_{len(cache)}.csv")
        return cache[key]

    return final


@pytest.mark.parametrize("system", ["cargo_airship_vpa", "cargo_airship_frozen"])
def test_ecos_flies_the_mission_as_our_master_in_its_coupling_order(system, ssp_dir, runs):
    packaged = existing(ssp_dir / f"{system}.ssp")
    ecos, predicted = runs("ecos", packaged), runs("predicted", variant_of(packaged))
    ours, ours_early_commands = runs("ours", packaged), runs("ours", variant_of(packaged))
    # The mission was flown: down from 50 m, cargo traded for ballast water, climbed out to
    # the terminal altitude (about 167 m). ecos ends at its sum of 120100 steps, 1200.9999999990528 s,
    # the last time of the summed grid.
    assert ours["time"] == MISSION_STOP_S and ours["airship.altitude"] > 150 and ours["sbs.volume_middle"] > 0.1
    assert ecos["time"] == predicted["time"] == pytest.approx(MISSION_STOP_S, abs=BASE_STEP_S / 2)
    assert predicted["time"] != MISSION_STOP_S
    for name in COMPARED:
        # ecos is our master with the commands one base step earlier and the summed time grid
        assert ecos[name] == predicted[name], name
        # ... so it differs from our master by what our master computes between the two orders:
        coupling = abs(ours_early_commands[name] - ours[name])
        time_grid = abs(predicted[name] - ours_early_commands[name])
        # both parts are real in every compared variable, so the equality above tells ecos's
        # order apart from ours and from the variant's (which of the two is the larger differs
        # by variable: on the issue-12 controller the time grid moves the total mass by
        # 2.6e-4 kg, the coupling order by 2.4e-4 kg)
        assert 0 < time_grid and 0 < coupling, (name, time_grid, coupling)
    # The coupling effect is small in altitude: the controller holds the terminal altitude
    # (with the issue-12 aerodynamic table the final altitudes differ by about 1e-6 m, with
    # the previous one by 2.5 cm).
    assert abs(ours_early_commands["airship.altitude"] - ours["airship.altitude"]) < 0.1


@pytest.mark.parametrize(
    ("ssv", "parameter", "value"),
    [("airship.ssv", "pitch_inertia_scale", "1.3"), ("sbs.ssv", "line_inertance_length", "80")],
)
def test_an_ssv_edit_moves_ecos_as_our_master_predicts(ssv, parameter, value, ssp_dir, runs, tmp_path):
    """Both .ssv files share the set name, so ecos applies an edit in either with one init. The
    edited package flies in ecos exactly as our master predicts it in ecos's coupling order (and
    the packaged one does, test above), so ecos moves by the predicted move to the last bit.
    The move is of the size of the coupling effect (line inertance 80 m: total mass +0.16 g
    under ecos's order, -0.06 g under ours), so it is compared under ecos's order, not ours."""
    packaged = existing(ssp_dir / "cargo_airship_vpa.ssp")
    edited = with_ssv_value(packaged, ssv, parameter, value, tmp_path / f"edited_{parameter}.ssp")
    with_ssv_value(variant_of(packaged), ssv, parameter, value, tmp_path / f"edited_{parameter}_omsimulator.ssp")
    for name in COMPARED:
        assert runs("ecos", edited)[name] == runs("predicted", variant_of(edited))[name], name
    moved = [runs("ecos", edited)[n] - runs("ecos", packaged)[n] for n in COMPARED]
    assert any(abs(move) > 1e-6 for move in moved), "the edit must change the flight"
