"""fmu-build produces byte-identical archives on repeated runs."""

import filecmp

from project import ROOT, run_fmu_build


def _same_files(a, b):
    """Names (relative paths, files only) of the identical trees a and b."""
    names_a = sorted(str(p.relative_to(a)) for p in a.rglob("*") if p.is_file())
    names_b = sorted(str(p.relative_to(b)) for p in b.rglob("*") if p.is_file())
    assert names_a == names_b
    for n in names_a:
        assert filecmp.cmp(a / n, b / n, shallow=False), f"{n} differs between builds"
    return names_a


def test_sample_package_is_deterministic(sample_dir, tmp_path):
    so = next(iter((sample_dir).glob("*.fmu")))  # any file works as the binary
    for d in ("one", "two"):
        run_fmu_build("sample", "--out", tmp_path / d, "--so", so)
    assert _same_files(tmp_path / "one", tmp_path / "two") == [
        "WriterSample.fmu",
        "WriterSample.xml",
        "fmi3/WriterSample.fmu",
        "fmi3/WriterSample.xml",
    ]


def test_build_is_deterministic(tmp_path):
    for d in ("one", "two"):
        (tmp_path / d).mkdir()
        out = run_fmu_build("build", "--out", tmp_path / d)
        assert "built" in out or "registry" in out
    _same_files(tmp_path / "one", tmp_path / "two")
    # the checked-in descriptions name exactly the FMUs that were built
    built = sorted(p.stem for p in (tmp_path / "one").glob("*.fmu"))
    golden = sorted(p.stem for p in (ROOT / "modelDescription" / "generated").glob("*.xml"))
    assert built == golden
    built3 = sorted(p.stem for p in (tmp_path / "one" / "fmi3").glob("*.fmu"))
    golden3 = sorted(p.stem for p in (ROOT / "modelDescription" / "generated" / "fmi3").glob("*.xml"))
    assert built3 == golden3 == golden
