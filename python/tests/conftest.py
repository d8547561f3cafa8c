import json
import math
import os
import subprocess

import pytest


@pytest.fixture(scope="session")
def cli():
    """Runs the rheochaos CLI built with this module (RHEOCHAOS_CLI, set by CTest) with --json."""
    path = os.environ.get("RHEOCHAOS_CLI")
    if not path:
        pytest.skip("RHEOCHAOS_CLI not set (CTest sets it)")

    def run(*args):
        out = subprocess.run([path, *args, "--json"], check=True, capture_output=True, text=True)
        return json.loads(out.stdout)

    return run


@pytest.fixture(scope="session")
def cli_run():
    """Runs the CLI with these arguments (no --json); returns the CompletedProcess."""
    path = os.environ.get("RHEOCHAOS_CLI")
    if not path:
        pytest.skip("RHEOCHAOS_CLI not set (CTest sets it)")

    def run(*args):
        return subprocess.run([path, *args], capture_output=True, text=True)

    return run


def assert_same(a, b, path="$", rel=1e-12):
    """Equal structure and keys; floats equal to `rel` relative (the CLI prints 17 digits)."""
    if isinstance(a, dict):
        assert isinstance(b, dict), path
        assert sorted(a) == sorted(b), path
        for key in a:
            assert_same(a[key], b[key], f"{path}.{key}", rel)
    elif isinstance(a, list):
        assert isinstance(b, list) and len(a) == len(b), path
        for i, (x, y) in enumerate(zip(a, b)):
            assert_same(x, y, f"{path}[{i}]", rel)
    elif isinstance(a, float) or isinstance(b, float):
        assert math.isclose(a, b, rel_tol=rel, abs_tol=1e-300), f"{path}: {a} != {b}"
    else:
        assert a == b, path


def cli_fields(py, cli_json, ignore=()):
    """The Python result restricted to the CLI's fields (it adds arrays), minus `ignore`."""
    missing = sorted(set(cli_json) - set(py))
    assert not missing, f"fields of the CLI's --json missing from the Python result: {missing}"
    return ({k: py[k] for k in cli_json if k not in ignore}, {k: v for k, v in cli_json.items() if k not in ignore})
