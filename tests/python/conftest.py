"""Fixtures for the Python tests: the meshwire-cli they compare against and sample meshes
it generates (ctest sets MESHWIRE_CLI and PYTHONPATH to the build tree)."""

import json
import os
import subprocess

import pytest


@pytest.fixture(scope="session")
def cli():
    path = os.environ.get("MESHWIRE_CLI")
    if not path:
        pytest.fail("MESHWIRE_CLI is not set (run through ctest or scripts/test)")

    def run(*args):
        done = subprocess.run([path, *map(str, args)], capture_output=True, text=True)
        assert done.returncode == 0, done.stderr
        return json.loads(done.stdout)

    return run


@pytest.fixture(scope="session")
def samples(cli, tmp_path_factory):
    root = tmp_path_factory.mktemp("samples")
    meshes = {
        "block": root / "block.off",
        "molar": root / "molar.off",
    }
    cli("sample", "crease-block", "-o", meshes["block"], "--resolution", "10")
    cli("sample", "molar", "-o", meshes["molar"], "--resolution", "24")
    return meshes
