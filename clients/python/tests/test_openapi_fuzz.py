"""Schemathesis against a live `mtlhrl serve` (issue #12): every phase (examples, coverage,
fuzzing, stateful) over /openapi.json with a bearer token, a fixed seed and a bounded number of
examples, and not one failure.

Settings live in schemathesis.toml next to this file, the one custom check in
schemathesis_hooks.py. Schemathesis runs as a subprocess of this interpreter (`python -m
schemathesis.cli`): its CLI drives the phases, its Python API only the per-operation tests.
"""

import json
import os
import pathlib
import re
import secrets
import subprocess
import sys

import pytest
from conftest import running_server

HERE = pathlib.Path(__file__).resolve().parent
# Test cases per operation and phase (the coverage phase enumerates its cases regardless), and
# stateful scenarios.
MAX_EXAMPLES = 50
SEED = 1
# Wall-clock bound of the whole run. Not `--max-time`: in Schemathesis 4 that is a budget the
# fuzzing and stateful phases repeat until they have spent, so the run would always last that long.
RUN_TIMEOUT_S = 600
# Live plants the fuzzing server allows. Fuzzing creates vector envs of up to 4096 sub-envs
# (the documented maximum) and leaves most of them alive; at the default 4096 later creations get
# 429 and the stateful phase runs out of envs. Every plant is a few kB.
MAX_ENVS = 32768


@pytest.fixture(scope="module")
def fuzz_server():
    """A server that requires a bearer token: yields (url, token)."""
    token = secrets.token_hex(16)
    # --max-runs 0: the runs fuzzing submits wait queued (and are stopped, resumed, deleted
    # through the document's links) without training.
    with running_server(
        "--max-envs", str(MAX_ENVS), "--max-runs", "0", env={"MTLHRL_TOKEN": token}
    ) as url:
        yield url, token


def _summary_line(output):
    """The closing banner, e.g. `=== No issues found in 6.59s ===` or `=== 2 warnings in 6.28s ===`."""
    banners = [line for line in output.splitlines() if re.match(r"^=+ .+ =+$", line.strip())]
    return banners[-1].strip() if banners else "(no summary line)"


def test_schemathesis_finds_nothing(fuzz_server, tmp_path):
    if sys.version_info < (3, 11):
        pytest.skip("Schemathesis 4 needs Python >= 3.11")
    try:
        import schemathesis
    except ImportError:
        pytest.fail("schemathesis is not installed: pip install 'schemathesis>=4.32,<5'")
    assert tuple(map(int, schemathesis.__version__.split(".")[:2])) >= (4, 32), schemathesis.__version__
    url, token = fuzz_server
    report = tmp_path / "report.json"
    command = [
        sys.executable, "-m", "schemathesis.cli",
        "--no-color",
        "--config-file", str(HERE / "schemathesis.toml"),
        "run", f"{url}/openapi.json",
        "--header", f"Authorization: Bearer {token}",
        "--phases", "examples,coverage,fuzzing,stateful",
        "--max-examples", str(MAX_EXAMPLES),
        "--seed", str(SEED),
        "--report", "json", "--report-json-path", str(report),
    ]
    try:
        run = subprocess.run(
            command,
            # Its scratch files (.hypothesis/) go to tmp_path, not the source tree.
            cwd=tmp_path,
            env={**os.environ, "SCHEMATHESIS_HOOKS": str(HERE / "schemathesis_hooks.py"), "COLUMNS": "100"},
            capture_output=True,
            text=True,
            errors="replace",
            timeout=RUN_TIMEOUT_S,
        )
    except subprocess.TimeoutExpired as e:
        so_far = e.stdout.decode(errors="replace") if isinstance(e.stdout, bytes) else e.stdout or ""
        pytest.fail(f"schemathesis ran past {RUN_TIMEOUT_S} s; its output so far:\n{so_far[-20000:]}")
    output = run.stdout + run.stderr
    summary = _summary_line(output)
    print(summary)
    # Failure reports carry whole request bodies (up to 4096 points); the tail is enough.
    detail = output if len(output) < 40000 else output[:20000] + "\n[...]\n" + output[-20000:]
    status = run.returncode
    assert status == 0, f"schemathesis exited {status}: {summary}\n{detail}"
    result = json.loads(report.read_text())
    assert result["failures"] == [] and result["errors"] == [], f"{summary}\n{detail}"
    # Every phase ran and passed: the document's request examples, coverage, fuzzing, stateful.
    for phase in ("examples", "coverage", "fuzzing", "stateful"):
        assert result["phases"][phase]["status"] == "success", f"{phase}: {result['phases'][phase]}\n{detail}"
    # ... and followed the document's links from POST /v1/envs to the env routes.
    links = re.search(r"API Links:\s+(\d+) covered", output)
    assert links and int(links.group(1)) >= 4, f"stateful followed too few links:\n{detail}"
