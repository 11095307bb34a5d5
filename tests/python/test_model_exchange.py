"""The plant as Model Exchange under fmpy: both archives (FMI 2.0 and 3.0)
validate with both interfaces, and fmpy's CVode (relative tolerance 1e-10)
integrating the plant's Model Exchange interface from the Table 2 start with
tau[2] held 30 N m above its start value for 2 s follows the Co-Simulation
plant with Dormand-Prince at tol = 1e-10 to 1e-6 rad in q and 1e-6 m /
1e-6 rad in the base pose at every 10 ms; the FMI 3.0 archive's Model
Exchange gives the FMI 2.0 one's results."""

import numpy as np
import pytest
from fmpy import read_model_description, simulate_fmu
from fmpy.validation import validate_fmu

from project import FMU_DIR, fmu3_path

PLANT = FMU_DIR / "ContinuumSpaceRobot.fmu"
PLANT3 = fmu3_path("ContinuumSpaceRobot")
Q = [f"q[{i}]" for i in range(1, 7)]
R = [f"base.r[{i}]" for i in range(1, 4)]
QUAT = [f"base.quat[{i}]" for i in range(1, 5)]


@pytest.fixture(scope="module")
def plant():
    if not PLANT.is_file():
        pytest.fail(f"{PLANT} is missing: run `cargo run --release -p fmu-build -- build` first")
    return str(PLANT)


def test_both_interfaces_validate(plant):
    assert validate_fmu(plant) == []
    md = read_model_description(plant, validate=True)
    assert md.modelExchange is not None and md.coSimulation is not None
    assert md.modelExchange.modelIdentifier == md.coSimulation.modelIdentifier
    states = [d.variable.derivative.name for d in md.derivatives]
    assert states == (
        [f"state.x[{i}]" for i in range(1, 7)]
        + [f"state.xd[{i}]" for i in range(1, 7)]
        + [f"state.r0[{i}]" for i in range(1, 4)]
        + [f"state.quat[{i}]" for i in range(1, 5)]
    )
    assert [d.variable.name for d in md.derivatives] == [f"der({s})" for s in states]


def attitude_gap(a, b):
    """Angle (rad) between the attitudes of the quaternion rows of a and b:
    2 |vector part of conj(a) b|, sign-free (exact to second order)."""
    aw, av = a[:, 0], a[:, 1:]
    bw, bv = b[:, 0], b[:, 1:]
    w = aw * bw + np.sum(av * bv, axis=1)
    v = aw[:, None] * bv - bw[:, None] * av - np.cross(av, bv)
    return 2.0 * np.arctan2(np.linalg.norm(v, axis=1), np.abs(w))


def test_cvode_on_model_exchange_follows_the_co_simulation_plant(plant):
    md = read_model_description(plant)
    tau2 = next(float(v.start) for v in md.modelVariables if v.name == "tau[2]") + 30.0
    outputs = Q + R + QUAT
    common = dict(stop_time=2.0, output_interval=0.01, output=outputs)
    me = simulate_fmu(
        plant,
        fmi_type="ModelExchange",
        solver="CVode",
        relative_tolerance=1e-10,
        start_values={"tau[2]": tau2},
        **common,
    )
    # the master's tolerance wins over the parameter tol: both say 1e-10
    cs = simulate_fmu(
        plant,
        fmi_type="CoSimulation",
        relative_tolerance=1e-10,
        start_values={"tau[2]": tau2, "solver": 3, "tol": 1e-10},
        **common,
    )
    assert len(me) == len(cs) == 201
    assert np.allclose(me["time"], cs["time"], rtol=0, atol=1e-12)
    dq = max(np.max(np.abs(me[n] - cs[n])) for n in Q)
    dr = max(np.max(np.abs(me[n] - cs[n])) for n in R)
    da = np.max(
        attitude_gap(np.stack([me[n] for n in QUAT], 1), np.stack([cs[n] for n in QUAT], 1))
    )
    moved = max(np.ptp(me[n]) for n in Q)
    print(f"ME vs CS over 2 s: q {dq:.3g} rad, base position {dr:.3g} m, attitude {da:.3g} rad "
          f"(q moves {moved:.3g} rad)")
    assert moved > 1e-3, "the held torque must move the arm"
    assert dq <= 1e-6
    assert dr <= 1e-6
    assert da <= 1e-6


def test_fmi3_archive_declares_model_exchange():
    assert validate_fmu(str(PLANT3)) == []
    md = read_model_description(str(PLANT3), validate=True)
    assert md.modelExchange is not None and md.coSimulation is not None
    names = {v.name: v for v in md.modelVariables}
    for state, n in [("state.x", 6), ("state.xd", 6), ("state.r0", 3), ("state.quat", 4)]:
        der = names[f"der({state})"]
        assert der.derivative is names[state] and names[state].shape == (n,)
    assert [d.variable.name for d in md.derivatives] == [
        "der(state.x)",
        "der(state.xd)",
        "der(state.r0)",
        "der(state.quat)",
    ]


def test_fmi3_model_exchange_equals_fmi2(plant):
    md = read_model_description(plant)
    tau = [float(v.start) for v in md.modelVariables if v.name.startswith("tau[")]
    tau[1] += 30.0
    common = dict(
        fmi_type="ModelExchange", solver="CVode", relative_tolerance=1e-10, stop_time=0.5,
        output_interval=0.01,
    )
    two = simulate_fmu(plant, output=Q + R, start_values={"tau[2]": tau[1]}, **common)
    three = simulate_fmu(str(PLANT3), output=["q", "base.r"], start_values={"tau": tau}, **common)
    assert len(two) == len(three) == 51
    gap = max(
        np.max(np.abs(three["q"][:, i] - two[f"q[{i + 1}]"])) for i in range(6)
    )
    gap_r = max(
        np.max(np.abs(three["base.r"][:, i] - two[f"base.r[{i + 1}]"])) for i in range(3)
    )
    print(f"FMI 3.0 vs FMI 2.0 Model Exchange: q {gap:.3g} rad, base.r {gap_r:.3g} m")
    assert gap <= 1e-9 and gap_r <= 1e-9
