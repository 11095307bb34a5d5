"""FMI 2.0 validation with fmpy: XSD schema plus fmpy's semantic checks
(start values, causality/variability, units, ModelStructure)."""

import re
import shutil
import subprocess
import zipfile

import pytest
from fmpy import read_model_description
from fmpy.model_description import ValidationError
from fmpy.validation import validate_fmu

from project import GOLDEN3_DIR, GOLDEN_DIR, ROOT


def test_built_fmu_is_valid(fmu_path):
    assert validate_fmu(str(fmu_path)) == []
    md = read_model_description(str(fmu_path), validate=True)
    ident = md.coSimulation.modelIdentifier
    assert ident == fmu_path.stem
    with zipfile.ZipFile(fmu_path) as z:
        names = z.namelist()
        assert f"binaries/linux64/{ident}.so" in names
        assert "documentation/index.html" in names
        golden = GOLDEN_DIR / f"{ident}.xml"
        assert golden.is_file(), f"no checked-in {golden}"
        assert z.read("modelDescription.xml") == golden.read_bytes()
        check_build_and_licenses(z)


def check_build_and_licenses(z):
    """documentation/build.txt names this checkout's commit and the compiler;
    documentation/licenses/ holds the project's license and, for every crate
    its README lists, that crate's license files."""
    names = set(z.namelist())
    build = dict(line.split(": ", 1) for line in z.read("documentation/build.txt").decode().splitlines())
    head = subprocess.run(["git", "rev-parse", "HEAD"], cwd=ROOT, capture_output=True, text=True)
    if head.returncode == 0:
        assert build["git commit"].split()[0] == head.stdout.strip(), build
    assert build["compiler"].startswith("rustc "), build
    assert build["target"] == "x86_64-unknown-linux-gnu", build
    for own in ("LICENSE-MIT", "LICENSE-APACHE"):
        assert z.read(f"documentation/licenses/{own}") == (ROOT / own).read_bytes()
    readme = z.read("documentation/licenses/README.txt").decode()
    crates = re.findall(r"^(\S+) (\d\S*): .* \((.*)\)$", readme, re.M)
    assert any(c[0] == "nalgebra" for c in crates), readme
    for name, version, files in crates:
        for f in files.split(", "):
            assert f"documentation/licenses/{name}-{version}/{f}" in names, (name, f)


def test_sample_xml_is_schema_valid(sample_dir):
    # An .xml path is validated against fmpy's fmi2ModelDescription.xsd.
    md = read_model_description(str(sample_dir / "WriterSample.xml"), validate=True)
    assert md.fmiVersion == "2.0"
    assert md.coSimulation.modelIdentifier == "WriterSample"


def test_sample_fmu_passes_validate_fmu(sample_dir):
    assert validate_fmu(str(sample_dir / "WriterSample.fmu")) == []


def test_schema_validation_really_runs(sample_dir, tmp_path):
    """Sanity check of the check: a description that breaks the XSD element
    order or uses an unknown attribute must be rejected."""
    xml = (sample_dir / "WriterSample.xml").read_text()
    cases = {
        # DefaultExperiment moved after ModelVariables
        "order": re.sub(r"(  <DefaultExperiment [^>]*/>\n)(.*</ModelVariables>\n)", r"\2\1", xml, flags=re.S),
        "attribute": xml.replace('causality="input"', 'causality="input" bogus="1"'),
        "value": xml.replace('start="1.05e11"', 'start="1.05 e11"'),
    }
    for name, bad in cases.items():
        assert bad != xml, name
        path = tmp_path / f"{name}.xml"
        path.write_text(bad)
        with pytest.raises(ValidationError):
            read_model_description(str(path), validate=True)
    # validate_fmu on an extracted FMU folder reports problems instead of raising.
    folder = tmp_path / "extracted"
    folder.mkdir()
    (folder / "modelDescription.xml").write_text(cases["attribute"])
    assert validate_fmu(str(folder)) != []


def test_sample_values_round_trip(sample_dir):
    md = read_model_description(str(sample_dir / "WriterSample.fmu"), validate=True)
    v = {sv.name: sv for sv in md.modelVariables}
    assert float(v["E"].start) == 1.05e11
    assert float(v["k_small"].start) == 1e-8
    assert float(v["h"].start) == 0.001
    assert int(v["n"].start) == 3
    assert v["enable"].start in (True, "true")
    assert v["arm.q[1]"].unit == "rad" and v["arm.q[1]"].displayUnit == "deg"
    assert v["arm.q[1]"].description == 'Joint angle <input> & "quoted"'
    units = {u.name: u for u in md.unitDefinitions}
    assert units["rad"].baseUnit.rad == 1
    deg = units["rad"].displayUnits[0]
    assert deg.name == "deg" and abs(deg.factor - 57.29577951308232) == 0
    deps = {o.variable.name: o.dependencies for o in md.outputs}
    assert [d.name for d in deps["arm.tip.x"]] == ["arm.q[1]", "E"]
    assert deps["steps"] == []
    assert deps["ok"] is None
    assert md.defaultExperiment.stepSize in ("0.001", 0.001)
    assert md.guid == "{" + md.guid.strip("{}") + "}" and len(md.guid) == 38


def test_sample_fmu_extracted_folder_is_valid(sample_dir, tmp_path):
    shutil.unpack_archive(str(sample_dir / "WriterSample.fmu"), str(tmp_path), "zip")
    assert validate_fmu(str(tmp_path)) == []


# --- FMI 3.0 -----------------------------------------------------------------
# The FMI 3.0 archives (target/fmu/fmi3/) hold the same binary; its FMI 3.0
# functions are not exercised here, only the modelDescription.xml: fmpy's
# fmi3 XSD and checks, and the mapping from the FMI 2.0 scalars.

FMI3_TYPES = {"Real": "Float64", "Integer": "Int32", "Enumeration": "Enumeration", "Boolean": "Boolean"}


def _element(name):
    """("q", 3) for "q[3]", ("der(x)", 2) for "der(x[2])", (name, 0) for a
    scalar name."""
    m = re.fullmatch(r"der\((.*)\[(\d+)\]\)", name)
    if m:
        return (f"der({m.group(1)})", int(m.group(2)))
    m = re.fullmatch(r"(.*)\[(\d+)\]", name)
    return (m.group(1), int(m.group(2))) if m else (name, 0)


def _starts(v):
    return v.start.split() if v.start is not None else []


def _same_start(v2, start3):
    if v2.start is None:
        return start3 is None
    if v2.type == "Real":
        return float(start3) == float(v2.start)
    if v2.type == "Boolean":
        return start3 in ("true", "1") if v2.start in ("true", "1") else start3 in ("false", "0")
    return int(start3) == int(v2.start)


def test_fmi3_archive_is_valid(fmu3_path):
    assert validate_fmu(str(fmu3_path)) == []
    md = read_model_description(str(fmu3_path), validate=True)
    assert md.fmiVersion == "3.0"
    ident = md.coSimulation.modelIdentifier
    assert ident == fmu3_path.stem
    assert md.instantiationToken.startswith("{") and len(md.instantiationToken) == 38
    fmi2 = fmu3_path.parent.parent / f"{ident}.fmu"
    with zipfile.ZipFile(fmu3_path) as z, zipfile.ZipFile(fmi2) as z2:
        names = z.namelist()
        assert "documentation/index.html" in names
        assert 'id="fmi3"' in z.read("documentation/index.html").decode()
        assert z.read(f"binaries/x86_64-linux/{ident}.so") == z2.read(f"binaries/linux64/{ident}.so")
        golden = GOLDEN3_DIR / f"{ident}.xml"
        assert golden.is_file(), f"no checked-in {golden}"
        assert z.read("modelDescription.xml") == golden.read_bytes()
        check_build_and_licenses(z)
        # one binary, one build: the same build information and licenses
        for n in z2.namelist():
            if n.startswith("documentation/") and n != "documentation/index.html" and not n.endswith("/"):
                assert z.read(n) == z2.read(n), n


def test_fmi3_variables_map_the_fmi2_scalars(fmu3_path):
    ident = fmu3_path.stem
    md2 = read_model_description(str(GOLDEN_DIR / f"{ident}.xml"), validate=False)
    md3 = read_model_description(str(fmu3_path), validate=True)
    v3 = {v.name: v for v in md3.modelVariables}
    assert len(v3) == len(md3.modelVariables)

    time = md3.modelVariables[0]
    assert (time.name, time.type, time.causality) == ("time", "Float64", "independent")
    # fixed (variables added later do not move it), above every declared one
    assert time.valueReference == 1_000_000
    assert all(v.valueReference < 1_000_000 for v in md2.modelVariables)
    assert v3["q"].shape == (6,) and v3["tau"].shape == (6,)
    if ident == "ContinuumSpaceRobot":
        assert v3["qd"].shape == (6,) and v3["base.quat"].shape == (4,)

    seen = set()
    first_vr = {}
    for v2 in md2.modelVariables:
        base, k = _element(v2.name)
        v = v3[base]
        assert (base, k) not in seen, v2.name
        seen.add((base, k))
        assert v.type == FMI3_TYPES[v2.type], v2.name
        assert (v.causality, v.variability, v.initial) == (v2.causality, v2.variability, v2.initial), v2.name
        starts = _starts(v)
        if k == 0:
            assert v.shape == () and v.valueReference == v2.valueReference, v2.name
            assert _same_start(v2, starts[0] if starts else None), v2.name
        else:
            assert 1 <= k <= v.shape[0], v2.name
            if k == 1:
                first_vr[base] = v2.valueReference
            assert v.valueReference == first_vr[base], v2.name
            assert _same_start(v2, starts[k - 1] if starts else None), v2.name
            if starts:
                assert len(starts) == v.shape[0], v2.name
    # every FMI 3.0 value (but time) is one FMI 2.0 scalar
    n_values = sum((v.shape[0] if v.shape else 1) for v in md3.modelVariables[1:])
    assert n_values == len(md2.modelVariables) == len(seen)

    # ModelStructure: the FMI 2.0 dependencies, collapsed to FMI 3.0 variables
    kinds = [
        (md2.outputs, md3.outputs),
        (md2.derivatives, md3.derivatives),
        (md2.initialUnknowns, md3.initialUnknowns),
    ]
    for kind2, kind3 in kinds:
        want = {}
        for u in kind2:
            base = _element(u.variable.name)[0]
            deps = want.setdefault(base, set())
            if u.dependencies is None or deps is None:
                want[base] = None
            else:
                deps.update(_element(d.name)[0] for d in u.dependencies)
        have = {
            u.variable.name: None if u.dependencies is None else {d.name for d in u.dependencies} for u in kind3
        }
        assert len(have) == len(kind3)
        assert have == want


def test_fmi3_sample_is_valid(sample_dir):
    fmu = sample_dir / "fmi3" / "WriterSample.fmu"
    assert validate_fmu(str(fmu)) == []
    md = read_model_description(str(sample_dir / "fmi3" / "WriterSample.xml"), validate=True)
    assert md.fmiVersion == "3.0"
    v = {sv.name: sv for sv in md.modelVariables}
    assert v["arm.q"].shape == (1,) and v["arm.q"].displayUnit == "deg"
    assert float(v["E"].start) == 1.05e11 and float(v["k_small"].start) == 1e-8
    deps = {o.variable.name: o.dependencies for o in md.outputs}
    assert [d.name for d in deps["arm.tip.x"]] == ["arm.q", "E"]
    assert deps["steps"] == [] and deps["ok"] is None


def test_fmi3_schema_validation_really_runs(sample_dir, tmp_path):
    xml = (sample_dir / "fmi3" / "WriterSample.xml").read_text()
    cases = {
        "attribute": xml.replace('causality="input"', 'causality="input" bogus="1"'),
        "dimension": xml.replace('<Dimension start="1"/>', '<Dimension start="-1"/>'),
        "order": xml.replace("<ModelStructure>", "<ModelStructure>\n    <Unknown valueReference=\"0\"/>"),
    }
    for name, bad in cases.items():
        assert bad != xml, name
        path = tmp_path / f"{name}.xml"
        path.write_text(bad)
        with pytest.raises(ValidationError):
            read_model_description(str(path), validate=True)
