"""Shared fixtures: the repository root (shipped policies) and the `hexapod` binary."""

from __future__ import annotations

import os
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]


@pytest.fixture(scope="module")
def root() -> Path:
    return ROOT


@pytest.fixture(scope="module")
def hexapod_bin() -> Path:
    """The release binary (scripts/test-python.sh builds it and sets HEXAPOD_BIN)."""
    path = Path(os.environ.get("HEXAPOD_BIN", ROOT / "target" / "release" / "hexapod"))
    if not path.is_file():
        pytest.fail(f"`{path}` is missing: build it with `cargo build --release -p hexapod-cli`")
    return path
