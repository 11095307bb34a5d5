//! The plant's FMU state (`fmi2SerializeFMUstate` and what reads it back):
//! every variable as `var.<name>`, the experiment (`t_start`, `tolerance`),
//! `qdd_dirty` and, once initialized, the running state (`run.*`) and the
//! run statistics (`stats.*`).

use super::{description, ranges, Plant};
use crate::fmi::fields::{FieldWriter, Fields};
use crate::fmi::ModelResult;
use crate::fmus::vars::{read_values, state_error, write_values};
use crate::model::integrate::State;
use crate::model::run::RunStats;

/// Version of the plant's FMU-state fields (raise it when a field changes meaning).
/// 2: the run's integrator statistics (`stats.*`).
/// 3: the values by variable name (`var.*`, no `values`).
/// 4: the velocity and configuration passes (`stats.partial`, `stats.configurations`).
/// 5: Model Exchange: `time`, `host_pending`, `outputs_dirty`.
const STATE_VERSION: u32 = 5;

/// Appends the FMU state of `plant` to `out`.
pub(super) fn write(plant: &Plant, out: &mut Vec<u8>) {
    let mut w = FieldWriter::new(out, STATE_VERSION);
    write_values(&mut w, description(), &plant.vals);
    w.f64("t_start", plant.t_start)
        .bool("qdd_dirty", plant.qdd_dirty)
        .f64("time", plant.time)
        .bool("host_pending", plant.host_pending)
        .bool("outputs_dirty", plant.outputs_dirty);
    // NaN: no tolerance from fmi2SetupExperiment
    w.f64("tolerance", plant.tolerance.unwrap_or(f64::NAN));
    if let Some(run) = &plant.run {
        w.f64s("run.y", run.state().0.as_slice())
            .f64s("run.phi_last", &run.phi_last())
            .f64("run.h_adapt", run.h_adapt());
        write_stats(&mut w, &plant.stats);
    }
}

/// The plant a state of [`write`] describes; an error if `buf` is no such
/// state or holds values no `fmi2Set*` would have accepted.
pub(super) fn read(buf: &[u8]) -> ModelResult<Plant> {
    let f = Fields::parse(buf, "plant", STATE_VERSION).map_err(|e| state_error(e, "plant"))?;
    let mut next = Plant::with_values(read_values(&f, description())?);
    next.t_start = f.f64("t_start")?;
    next.qdd_dirty = f.bool("qdd_dirty")?;
    next.time = f.f64("time")?;
    next.host_pending = f.bool("host_pending")?;
    next.outputs_dirty = f.bool("outputs_dirty")?;
    let tolerance = f.f64("tolerance")?;
    next.tolerance = (!tolerance.is_nan()).then_some(tolerance);
    // a state whose parameters no fmi2Set* would have accepted
    ranges().check_all(&next.vals)?;
    if f.has("run.y") {
        let mut run = next.initialize()?;
        let y = State(nalgebra::SVector::<f64, 25>::from(f.array::<25>("run.y")?));
        let phi_last = f.array::<3>("run.phi_last")?;
        let h_adapt = f.f64("run.h_adapt")?;
        run.restore(y, phi_last, h_adapt);
        next.run = Some(Box::new(run));
        next.stats = read_stats(&f)?;
    }
    Ok(next)
}

/// Writes the run statistics as the fields `stats.*`.
fn write_stats(w: &mut FieldWriter<'_>, s: &RunStats) {
    w.count("stats.comm_steps", s.comm_steps)
        .count("stats.steps", s.steps)
        .count("stats.rejected", s.rejected)
        .count("stats.evaluations", s.evaluations)
        .count("stats.partial", s.partial)
        .count("stats.configurations", s.configurations)
        .count("stats.busiest", s.busiest)
        .f64("stats.busiest_t", s.busiest_t)
        .f64("stats.t_end", s.t_end);
}

/// Reads the fields of [`write_stats`].
fn read_stats(f: &Fields<'_>) -> ModelResult<RunStats> {
    Ok(RunStats {
        comm_steps: f.count("stats.comm_steps")?,
        steps: f.count("stats.steps")?,
        rejected: f.count("stats.rejected")?,
        evaluations: f.count("stats.evaluations")?,
        partial: f.count("stats.partial")?,
        configurations: f.count("stats.configurations")?,
        busiest: f.count("stats.busiest")?,
        busiest_t: f.f64("stats.busiest_t")?,
        t_end: f.f64("stats.t_end")?,
    })
}
