"""ruff and mypy hold on the package from the first commit (the test extra installs both)."""

from __future__ import annotations

import shutil
import subprocess
import sys

import pytest
from catalog import ROOT


@pytest.mark.parametrize("tool", [["ruff", "check", "."], ["mypy"]], ids=["ruff", "mypy"])
def test_clean(tool: list[str]) -> None:
    if (
        shutil.which(tool[0]) is None
        and subprocess.run([sys.executable, "-m", tool[0], "--version"], capture_output=True).returncode
    ):
        pytest.skip(f"{tool[0]} is not installed")
    result = subprocess.run([sys.executable, "-m", *tool], cwd=ROOT, capture_output=True, text=True)
    assert result.returncode == 0, result.stdout + result.stderr
