//! Packaging tests with the writer's sample description and a stand-in
//! shared library: archive structure, metadata and byte-identical rebuilds.

use std::io::{Cursor, Read};
use std::path::PathBuf;

use fmu_build::archive::{zip_bytes, ArchiveEntry};
use fmu_build::docs::{index_html, index_html_for};
use fmu_build::fmu::{
    check_description, fmu_entries, fmu_entries_for, write_fmu, write_fmu_for, FmiVersion,
};
use fmu_build::provenance::{BuildInfo, CrateLicense, Provenance};
use model_description::sample::{sample, SAMPLE_IDENTIFIER};
use model_description::writer::{instantiation_token, to_xml, to_xml3};
use zip::{CompressionMethod, ZipArchive};

const FAKE_SO: &[u8] = b"\x7fELF stand-in shared library bytes for packaging tests";

/// A stand-in for the build information and licenses of a real build.
fn stand_in() -> Provenance {
    Provenance {
        build: BuildInfo {
            version: "0.0.0".into(),
            commit: "0123abc".into(),
            target: "x86_64-unknown-linux-gnu".into(),
            rustc: "rustc 1.0.0".into(),
            profile: "release".into(),
        },
        own_crates: vec!["spacerobot".into()],
        own_license: vec![("LICENSE-MIT".into(), b"own license".to_vec())],
        crates: vec![CrateLicense {
            name: "dep".into(),
            version: "1.2.3".into(),
            license: "MIT".into(),
            files: vec![("LICENSE".into(), b"dep license".to_vec())],
        }],
    }
}

/// The entries a build with `stand_in()` adds after the documentation page.
const STAND_IN_ENTRIES: [&str; 6] = [
    "documentation/build.txt",
    "documentation/licenses/",
    "documentation/licenses/README.txt",
    "documentation/licenses/LICENSE-MIT",
    "documentation/licenses/dep-1.2.3/",
    "documentation/licenses/dep-1.2.3/LICENSE",
];

fn scratch(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("fmu-build-test-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

#[test]
fn fmu_layout_and_metadata() {
    let md = sample();
    let bytes = zip_bytes(&fmu_entries(&md, FAKE_SO.to_vec(), &stand_in().entries())).unwrap();
    let mut z = ZipArchive::new(Cursor::new(bytes)).unwrap();
    let so_name = format!("binaries/linux64/{SAMPLE_IDENTIFIER}.so");
    let names: Vec<String> = (0..z.len())
        .map(|i| z.by_index(i).unwrap().name().unwrap().to_string())
        .collect();
    let mut expected = vec![
        "modelDescription.xml",
        "binaries/",
        "binaries/linux64/",
        so_name.as_str(),
        "documentation/",
        "documentation/index.html",
    ];
    expected.extend(STAND_IN_ENTRIES);
    assert_eq!(names, expected);
    for i in 0..z.len() {
        let mut f = z.by_index(i).unwrap();
        let t = f.last_modified().expect("timestamp");
        assert_eq!(
            (
                t.year(),
                t.month(),
                t.day(),
                t.hour(),
                t.minute(),
                t.second()
            ),
            (1980, 1, 1, 0, 0, 0)
        );
        let mode = f.unix_mode().expect("unix mode") & 0o777;
        let name = f.name().unwrap().to_string();
        if f.is_dir() {
            assert_eq!(mode, 0o755, "{name}");
        } else {
            assert_eq!(f.compression(), CompressionMethod::Deflated, "{name}");
            assert_eq!(
                mode,
                if name.ends_with(".so") { 0o755 } else { 0o644 },
                "{name}"
            );
            let mut data = Vec::new();
            f.read_to_end(&mut data).unwrap();
            match name.as_str() {
                "modelDescription.xml" => assert_eq!(data, to_xml(&md).into_bytes()),
                "documentation/index.html" => assert_eq!(data, index_html(&md).into_bytes()),
                "documentation/build.txt" => {
                    assert_eq!(data, stand_in().build.text().into_bytes())
                }
                "documentation/licenses/README.txt" => {
                    let text = String::from_utf8(data).unwrap();
                    assert!(text.contains("dep 1.2.3: MIT (LICENSE)"), "{text}");
                    assert!(text.contains("This project (spacerobot)"), "{text}");
                }
                "documentation/licenses/LICENSE-MIT" => assert_eq!(data, b"own license"),
                "documentation/licenses/dep-1.2.3/LICENSE" => assert_eq!(data, b"dep license"),
                _ => assert_eq!(data, FAKE_SO),
            }
        }
    }
}

#[test]
fn repeated_builds_are_byte_identical() {
    let (a, b) = (scratch("a"), scratch("b"));
    let so = a.join("lib.so");
    std::fs::write(&so, FAKE_SO).unwrap();
    // the build information and licenses of this checkout, collected twice
    let (pa, pb) = (
        Provenance::collect("release").unwrap(),
        Provenance::collect("release").unwrap(),
    );
    let fa = write_fmu(&a.join("out"), &sample(), &so, &pa.entries()).unwrap();
    let fb = write_fmu(&b.join("out"), &sample(), &so, &pb.entries()).unwrap();
    assert_eq!(
        fa.path.file_name().unwrap(),
        format!("{SAMPLE_IDENTIFIER}.fmu").as_str()
    );
    assert_eq!(fa.guid, sample().guid);
    let (ba, bb) = (
        std::fs::read(&fa.path).unwrap(),
        std::fs::read(&fb.path).unwrap(),
    );
    assert_eq!(ba.len() as u64, fa.size);
    assert!(ba == bb, "two builds of the same FMU differ");
    // A different binary gives a different archive.
    std::fs::write(&so, b"other").unwrap();
    let fc = write_fmu(&b.join("out2"), &sample(), &so, &pa.entries()).unwrap();
    assert_ne!(std::fs::read(fc.path).unwrap(), ba);
    let _ = std::fs::remove_dir_all(a);
    let _ = std::fs::remove_dir_all(b);
}

#[test]
fn archive_rejects_bad_paths() {
    for p in ["", "/abs", "a/../b", "a\\b", "dir/", "a//b", "./a"] {
        assert!(
            zip_bytes(&[ArchiveEntry::file(p, "x")]).is_err(),
            "{p:?} accepted"
        );
    }
    let dup = [
        ArchiveEntry::file("a/b", "1"),
        ArchiveEntry::file("a/b", "2"),
    ];
    assert!(zip_bytes(&dup).is_err());
    // Directories appear once, before their first file, in entry order.
    let bytes = zip_bytes(&[
        ArchiveEntry::file("z/1", "1"),
        ArchiveEntry::file("a/2", "2"),
        ArchiveEntry::file("z/3", "3"),
    ])
    .unwrap();
    let mut z = ZipArchive::new(Cursor::new(bytes)).unwrap();
    let names: Vec<String> = (0..z.len())
        .map(|i| z.by_index(i).unwrap().name().unwrap().to_string())
        .collect();
    assert_eq!(names, ["z/", "z/1", "a/", "a/2", "z/3"]);
}

#[test]
fn stale_guid_is_rejected() {
    let mut md = sample();
    md.model_name.push('!');
    let err = check_description(&md).unwrap_err().to_string();
    assert!(err.contains("GUID"), "{err}");
    assert!(check_description(&md.with_guid()).is_ok());
    let mut bad = sample();
    bad.co_simulation.model_identifier = "has space".into();
    assert!(check_description(&bad.with_guid()).is_err());
}

#[test]
fn documentation_of_both_fmus_explains_the_parameter_contract() {
    for (id, own) in [
        ("ContinuumSpaceRobot", "computes them from its parameters"),
        ("ExplicitTimeController", "ctrl.check_params = false"),
    ] {
        let md = fmu_build::fmu::registered(id).unwrap();
        let html = index_html(md);
        assert!(
            html.contains("Connecting the FMUs: the parameter contract"),
            "{id}"
        );
        for want in [
            "contract.stiffness",
            "rod.E, rod.Ixx",
            "contract.integrator",
            "InitialUnknowns",
            own,
        ] {
            assert!(html.contains(want), "{id}: {want}");
        }
        assert_eq!(
            html.matches("<tr><td>").count(),
            md.variables.len() + md.units.len() + md.log_categories.len(),
            "{id}"
        );
    }
}

#[test]
fn documentation_lists_variables_units_and_paper() {
    let md = sample();
    let html = index_html(&md);
    assert!(html.starts_with("<!DOCTYPE html>"));
    assert!(!html.to_ascii_lowercase().contains("<script"));
    for v in &md.variables {
        assert!(
            html.contains(&format!("<code>{}</code>", v.name)),
            "{}",
            v.name
        );
    }
    assert!(html.contains("Joint angle &lt;input&gt; &amp; &quot;quoted&quot;"));
    assert!(html.contains("rad (shown in deg)"));
    assert!(html.contains("deg: value = 57.29577951308232 &times; value in rad"));
    assert!(html.contains("kg&middot;m<sup>-1</sup>&middot;s<sup>-2</sup>"));
    assert!(html.contains("<th>Step size</th><td class=\"num\">0.001</td>"));
    assert!(html.contains("Appl") && html.contains("2025, 15, 2730"));
    assert!(html.contains(&md.guid));
    // One data row per variable, unit and log category.
    assert_eq!(
        html.matches("<tr><td>").count(),
        md.variables.len() + md.units.len() + md.log_categories.len()
    );
}

/// `docs/variables.md` is generated from the declarations like the
/// modelDescriptions: the checked-in file must be the generated one.
#[test]
fn checked_in_variables_table_is_current() {
    let mds: Vec<_> = spacerobot::fmus::registry()
        .iter()
        .map(|e| (e.description)())
        .collect();
    let want = fmu_build::docs::variables_markdown(&mds);
    let path = fmu_build::cargo::workspace_root().join("docs/variables.md");
    let have = std::fs::read_to_string(&path).unwrap_or_default();
    assert!(
        have == want,
        "{} is out of date: run `cargo run -p fmu-build -- xml` and commit it",
        path.display()
    );
    for md in &mds {
        assert!(have.contains(&format!(
            "## {} ({} variables)",
            md.model_name,
            md.variables.len()
        )));
    }
}

#[test]
fn fmi3_archive_layout_and_contents() {
    let md = sample();
    let bytes = zip_bytes(
        &fmu_entries_for(&md, FAKE_SO.to_vec(), FmiVersion::V3, &stand_in().entries()).unwrap(),
    )
    .unwrap();
    let mut z = ZipArchive::new(Cursor::new(bytes)).unwrap();
    let so_name = format!("binaries/x86_64-linux/{SAMPLE_IDENTIFIER}.so");
    let names: Vec<String> = (0..z.len())
        .map(|i| z.by_index(i).unwrap().name().unwrap().to_string())
        .collect();
    let mut expected = vec![
        "modelDescription.xml",
        "binaries/",
        "binaries/x86_64-linux/",
        so_name.as_str(),
        "documentation/",
        "documentation/index.html",
    ];
    expected.extend(STAND_IN_ENTRIES);
    assert_eq!(names, expected);
    let mut read = |name: &str| {
        let mut data = Vec::new();
        z.by_name(name).unwrap().read_to_end(&mut data).unwrap();
        data
    };
    assert_eq!(read("modelDescription.xml"), to_xml3(&md).into_bytes());
    assert_eq!(read(&so_name), FAKE_SO);
    let html = String::from_utf8(read("documentation/index.html")).unwrap();
    assert_eq!(html, index_html_for(&md, FmiVersion::V3));
    assert!(html.contains(&instantiation_token(&md)));
    assert!(html.contains("3.0 (Co-Simulation)"));
    assert!(html.contains("<h2 id=\"fmi3\">FMI 3.0 variables"));
    assert!(html.contains("<tr><td><code>arm.q</code></td><td>Float64</td><td>1</td><td>0</td>"));
    // the FMI 2.0 page is the one index_html writes, without the FMI 3.0 parts
    let html2 = index_html_for(&md, FmiVersion::V2);
    assert_eq!(html2, index_html(&md));
    assert!(!html2.contains("id=\"fmi3\"") && !html2.contains("fmi3"));
}

#[test]
fn fmi3_builds_are_byte_identical_and_beside_the_fmi2_ones() {
    let a = scratch("fmi3");
    let so = a.join("lib.so");
    std::fs::write(&so, FAKE_SO).unwrap();
    let out = a.join("out");
    let prov = stand_in().entries();
    let f2 = write_fmu(&out, &sample(), &so, &prov).unwrap();
    let f3 = write_fmu_for(&out, &sample(), &so, FmiVersion::V3, &prov).unwrap();
    let again = write_fmu_for(&a.join("again"), &sample(), &so, FmiVersion::V3, &prov).unwrap();
    assert_eq!(f2.version, FmiVersion::V2);
    assert_eq!(f3.version, FmiVersion::V3);
    assert_eq!(
        f3.path,
        out.join("fmi3").join(format!("{SAMPLE_IDENTIFIER}.fmu"))
    );
    assert_eq!(f3.guid, instantiation_token(&sample()));
    assert_eq!(f2.guid, sample().guid);
    assert_eq!(
        std::fs::read(&f3.path).unwrap(),
        std::fs::read(&again.path).unwrap()
    );
    let _ = std::fs::remove_dir_all(a);
}

#[test]
fn documentation_of_the_fmi3_archives_names_the_fmi3_functions() {
    for id in ["ContinuumSpaceRobot", "ExplicitTimeController"] {
        let md = fmu_build::fmu::registered(id).unwrap();
        let html = index_html_for(md, FmiVersion::V3);
        for want in [
            "fmi3DoStep",
            "binaries/x86_64-linux/",
            "<code>q</code></td><td>Float64</td><td>6</td>",
        ] {
            assert!(html.contains(want), "{id}: {want}");
        }
        // the page's own text names no FMI 2.0 function (variable and log
        // category descriptions are the FMU's and may)
        let contract = html
            .split("<h2>Connecting the FMUs")
            .nth(1)
            .and_then(|s| s.split("<h2>Variables").next())
            .unwrap();
        assert!(!contract.contains("fmi2"), "{id}");
        assert!(
            html.contains("Connecting the FMUs: the parameter contract"),
            "{id}"
        );
    }
}

#[test]
fn documentation_of_both_fmus_explains_model_exchange() {
    for (id, wants) in [
        (
            "ContinuumSpaceRobot",
            &["19 continuous states", "no time events"][..],
        ),
        (
            "ExplicitTimeController",
            &[
                "discrete-time FMU",
                "nextEventTime = startTime + (k+1) ctrl.Ts",
                "<code>ctrl.delay</code> is ignored",
            ][..],
        ),
    ] {
        let md = fmu_build::fmu::registered(id).unwrap();
        for (version, update) in [
            (FmiVersion::V2, "fmi2NewDiscreteStates"),
            (FmiVersion::V3, "fmi3UpdateDiscreteStates"),
        ] {
            let html = index_html_for(md, version);
            assert!(html.contains("(Co-Simulation and Model Exchange)"), "{id}");
            assert!(
                html.contains("<h2 id=\"model-exchange\">Model Exchange</h2>"),
                "{id}"
            );
            for want in wants {
                assert!(html.contains(want), "{id} {version:?}: {want}");
            }
            if id == "ExplicitTimeController" {
                assert!(html.contains(update), "{id} {version:?}: {update}");
            }
        }
    }
}
