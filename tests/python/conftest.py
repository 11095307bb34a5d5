"""Fixtures for the Python tests: the built FMUs (one expected per checked-in
modelDescription/generated/<id>.xml) and the sample FMU of `fmu-build sample`."""

import pytest

from project import FMU_DIR, GOLDEN_DIR, fmu3_path as _fmu3_path, run_fmu_build


def expected_ids():
    """Model identifiers of the registered FMUs (the Rust golden test keeps
    one checked-in XML per registry entry)."""
    return sorted(p.stem for p in GOLDEN_DIR.glob("*.xml"))


def fmu_ids():
    """Expected FMUs plus any other .fmu found in target/fmu."""
    found = {p.stem for p in FMU_DIR.glob("*.fmu")}
    return sorted(found | set(expected_ids()))


@pytest.fixture(params=fmu_ids())
def fmu_path(request):
    """Path of one built FMU; fails (not skips) if an expected one is missing."""
    path = FMU_DIR / f"{request.param}.fmu"
    if not path.is_file():
        pytest.fail(f"{path} is missing: run `cargo run --release -p fmu-build -- build` first")
    return path


@pytest.fixture(params=expected_ids())
def fmu3_path(request):
    """Path of one built FMI 3.0 archive (target/fmu/fmi3/<id>.fmu); fails if
    it is missing. Only its modelDescription.xml is checked: these tests do
    not call the FMI 3.0 functions."""
    path = _fmu3_path(request.param)
    if not path.is_file():
        pytest.fail(f"{path} is missing: run `cargo run --release -p fmu-build -- build` first")
    return path


@pytest.fixture(scope="session")
def sample_dir(tmp_path_factory):
    """Folder with WriterSample.xml and WriterSample.fmu from `fmu-build sample`
    (and their FMI 3.0 forms in fmi3/)."""
    out = tmp_path_factory.mktemp("sample")
    run_fmu_build("sample", "--out", out)
    assert (out / "WriterSample.xml").is_file() and (out / "WriterSample.fmu").is_file()
    return out
