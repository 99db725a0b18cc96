"""The service's vector env (MtlhrlVectorEnv) against Gymnasium's own SyncVectorEnv over
MtlhrlEnv instances, bit for bit, in each autoreset mode.

Four hyperchaos8d sub-envs with a 20-step horizon and a divergence bound of 10: sub-envs 0 and 3
track the target (feedback linearization) and run to the horizon (truncated), sub-env 1 pushes
with u = -100 and diverges within a few steps (terminated), sub-env 2 applies nothing and
diverges some steps later. 50 steps end every sub-env at least twice, on different steps, so
each mode's reset path runs many times, for several sub-envs at once and for one alone.
"""

import functools

import gymnasium as gym
import numpy as np
import pytest
from gymnasium.vector import AutoresetMode

from mtlhrl_client import MtlhrlEnv, MtlhrlError, MtlhrlVectorEnv

PLANT = "hyperchaos8d"
CONFIG = {"horizon": 0.2, "divergence_bound": 10.0}
N, SEED, STEPS = 4, 7, 50
MODES = {"next_step": AutoresetMode.NEXT_STEP, "same_step": AutoresetMode.SAME_STEP, "disabled": AutoresetMode.DISABLED}
# configs/hyperchaos8d.toml's gamma and target (the policy only needs them roughly right).
GAMMA = [10.0, 76.0, 3.0, 0.2, 0.1, 0.1, 0.2]
TARGET = np.array([1.0, 1.0, 1.0, 1.0, 0.0, 0.0, 0.0, 0.0])


def drift(x):
    """The plant's f(x), row by row."""
    g1, g2, g3, g4, g5, g6, g7 = GAMMA
    x1, x2, x3, x4, x5, x6, x7, x8 = x.T
    return np.stack([
        g1 * (x2 - x1) + x4, g2 * x1 - x1 * x3 + x4, x1 * x2 - x3 - x4 + x7, -g3 * (x1 + x2) + x5,
        -x2 - g4 * x4 + x6, -g5 * (x1 + x5) + g4 * x7, -g6 * (x1 + x6 - x8), -g7 * x7,
    ], axis=1)


def policy(obs):
    # The observation is the error e = x_d - x. u = -f(x) + 10 e holds x near x_d (clipped at the
    # action limit it still does); the open-loop rows leave the bound of 10.
    u = np.clip(-drift(TARGET - obs) + 10.0 * obs, -100.0, 100.0)
    u[1] = -100.0
    u[2] = 0.0
    return u


@pytest.fixture
def make_pair(server):
    """make_pair(mode) -> (MtlhrlVectorEnv, SyncVectorEnv of MtlhrlEnv), closed after the test
    even when it fails (live envs count against the server's limit)."""
    made = []

    def make(mode):
        ours = MtlhrlVectorEnv(PLANT, N, autoreset_mode=mode, base_url=server, config=CONFIG)
        made.append(ours)
        theirs = gym.vector.SyncVectorEnv(
            [functools.partial(MtlhrlEnv, PLANT, base_url=server, config=CONFIG)] * N, autoreset_mode=MODES[mode]
        )
        made.append(theirs)
        assert ours.metadata["autoreset_mode"] == theirs.metadata["autoreset_mode"] == MODES[mode]
        return ours, theirs

    yield make
    for env in made:
        env.close()


def assert_same_array(mine, theirs, where):
    # Bit for bit: same dtype, shape and bytes (array_equal would pass 0.0 for -0.0).
    mine, theirs = np.asarray(mine), np.asarray(theirs)
    assert (mine.dtype, mine.shape) == (theirs.dtype, theirs.shape), where
    if theirs.dtype == object:  # final_obs: one array per sub-env, None where none ended
        for i, (a, b) in enumerate(zip(mine, theirs)):
            if b is None:
                assert a is None, f"{where}[{i}]"
            else:
                assert_same_array(a, b, f"{where}[{i}]")
    else:
        assert mine.tobytes() == theirs.tobytes(), f"{where}: {mine} != {theirs}"


def assert_same_infos(mine, theirs, where, extra=frozenset({"autoreset", "_autoreset"})):
    # Every key SyncVectorEnv produces, with its `_key` mask; besides them the service's vector
    # env carries only its per-sub-env `autoreset` flag.
    assert set(theirs) <= set(mine) and set(mine) - set(theirs) <= extra, (where, sorted(mine), sorted(theirs))
    for key, value in theirs.items():
        if isinstance(value, dict):  # final_info: the same layout one level down
            assert isinstance(mine[key], dict), f"{where}.{key}"
            assert_same_infos(mine[key], value, f"{where}.{key}", extra=frozenset())
        else:
            assert_same_array(mine[key], value, f"{where}.{key}")


def assert_same(mine, theirs, where):
    """Equal reset or step results; returns ours."""
    assert len(mine) == len(theirs), where
    names = ("obs", "info") if len(theirs) == 2 else ("obs", "reward", "terminated", "truncated", "info")
    for name, a, b in zip(names, mine, theirs):
        if name == "info":
            assert_same_infos(a, b, f"{where} {name}")
        else:
            assert_same_array(a, b, f"{where} {name}")
    return mine


def carries(infos, key):
    """The `_key` mask; Gymnasium leaves out a key (and its mask) that no sub-env has."""
    return infos.get("_" + key, np.zeros(N, dtype=bool))


def assert_covers(ends):
    """The run did what the module docstring promises: `ends` lists (step, sub-env, terminated)."""
    assert any(t for _, _, t in ends) and not all(t for _, _, t in ends), "both divergence and truncation"
    assert len({k for k, _, _ in ends}) >= 3, "episodes end on different steps"
    per_env = [[k for k, i, _ in ends if i == j] for j in range(N)]
    assert all(len(steps) >= 2 for steps in per_env), f"every sub-env ends again after a reset: {per_env}"
    assert {i for _, i, t in ends if t} == {1, 2} and {i for _, i, t in ends if not t} == {0, 3}


@pytest.mark.parametrize("mode", ["next_step", "same_step", "disabled"])
def test_reset_matches_sync_vector_env(make_pair, mode):
    ours, theirs = make_pair(mode)
    _, infos = assert_same(ours.reset(seed=SEED), theirs.reset(seed=SEED), "reset")
    # Sub-env i is seeded SEED + i; no sub-env has applied an action, so the key is absent.
    assert infos["episode_seed"].tolist() == [SEED + i for i in range(N)]
    assert "applied_action" not in infos and infos["_time"].all()


def test_next_step_matches_sync_vector_env(make_pair):
    ours, theirs = make_pair("next_step")
    obs, _ = assert_same(ours.reset(seed=SEED), theirs.reset(seed=SEED), "reset")
    pending = np.zeros(N, dtype=bool)  # sub-envs whose episode ended last step: reset now
    ends = []
    for k in range(STEPS):
        actions = policy(obs)
        # The reset step ignores the action: a different one for those sub-envs changes nothing.
        decoy = actions.copy()
        decoy[pending] = 37.0
        mine = assert_same(ours.step(decoy), theirs.step(actions), f"step {k}")
        obs, rewards, terminated, truncated, infos = mine
        assert np.array_equal(infos["autoreset"], pending), k
        assert (rewards[pending] == 0).all() and not (terminated | truncated)[pending].any(), k
        assert (infos["time"][pending] == 0).all() and not carries(infos, "episode_seed")[pending].any(), k
        assert "final_obs" not in infos, k
        ends += [(k, i, bool(terminated[i])) for i in np.flatnonzero(terminated | truncated)]
        pending = terminated | truncated
    assert_covers(ends)


def test_same_step_matches_sync_vector_env(make_pair):
    ours, theirs = make_pair("same_step")
    obs, _ = assert_same(ours.reset(seed=SEED), theirs.reset(seed=SEED), "reset")
    ends = []
    for k in range(STEPS):
        mine = assert_same(ours.step(policy(obs)), theirs.step(policy(obs)), f"step {k}")
        obs, _, terminated, truncated, infos = mine
        ended = terminated | truncated
        assert np.array_equal(infos["autoreset"], ended), k
        if ended.any():
            # The returned observation is the new episode's; the ended one's is in final_obs /
            # final_info, present exactly for the sub-envs that ended.
            assert np.array_equal(infos["_final_obs"], ended) and np.array_equal(infos["_final_info"], ended), k
            assert (infos["time"][ended] == 0).all(), k
            final = infos["final_info"]
            assert np.array_equal(final["diverged"][ended], terminated[ended]), k
            for i in np.flatnonzero(ended):
                assert np.array_equal(infos["final_obs"][i], final["error"][i]), k  # obs is e
                assert not np.array_equal(infos["final_obs"][i], obs[i]), k
        else:
            assert "final_obs" not in infos and "final_info" not in infos, k
        ends += [(k, i, bool(terminated[i])) for i in np.flatnonzero(ended)]
    assert_covers(ends)


def test_disabled_matches_sync_vector_env_with_masked_resets(make_pair):
    ours, theirs = make_pair("disabled")
    obs, _ = assert_same(ours.reset(seed=SEED), theirs.reset(seed=SEED), "reset")
    ends, resets = [], 0
    for k in range(STEPS):
        mine = assert_same(ours.step(policy(obs)), theirs.step(policy(obs)), f"step {k}")
        obs, _, terminated, truncated, infos = mine
        assert not infos["autoreset"].any(), k
        ended = terminated | truncated
        ends += [(k, i, bool(terminated[i])) for i in np.flatnonzero(ended)]
        if not ended.any():
            continue
        # Nothing restarts by itself: stepping an ended sub-env is refused, and changes nothing
        # (the comparisons after it would fail otherwise).
        with pytest.raises(MtlhrlError) as refused:
            ours.step(policy(obs))
        assert (refused.value.status, refused.value.code) == (409, "needs_reset"), k
        before = ours.client.state(ours.env_id)["envs"]
        # Every other masked reset reseeds (sub-env i: seed + i), the others continue the streams.
        seed = SEED + 100 * resets if resets % 2 else None
        resets += 1
        reset = assert_same(
            ours.reset(seed=seed, options={"reset_mask": ended.copy()}),
            theirs.reset(seed=seed, options={"reset_mask": ended.copy()}),
            f"masked reset at step {k}",
        )
        after = ours.client.state(ours.env_id)["envs"]
        # Only the masked sub-envs restarted: the others keep their observation, time and state.
        assert np.array_equal(reset[0][~ended], obs[~ended]) and np.array_equal(reset[1]["_time"], ended), k
        for i in range(N):
            if ended[i]:
                assert after[i]["time"] == 0 and after[i]["episode_seed"] == (None if seed is None else seed + i), k
            else:
                assert after[i] == before[i], k
        obs = reset[0]
    assert_covers(ends)
    assert resets >= 4


@pytest.mark.parametrize("mode", ["next_step", "disabled"])
def test_a_list_of_seeds_seeds_each_sub_env_as_sync_vector_env_does(make_pair, mode):
    ours, theirs = make_pair(mode)
    assert_same(ours.reset(seed=SEED), theirs.reset(seed=SEED), "reset")
    # Sub-envs 0 and 1 share s_i - i = 11 (one request), sub-env 3 has 0, sub-env 2 continues its
    # streams (no seed: the key is absent for it).
    seeds = [11, 12, None, 3]
    _, infos = assert_same(ours.reset(seed=seeds), theirs.reset(seed=seeds), "list reset")
    assert infos["_episode_seed"].tolist() == [True, True, False, True]
    assert infos["episode_seed"][[0, 1, 3]].tolist() == [11, 12, 3]
    if mode == "disabled":
        mask = np.array([False, True, True, False])
        assert_same(
            ours.reset(seed=[5, 40, 6, 1], options={"reset_mask": mask.copy()}),
            theirs.reset(seed=[5, 40, 6, 1], options={"reset_mask": mask.copy()}),
            "masked list reset",
        )
    # A wrong length, a negative seed or a bad mask is refused before anything changes.
    before = ours.client.state(ours.env_id)["envs"]
    for bad in ([1, 2, 3], [1, 2, 3, -4]):
        with pytest.raises(ValueError):
            ours.reset(seed=bad)
    for mask in (np.array([True, False]), np.zeros(N, dtype=bool)):
        with pytest.raises(ValueError):
            ours.reset(seed=[1, 2, 3, 4], options={"reset_mask": mask})
    assert ours.client.state(ours.env_id)["envs"] == before

