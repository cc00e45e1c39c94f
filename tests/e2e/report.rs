//! End-to-end tests of the report: the committed copy in docs/report is
//! current, and the binary writes exactly what the library builds — two builds
//! in two processes, so the report is also deterministic. The library builds
//! it once for all the tests of this binary.

use std::fs;
use std::path::{Path, PathBuf};
use std::process::Command;
use std::sync::OnceLock;

const REGENERATE: &str = "cargo run --release -- report --out docs/report";

fn committed_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("docs/report")
}

/// The report's files `(name, contents)`, built once by the library.
fn files() -> &'static [(String, String)] {
    static FILES: OnceLock<Vec<(String, String)>> = OnceLock::new();
    FILES.get_or_init(|| mohr::report::build().expect("report builds").files())
}

/// The names of the files in `dir`, sorted, without hidden ones.
fn listing(dir: &Path) -> Vec<String> {
    let mut present: Vec<String> = fs::read_dir(dir)
        .expect("the directory exists")
        .filter_map(|e| e.ok().map(|e| e.file_name().to_string_lossy().into_owned()))
        .filter(|n| !n.starts_with('.'))
        .collect();
    present.sort();
    present
}

#[test]
fn committed_report_is_current() {
    let dir = committed_dir();
    let mut expected: Vec<String> = Vec::new();
    for (name, contents) in files() {
        let path = dir.join(name);
        let committed = fs::read_to_string(&path).unwrap_or_else(|e| {
            panic!(
                "{} missing ({e}); regenerate with `{REGENERATE}`",
                path.display()
            )
        });
        assert!(
            committed == *contents,
            "{} is stale; regenerate with `{REGENERATE}`",
            path.display()
        );
        expected.push(name.clone());
    }
    expected.sort();
    assert_eq!(
        listing(&dir),
        expected,
        "docs/report holds files the report no longer writes; regenerate with `{REGENERATE}` after removing them"
    );
}

/// The binary builds the report in its own process: the same files, byte for
/// byte, as the library's build here (so two builds agree: deterministic).
#[test]
fn binary_writes_the_report() {
    let out = std::env::temp_dir().join(format!("mohr-report-test-{}", std::process::id()));
    let _ = fs::remove_dir_all(&out);
    let status = Command::new(env!("CARGO_BIN_EXE_mohr"))
        .args(["report", "--out"])
        .arg(&out)
        .output()
        .expect("mohr runs");
    assert!(
        status.status.success(),
        "mohr report failed: {}",
        String::from_utf8_lossy(&status.stderr)
    );
    let mut expected: Vec<String> = Vec::new();
    for (name, contents) in files() {
        let written = fs::read_to_string(out.join(name)).expect("file written");
        assert_eq!(
            written, *contents,
            "{name} differs from the library's build"
        );
        expected.push(name.clone());
    }
    expected.sort();
    let written = listing(&out);
    let _ = fs::remove_dir_all(&out);
    assert_eq!(
        written, expected,
        "the binary wrote other files than the library builds"
    );
}
