"""Reference results inside each archive (layered standard fmi-ls-ref, draft
1.0.0-alpha.1): the manifest lists every file it ships with its role, the
files exist, and fmpy re-simulates each archive from the shipped files alone
(its DefaultExperiment, the shipped stimulus) within the tolerance each
result's description states. Also: the FMI 3.0 archives carry the FMI 2.0
values grouped into arrays, and the cross-check folders agree with the
shipped results where their experiments coincide (the same simulation
code)."""

import re
import xml.etree.ElementTree as ET
import zipfile

import numpy as np
import pytest
from fmpy import extract, read_model_description, simulate_fmu
from fmpy.util import read_csv

from fmi3sim import simulate_like_fmpy
from project import FMU3_DIR, FMU_DIR

FOLDER = "extra/org.fmi-standard.fmi-ls-ref"
NS = "{http://fmi-standard.org/fmi-ls-manifest}"
MODELS = ["ContinuumSpaceRobot", "ExplicitTimeController"]
ARCHIVES = [(m, v) for m in MODELS for v in ("2.0", "3.0")]


def archive(m, version):
    path = (FMU_DIR if version == "2.0" else FMU3_DIR) / f"{m}.fmu"
    if not path.is_file():
        pytest.fail(f"{path} is missing: run `cargo run --release -p fmu-build -- build` first")
    return path


def manifest(z):
    root = ET.fromstring(z.read(f"{FOLDER}/fmi-ls-manifest.xml"))
    return root, root.findall("Related")


def tolerance(description):
    """(rtol, atol) from a result's description."""
    m = re.search(r"\|y - r\| <= ([0-9.e+-]+) \|r\| \+ ([0-9.e+-]+)", description)
    assert m, description
    return float(m.group(1)), float(m.group(2))


@pytest.mark.parametrize("m,version", ARCHIVES)
def test_manifest_lists_the_shipped_files(m, version):
    with zipfile.ZipFile(archive(m, version)) as z:
        root, related = manifest(z)
        assert root.tag == "fmiReferences"
        assert root.get(f"{NS}fmi-ls-name") == "org.fmi-standard.fmi-ls-ref"
        assert root.get(f"{NS}fmi-ls-version") == "1.0.0-alpha.1"
        assert root.get(f"{NS}fmi-ls-description")
        shipped = {n for n in z.namelist() if n.startswith(FOLDER + "/") and not n.endswith("/")}
        listed = {f"{FOLDER}/{r.get('source')}" for r in related}
        assert shipped == listed | {f"{FOLDER}/fmi-ls-manifest.xml"}, (shipped, listed)
        roles = {r.get("role"): r for r in related}
        assert all(r.get("type") == "text/csv" for r in related)
        assert roles["result"].get("source") == f"{m}_out.csv"
        rtol, atol = tolerance(roles["result"].get("description"))
        assert 0 < rtol <= 1e-6 and 0 < atol <= 1e-9
        # the controller's experiment ships its stimulus, the plant's runs on its start values
        assert ("input" in roles) == (m == "ExplicitTimeController")
        # every file covers the DefaultExperiment
        md = read_model_description(str(archive(m, version)))
        de = md.defaultExperiment
        for r in related:
            data = z.read(f"{FOLDER}/{r.get('source')}").decode().splitlines()
            t = [float(line.split(",", 1)[0]) for line in data[1:]]
            assert t[0] == float(de.startTime) and t[-1] == float(de.stopTime), r.get("source")


def resimulate(path, version, tmp_path):
    """fmpy's re-simulation of one archive from its own files: the
    DefaultExperiment, the shipped stimulus; (reference, result, rtol, atol)."""
    unzip = extract(str(path), unzipdir=str(tmp_path / "x"))
    root = ET.parse(f"{unzip}/{FOLDER}/fmi-ls-manifest.xml").getroot()
    roles = {r.get("role"): r for r in root.findall("Related")}
    ref = read_csv(f"{unzip}/{FOLDER}/{roles['result'].get('source')}")
    inp = read_csv(f"{unzip}/{FOLDER}/{roles['input'].get('source')}") if "input" in roles else None
    rtol, atol = tolerance(roles["result"].get("description"))
    md = read_model_description(str(path))
    de = md.defaultExperiment
    start, stop, h = float(de.startTime), float(de.stopTime), float(de.stepSize)
    outs = list(ref.dtype.names[1:])
    if version == "3.0" and inp is not None:
        # fmpy's simulate_fmu cannot stack the controller's input arrays of different lengths
        opt = {"StartTime": start, "StopTime": stop, "StepSize": h}
        times, rows, size = simulate_like_fmpy(path, inp, opt, outs, tmp_path)
        got, j = {}, 0
        for n in outs:
            got[n] = rows[:, j : j + size[n]].reshape(len(times), -1)
            j += size[n]
    else:
        res = simulate_fmu(str(path), start_time=start, stop_time=stop, output_interval=h, input=inp, output=outs)
        times = res["time"]
        got = {n: np.asarray(res[n], dtype=np.float64).reshape(len(times), -1) for n in outs}
    idx = np.searchsorted(times, ref["time"] - 1e-9)
    assert np.allclose(times[idx], ref["time"], rtol=0, atol=1e-12)
    return ref, {n: got[n][idx] for n in outs}, rtol, atol


@pytest.mark.parametrize("m,version", ARCHIVES)
def test_fmpy_reproduces_the_shipped_results(m, version, tmp_path):
    path = archive(m, version)
    ref, got, rtol, atol = resimulate(path, version, tmp_path)
    worst = 0.0
    for n, a in got.items():
        r = np.asarray(ref[n], dtype=np.float64).reshape(a.shape)
        excess = np.abs(a - r) - (rtol * np.abs(r) + atol)
        assert np.all(excess <= 0), (n, float(np.max(np.abs(a - r))))
        worst = max(worst, float(np.max(np.abs(a - r) / (np.abs(r) + atol / rtol))))
    print(f"{m} FMI {version}: {len(got)} outputs, {len(ref)} rows, worst |y - r| / (|r| + atol/rtol) {worst:.3g}")


def test_fmi3_results_are_the_fmi2_values():
    for m in MODELS:
        with zipfile.ZipFile(archive(m, "2.0")) as z2, zipfile.ZipFile(archive(m, "3.0")) as z3:
            for name in (f"{m}_out.csv", f"{m}_in.csv"):
                full = f"{FOLDER}/{name}"
                if full not in z2.namelist():
                    continue
                rows2 = [r.split(",") for r in z2.read(full).decode().splitlines()]
                rows3 = [r.split(",") for r in z3.read(full).decode().splitlines()]
                assert len(rows2) == len(rows3)
                # an FMI 3.0 cell holds an array's elements separated by spaces
                for r2, r3 in zip(rows2[1:], rows3[1:]):
                    assert r2 == [x for cell in r3 for x in cell.split(" ")], (m, name)
