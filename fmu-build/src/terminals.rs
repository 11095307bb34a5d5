//! Terminals and icons (FMI 3.0 `terminalsAndIcons/terminalsAndIcons.xml`,
//! `terminalsAndIcons/icon.png`; FMI 2.0 `model.png` at the archive root).
//!
//! Two terminals connect the plant and the controller with one connection
//! each (`matchingRule="plug"`, the same `terminalKind` on both sides,
//! `memberName` = the variable's name): the measured-state bus (every
//! controller input, each a plant output of the same name: the joint
//! angles and rates, the base and end-effector pose, the base twist and the
//! parameter contract's Integers) and the torque bus (every controller
//! output that is a plant input: `tau`). The members are read from both
//! FMUs' FMI 3.0 descriptions, so the two sides cannot drift apart.

use std::fmt::Write as _;
use std::path::Path;

use model_description::fmi3::view;
use model_description::{Causality, ModelDescription};
use plotters::prelude::*;

use crate::archive::ArchiveEntry;
use crate::file::FileError;
use crate::fmu::{registered, FmiVersion, NotRegistered};
use crate::ssp::{CONTROLLER_MODEL, PLANT_MODEL};

/// The FMI 3.0 archive path of the terminals.
pub const TERMINALS_XML: &str = "terminalsAndIcons/terminalsAndIcons.xml";
/// The FMI 3.0 archive path of the icon.
pub const ICON_PNG: &str = "terminalsAndIcons/icon.png";
/// The FMI 2.0 archive path of the icon.
pub const MODEL_PNG: &str = "model.png";
/// The icon's size in pixels.
const ICON_PX: u32 = 200;

/// One terminal: name, kind, description and member variables (FMI 3.0 names).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Terminal {
    pub name: &'static str,
    pub kind: &'static str,
    pub description: &'static str,
    pub members: Vec<String>,
}

/// Why the terminals or the icon could not be made.
#[derive(Debug, thiserror::Error)]
pub enum TerminalError {
    #[error(transparent)]
    NotRegistered(#[from] NotRegistered),
    /// A description has no FMI 3.0 form.
    #[error("{0}: no FMI 3.0 form")]
    NoFmi3(String),
    /// A controller input that is no plant output of the same name.
    #[error("controller input {0} is no output of the plant")]
    Unmatched(String),
    /// Drawing the icon failed.
    #[error("icon: {0}")]
    Draw(String),
    #[error(transparent)]
    File(#[from] FileError),
}

/// The FMI 3.0 variables of `md` with causality `c`, in description order.
fn names3(md: &ModelDescription, c: Causality) -> Result<Vec<String>, TerminalError> {
    let v = view(md).map_err(|_| TerminalError::NoFmi3(md.model_name.clone()))?;
    Ok(v.variables
        .iter()
        .filter(|x| md.variables[x.elements[0]].causality == c)
        .map(|x| x.name.clone())
        .collect())
}

/// The two terminals both FMUs carry.
pub fn terminals() -> Result<Vec<Terminal>, TerminalError> {
    let plant = registered(PLANT_MODEL)?;
    let ctrl = registered(CONTROLLER_MODEL)?;
    let plant_out = names3(plant, Causality::Output)?;
    let plant_in = names3(plant, Causality::Input)?;
    let measured = names3(ctrl, Causality::Input)?;
    if let Some(n) = measured.iter().find(|n| !plant_out.contains(n)) {
        return Err(TerminalError::Unmatched(n.clone()));
    }
    let torque = names3(ctrl, Causality::Output)?
        .into_iter()
        .filter(|n| plant_in.contains(n))
        .collect();
    Ok(vec![
        Terminal {
            name: "measured",
            kind: "org.spacerobot.measured-state",
            description:
                "The plant's measured state and parameter contract, the controller's inputs",
            members: measured,
        },
        Terminal {
            name: "torque",
            kind: "org.spacerobot.joint-torque",
            description:
                "The generalized joint forces the controller commands and the plant applies",
            members: torque,
        },
    ])
}

/// `terminalsAndIcons.xml` with `terminals` and the icon's extent.
pub fn terminals_xml(terminals: &[Terminal]) -> String {
    let mut s = String::from(
        "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<fmiTerminalsAndIcons fmiVersion=\"3.0\">\n  \
         <GraphicalRepresentation>\n    \
         <CoordinateSystem x1=\"-100\" y1=\"-100\" x2=\"100\" y2=\"100\" suggestedScalingFactorTo_mm=\"0.1\"/>\n    \
         <Icon x1=\"-100\" y1=\"-100\" x2=\"100\" y2=\"100\"/>\n  \
         </GraphicalRepresentation>\n  <Terminals>\n",
    );
    for t in terminals {
        let _ = writeln!(
            s,
            "    <Terminal name=\"{}\" matchingRule=\"plug\" terminalKind=\"{}\" description=\"{}\">",
            t.name, t.kind, t.description
        );
        for m in &t.members {
            let _ = writeln!(
                s,
                "      <TerminalMemberVariable variableName=\"{m}\" memberName=\"{m}\" variableKind=\"signal\"/>"
            );
        }
        s.push_str("    </Terminal>\n");
    }
    s.push_str("  </Terminals>\n</fmiTerminalsAndIcons>\n");
    s
}

/// Draws the icon of `model_identifier` (plant: the satellite and its
/// three-segment arm; controller: a feedback loop) as a PNG file at `path`.
fn draw_icon(model_identifier: &str, path: &Path) -> Result<(), TerminalError> {
    let err = |e: &dyn std::fmt::Display| TerminalError::Draw(e.to_string());
    let root = BitMapBackend::new(path, (ICON_PX, ICON_PX)).into_drawing_area();
    root.fill(&WHITE).map_err(|e| err(&e))?;
    let frame = RGBColor(60, 60, 60);
    root.draw(&Rectangle::new([(4, 4), (195, 195)], frame.stroke_width(3)))
        .map_err(|e| err(&e))?;
    if model_identifier == PLANT_MODEL {
        // the satellite base with its solar panels
        let body = RGBColor(150, 150, 160);
        let panel = RGBColor(40, 80, 170);
        for r in [
            Rectangle::new([(20, 120), (60, 150)], panel.filled()),
            Rectangle::new([(100, 120), (140, 150)], panel.filled()),
            Rectangle::new([(60, 110), (100, 160)], body.filled()),
        ] {
            root.draw(&r).map_err(|e| err(&e))?;
        }
        // three constant-curvature segments from the top of the base
        let colors = [
            RGBColor(200, 60, 40),
            RGBColor(230, 140, 30),
            RGBColor(40, 150, 70),
        ];
        let (mut x, mut y, mut heading) = (80.0_f64, 110.0_f64, -std::f64::consts::FRAC_PI_2);
        for (i, c) in colors.iter().enumerate() {
            let curvature = [0.012, 0.018, 0.024][i];
            let mut pts = vec![(x as i32, y as i32)];
            for _ in 0..30 {
                heading += curvature * 1.2;
                x += 1.2 * heading.cos();
                y += 1.2 * heading.sin();
                pts.push((x.round() as i32, y.round() as i32));
            }
            root.draw(&PathElement::new(pts, c.stroke_width(7)))
                .map_err(|e| err(&e))?;
        }
        root.draw(&Circle::new(
            (x.round() as i32, y.round() as i32),
            6,
            frame.filled(),
        ))
        .map_err(|e| err(&e))?;
    } else {
        // a feedback loop: the controller block, the plant block, two arrows
        let block = RGBColor(40, 80, 170);
        for r in [
            Rectangle::new([(60, 40), (140, 90)], block.filled()),
            Rectangle::new([(60, 120), (140, 165)], RGBColor(150, 150, 160).filled()),
        ] {
            root.draw(&r).map_err(|e| err(&e))?;
        }
        let line = frame.stroke_width(4);
        for pts in [
            vec![(140, 65), (170, 65), (170, 142), (140, 142)],
            vec![(60, 142), (30, 142), (30, 65), (60, 65)],
        ] {
            root.draw(&PathElement::new(pts, line))
                .map_err(|e| err(&e))?;
        }
        for tip in [
            [(140, 142), (150, 135), (150, 149)],
            [(60, 65), (50, 58), (50, 72)],
        ] {
            root.draw(&Polygon::new(tip.to_vec(), frame.filled()))
                .map_err(|e| err(&e))?;
        }
    }
    root.present().map_err(|e| err(&e))?;
    Ok(())
}

/// The icon's PNG bytes (drawn into a scratch file under `scratch_dir`).
pub fn icon_png(model_identifier: &str, scratch_dir: &Path) -> Result<Vec<u8>, TerminalError> {
    crate::file::create_dir_all(scratch_dir)?;
    let path = scratch_dir.join(format!("{model_identifier}-icon.png"));
    draw_icon(model_identifier, &path)?;
    Ok(crate::file::read(&path)?)
}

/// Whether the archives of `model_identifier` carry terminals and an icon.
pub fn covers(model_identifier: &str) -> bool {
    [PLANT_MODEL, CONTROLLER_MODEL].contains(&model_identifier)
}

/// The archive entries of `md`'s `version` archive: FMI 3.0 the terminals
/// and `terminalsAndIcons/icon.png`, FMI 2.0 `model.png`; none for a model
/// this module does not cover.
pub fn entries(
    md: &ModelDescription,
    version: FmiVersion,
    scratch_dir: &Path,
) -> Result<Vec<ArchiveEntry>, TerminalError> {
    let id = &md.co_simulation.model_identifier;
    if !covers(id) {
        return Ok(Vec::new());
    }
    let png = icon_png(id, scratch_dir)?;
    Ok(match version {
        FmiVersion::V2 => vec![ArchiveEntry::file(MODEL_PNG, png)],
        FmiVersion::V3 => vec![
            ArchiveEntry::file(TERMINALS_XML, terminals_xml(&terminals()?)),
            ArchiveEntry::file(ICON_PNG, png),
        ],
    })
}
