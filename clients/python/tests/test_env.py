"""The Gymnasium environments over a live server."""

import gymnasium as gym
import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env

from mtlhrl_client import Client, MtlhrlEnv, MtlhrlError, MtlhrlVectorEnv


@pytest.mark.parametrize("plant", ["hyperchaos8d", "arm5dof", "pendulum"])
def test_passes_gymnasiums_env_checker(server, plant):
    env = MtlhrlEnv(plant, base_url=server)
    check_env(env, skip_render_check=True)
    env.close()


def test_three_lines_step_an_env(server):
    env = MtlhrlEnv("hyperchaos8d", base_url=server)
    obs, info = env.reset(seed=0)
    obs, reward, terminated, truncated, info = env.step(env.action_space.sample())
    assert obs.shape == (8,) and obs.dtype == np.float64 and obs in env.observation_space
    assert np.isfinite(reward) and not terminated and not truncated
    assert info["time"] == pytest.approx(0.01) and info["state"].shape == (8,)
    env.close()


def test_same_seed_same_actions_same_trajectory(server):
    def run():
        env = MtlhrlEnv("arm5dof", base_url=server, config={"horizon": 1.0})
        obs, _ = env.reset(seed=5)
        trace = [obs]
        for k in range(50):
            obs, *_ = env.step(np.full(5, np.sin(k * 0.1)))
            trace.append(obs)
        env.close()
        return np.array(trace)

    first, second = run(), run()
    assert np.array_equal(first, second)


def test_service_errors_raise_with_status_and_code(server):
    env = MtlhrlEnv("hyperchaos8d", base_url=server)
    env.reset(seed=0)
    with pytest.raises(MtlhrlError) as bad_shape:
        env.step(np.zeros(7))
    assert bad_shape.value.status == 422 and bad_shape.value.code == "wrong_shape"
    with pytest.raises(MtlhrlError) as unknown:
        MtlhrlEnv("nope", base_url=server)
    assert unknown.value.status == 404 and unknown.value.code == "unknown_plant"
    with pytest.raises(MtlhrlError) as bad_config:
        MtlhrlEnv("hyperchaos8d", base_url=server, config={"dt": -1})
    assert bad_config.value.code == "invalid_config"
    env.close()


def test_vector_env_steps_all_sub_envs_and_autoresets(server):
    envs = MtlhrlVectorEnv("hyperchaos8d", num_envs=4, base_url=server, config={"horizon": 0.02})
    obs, infos = envs.reset(seed=1)
    assert obs.shape == (4, 8) and infos["time"].tolist() == [0.0] * 4
    # Every info key arrives, with Gymnasium's masks; no action applied yet after a reset, so
    # that key is absent (as SyncVectorEnv leaves out a key no sub-env has).
    assert infos["state"].shape == (4, 8) and infos["episode_seed"].tolist() == [1, 2, 3, 4]
    assert "applied_action" not in infos and infos["_state"].all()
    actions = np.zeros((4, 8))
    _, _, _, _, infos = envs.step(actions)
    assert infos["applied_action"].shape == (4, 8) and infos["_applied_action"].all()
    assert not infos["autoreset"].any() and not infos["disturbance_active"].any()
    _, _, terminated, truncated, _ = envs.step(actions)
    assert truncated.all() and not terminated.any()
    obs, rewards, terminated, truncated, infos = envs.step(actions)
    # next_step: this step was the reset.
    assert (rewards == 0).all() and infos["time"].tolist() == [0.0] * 4
    assert infos["autoreset"].all()
    envs.close()


def test_same_step_vector_env_reports_final_observation_and_info(server):
    envs = MtlhrlVectorEnv(
        "hyperchaos8d", num_envs=2, base_url=server, config={"horizon": 0.02}, autoreset_mode="same_step"
    )
    envs.reset(seed=5)
    actions = np.zeros((2, 8))
    envs.step(actions)
    obs, _, _, truncated, infos = envs.step(actions)
    assert truncated.all() and infos["_final_obs"].all()
    # The new episode's first observation is returned; the ended one's is in final_obs.
    assert infos["time"].tolist() == [0.0, 0.0]
    assert infos["final_info"]["time"].tolist() == [0.02, 0.02] and infos["final_info"]["_time"].all()
    assert not np.allclose(infos["final_obs"][0], obs[0])
    envs.close()


def test_model_queries(server):
    client = Client(server)
    reply = client.model("hyperchaos8d", [[0.0] * 8], [[0.0] * 8], quantities=["drift"])
    # de/dt at e = 0, u = 0 is -f(x_d) = [-1, -76, 1, 6, 1.2, 0.1, 0.1, 0].
    assert np.allclose(reply["drift"][0], [-1, -76, 1, 6, 1.2, 0.1, 0.1, 0])


def test_pendulum_is_gymnasiums_pendulum_v1_to_the_last_bit(server):
    # Same start, same torques (some beyond the bound, to check the clip): the same states and
    # rewards exactly; observations within float32 rounding (Gymnasium returns float32).
    reference = gym.make("Pendulum-v1").unwrapped
    reference.reset(seed=0)
    env = MtlhrlEnv("pendulum", base_url=server)
    rng = np.random.default_rng(3)
    start = [float(rng.uniform(-np.pi, np.pi)), float(rng.uniform(-1, 1))]
    obs, info = env.reset(seed=0, options={"initial_state": start})
    reference.state = np.array(start)
    np.testing.assert_allclose(obs, reference._get_obs(), rtol=0, atol=1e-6)
    for k in range(200):
        u = rng.uniform(-3, 3, size=1)
        obs, reward, terminated, truncated, info = env.step(u)
        ref_obs, ref_reward, *_ = reference.step(u)
        assert info["state"].tolist() == reference.state.tolist(), k
        assert reward == ref_reward, k
        np.testing.assert_allclose(obs, ref_obs, rtol=0, atol=1e-6)
        assert not terminated and truncated == (k == 199)
    env.close()
