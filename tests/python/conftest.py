"""Shared fixtures: the FMUs that scripts/build-fmus wrote into dist/."""
import pathlib

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]
DIST = ROOT / "dist"


def fmu_path(name: str) -> pathlib.Path:
    path = DIST / f"{name}.fmu"
    if not path.exists():
        pytest.fail(f"{path} is missing: run scripts/build-fmus first")
    return path


@pytest.fixture(scope="session")
def plant_fmu() -> str:
    return str(fmu_path("pam_arm_plant"))


@pytest.fixture(scope="session")
def controller_fmu() -> str:
    return str(fmu_path("pam_arm_controller"))


@pytest.fixture(scope="session")
def third_party_fmus(tmp_path_factory, controller_fmu) -> dict:
    """The FMUs of other exporters, built from registry packages into a temporary folder by
    tests/fmus/build_third_party.py: {"AngleSensor": path (PythonFMU 0.7, FMI 2.0 CS),
    "AngleSensor3": path (pythonfmu3, FMI 3.0 CS), "ControllerContainer": path (FMPy's container
    FMU around dist/pam_arm_controller.fmu)}."""
    import sys

    sys.path.insert(0, str(ROOT / "tests" / "fmus"))
    import build_third_party

    out = tmp_path_factory.mktemp("third_party")
    build_third_party.main([str(out), "--controller", controller_fmu])
    fmus = {p.stem: str(p) for p in out.glob("*.fmu")}
    assert set(fmus) == {"AngleSensor", "AngleSensor3", "ControllerContainer"}, fmus
    return fmus
