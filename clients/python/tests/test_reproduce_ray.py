"""The Ray executor of `mtlhrl reproduce` on a local Ray instance (127.0.0.1, 2 CPUs): its run
outputs are the bytes of the `--jobs` run of the same grid, and a task whose worker is killed
mid-training is retried by Ray and resumes from its checkpoint instead of starting over."""

import os
import pathlib
import signal
import subprocess
import sys
import time

import pytest

from conftest import ROOT

BINARY = os.environ.get("MTLHRL_BIN", str(ROOT / "target" / "debug" / "mtlhrl"))
# Two PPO runs of 20 000 steps on 2-second hyperchaos8d episodes, a checkpoint every 2000 steps:
# long enough to kill one mid-run, short enough for the suite.
GRID = [
    "--plants", "hyperchaos8d", "--algos", "ppo", "--seeds", "2", "--budget", "20000",
    "--set", "checkpoint_every=2000", "--set", "plant.horizon=2",
]
RUN = pathlib.Path("runs/ppo-hyperchaos8d-s0")
# The outputs that must be the same bytes; curve.csv is compared without its wall-time column.
SAME = ["episodes.csv", "eval.json", "trajectory.csv", "config.toml", "stability/stability.json", "stability/stability.csv"]


def task_process(out: pathlib.Path, name: str):
    """The pid of the process running `mtlhrl reproduce --out OUT --task NAME`, or None."""
    for proc in pathlib.Path("/proc").iterdir():
        try:
            argv = (proc / "cmdline").read_bytes().split(b"\0")
        except OSError:
            continue
        if b"--task" in argv and name.encode() in argv and str(out).encode() in argv:
            return int(proc.name)
    return None


def curve_without_wall_time(path: pathlib.Path):
    return [",".join(c for k, c in enumerate(line.split(",")) if k != 8) for line in path.read_text().splitlines()]


def test_a_ray_grid_is_the_jobs_grid_bit_for_bit_and_a_killed_task_resumes(tmp_path):
    if not pathlib.Path(BINARY).exists():
        pytest.fail(f"no mtlhrl binary at {BINARY}: run `cargo build` or set MTLHRL_BIN")
    jobs = tmp_path / "jobs"
    subprocess.run([BINARY, "reproduce", "--out", str(jobs), *GRID, "--jobs", "2"], check=True, capture_output=True)

    on_ray = tmp_path / "ray"
    driver = subprocess.Popen(
        [sys.executable, "-m", "mtlhrl_client.reproduce", "--binary", BINARY, "--out", str(on_ray), "--num-cpus", "2", "--", *GRID],
        stderr=subprocess.PIPE,
        text=True,
    )
    deadline = time.monotonic() + 300
    while not (on_ray / RUN / "checkpoint").exists():
        assert driver.poll() is None, f"the driver ended early: {driver.stderr.read()}"
        assert time.monotonic() < deadline, "no checkpoint in 5 min"
        time.sleep(0.01)
    pid = task_process(on_ray, RUN.name)
    assert pid is not None, "the task's process is running"
    os.kill(pid, signal.SIGKILL)
    assert not (on_ray / RUN / "eval.json").exists(), "killed mid-training"
    _, stderr = driver.communicate(timeout=600)
    assert driver.returncode == 0, stderr

    log = (on_ray / RUN / "log.txt").read_text()
    assert log.count("$ mtlhrl train --algo ppo") == 1, log
    assert "$ mtlhrl train --resume runs/ppo-hyperchaos8d-s0" in log, "the retry resumed"
    for run in ["runs/ppo-hyperchaos8d-s0", "runs/ppo-hyperchaos8d-s1", "anchors/anchor-hyperchaos8d-reference"]:
        for name in SAME if run.startswith("runs") else ["eval.json", "trajectory.csv"]:
            assert (on_ray / run / name).read_bytes() == (jobs / run / name).read_bytes(), f"{run}/{name}"
        if run.startswith("runs"):
            assert curve_without_wall_time(on_ray / run / "curve.csv") == curve_without_wall_time(jobs / run / "curve.csv")
    assert (on_ray / "report.md").is_file() and (on_ray / "tables" / "table-hyperchaos8d.tex").is_file()
