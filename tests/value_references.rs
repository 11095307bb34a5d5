//! Value references never move: `modelDescription/generated/value_references.csv`
//! is the append-only ledger of every FMU's value references in both
//! standards (`spacerobot::fmus::vr_table`). This test fails when an
//! existing value reference changed (or a variable's type, or a variable
//! went), and while a new variable is not appended to the ledger yet
//! (`cargo run -p fmu-build -- xml` appends it).

use spacerobot::fmus::vars::RESERVED_FROM;
use spacerobot::fmus::vr_table::{rows, updated, HEADER};
use std::path::Path;

fn ledger() -> String {
    let path = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("modelDescription/generated/value_references.csv");
    std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

#[test]
fn no_value_reference_moved_and_the_ledger_is_current() {
    let ledger = ledger();
    let now = updated(&ledger).unwrap_or_else(|e| panic!("value references moved:\n{e}"));
    let added: Vec<&str> = now.lines().skip(ledger.lines().count()).collect();
    assert!(
        added.is_empty(),
        "variables missing from value_references.csv (run `cargo run -p fmu-build -- xml` and \
         commit it):\n{}",
        added.join("\n")
    );
}

#[test]
fn a_moved_value_reference_or_a_lost_variable_is_refused() {
    let ledger = ledger();
    let moved = ledger.replacen(
        "ContinuumSpaceRobot,fmi2,rod.E,79,Real",
        "ContinuumSpaceRobot,fmi2,rod.E,80,Real",
        1,
    );
    assert_ne!(moved, ledger, "the ledger lists the plant's rod.E at 79");
    let e = updated(&moved).unwrap_err();
    assert!(e.contains("rod.E") && e.contains("never moves"), "{e}");
    let lost = format!("{ledger}ExplicitTimeController,fmi2,ctrl.gone,3999,Real\n");
    let e = updated(&lost).unwrap_err();
    assert!(e.contains("ctrl.gone") && e.contains("no variable"), "{e}");
    // a new variable is only appended: every existing line stays where it is
    let first: Vec<&str> = ledger.lines().take(40).collect();
    let shorter = first.join("\n") + "\n";
    let grown = updated(&shorter).unwrap();
    assert!(grown.starts_with(&shorter) && grown.lines().count() == ledger.lines().count());
}

#[test]
fn r23_value_references_were_positions_and_new_ones_come_from_reserved_ranges() {
    let ledger = ledger();
    assert_eq!(ledger.lines().next(), Some(HEADER));
    for fmu in ["ContinuumSpaceRobot", "ExplicitTimeController"] {
        let fmi2: Vec<u32> = rows()
            .into_iter()
            .filter(|r| r.fmu == fmu && r.standard == "fmi2")
            .map(|r| r.value_reference)
            .collect();
        let frozen: Vec<u32> = fmi2
            .iter()
            .copied()
            .filter(|vr| *vr < RESERVED_FROM)
            .collect();
        let n = frozen.len() as u32;
        assert_eq!(
            frozen,
            (0..n).collect::<Vec<_>>(),
            "{fmu}: r23's value references"
        );
        let mut all = fmi2.clone();
        all.sort_unstable();
        all.dedup();
        assert_eq!(all.len(), fmi2.len(), "{fmu}: a value reference twice");
    }
}
