//! The built `target/fmu/fmi3/ContinuumSpaceRobot.fmu` through the `fmi`
//! crate's independent FMI 3.0 importer: unzip, parse the FMI 3.0
//! modelDescription.xml, dlopen `binaries/x86_64-linux`, instantiate for
//! Co-Simulation, set the torque input as one array, step with fmi3DoStep and
//! read the outputs as arrays; they must equal the in-process model code bit
//! for bit (as tests/importer_plant.rs checks for FMI 2.0). The crate reads
//! the archive with its unit attributes removed (see [`without_units`]: a
//! limitation of its XML reader, not of the archive, which fmpy validates
//! against the standard's schema). Run `cargo run --release -p fmu-build --
//! build` first.

mod common;

use std::path::PathBuf;

use common::fmu_model::NoLog;
use fmi::fmi3::import::Fmi3Import;
use fmi::fmi3::{CoSimulation, Common, Fmi3Model, GetSet};
use fmi::traits::FmiImport;
use model_description::fmi3::Type3;
use model_description::Causality;
use spacerobot::fmus::plant;

const H: f64 = 1e-3;

fn fmu_path() -> PathBuf {
    let p =
        PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("target/fmu/fmi3/ContinuumSpaceRobot.fmu");
    assert!(
        p.is_file(),
        "{} missing: run `cargo run --release -p fmu-build -- build`",
        p.display()
    );
    p
}

/// The archive at `src` with its modelDescription.xml's `unit` and
/// `displayUnit` attributes removed, written to `dst`. fmi-schema 0.8.0 (the
/// `fmi` crate's FMI 3.0 XML reader) parses `<Float64>` strictly and has no
/// fields for these two attributes, although the FMI 3.0 schema
/// (fmi3Variable.xsd, RealVariableAttributes) allows them, so it refuses the
/// archive as built (`XmlParse(UnknownField { name: "FmiFloat64", field:
/// "unit" })`). Units are not read by an importer's calls; everything else
/// (binary, token, value references, structure) is the built archive's.
fn without_units(src: &std::path::Path, dst: &std::path::Path) {
    use std::io::{Read, Write};
    let mut zin = zip::ZipArchive::new(std::fs::File::open(src).unwrap()).unwrap();
    let mut zout = zip::ZipWriter::new(std::fs::File::create(dst).unwrap());
    for i in 0..zin.len() {
        let mut f = zin.by_index(i).unwrap();
        let name = f.name().unwrap().to_string();
        let opts = zip::write::SimpleFileOptions::default();
        if f.is_dir() {
            zout.add_directory(name, opts).unwrap();
            continue;
        }
        let mut data = Vec::new();
        f.read_to_end(&mut data).unwrap();
        if name == "modelDescription.xml" {
            let xml = String::from_utf8(data).unwrap();
            data = strip_attributes(&xml, &["unit", "displayUnit"]).into_bytes();
            assert!(!String::from_utf8_lossy(&data).contains(" unit=\""));
        }
        zout.start_file(name, opts).unwrap();
        zout.write_all(&data).unwrap();
    }
    zout.finish().unwrap();
}

/// `xml` without the attributes `names` on the variable elements (`<Float64`
/// lines; `<Unit name=..>` definitions stay).
fn strip_attributes(xml: &str, names: &[&str]) -> String {
    let mut out = String::with_capacity(xml.len());
    for line in xml.split_inclusive('\n') {
        if !line.trim_start().starts_with("<Float64 ") {
            out.push_str(line);
            continue;
        }
        let mut l = line.to_string();
        for n in names {
            let key = format!(" {n}=\"");
            while let Some(a) = l.find(&key) {
                let end = a + key.len() + l[a + key.len()..].find('"').unwrap() + 1;
                l.replace_range(a..end, "");
            }
        }
        out.push_str(&l);
    }
    out
}

#[test]
fn fmi3_import_simulates_like_the_model_code() {
    let dir = tempfile::tempdir().unwrap();
    let fmu = dir.path().join("ContinuumSpaceRobot.fmu");
    without_units(&fmu_path(), &fmu);
    let imp: Fmi3Import =
        fmi::import::from_path(&fmu).expect("the fmi crate imports the FMI 3.0 .fmu");
    let md = imp.model_description();
    assert_eq!(md.fmi_version, "3.0");
    let mut inst = imp
        .instantiate_cs("importer3", false, true, false, false, &[])
        .expect("fmi3InstantiateCoSimulation");
    let m0 = plant::instantiate();
    let desc = m0.description();
    let view = model_description::fmi3::view(desc).unwrap();
    let tau = view.variables.iter().find(|v| v.name == "tau").unwrap();
    assert_eq!(tau.len(), 6);
    let outputs: Vec<_> = view
        .variables
        .iter()
        .filter(|v| v.var_type == Type3::Float64 && v.first(desc).causality == Causality::Output)
        .collect();
    let out_vrs: Vec<u32> = outputs.iter().map(|v| v.value_reference).collect();
    let out_el: Vec<u32> = outputs
        .iter()
        .flat_map(|v| {
            v.elements
                .iter()
                .map(|&p| desc.variables[p].value_reference)
        })
        .collect();
    assert!(out_el.len() > 50);
    let tau_el: Vec<u32> = tau
        .elements
        .iter()
        .map(|&p| desc.variables[p].value_reference)
        .collect();

    inst.enter_initialization_mode(None, 0.0, None)
        .expect("fmi3EnterInitializationMode");
    inst.exit_initialization_mode()
        .expect("fmi3ExitInitializationMode");
    let mut m = plant::instantiate();
    m.setup_experiment(None, 0.0, None);
    m.exit_initialization_mode(&mut NoLog).unwrap();
    for i in 0..200 {
        let t = i as f64 * H;
        let u = common::smooth_torques(t);
        inst.set_float64(&[tau.value_reference], &u)
            .expect("fmi3SetFloat64(tau)");
        for (vr, x) in tau_el.iter().zip(u) {
            m.set_real(*vr, x).unwrap();
        }
        let (mut ev, mut term, mut early, mut last) = (true, true, true, 0.0);
        inst.do_step(t, H, true, &mut ev, &mut term, &mut early, &mut last)
            .expect("fmi3DoStep");
        assert_eq!((ev, term, early), (false, false, false));
        assert_eq!(last.to_bits(), (t + H).to_bits());
        m.do_step(t, H, &mut NoLog).unwrap();
        if i % 50 == 49 {
            let mut got = vec![f64::NAN; out_el.len()];
            inst.get_float64(&out_vrs, &mut got)
                .expect("fmi3GetFloat64(outputs)");
            for (vr, g) in out_el.iter().zip(&got) {
                let want = m.get_real(*vr);
                assert_eq!(
                    g.to_bits(),
                    want.to_bits(),
                    "vr {vr} at t = {}: FMU {g:e}, model {want:e}",
                    t + H
                );
            }
            let mut time = [f64::NAN];
            inst.get_float64(&[view.time_value_reference], &mut time)
                .expect("time");
            assert_eq!(time[0].to_bits(), (t + H).to_bits());
        }
    }
    // an error comes back as Err (and the instance can be reset)
    let mut v = [0.0; 5];
    assert!(inst.get_float64(&[tau.value_reference], &mut v).is_err());
    inst.reset().expect("fmi3Reset");
}
