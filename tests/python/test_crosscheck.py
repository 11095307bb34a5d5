"""FMI cross-check artifacts (`fmu-build crosscheck`): the vendor-repository
layout passes `python -m fmpy.cross_check.validate_vendor_repo`, the files
fit the size limits, and fmpy re-simulating each FMU from its `_in.csv` and
`_ref.opt` reproduces `_ref.csv`.

The references are simulated by the Rust side through the `fmi` crate
importer with the same call sequence and the same input interpolation as
fmpy's `simulate_fmu` (inputs set at each communication point before
fmi2DoStep, linearly interpolated between the 10 ms rows of `_in.csv` with
fmpy's formula, outputs read after the step), so the agreement is to
rounding: REF_RTOL of each signal's scale (it is in fact bit for bit).

The FMI 3.0 archives (target/fmu/fmi3/) get the same folders under
`fmus/3.0/cs/...`; their CSVs name the FMI 3.0 variables, an array (`q`)
one column of space-separated elements (fmpy.util.read_csv's format), with
the values of the FMI 2.0 tables. fmpy's vendor-repository walker skips FMI
3.0 folders, so each is checked with its per-folder validation
(`validate_test_fmu`); the FMI 3.0 archive re-simulated from its `_in.csv`
reproduces `_ref.csv` bit for bit."""

import subprocess
import sys

import numpy as np
import pytest
from fmpy import read_model_description, simulate_fmu
from fmpy.util import read_csv, read_ref_opt_file


from fmi3sim import simulate_like_fmpy
from project import FMU_DIR, ROOT, run_fmu_build

MODELS = ["ContinuumSpaceRobot", "ExplicitTimeController"]
REF_RTOL = 1e-12  # of max(|ref|, range of ref) per signal


def crate_version():
    for line in (ROOT / "Cargo.toml").read_text().splitlines():
        if line.startswith("version = "):
            return line.split('"')[1]
    raise AssertionError("no workspace version in Cargo.toml")


@pytest.fixture(scope="module")
def repo(tmp_path_factory):
    for m in MODELS:
        if not (FMU_DIR / f"{m}.fmu").is_file() or not (FMU_DIR / "fmi3" / f"{m}.fmu").is_file():
            run_fmu_build("build")
    out = tmp_path_factory.mktemp("xc")
    run_fmu_build("crosscheck", "--fmus", FMU_DIR, "--out", out)
    return out


def model_dir(repo, m, version="2.0"):
    return repo / "fmus" / version / "cs" / "linux64" / "spacerobot" / crate_version() / m


def model_dir3(repo, m):
    return model_dir(repo, m, "3.0")


def test_layout(repo):
    for m in MODELS:
        d = model_dir(repo, m)
        assert sorted(p.name for p in d.iterdir()) == sorted(
            [f"{m}.fmu", f"{m}_in.csv", f"{m}_ref.csv", f"{m}_ref.opt", "README.md"]
        )
        assert (d / f"{m}.fmu").read_bytes() == (FMU_DIR / f"{m}.fmu").read_bytes()
        assert (d / f"{m}.fmu").stat().st_size < 5e6
        for f in (f"{m}_in.csv", f"{m}_ref.csv"):
            assert (d / f).stat().st_size < 1e6, f
        opt = read_ref_opt_file(str(d / f"{m}_ref.opt"))
        assert (opt["StartTime"], opt["StopTime"], opt["StepSize"]) == (0.0, 2.0, 1e-3)


def test_validate_vendor_repo(repo):
    p = subprocess.run(
        [sys.executable, "-m", "fmpy.cross_check.validate_vendor_repo", str(repo)],
        capture_output=True,
        text=True,
    )
    assert p.returncode == 0, p.stdout + p.stderr
    assert "0 problems found" in p.stdout, p.stdout
    # fmpy counts the FMI 3.0 folders too (it validates only 1.0 and 2.0 ones)
    assert "Validated 4 FMUs" in p.stdout, p.stdout


def test_csvs_cover_inputs_and_outputs(repo):
    """fmpy's cross-check tool reads `_in.csv` with every input and
    `_ref.csv` with every output (fmpy.util.read_csv(variable_names=...))."""
    for m in MODELS:
        d = model_dir(repo, m)
        md = read_model_description(str(d / f"{m}.fmu"))
        ins = [v.name for v in md.modelVariables if v.causality == "input"]
        outs = [v.name for v in md.modelVariables if v.causality == "output"]
        inp = read_csv(str(d / f"{m}_in.csv"), variable_names=ins)
        ref = read_csv(str(d / f"{m}_ref.csv"), variable_names=outs)
        assert inp.size <= 1000 and ref.size <= 1000  # no size warning
        for a in (inp, ref):
            for n in a.dtype.names:
                assert np.all(np.isfinite(a[n])), (m, n)
        assert ref["time"][0] == 0.0 and ref["time"][-1] == 2.0
        assert np.allclose(np.diff(ref["time"]), 0.01)


@pytest.mark.parametrize("m", MODELS)
def test_fmpy_reproduces_reference(repo, m):
    d = model_dir(repo, m)
    ref = read_csv(str(d / f"{m}_ref.csv"))
    inp = read_csv(str(d / f"{m}_in.csv"))
    opt = read_ref_opt_file(str(d / f"{m}_ref.opt"))
    outs = list(ref.dtype.names[1:])
    res = simulate_fmu(
        str(d / f"{m}.fmu"),
        start_time=opt["StartTime"],
        stop_time=opt["StopTime"],
        output_interval=opt["StepSize"],
        input=inp,
        output=outs,
    )
    assert len(res) == round((opt["StopTime"] - opt["StartTime"]) / opt["StepSize"]) + 1
    idx = np.searchsorted(res["time"], ref["time"] - 1e-9)
    assert np.allclose(res["time"][idx], ref["time"], rtol=0, atol=1e-12)
    worst = 0.0
    for n in outs:
        a, b = res[n][idx], ref[n]
        scale = max(float(np.max(np.abs(b))), float(np.ptp(b)), 1e-300)
        err = float(np.max(np.abs(a - b))) / scale
        assert err <= REF_RTOL, (n, err)
        worst = max(worst, err)
    print(f"{m}: {len(outs)} outputs, worst relative difference {worst:.3g}")


# ---------------------------------------------------------------------------
# FMI 3.0


def bits(a):
    return np.ascontiguousarray(np.asarray(a, dtype=np.float64)).view(np.uint64)


def test_layout_fmi3(repo):
    for m in MODELS:
        d = model_dir3(repo, m)
        assert sorted(p.name for p in d.iterdir()) == sorted(
            [f"{m}.fmu", f"{m}_in.csv", f"{m}_ref.csv", f"{m}_ref.opt", "README.md"]
        )
        assert (d / f"{m}.fmu").read_bytes() == (FMU_DIR / "fmi3" / f"{m}.fmu").read_bytes()
        for f in (f"{m}_in.csv", f"{m}_ref.csv"):
            assert (d / f).stat().st_size < 1e6, f
        assert (d / f"{m}_ref.opt").read_text() == (model_dir(repo, m) / f"{m}_ref.opt").read_text()
        readme = (d / "README.md").read_text()
        assert readme.startswith(f"# {m} (FMI 3.0 Co-Simulation, x86_64-linux)"), readme[:80]
        assert "instantiation token" in readme


def test_validate_fmi3_folders(repo):
    """fmpy's checks of one vendor-repository FMU folder (the FMI 3.0
    modelDescription.xml against the schema, FMI version from the path,
    co-simulation, `_ref.opt`, every CSV column an FMU variable)."""
    from fmpy.cross_check.validate_vendor_repo import validate_test_fmu

    for m in MODELS:
        assert validate_test_fmu(str(model_dir3(repo, m))) == [], m


def test_fmi3_csvs_are_the_fmi2_values(repo):
    """Every input / output of the FMI 3.0 description is a column; array
    columns have the array's length; the values are the FMI 2.0 tables' bits
    (element k of `q` is column `q[k]`)."""
    for m in MODELS:
        d3, d2 = model_dir3(repo, m), model_dir(repo, m)
        md = read_model_description(str(d3 / f"{m}.fmu"))
        for suffix, causality in (("_in.csv", "input"), ("_ref.csv", "output")):
            names = [v.name for v in md.modelVariables if v.causality == causality]
            t3 = read_csv(str(d3 / f"{m}{suffix}"), variable_names=names)
            t2 = read_csv(str(d2 / f"{m}{suffix}"))
            assert list(t3.dtype.names) == ["time"] + names
            assert np.array_equal(bits(t3["time"]), bits(t2["time"]))
            for v in md.modelVariables:
                if v.causality != causality:
                    continue
                n = int(np.prod([int(x.start) for x in v.dimensions])) if v.dimensions else None
                if n is None:
                    assert t3[v.name].shape == (len(t3),)
                    assert np.array_equal(bits(t3[v.name]), bits(t2[v.name])), (m, v.name)
                else:
                    assert t3[v.name].shape == (len(t3), n), (m, v.name)
                    for k in range(n):
                        assert np.array_equal(bits(t3[v.name][:, k]), bits(t2[f"{v.name}[{k + 1}]"])), (m, v.name, k)


@pytest.mark.parametrize("m", MODELS)
def test_fmi3_reproduces_reference_bit_for_bit(repo, m, tmp_path):
    d = model_dir3(repo, m)
    ref = read_csv(str(d / f"{m}_ref.csv"))
    inp = read_csv(str(d / f"{m}_in.csv"))
    opt = read_ref_opt_file(str(d / f"{m}_ref.opt"))
    outs = list(ref.dtype.names[1:])
    times, rows, size = simulate_like_fmpy(d / f"{m}.fmu", inp, opt, outs, tmp_path)
    idx = np.searchsorted(times, ref["time"] - 1e-9)
    assert np.array_equal(times[idx], ref["time"])
    j = 0
    for n in outs:
        got = rows[idx, j : j + size[n]]
        want = np.asarray(ref[n], dtype=np.float64).reshape(len(ref), size[n])
        assert np.array_equal(bits(got), bits(want)), n
        j += size[n]


def test_fmpy_simulate_fmu_reproduces_plant_reference(repo):
    """fmpy's own simulate_fmu with the FMI 3.0 `_in.csv` (tau and d, both
    arrays of 6) gives the `_ref.csv` bits."""
    m = "ContinuumSpaceRobot"
    d = model_dir3(repo, m)
    ref = read_csv(str(d / f"{m}_ref.csv"))
    inp = read_csv(str(d / f"{m}_in.csv"))
    opt = read_ref_opt_file(str(d / f"{m}_ref.opt"))
    outs = list(ref.dtype.names[1:])
    res = simulate_fmu(str(d / f"{m}.fmu"), start_time=opt["StartTime"], stop_time=opt["StopTime"],
                       output_interval=opt["StepSize"], input=inp, output=outs)
    idx = np.searchsorted(res["time"], ref["time"] - 1e-9)
    for n in outs:
        assert np.array_equal(bits(res[n][idx]), bits(ref[n])), n
