"""Starts `mtlhrl serve` on an ephemeral loopback port for the tests."""

import os
import pathlib
import subprocess

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[3]


@pytest.fixture(scope="session")
def server():
    binary = os.environ.get("MTLHRL_BIN", str(ROOT / "target" / "debug" / "mtlhrl"))
    if not pathlib.Path(binary).exists():
        pytest.fail(f"no mtlhrl binary at {binary}: run `cargo build` or set MTLHRL_BIN")
    process = subprocess.Popen([binary, "serve", "--bind", "127.0.0.1:0"], stderr=subprocess.PIPE, text=True)
    line = process.stderr.readline()
    if "listening on" not in line:
        process.kill()
        pytest.fail(f"the server did not start: {line!r}")
    yield line.strip().rsplit(" ", 1)[-1]
    process.terminate()
    assert process.wait(timeout=10) == 0, "graceful shutdown exits 0"
