"""fmpy's ``simulate_fmu`` call sequence for FMI 3.0 co-simulation FMUs,
one variable at a time (shared by the cross-check and the reference-result
tests)."""

import numpy as np
from fmpy import read_model_description


def simulate_like_fmpy(fmu, inp, opt, outputs, tmp_path):
    """fmpy's simulate_fmu call sequence for an FMI 3.0 co-simulation FMU
    with a CSV input (each input interpolated with fmpy's
    ``Input.interpolate``, set at every communication point before
    fmi3DoStep, outputs read after it), one variable at a time: fmpy
    0.3.32's ``Input`` stacks all Float64 inputs into one table, which
    fails for arrays of different lengths (the controller's q and base.r)."""
    from fmpy import extract
    from fmpy.fmi3 import FMU3Slave
    from fmpy.simulation import Input

    md = read_model_description(str(fmu))
    f = FMU3Slave(guid=md.guid, unzipDirectory=extract(str(fmu), unzipdir=str(tmp_path / "u")),
                  modelIdentifier=md.coSimulation.modelIdentifier, instanceName="xc3")
    f.instantiate()
    vars_ = {v.name: v for v in md.modelVariables}
    t = inp["time"]

    def apply(time):
        for name in inp.dtype.names[1:]:
            v = vars_[name]
            table = np.asarray(inp[name], dtype=np.float64).reshape(len(t), -1).T
            discrete = v.variability in ("discrete", "tunable") or v.type != "Float64"
            vals, _ = Input.interpolate(time=time, t=t, table=table, discrete=discrete)
            vals = np.ravel(vals)
            if v.type == "Float64":
                f.setFloat64([v.valueReference], [float(x) for x in vals])
            else:
                f.setInt32([v.valueReference], [int(x) for x in vals])

    size = {n: int(np.prod([int(x.start) for x in vars_[n].dimensions])) if vars_[n].dimensions else 1 for n in outputs}
    start, stop, h = opt["StartTime"], opt["StopTime"], opt["StepSize"]
    f.enterInitializationMode(tolerance=None, startTime=start, stopTime=stop)
    apply(start)
    f.exitInitializationMode()

    def read():
        row = []
        for n in outputs:
            v = vars_[n]
            get = f.getFloat64 if v.type == "Float64" else f.getInt32
            row.extend(float(x) for x in get([v.valueReference], size[n]))
        return np.array(row)

    n = round((stop - start) / h)
    rows, times = [read()], [start]
    time = start
    for k in range(n):
        nxt = start + (k + 1) * h
        apply(time)
        f.doStep(time, nxt - time)
        time = nxt
        rows.append(read())
        times.append(time)
    f.terminate()
    f.freeInstance()
    return np.array(times), np.array(rows), size
