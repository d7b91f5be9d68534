"""Shared fixtures: the command line (QWELL_CLI, set by ctest) for the comparisons with it."""
import json
import os
import subprocess

import pytest


@pytest.fixture(scope="session")
def cli():
    path = os.environ.get("QWELL_CLI")
    if not path or not os.path.exists(path):
        pytest.skip("QWELL_CLI is not set to the qwell executable (ctest sets it)")

    def run(*args, expect=(0, 1), input=None):
        p = subprocess.run([path, *args], capture_output=True, text=True, input=input)
        assert p.returncode in expect, (args, p.returncode, p.stderr)
        return p

    def run_json(*args, expect=(0, 1)):
        return json.loads(run(*args, "--format", "json", expect=expect).stdout)

    run.json = run_json
    return run
