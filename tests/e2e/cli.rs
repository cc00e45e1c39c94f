//! End-to-end tests of the CLI skeleton: help, `fabric`, and one-line errors.

use crate::common::mohr;

use std::process::Output;

fn stdout(o: &Output) -> String {
    String::from_utf8_lossy(&o.stdout).into_owned()
}

#[test]
fn help_lists_subcommands_with_examples() {
    let o = mohr(&["--help"]);
    assert!(o.status.success());
    let text = stdout(&o);
    for sub in ["fabric", "report", "rules", "moduli", "homogenize", "drive"] {
        assert!(text.contains(sub), "--help does not list `{sub}`:\n{text}");
        assert!(
            text.contains(&format!("mohr {sub} ")),
            "--help has no example of `{sub}`:\n{text}"
        );
    }
}

#[test]
fn fabric_prints_the_exact_coefficients() {
    let d3 = stdout(&mohr(&["fabric", "--dim", "3"]));
    assert!(d3.contains("D⟨N⊗N⟩ = 3/5·I_vol + 2/5·I"), "{d3}");
    assert!(d3.contains("D⟨T^T·T⟩ = -3/5·I_vol + 3/5·I"), "{d3}");
    let d2 = stdout(&mohr(&["fabric", "--dim", "2"]));
    assert!(d2.contains("D⟨N⊗N⟩ = 1/2·I_vol + 1/2·I"), "{d2}");
    assert!(d2.contains("D⟨T^T·T⟩ = -1/2·I_vol + 1/2·I"), "{d2}");
    assert!(!d2.contains("FAIL") && !d3.contains("FAIL"));
}

#[test]
fn fabric_json_is_valid_and_complete() {
    let o = mohr(&["fabric", "--dim", "2", "--format", "json"]);
    assert!(o.status.success());
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).expect("valid JSON");
    assert_eq!(v["dim"], 2);
    assert_eq!(v["all_hold"], true);
    assert_eq!(v["checks"].as_array().map(Vec::len), Some(5));
}

#[test]
fn a_bad_dimension_exits_2_with_one_line_naming_the_allowed_values() {
    let o = mohr(&["fabric", "--dim", "4"]);
    assert_eq!(o.status.code(), Some(2));
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(err.trim_end().lines().count(), 1, "not one line: {err}");
    assert!(err.contains('4') && err.contains("2, 3"), "{err}");
}

/// `report --out DIR` replaced a user's DIR/index.md; a directory with files
/// the report did not write is refused before anything is computed or written.
#[test]
fn report_refuses_a_directory_it_does_not_own() {
    let dir = std::env::temp_dir().join(format!("mohr-report-owned-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");
    let index = dir.join("index.md");
    std::fs::write(&index, "my notes\n").expect("user file");
    let o = mohr(&["report", "--out", dir.to_str().expect("utf-8")]);
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(2), "{err}");
    assert!(err.contains("not written by `mohr report`"), "{err}");
    assert_eq!(std::fs::read_to_string(&index).expect("kept"), "my notes\n");
    let _ = std::fs::remove_dir_all(&dir);
}
