"""Starts `mtlhrl serve` on an ephemeral loopback port for the tests."""

import collections
import contextlib
import os
import pathlib
import re
import shutil
import subprocess
import tempfile
import threading

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[3]
# A debug build on a loaded machine can take a while to bind; the wait ends as soon as it does.
READY_TIMEOUT_S = 60.0
LISTENING = re.compile(r"listening on (\S+)")


class _Stderr:
    """Reads the server's stderr for its whole life, in a thread: with RUST_LOG set, tracing
    lines come before the "listening on" line and keep coming after it, and a pipe nobody reads
    fills up and blocks the server."""

    def __init__(self, stream):
        self.url = None
        self.ready = threading.Event()  # set on "listening on", or when the stream ends
        self.printed = collections.deque(maxlen=200)  # the tail, for the failure message
        self.thread = threading.Thread(target=self._run, args=(stream,), daemon=True)
        self.thread.start()

    def _run(self, stream):
        for line in stream:
            self.printed.append(line)
            if self.url is None and (match := LISTENING.search(line)):
                self.url = match.group(1)
                self.ready.set()
        self.ready.set()


@contextlib.contextmanager
def running_server(*args, env=None):
    """`mtlhrl serve --bind 127.0.0.1:0 ARGS` with `env` added to the environment: yields its
    URL once it listens; stops it gracefully afterwards (and checks that it exits 0)."""
    binary = os.environ.get("MTLHRL_BIN", str(ROOT / "target" / "debug" / "mtlhrl"))
    if not pathlib.Path(binary).exists():
        pytest.fail(f"no mtlhrl binary at {binary}: run `cargo build` or set MTLHRL_BIN")
    # Its own data dir unless the caller names one: a server resumes the unfinished training
    # runs it finds, and the user's data dir may hold some.
    own_data = None
    if "--data-dir" not in args:
        own_data = tempfile.mkdtemp(prefix="mtlhrl-serve-data-")
        args = (*args, "--data-dir", own_data)
    process = subprocess.Popen(
        [binary, "serve", "--bind", "127.0.0.1:0", *args],
        env={**os.environ, **(env or {})},
        stderr=subprocess.PIPE,
        text=True,
        errors="replace",
    )
    stderr = _Stderr(process.stderr)
    stderr.ready.wait(READY_TIMEOUT_S)
    if stderr.url is None:
        stderr.thread.join(timeout=1)  # ended with stderr closed, i.e. the server exited?
        if stderr.thread.is_alive():
            why = f"no 'listening on' in {READY_TIMEOUT_S:.0f} s"
            process.kill()
            process.wait(timeout=10)
        else:
            try:
                why = f"exited with status {process.wait(timeout=10)}"
            except subprocess.TimeoutExpired:  # closed stderr but kept running
                why = "closed stderr without 'listening on'"
                process.kill()
                process.wait(timeout=10)
        pytest.fail(f"the server did not start ({why}); its stderr:\n{''.join(stderr.printed)}")
    try:
        yield stderr.url
    finally:
        process.terminate()
        status = process.wait(timeout=10)
        if own_data is not None:
            shutil.rmtree(own_data, ignore_errors=True)
    assert status == 0, "graceful shutdown exits 0"


@pytest.fixture(scope="session")
def server():
    with running_server() as url:
        yield url
