"""`mtlhrl reproduce` on a Ray cluster: each (algorithm, plant, seed) run of the grid is one Ray
task that needs one CPU and runs `mtlhrl reproduce --out DIR --task NAME`; the report is then
built by the same binary (`--report-only`), so it is the same code as a local `--jobs` run and
the run outputs are the same bytes.

    python -m mtlhrl_client.reproduce --binary /opt/mtlhrl --out /shared/paper \\
        --ray-address auto -- --budget default --seeds 3

Everything after `--` is the grid's options, as `mtlhrl reproduce` takes them. DIR and the
binary must be at the same paths on every node (a shared filesystem); the grid's commands run in
DIR. A task is idempotent: a retried one (Ray's `max_retries`, a worker lost) goes on from its
run's last checkpoint, and `mtlhrl` lets one executor at a time into a task.
"""

from __future__ import annotations

import argparse
import json
import pathlib
import subprocess
import sys
import time


def plan(binary: str, out: pathlib.Path, grid: list[str]) -> dict:
    """The grid's plan (`mtlhrl reproduce --plan`): writes grid.toml and plan.json into `out`."""
    done = subprocess.run(
        [binary, "reproduce", "--out", str(out), *grid, "--plan"],
        capture_output=True,
        text=True,
    )
    if done.returncode != 0:
        raise RuntimeError(f"mtlhrl reproduce --plan failed: {done.stderr.strip()}")
    return json.loads(done.stdout)


def _run_task(binary: str, out: str, name: str) -> tuple[str, float]:
    """One task, in a Ray worker: its commands, skipping what is done, resuming training."""
    start = time.monotonic()
    done = subprocess.run(
        [binary, "reproduce", "--out", out, "--task", name],
        capture_output=True,
        text=True,
    )
    if done.returncode != 0:
        raise RuntimeError(f"task {name} failed ({done.returncode}): {done.stderr.strip()}")
    return name, time.monotonic() - start


def run(
    binary: str,
    out: pathlib.Path,
    grid: list[str],
    address: str | None = None,
    num_cpus: int | None = None,
    max_retries: int = 3,
) -> list[str]:
    """Runs the grid's pending tasks as Ray tasks (one CPU each) and writes the report; returns
    the names of the tasks that failed after their retries. `address` is a cluster's
    (`"auto"`: the one this machine belongs to), or None for a local instance of `num_cpus`
    CPUs on 127.0.0.1."""
    import ray

    out = out.resolve()
    binary = str(pathlib.Path(binary).resolve())
    tasks = plan(binary, out, grid)["tasks"]
    if address is None:
        ray.init(num_cpus=num_cpus, include_dashboard=False, _node_ip_address="127.0.0.1")
    else:
        ray.init(address=address)
    remote = ray.remote(num_cpus=1, max_retries=max_retries, retry_exceptions=True)(_run_task)
    try:
        pending = {remote.remote(binary, str(out), t["name"]): t["name"] for t in tasks}
        failed = []
        total = len(pending)
        while pending:
            ready, _ = ray.wait(list(pending), num_returns=1)
            name = pending.pop(ready[0])
            try:
                _, took = ray.get(ready[0])
                print(f"done {name} in {took:.1f} s ({total - len(pending)}/{total})", file=sys.stderr)
            except Exception as error:  # a task that failed all its retries
                failed.append(name)
                print(f"FAILED {name}: {error}", file=sys.stderr)
    finally:
        ray.shutdown()
    report = subprocess.run([binary, "reproduce", "--out", str(out), "--report-only"])
    if report.returncode != 0:
        raise RuntimeError("mtlhrl reproduce --report-only failed")
    return failed


def main(argv: list[str] | None = None) -> int:
    argv = sys.argv[1:] if argv is None else argv
    grid = []
    if "--" in argv:
        split = argv.index("--")
        argv, grid = argv[:split], argv[split + 1 :]
    parser = argparse.ArgumentParser(
        prog="python -m mtlhrl_client.reproduce",
        description="Run an `mtlhrl reproduce` grid as Ray tasks; grid options after `--`.",
    )
    parser.add_argument("--binary", required=True, help="the mtlhrl binary (same path on every node)")
    parser.add_argument("--out", required=True, type=pathlib.Path, help="the grid's directory (shared by every node)")
    parser.add_argument("--ray-address", help="a Ray cluster's address ('auto': this machine's); default: a local instance")
    parser.add_argument("--num-cpus", type=int, help="CPUs of the local instance (default: all)")
    parser.add_argument("--max-retries", type=int, default=3, help="Ray retries of a failed task (each resumes)")
    args = parser.parse_args(argv)
    failed = run(args.binary, args.out, grid, args.ray_address, args.num_cpus, args.max_retries)
    if failed:
        print(f"{len(failed)} task(s) failed: {', '.join(failed)}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
