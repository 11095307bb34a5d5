//! Reference results inside each archive, as the layered standard
//! fmi-ls-ref describes them (a draft: `fmi-ls-version="1.0.0-alpha.1"`):
//! `extra/org.fmi-standard.fmi-ls-ref/fmi-ls-manifest.xml` (root
//! `fmiReferences`, one `<Related type="text/csv">` per file) beside the
//! files it lists.
//!
//! Each FMU's reference experiment is its DefaultExperiment (start, stop and
//! communication step), its parameters at their start values, simulated
//! from the built FMI 2.0 archive exactly as the cross-check folders are
//! ([`crate::crosscheck::simulate_with_inputs`]: no tolerance passed to
//! `fmi2SetupExperiment`, inputs set in Initialization Mode and before every
//! `fmi2DoStep`, outputs read after it). The plant's inputs keep their start
//! values (the torque that holds the Table 2 pose at rest); the controller's
//! measured inputs come from `<id>_in.csv`, the plant's outputs in the
//! closed loop of both FMUs on the same grid, interpolated linearly between
//! its rows (fmpy's rule). The FMI 3.0 archive carries the same values with
//! the columns grouped into its arrays (one binary, the same bits).
//!
//! The manifest has no tolerance field; each `Related` element's
//! description states the comparison rule, [`REL_TOL`] and [`ABS_TOL`].

use std::fmt::Write as _;
use std::path::Path;

use model_description::{Causality, ModelDescription};

use crate::archive::ArchiveEntry;
use crate::crosscheck::{
    controller_inputs, fmi3_groups, names_of, simulate_with_inputs, CrosscheckError, Grid, Table,
};
use crate::fmu::{registered, FmiVersion};
use crate::ssp::{CONTROLLER_MODEL, PLANT_MODEL};

/// The archive folder of the layered standard.
pub const FOLDER: &str = "extra/org.fmi-standard.fmi-ls-ref";
/// The draft version the manifest follows.
pub const LS_VERSION: &str = "1.0.0-alpha.1";
/// The layered standard's own description, the value its schema gives.
pub const LS_DESCRIPTION: &str =
    "Layered Standard providing information on related files included in an FMU.";
/// Outputs and input rows every this many communication steps (100 ms at
/// the 1 ms steps of both FMUs: 151 rows over 15 s, about 100 kB deflated
/// per file).
pub const RECORD_EVERY: usize = 100;
/// A re-simulated value `y` matches the reference `r` when
/// `|y - r| <= REL_TOL |r| + ABS_TOL`.
pub const REL_TOL: f64 = 1e-9;
/// See [`REL_TOL`].
pub const ABS_TOL: f64 = 1e-12;

/// Whether the archives of `model_identifier` carry reference results.
pub fn covers(model_identifier: &str) -> bool {
    [PLANT_MODEL, CONTROLLER_MODEL].contains(&model_identifier)
}

/// Whether its reference experiment ships an input stimulus.
pub fn has_stimulus(model_identifier: &str) -> bool {
    model_identifier == CONTROLLER_MODEL
}

/// The DefaultExperiment grid of `md` (start 0 and a 1 ms step where it
/// names none).
pub fn default_grid(md: &ModelDescription) -> Grid {
    let de = md.default_experiment.unwrap_or_default();
    Grid {
        start: de.start_time.unwrap_or(0.0),
        stop: de.stop_time.unwrap_or(1.0),
        step: de.step_size.unwrap_or(1e-3),
        record_every: RECORD_EVERY,
        knot_every: RECORD_EVERY,
    }
}

/// One FMU's reference experiment: the stimulus (if any) and the results.
#[derive(Clone, Debug)]
pub struct Reference {
    pub model_identifier: String,
    pub grid: Grid,
    pub inputs: Option<Table>,
    pub outputs: Table,
}

/// The comparison rule, as the manifest's descriptions state it.
pub fn tolerance_text() -> String {
    format!(
        "compare each value y of a re-simulation with the reference r as |y - r| <= {REL_TOL:e} |r| + {ABS_TOL:e}"
    )
}

/// Simulates the reference experiments of the plant and the controller
/// from their FMI 2.0 archives in `fmu_dir`.
pub fn simulate(fmu_dir: &Path) -> Result<Vec<Reference>, CrosscheckError> {
    let plant = registered(PLANT_MODEL)?;
    let ctrl = registered(CONTROLLER_MODEL)?;
    let pf = fmu_dir.join(format!("{PLANT_MODEL}.fmu"));
    let cf = fmu_dir.join(format!("{CONTROLLER_MODEL}.fmu"));
    let run = |md: &ModelDescription, fmu: &Path, inputs: Option<Table>, grid: Grid| {
        let outputs = names_of(md, Causality::Output);
        let r = simulate_with_inputs(fmu, inputs.as_ref(), &outputs, &grid)?;
        let id = md.co_simulation.model_identifier.clone();
        if let Some(i) = r
            .rows
            .iter()
            .position(|row| row.iter().any(|v| !v.is_finite()))
        {
            return Err(CrosscheckError::NonFinite {
                model_identifier: id,
                t: r.time[i],
            });
        }
        Ok(Reference {
            model_identifier: id,
            grid,
            inputs,
            outputs: r,
        })
    };
    let pg = default_grid(plant);
    let cg = default_grid(ctrl);
    debug_assert!(has_stimulus(CONTROLLER_MODEL) && !has_stimulus(PLANT_MODEL));
    let stimulus = controller_inputs(&pf, &cf, ctrl, &cg)?;
    Ok(vec![
        run(plant, &pf, None, pg)?,
        run(ctrl, &cf, Some(stimulus), cg)?,
    ])
}

fn xml_attr(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('"', "&quot;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
}

impl Reference {
    /// `<id>_out.csv`, the results.
    pub fn results_name(&self) -> String {
        format!("{}_out.csv", self.model_identifier)
    }

    /// `<id>_in.csv`, the stimulus.
    pub fn inputs_name(&self) -> String {
        format!("{}_in.csv", self.model_identifier)
    }

    fn experiment_text(&self) -> String {
        let g = &self.grid;
        format!(
            "the DefaultExperiment (start {} s, stop {} s, communication step {} s), parameters at their start values, \
             no tolerance passed to the FMU, outputs read after each step and listed every {} ms",
            g.start,
            g.stop,
            g.step,
            g.step * g.record_every as f64 * 1e3
        )
    }

    /// The manifest listing the files of this experiment.
    pub fn manifest(&self) -> String {
        let mut s = format!(
            "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<fmiReferences\n  \
             xmlns:fmi-ls=\"http://fmi-standard.org/fmi-ls-manifest\"\n  \
             fmi-ls:fmi-ls-name=\"org.fmi-standard.fmi-ls-ref\"\n  \
             fmi-ls:fmi-ls-version=\"{LS_VERSION}\"\n  \
             fmi-ls:fmi-ls-description=\"{LS_DESCRIPTION}\">\n"
        );
        let inputs = match &self.inputs {
            Some(_) => format!(
                "; the inputs set in Initialization Mode and before every step from {}, interpolated linearly between its rows",
                self.inputs_name()
            ),
            None => "; the inputs at their start values".to_string(),
        };
        let _ = writeln!(
            s,
            "  <Related type=\"text/csv\" source=\"{}\" role=\"result\" description=\"{}\"/>",
            self.results_name(),
            xml_attr(&format!(
                "Outputs of {}{inputs}; {}",
                self.experiment_text(),
                tolerance_text()
            ))
        );
        if self.inputs.is_some() {
            let _ = writeln!(
                s,
                "  <Related type=\"text/csv\" source=\"{}\" role=\"input\" description=\"{}\"/>",
                self.inputs_name(),
                xml_attr(&format!(
                    "Stimulus of the reference experiment: the measured inputs recorded from the closed loop with {PLANT_MODEL} \
                     (both at their defaults, Gauss-Seidel order) every {} ms",
                    self.grid.step * self.grid.knot_every as f64 * 1e3
                ))
            );
        }
        s.push_str("</fmiReferences>\n");
        s
    }

    /// The archive entries of `version`: the manifest and the CSV files
    /// (FMI 3.0: the columns grouped into the arrays of `md`).
    pub fn entries(
        &self,
        md: &ModelDescription,
        version: FmiVersion,
    ) -> Result<Vec<ArchiveEntry>, CrosscheckError> {
        let csv = |t: &Table| -> Result<String, CrosscheckError> {
            match version {
                FmiVersion::V2 => Ok(t.to_csv()),
                FmiVersion::V3 => Ok(t.to_csv_grouped(&fmi3_groups(md, &t.names)?)),
            }
        };
        let mut out = vec![
            ArchiveEntry::file(format!("{FOLDER}/fmi-ls-manifest.xml"), self.manifest()),
            ArchiveEntry::file(
                format!("{FOLDER}/{}", self.results_name()),
                csv(&self.outputs)?,
            ),
        ];
        if let Some(inputs) = &self.inputs {
            out.push(ArchiveEntry::file(
                format!("{FOLDER}/{}", self.inputs_name()),
                csv(inputs)?,
            ));
        }
        Ok(out)
    }
}
