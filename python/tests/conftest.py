"""Shared fixtures: the CLI binary the package is compared with (``TENSIONLESS_BIN``, else the
repository's ``target/release/tensionless``, built by ``cargo build --release`` if missing)."""

from __future__ import annotations

import os
import pathlib
import subprocess

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]


@pytest.fixture(scope="session")
def cli() -> str:
    path = os.environ.get("TENSIONLESS_BIN") or str(ROOT / "target" / "release" / "tensionless")
    if not os.path.isfile(path):
        subprocess.run(["cargo", "build", "--release", "--bin", "tensionless"], cwd=ROOT, check=True)
    return path
