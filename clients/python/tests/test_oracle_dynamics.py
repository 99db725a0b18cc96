"""The served arm model against an independent rigid-body library: Pinocchio (`pip install pin`)
reads each shipped robot's URDF itself, and at 200 random states and torques per robot its
joint-space inertia, gravity, bias, inverse and forward dynamics must agree with what the
service's model route answers; and the simulation itself, one control period of rapier's
steps, converges to Pinocchio's motion at the integrator's order (first).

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
# The served plant's noises and disturbance off: its step is the physics alone.
QUIET = {"process_noise_variance": 0.0, "actuator_noise_std": 0.0, "sensor_noise_variance": 0.0,
         "disturbance_amplitude": 0.0}


def prismatic_elbow():
    """arm5dof.urdf with its elbow sliding along y: the text tests/it/arm_model.rs builds too."""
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


def test_the_served_directory_lists_the_variant_and_its_prismatic_elbow(served):
    # The file the server serves by name is listed, and described as the model uses it: one
    # joint slides, within the +-0.3 m the variant gives it.
    client = Client(served)
    assert client.urdf_files() == [PRISMATIC]
    joints = client.urdf_file(PRISMATIC)["joints"]
    sliding = [j for j in joints if j["kind"] == "prismatic"]
    assert len(joints) == 5 and len(sliding) == 1, joints
    assert (sliding[0]["lower"], sliding[0]["upper"]) == (-0.3, 0.3)


def pinocchio_motion(model, q, v, tau, duration, steps=1000):
    """q, v after `duration` under the constant torque `tau`, the URDF's damping acting, by RK4
    on Pinocchio's forward dynamics (ABA) at `steps` steps: its error, O(h^4) at h = 1e-5 s, is
    far below the first-order step it is compared with."""
    data = model.createData()

    def f(q, v):
        return v, pin.aba(model, data, q, v, tau - model.damping * v)

    h = duration / steps
    for _ in range(steps):
        k1 = f(q, v)
        k2 = f(q + 0.5 * h * k1[0], v + 0.5 * h * k1[1])
        k3 = f(q + 0.5 * h * k2[0], v + 0.5 * h * k2[1])
        k4 = f(q + h * k3[0], v + h * k3[1])
        q = q + h / 6 * (k1[0] + 2 * k2[0] + 2 * k3[0] + k4[0])
        v = v + h / 6 * (k1[1] + 2 * k2[1] + 2 * k3[1] + k4[1])
    return q, v


@pytest.mark.parametrize("robot", sorted(ROBOTS))
def test_the_simulated_step_converges_to_pinocchios_motion_at_first_order(served, urdf_dir, robot):
    # One control period of rapier's simulation (noises and the disturbance off) from random
    # states under a constant torque, against Pinocchio's motion integrated finely. Rapier's
    # step is first order (semi-implicit Euler): doubling the substeps must halve its error.
    model = oracle(robot, urdf_dir)
    data = model.createData()
    n = model.nv
    rng = np.random.default_rng(5)
    lower, upper = model.lowerPositionLimit, model.upperPositionLimit
    efforts = model.effortLimit
    client = Client(served)
    worst = {}
    for trial in range(3):
        # Well inside the limits, which the 10 ms period cannot reach at these speeds.
        q0 = 0.5 * (lower + upper) + 0.1 * (upper - lower) * rng.uniform(-1.0, 1.0, n)
        v0 = rng.normal(0.0, 0.5, n)
        tau = pin.computeGeneralizedGravity(model, data, q0) + 0.2 * efforts * rng.uniform(-1.0, 1.0, n)
        tau = np.clip(tau, -0.9 * efforts, 0.9 * efforts)
        errors = []
        for substeps in (4, 8, 16):
            config = {
                **named(robot), **QUIET, "armature": ARMATURE, "substeps": substeps,
                "initial_position": q0.tolist(), "initial_velocity": v0.tolist(),
            }
            env = client.create_env("arm", seed=0, config=config)["env_id"]
            client.step(env, tau.tolist())
            state = np.array(client.state(env)["state"])
            client.delete(env)
            dt = client.plant("arm")["spec"]["dt"]
            q, v = pinocchio_motion(model, q0, v0, tau, dt)
            errors.append(max(np.abs(state[:n] - q).max(), np.abs(state[n:] - v).max()))
        worst[trial] = errors
        # Each halving of h halves the error (first order; measured 1.99-2.01 on every robot):
        # the ratio within [1.9, 2.1], which a wrong term (an error that does not shrink with
        # h, ratio ~1) or a second-order step (ratio 4) falls outside of.
        for coarse, fine in zip(errors, errors[1:]):
            assert 1.9 < coarse / fine < 2.1, f"{robot}: errors at 4, 8, 16 substeps {errors}"
    print(f"{robot}: errors at 4, 8, 16 substeps " + "; ".join(
        ", ".join(f"{e:.2e}" for e in errors) for errors in worst.values()))
