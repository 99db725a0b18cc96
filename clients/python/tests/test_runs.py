"""The training daemon through the Python client: submit, wait, curve, policy, stop, delete."""

import tempfile

import pytest
from conftest import running_server

from mtlhrl_client import Client, MtlhrlError, RunEnded

# A short SAC run on the pendulum (episodes of 200 steps): evaluations every 500 env steps, tiny
# networks, so that it trains in seconds.
CONFIG = {
    "train.eval_every": 500,
    "train.checkpoint_every": 500,
    "train.eval_seeds": 2,
    "sac.learning_starts": 200,
    "sac.batch_size": 32,
    "sac.actor.width": 16,
    "sac.critic.width": 16,
}


@pytest.fixture(scope="module")
def daemon():
    with tempfile.TemporaryDirectory(prefix="mtlhrl-py-runs-") as data:
        with running_server("--data-dir", data, "--max-runs", "1") as url:
            yield Client(url)


def test_a_run_trains_and_its_policy_acts(daemon):
    run = daemon.runs.submit("sac", "pendulum", seed=3, total_steps=1000, config=CONFIG)
    info = run.wait(timeout=300, poll=0.1)
    assert info["progress"]["env_steps"] == 1000
    assert info["effective_config"]["sac"]["batch_size"] == 32
    curve = run.curve()
    assert [p["env_steps"] for p in curve] == [500, 1000]
    assert all(isinstance(p["iae"], float) for p in curve)
    assert [r["run_id"] for r in daemon.runs.list(status="finished")] == [run.id]

    policy = run.policy()
    action = policy.act([0.6, -0.8, 0.3])
    assert len(action) == 1 and abs(action[0]) <= 2.0
    # The same request, the same action; a batch's rows act from fresh states too.
    assert policy.act([0.6, -0.8, 0.3]) == action
    assert policy.act_batch([[0.6, -0.8, 0.3], [1.0, 0.0, 0.0]])[0] == action
    # A session starts from a fresh state as well: its first action is the same.
    session = run.policy(session="episode-1")
    assert session.act([0.6, -0.8, 0.3]) == action
    with pytest.raises(ValueError):
        session.act_batch([[0.6, -0.8, 0.3]])

    # The service evaluates the run's policy: the same report twice, two seeds.
    report = daemon.evaluate("pendulum", f"run:{run.id}", seeds=2, timeout=120)
    assert [s["seed"] for s in report["per_seed"]] == [0, 1]
    assert report == daemon.evaluate("pendulum", f"run:{run.id}", seeds=2, timeout=120)
    reference = daemon.evaluate("hyperchaos8d", "reference", seeds=1, config={"plant.horizon": 0.5})
    assert reference["config"]["plant"]["horizon"] == 0.5 and reference["diverged"] == 0
    # The training runs' warm start (configs/training/hyperchaos8d.toml: the LQR of the held
    # action at R = 1e-6), faster than the plant file's R = 0.01 law over the same half second.
    warm = daemon.evaluate("hyperchaos8d", "reference", seeds=1, config={"plant.horizon": 0.5},
                           training_defaults=True)
    assert warm["config"]["controller"]["feedback_lqr"]["action_weight"] == 1e-6
    assert warm["mean"]["iae"] < reference["mean"]["iae"]
    # Paired with the zero controller on the same seeds: the IAE difference is the per-seed
    # difference of the two reports, and the learned policy holds the pendulum far better.
    paired = daemon.evaluate("pendulum", f"run:{run.id}", seeds=2, timeout=120, against="zero")
    zero = daemon.evaluate("pendulum", "zero", seeds=2, timeout=120)
    differences = [a["iae"] - b["iae"] for a, b in zip(report["per_seed"], zero["per_seed"])]
    assert paired["per_seed"] == report["per_seed"]
    assert paired["paired"]["against"] == "zero"
    assert abs(paired["paired"]["iae"]["mean"] - sum(differences) / 2) < 1e-9

    with pytest.raises(MtlhrlError) as refused:
        run.stop()
    assert (refused.value.status, refused.value.code) == (409, "conflict")
    run.delete()
    with pytest.raises(MtlhrlError) as gone:
        run.info()
    assert gone.value.code == "unknown_run"


def test_bad_runs_are_refused_and_a_stopped_run_ends_the_wait(daemon):
    with pytest.raises(MtlhrlError) as refused:
        daemon.runs.submit("sac", "pendulum", config={"sac.no_such_key": 1})
    assert (refused.value.status, refused.value.code) == (422, "invalid_config")
    run = daemon.runs.submit("sac", "pendulum", seed=1, total_steps=100_000, config=CONFIG)
    run.stop()
    with pytest.raises(RunEnded) as ended:
        run.wait(timeout=60)
    assert ended.value.run["status"] == "stopped"
    run.delete()
