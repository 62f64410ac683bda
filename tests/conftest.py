"""Shared fixtures.

Tests that read the shared airport data (outside the repository) skip, saying why, where it is
absent; the rest of the suite works from the repository alone.
"""

from __future__ import annotations

import os
from pathlib import Path

import pytest

REPO_ROOT = Path(__file__).resolve().parent.parent


def shared_data_dir() -> Path | None:
    """The shared airport data folder: $ETAXI_SHARED_DATA, else ../shared/data beside the repo."""
    env = os.environ.get("ETAXI_SHARED_DATA")
    candidates = [Path(env)] if env else []
    candidates.append(REPO_ROOT.parent / "shared" / "data")
    for c in candidates:
        if (c / "groundnets").is_dir():
            return c
    return None


@pytest.fixture(scope="session")
def shared_data() -> Path:
    path = shared_data_dir()
    if path is None:
        pytest.skip("shared airport data (FlightGear groundnets) not found beside the repository")
    return path


@pytest.fixture
def path_grid_day():
    """A day configuration whose profiles are solved on the 5 m movement path itself (no
    coarser grid, straights included): the reference the profile grids are compared with."""
    from etaxi_cosim.day import PATH_STEP_M, DayConfig

    return DayConfig(
        airport="EDDF",
        schedule=REPO_ROOT,
        out_dir=REPO_ROOT,
        profile_step_m=PATH_STEP_M,
        profile_straight_step_m=PATH_STEP_M,
    )
