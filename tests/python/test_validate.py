"""FMI 2.0 validation with fmpy: XSD schema plus fmpy's semantic checks
(start values, causality/variability, units, ModelStructure)."""

import re
import shutil
import zipfile

import pytest
from fmpy import read_model_description
from fmpy.model_description import ValidationError
from fmpy.validation import validate_fmu

from project import GOLDEN_DIR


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
