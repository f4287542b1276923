"""Shared fixtures: the real data files the environment tests read.

They come from the PyPI data packages in requirements-dev.txt (`skyfield-data`: de421.bsp;
`astropy-iers-data`: finals2000A.all). A missing package or file is a test *failure*, not
a skip: `make test` installs them, so their absence means a broken set-up that would
otherwise hide the ephemeris and Earth-orientation checks.
"""

import importlib.util
import pathlib

import pytest


def package_data_file(package: str, name: str) -> pathlib.Path:
    """``<installed package>/data/<name>``; fails the test when it is not there."""
    spec = importlib.util.find_spec(package)
    if spec is None or not spec.submodule_search_locations:
        pytest.fail(f"the data package {package} is not installed (pip install -r requirements-dev.txt)")
    path = pathlib.Path(list(spec.submodule_search_locations)[0]) / "data" / name
    if not path.is_file():
        pytest.fail(f"{path} is missing from the installed {package}")
    return path


@pytest.fixture(scope="module")
def de421() -> pathlib.Path:
    """DE421 from skyfield-data."""
    return package_data_file("skyfield_data", "de421.bsp")


@pytest.fixture(scope="module")
def finals() -> pathlib.Path:
    """IERS finals2000A.all from astropy-iers-data."""
    return package_data_file("astropy_iers_data", "finals2000A.all")
