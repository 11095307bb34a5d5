"""Terminals and icons: terminalsAndIcons.xml of both FMI 3.0 archives is
valid against the fmi3TerminalsAndIcons.xsd that fmpy installs, every member
is a variable of its FMU with the causality its side of the connection
needs (plant outputs feed controller inputs, the controller's tau feeds the
plant's), both FMUs declare the same terminals, and each archive carries
its icon (FMI 3.0 terminalsAndIcons/icon.png, FMI 2.0 model.png, the same
PNG), shown on the documentation page."""

import os
import xml.etree.ElementTree as ET
import zipfile

import fmpy
import pytest
from fmpy import read_model_description

from project import FMU3_DIR, FMU_DIR

PLANT, CTRL = "ContinuumSpaceRobot", "ExplicitTimeController"
XML = "terminalsAndIcons/terminalsAndIcons.xml"
# which side of each terminal sends: the plant the measured state, the controller the torque
SENDER = {"measured": PLANT, "torque": CTRL}


def path3(m):
    p = FMU3_DIR / f"{m}.fmu"
    if not p.is_file():
        pytest.fail(f"{p} is missing: run `cargo run --release -p fmu-build -- build` first")
    return p


def terminals(m):
    with zipfile.ZipFile(path3(m)) as z:
        root = ET.fromstring(z.read(XML))
    return {
        t.get("name"): (t.get("terminalKind"), t.get("matchingRule"),
                        [(v.get("variableName"), v.get("memberName"), v.get("variableKind"))
                         for v in t.findall("TerminalMemberVariable")])
        for t in root.find("Terminals").findall("Terminal")
    }


@pytest.mark.parametrize("m", [PLANT, CTRL])
def test_schema_valid(m):
    from lxml import etree

    xsd = os.path.join(os.path.dirname(fmpy.__file__), "schema", "fmi3", "fmi3TerminalsAndIcons.xsd")
    schema = etree.XMLSchema(etree.parse(xsd))
    with zipfile.ZipFile(path3(m)) as z:
        doc = etree.fromstring(z.read(XML))
    assert schema.validate(doc), schema.error_log


def test_members_exist_with_matching_causality():
    assert terminals(PLANT) == terminals(CTRL), "both FMUs declare the same terminals"
    mds = {m: read_model_description(str(path3(m))) for m in (PLANT, CTRL)}
    causality = {m: {v.name: v.causality for v in mds[m].modelVariables} for m in mds}
    ts = terminals(PLANT)
    assert set(ts) == set(SENDER)
    for name, (kind, rule, members) in ts.items():
        assert rule == "plug" and kind.startswith("org.spacerobot."), (name, kind, rule)
        assert members, name
        for var, member, vkind in members:
            assert member == var and vkind == "signal", (name, var)
            sender = SENDER[name]
            receiver = CTRL if sender == PLANT else PLANT
            assert causality[sender].get(var) == "output", (name, var, sender)
            assert causality[receiver].get(var) == "input", (name, var, receiver)
    # the measured bus is every controller input, the torque bus is tau
    ctrl_inputs = [v.name for v in mds[CTRL].modelVariables if v.causality == "input"]
    assert [v for v, _, _ in ts["measured"][2]] == ctrl_inputs
    assert [v for v, _, _ in ts["torque"][2]] == ["tau"]


@pytest.mark.parametrize("m", [PLANT, CTRL])
def test_icons_and_documentation(m):
    with zipfile.ZipFile(path3(m)) as z3, zipfile.ZipFile(FMU_DIR / f"{m}.fmu") as z2:
        icon = z3.read("terminalsAndIcons/icon.png")
        assert icon[:8] == b"\x89PNG\r\n\x1a\n" and len(icon) > 500
        assert z2.read("model.png") == icon
        assert "terminalsAndIcons" not in " ".join(z2.namelist())
        assert 'src="../terminalsAndIcons/icon.png"' in z3.read("documentation/index.html").decode()
        assert 'src="../model.png"' in z2.read("documentation/index.html").decode()
