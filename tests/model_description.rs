//! Golden test: the modelDescription.xml generated for every registered FMU
//! equals the checked-in `modelDescription/generated/<ModelIdentifier>.xml`
//! (FMI 2.0) and `modelDescription/generated/fmi3/<ModelIdentifier>.xml`
//! (FMI 3.0).
//! Run with `UPDATE_GOLDEN=1` to rewrite those files after an intended change
//! (or use `cargo run -p fmu-build -- xml`).

use std::path::{Path, PathBuf};

use model_description::writer::{guid, to_xml, to_xml3};

fn golden_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("modelDescription/generated")
}

/// Compares `xml` with `<dir>/<id>.xml` (or writes it there if `update`).
fn compare(dir: &Path, id: &str, xml: &str, update: bool, problems: &mut Vec<String>) {
    let path = dir.join(format!("{id}.xml"));
    if update {
        std::fs::create_dir_all(dir).unwrap();
        std::fs::write(&path, xml).unwrap();
        return;
    }
    match std::fs::read_to_string(&path) {
        Err(e) => problems.push(format!(
            "{id}: checked-in {} is missing ({e}); create it with UPDATE_GOLDEN=1 cargo test --test model_description",
            path.display()
        )),
        Ok(golden) if golden != xml => {
            let line = golden.lines().zip(xml.lines()).position(|(a, b)| a != b).map_or_else(
                || golden.lines().count().min(xml.lines().count()) + 1,
                |i| i + 1,
            );
            problems.push(format!(
                "{id}: generated modelDescription.xml differs from {} (first at line {line}); \
                 if intended, rerun with UPDATE_GOLDEN=1",
                path.display()
            ));
        }
        Ok(_) => {}
    }
}

#[test]
fn generated_xml_matches_checked_in_copies() {
    let update = std::env::var("UPDATE_GOLDEN").is_ok_and(|v| v == "1");
    let dir = golden_dir();
    let mut problems = Vec::new();
    for entry in spacerobot::fmus::registry() {
        let md = (entry.description)();
        let id = &md.co_simulation.model_identifier;
        assert_eq!(
            md.guid,
            guid(md),
            "{id}: GUID is stale (build the description with with_guid())"
        );
        for (dir, xml) in [(dir.clone(), to_xml(md)), (dir.join("fmi3"), to_xml3(md))] {
            compare(&dir, id, &xml, update, &mut problems);
        }
    }
    assert!(problems.is_empty(), "{}", problems.join("\n"));
}

#[test]
fn model_identifiers_and_guids_are_unique() {
    let mut guids: Vec<&str> = spacerobot::fmus::registry()
        .iter()
        .map(|e| (e.description)().guid.as_str())
        .collect();
    let n = guids.len();
    guids.sort_unstable();
    guids.dedup();
    assert_eq!(guids.len(), n, "two registry entries share a GUID");
    let mut tokens: Vec<String> = spacerobot::fmus::registry()
        .iter()
        .map(|e| model_description::writer::instantiation_token((e.description)()))
        .collect();
    tokens.sort_unstable();
    tokens.dedup();
    assert_eq!(
        tokens.len(),
        n,
        "two registry entries share an instantiation token"
    );

    let mut ids: Vec<&str> = spacerobot::fmus::registry()
        .iter()
        .map(|e| (e.description)().co_simulation.model_identifier.as_str())
        .collect();
    ids.sort_unstable();
    ids.dedup();
    assert_eq!(ids.len(), n, "duplicate model identifier in the registry");
}
