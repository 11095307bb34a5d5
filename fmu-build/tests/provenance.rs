//! The build information and the licenses an archive carries, checked
//! against independent answers: `git rev-parse`, `rustc -vV`, the library's
//! crate graph and the crate sources the built binary names.

use std::collections::BTreeSet;
use std::process::Command;

use fmu_build::cargo::workspace_root;
use fmu_build::provenance::{
    compiled_crates, host_triple, Provenance, BUILD_TXT, LICENSES, OWN_LICENSE_FILES,
};

fn stdout(program: &str, args: &[&str]) -> String {
    let out = Command::new(program)
        .current_dir(workspace_root())
        .args(args)
        .output()
        .unwrap_or_else(|e| panic!("{program}: {e}"));
    assert!(out.status.success(), "{program} {args:?}: {}", out.status);
    String::from_utf8(out.stdout).unwrap()
}

#[test]
fn build_information_names_commit_target_and_compiler() {
    let p = Provenance::collect("release").unwrap();
    let text = p.build.text();
    let head = stdout("git", &["rev-parse", "HEAD"]);
    assert!(
        p.build.commit.starts_with(head.trim()),
        "{} vs {head}",
        p.build.commit
    );
    let vv = stdout("rustc", &["-vV"]);
    let host = vv.lines().find_map(|l| l.strip_prefix("host: ")).unwrap();
    assert_eq!(p.build.target, host);
    assert_eq!(host_triple().unwrap(), host);
    let release = vv.lines().next().unwrap();
    assert_eq!(p.build.rustc, release, "rustc -V is the first line of -vV");
    for line in [
        format!("crate version: {}", env!("CARGO_PKG_VERSION")),
        format!("git commit: {}", p.build.commit),
        format!("target: {host}"),
        format!("compiler: {release}"),
        "cargo profile: release".to_string(),
    ] {
        assert!(text.lines().any(|l| l == line), "{line:?} not in\n{text}");
    }
    // nothing in it changes between two builds of one checkout
    assert_eq!(Provenance::collect("release").unwrap(), p);
}

#[test]
fn licenses_cover_exactly_the_crates_compiled_into_the_binary() {
    let p = Provenance::collect("release").unwrap();
    let host = host_triple().unwrap();
    let listed: BTreeSet<(String, String)> = p
        .crates
        .iter()
        .map(|c| (c.name.clone(), c.version.clone()))
        .collect();
    // the library's graph: every crate cargo tree prints, the workspace's own apart
    let graph = compiled_crates(&host).unwrap();
    let third_party: BTreeSet<(String, String)> = graph
        .iter()
        .filter(|c| !c.2)
        .map(|c| (c.0.clone(), c.1.clone()))
        .collect();
    assert_eq!(
        listed, third_party,
        "licensed crates vs the library's graph"
    );
    let own: BTreeSet<String> = graph.iter().filter(|c| c.2).map(|c| c.0.clone()).collect();
    assert_eq!(p.own_crates.iter().cloned().collect::<BTreeSet<_>>(), own);
    assert!(own.contains("spacerobot") && own.contains("fmi-layer"));
    assert!(listed.iter().any(|(n, _)| n == "nalgebra"));
    // procedural macros and what only they use are not in the binary
    assert!(!listed
        .iter()
        .any(|(n, _)| n == "syn" || n == "nalgebra-macros"));
    // nor are crates that only the workspace's tests and tools enable
    assert!(!listed.iter().any(|(n, _)| n == "glam" || n == "zip"));
    // every registry crate whose source path the built binary names (panic
    // locations) is listed
    let so = fmu_build::cargo::profile_dir("release").join("libspacerobot.so");
    if let Ok(bytes) = std::fs::read(&so) {
        let text = String::from_utf8_lossy(&bytes);
        let named: BTreeSet<&str> = text
            .split("registry/src/")
            .skip(1)
            .filter_map(|rest| rest.split('/').nth(1))
            .collect();
        for dir in &named {
            assert!(
                p.crates.iter().any(|c| c.folder() == *dir),
                "{} names {dir}, which is not listed",
                so.display()
            );
        }
        eprintln!("the binary names {} listed crates: {named:?}", named.len());
    }

    let entries = p.entries();
    let names: Vec<&str> = entries.iter().map(|e| e.path.as_str()).collect();
    assert_eq!(names[0], BUILD_TXT);
    let readme = format!("{LICENSES}/README.txt");
    assert!(names.contains(&readme.as_str()));
    for own in OWN_LICENSE_FILES {
        let e = entries
            .iter()
            .find(|e| e.path == format!("{LICENSES}/{own}"))
            .unwrap_or_else(|| panic!("{own} missing"));
        assert_eq!(e.data, std::fs::read(workspace_root().join(own)).unwrap());
    }
    let text = p.licenses_readme();
    for c in &p.crates {
        assert!(!c.files.is_empty(), "{} ships no license file", c.name);
        assert!(
            text.contains(&format!("{} {}: {}", c.name, c.version, c.license)),
            "{} not in the README",
            c.name
        );
        for (file, data) in &c.files {
            let t = String::from_utf8_lossy(data).to_lowercase();
            // a license text, or (typenum's LICENSE) the expression it points to
            assert!(
                ["licen", "permission", "public domain", "apache-2.0"]
                    .iter()
                    .any(|w| t.contains(w)),
                "{}/{file} is not a license text",
                c.folder()
            );
            assert!(names.contains(&format!("{LICENSES}/{}/{file}", c.folder()).as_str()));
        }
    }
}
