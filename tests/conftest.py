from __future__ import annotations

from pathlib import Path

import pytest
from catalog import DOMAIN


@pytest.fixture(scope="session")
def domain_path() -> Path:
    return DOMAIN
