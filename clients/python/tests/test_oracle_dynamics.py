"""The served arm model against an independent rigid-body library: Pinocchio (`pip install pin`)
reads each shipped robot's URDF itself, and at 200 random states and torques per robot its
joint-space inertia, gravity, bias, inverse and forward dynamics must agree with what the
service's model route answers.

What the route gives: the error-state drift f(t, e, u) and the input matrix df/du of
e = [q_d - q, q_d' - q']. With the reference held at q_d = 0 (amplitude 0, centre 0), e = [-q, -v],
so the velocity rows give q'' = -f_v(e, u) and -M(q)^-1 = df_v/du. Pinocchio's model takes the same
armature (reflected rotor inertia on M's diagonal) and the URDF's damping it read itself; branches
that the service welds (the Panda's fingers) are locked at 0 with `buildReducedModel`, which merges
their inertia as the service does.

Tolerance: 1e-9 relative (norm-wise), the issue's. Both sides compute in f64 with O(N) recursions;
M comes back through two inversions (cond(M) < 1e3 here), so agreement is ~1e-12 and 1e-9 leaves
room for the condition number without hiding a wrong term (a missing Coriolis term or a mis-merged
link is off by 1e-2 or more).
"""

import pathlib

import numpy as np
import pytest

from conftest import running_server
from mtlhrl_client import Client

import pinocchio as pin  # noqa: E402  (pip install pin: the test extras have it)

ROOT = pathlib.Path(__file__).resolve().parents[3]
ROBOTS = {
    "arm5dof": ROOT / "urdf" / "arm5dof.urdf",
    "ur5": ROOT / "urdf/example-robot-data/robots/ur_description/urdf/ur5_robot.urdf",
    "panda": ROOT / "urdf/example-robot-data/robots/panda_description/urdf/panda.urdf",
    # The paper's arm with its elbow a prismatic joint along y (+-0.3 m), served from --urdf-dir:
    # a prismatic joint's RNEA terms are its own.
    "prismatic": None,
}
PRISMATIC = "prismatic.urdf"
# The joints the service welds on each robot (the branches off its chain).
WELDED = {"panda": ["panda_finger_joint1", "panda_finger_joint2"]}
ARMATURE = 0.1
POINTS = 200
TOLERANCE = 1e-9


def prismatic_elbow():
    """arm5dof.urdf with its elbow sliding along y: the text tests/arm_model.rs builds too."""
    text = (ROOT / "urdf" / "arm5dof.urdf").read_text()
    joint = '<joint name="elbow_pitch" type="revolute">'
    limit = '<limit lower="-3.0" upper="3.0" effort="80" velocity="6.0"/>'
    start = text.index(joint)
    at = text.index(limit, start)
    return (
        text[:start]
        + joint.replace("revolute", "prismatic")
        + text[start + len(joint) : at]
        + limit.replace('lower="-3.0" upper="3.0"', 'lower="-0.3" upper="0.3"')
        + text[at + len(limit) :]
    )


@pytest.fixture(scope="module")
def urdf_dir(tmp_path_factory):
    directory = tmp_path_factory.mktemp("oracle-urdf")
    (directory / PRISMATIC).write_text(prismatic_elbow())
    return directory


@pytest.fixture(scope="module")
def served(urdf_dir):
    """A server that serves the prismatic variant by name from its --urdf-dir."""
    with running_server("--urdf-dir", str(urdf_dir)) as url:
        yield url


def named(robot):
    """The config keys that name `robot` to the service."""
    return {"urdf": PRISMATIC} if ROBOTS[robot] is None else {"robot": robot}


def oracle(robot, urdf_dir):
    path = ROBOTS[robot] or urdf_dir / PRISMATIC
    model = pin.buildModelFromUrdf(str(path))
    locked = [model.getJointId(name) for name in WELDED.get(robot, [])]
    if locked:
        model = pin.buildReducedModel(model, locked, pin.neutral(model))
    model.armature = np.full(model.nv, ARMATURE)
    return model


def relative(ours, theirs):
    return np.linalg.norm(np.asarray(ours) - theirs) / max(np.linalg.norm(theirs), 1e-300)


@pytest.mark.parametrize("robot", sorted(ROBOTS))
def test_the_served_model_is_pinocchios(served, urdf_dir, robot):
    model = oracle(robot, urdf_dir)
    data = model.createData()
    n = model.nv
    rng = np.random.default_rng(7)
    lower, upper = model.lowerPositionLimit, model.upperPositionLimit
    efforts = model.effortLimit
    q = rng.uniform(lower, upper, size=(POINTS, n))
    v = rng.normal(0.0, 1.0, size=(POINTS, n))
    u = rng.uniform(-efforts, efforts, size=(POINTS, n))
    middle = 0.5 * (lower + upper)
    config = {
        **named(robot),
        "armature": ARMATURE,
        "reference_amplitude": 0.0,
        "reference_center": [0.0] * n,
        # The start must lie inside the limits (the Panda's fourth joint excludes 0).
        "initial_position": middle.tolist(),
    }
    client = Client(served)
    states = np.hstack([-q, -v]).tolist()
    at_rest = np.hstack([-q, np.zeros((POINTS, n))]).tolist()
    reply = client.model("arm", states, u.tolist(), quantities=["drift", "input_matrix"], config=config)
    free = client.model("arm", states, np.zeros((POINTS, n)).tolist(), quantities=["drift"], config=config)
    resting = client.model("arm", at_rest, np.zeros((POINTS, n)).tolist(), quantities=["drift"], config=config)
    worst = {}
    for k in range(POINTS):
        mass = -np.linalg.inv(np.array(reply["input_matrix"][k])[n:, :])
        qdd = -np.array(reply["drift"][k][n:])
        qdd_free = -np.array(free["drift"][k][n:])
        # At rest and zero torque q'' = -M^-1 G, and q'' = -f_v: G = M f_v.
        gravity = mass @ np.array(resting["drift"][k][n:])
        damping = model.damping * v[k]
        # bias C q' + G from q'' = M^-1 (0 - bias - D q') at zero torque.
        bias = -mass @ qdd_free - damping
        expected_mass = pin.crba(model, data, q[k])
        expected_mass = np.triu(expected_mass) + np.triu(expected_mass, 1).T
        checks = {
            "M(q)": (mass, expected_mass),
            "G(q)": (gravity, pin.computeGeneralizedGravity(model, data, q[k])),
            "C(q, q')q' + G(q)": (bias, pin.rnea(model, data, q[k], v[k], np.zeros(n))),
            "forward dynamics": (qdd, pin.aba(model, data, q[k], v[k], u[k] - damping)),
            # Pinocchio's inverse dynamics (its armature term included) at the served q'' gives
            # back the torque applied.
            "inverse dynamics": (u[k], pin.rnea(model, data, q[k], v[k], qdd) + damping),
        }
        for name, (ours, theirs) in checks.items():
            worst[name] = max(worst.get(name, 0.0), relative(ours, theirs))
    print(f"{robot}: worst relative errors " + ", ".join(f"{k} {v:.1e}" for k, v in worst.items()))
    assert all(w < TOLERANCE for w in worst.values()), f"{robot}: worst relative errors {worst}"


@pytest.mark.parametrize("robot", sorted(ROBOTS))
def test_the_tip_pose_is_pinocchios(served, urdf_dir, robot):
    # Forward kinematics composes a few rotations: both sides agree to rounding, 1e-12 (m, and
    # rotation-matrix entries) leaves a factor of ~100 over it.
    model = oracle(robot, urdf_dir)
    data = model.createData()
    rng = np.random.default_rng(11)
    q = rng.uniform(model.lowerPositionLimit, model.upperPositionLimit, size=(POINTS, model.nv))
    reply = Client(served).kinematics("arm", q.tolist(), config=named(robot))
    frame = model.getFrameId(reply["tip_link"])
    worst = 0.0
    for k in range(POINTS):
        pin.framesForwardKinematics(model, data, q[k])
        placement = data.oMf[frame]
        worst = max(
            worst,
            np.abs(np.array(reply["tip"][k]["translation"]) - placement.translation).max(),
            np.abs(np.array(reply["tip"][k]["rotation"]) - placement.rotation).max(),
        )
    print(f"{robot}: tip {reply['tip_link']} off by at most {worst:.1e}")
    assert worst < 1e-12, f"{robot}: tip {reply['tip_link']} off by {worst}"
