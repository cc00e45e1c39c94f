//! The exit-0 contract of every command (README "What each command
//! guarantees", `mohr::cli` docs): the sentences no other module backs.
//! - exit 2 prints nothing on stdout, one line on stderr, and writes nothing;
//! - every number printed on exit 0 is finite (JSON has no `null` for a
//!   number, text no `NaN` or `inf`);
//! - a stdout closed early (`mohr … | head`) is not an error.

use crate::common::mohr;

use serde_json::Value;
use std::fs;
use std::io::Read;
use std::path::{Path, PathBuf};
use std::process::{Command, Output, Stdio};

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

fn scratch(tag: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("mohr-contract-{tag}-{}", std::process::id()));
    let _ = fs::remove_dir_all(&dir);
    fs::create_dir_all(&dir).expect("scratch dir");
    dir
}

/// Every file (recursively) under `dir`, with its contents.
fn snapshot(dir: &Path) -> Vec<(PathBuf, Vec<u8>)> {
    let mut all = Vec::new();
    for entry in fs::read_dir(dir).expect("dir") {
        let path = entry.expect("entry").path();
        if path.is_dir() {
            all.extend(snapshot(&path));
        } else {
            let bytes = fs::read(&path).expect("file");
            all.push((path, bytes));
        }
    }
    all.sort();
    all
}

/// For each command, an input it refuses: exit 2, nothing on stdout, one
/// line on stderr that starts with `mohr: `, and no file created or changed
/// in the directory it was pointed at.
#[test]
fn exit_2_prints_nothing_and_writes_nothing_for_every_command() {
    let dir = scratch("exit2");
    let d = |p: &str| dir.join(p).display().to_string();
    fs::write(dir.join("index.md"), "my notes\n").expect("user file");
    fs::write(
        dir.join("bad.toml"),
        "name = \"bad\"\n[material]\nyoung = 30000.0\npoisson = 0.3\nfriction = 30.0\n[[segment]]\nsteps = 1\nstrain = { \"11\" = 1e-3, \"22\" = 0.0, \"33\" = 0.0, \"12\" = 0.0, \"13\" = 0.0, \"23\" = 0.0 }\n",
    )
    .expect("path");
    fs::write(dir.join("bad.csv"), "lx,ly,fx,fy\n1,0,nan,0\n").expect("csv");
    let before = snapshot(&dir);
    let cases: Vec<Vec<String>> = vec![
        vec!["fabric".into(), "--dim".into(), "4".into()],
        vec!["report".into(), "--out".into(), d("")],
        vec!["rules".into(), "show".into(), "lebedev:4".into()],
        vec!["rules".into(), "check".into(), "circle:100000".into()],
        vec![
            "moduli".into(),
            "--E".into(),
            "1e308".into(),
            "--nu".into(),
            "0.2".into(),
        ],
        vec![
            "homogenize".into(),
            d("bad.csv"),
            "--volume".into(),
            "1".into(),
        ],
        vec!["drive".into(), d("bad.toml"), "--out".into(), d("runs")],
        vec![
            "calibrate".into(),
            d("bad.csv"),
            "--volume".into(),
            "1".into(),
            "--rule".into(),
            "circle:16".into(),
            "--order".into(),
            "4".into(),
            "--out".into(),
            d("card.toml"),
        ],
        // A negative order-4 expansion (the cubic lattice's three axes).
        vec![
            "calibrate".into(),
            fixture("core/tests/fixtures/dem/cubic-lattice.csv"),
            "--volume".into(),
            "27".into(),
            "--rule".into(),
            "lebedev:9".into(),
            "--order".into(),
            "4".into(),
            "--out".into(),
            d("card.toml"),
        ],
    ];
    for args in &cases {
        let args: Vec<&str> = args.iter().map(String::as_str).collect();
        let o = mohr(&args);
        let err = stderr(&o);
        assert_eq!(o.status.code(), Some(2), "{args:?}: {err}");
        assert!(o.stdout.is_empty(), "{args:?} printed on stdout");
        assert_eq!(err.lines().count(), 1, "{args:?}: one line: {err}");
        assert!(err.starts_with("mohr: "), "{args:?}: {err}");
        assert_eq!(snapshot(&dir), before, "{args:?} wrote a file");
    }
    let _ = fs::remove_dir_all(&dir);
}

/// Every number of a JSON value is finite: serde_json writes a NaN or an
/// infinity as `null`, which must never stand for a number. The one `null`
/// allowed is a value that does not exist: the certified `degree` of a
/// rule that claims none (Monte Carlo, Fibonacci), and the `required_degree`
/// of a calibration that has no identity to need one (`calibrate --bins`).
fn all_finite(v: &Value, at: &str) {
    match v {
        Value::Null if at.ends_with(".degree") || at.ends_with(".required_degree") => {}
        Value::Null => panic!("{at}: null where a number would be"),
        Value::Number(n) => assert!(n.as_f64().is_some_and(f64::is_finite), "{at}: {n}"),
        Value::Array(a) => {
            for (i, x) in a.iter().enumerate() {
                all_finite(x, &format!("{at}[{i}]"));
            }
        }
        Value::Object(m) => {
            for (k, x) in m {
                all_finite(x, &format!("{at}.{k}"));
            }
        }
        Value::Bool(_) | Value::String(_) => {}
    }
}

/// No `NaN` or `inf` token in a text output (the way a non-finite float prints).
fn no_non_finite_text(text: &str, what: &str) {
    for token in text.split(|c: char| !c.is_ascii_alphanumeric() && c != '.') {
        assert!(
            !matches!(token, "NaN" | "nan" | "inf" | "Infinity"),
            "{what}: `{token}` in\n{text}"
        );
    }
}

fn ok(args: &[&str]) -> String {
    let o = mohr(args);
    assert!(o.status.success(), "{args:?}: {}", stderr(&o));
    String::from_utf8(o.stdout).expect("utf-8 output")
}

/// On exit 0 every printed number is finite: `fabric`, `moduli`,
/// `homogenize` (text and JSON), `rules show` and `rules check` of every
/// family, and the committed report (equal to a fresh build, see
/// `report::committed_report_is_current`). `drive`'s history: the property
/// of `drive_property`.
#[test]
fn every_number_printed_on_exit_0_is_finite() {
    let json = |args: &[&str]| -> Value { serde_json::from_str(&ok(args)).expect("JSON") };
    all_finite(
        &json(&["fabric", "--dim", "3", "--format", "json"]),
        "fabric",
    );
    for to in ["all", "microplane", "vdt", "lame"] {
        let args = ["moduli", "--E", "30000", "--nu", "0.2", "--to", to];
        no_non_finite_text(&ok(&args), "moduli");
        let mut args = args.to_vec();
        args.extend(["--format", "json"]);
        all_finite(&json(&args), "moduli");
    }
    // A conversion that does not exist for these constants says so, under --to all.
    let nt = ok(&["moduli", "--E", "30000", "--nu", "0.3"]);
    assert!(
        nt.contains("microplane moduli, N–T split (eqs. 43–44): not available"),
        "{nt}"
    );
    no_non_finite_text(&nt, "moduli");
    let lattice = crate::cli_caps::lattice();
    no_non_finite_text(
        &ok(&["homogenize", &lattice, "--volume", "16"]),
        "homogenize",
    );
    all_finite(
        &json(&["homogenize", &lattice, "--volume", "16", "--format", "json"]),
        "homogenize",
    );
    for rule in [
        "lebedev:17",
        "bazant-oh:21",
        "icosahedral:61",
        "fibonacci:500",
        "montecarlo:100:seed=7",
        "circle:64",
    ] {
        let csv = ok(&["rules", "show", rule]);
        for line in csv.lines().skip(1) {
            for field in line.split(',') {
                let x: f64 = field.parse().expect("a number");
                assert!(x.is_finite(), "{rule}: {line}");
            }
        }
        all_finite(&json(&["rules", "show", rule, "--format", "json"]), rule);
        no_non_finite_text(&ok(&["rules", "check", rule]), rule);
    }
    no_non_finite_text(&ok(&["rules", "list"]), "rules list");
    for (name, rule) in [("spheres-tri", "lebedev:9"), ("discs-tri", "circle:16")] {
        let csv = fixture(&format!("core/tests/fixtures/lammps/{name}-contacts.csv"));
        let cell = fixture(&format!("core/tests/fixtures/lammps/{name}-cell.json"));
        for calibration in [&["--order", "4"][..], &["--bins"][..]] {
            let mut args = vec!["calibrate", &csv, "--cell", &cell, "--rule", rule];
            args.extend(calibration);
            no_non_finite_text(&ok(&args), name);
            args.extend(["--format", "json"]);
            all_finite(&json(&args), name);
        }
    }
    let report = Path::new(env!("CARGO_MANIFEST_DIR")).join("docs/report/index.md");
    no_non_finite_text(&fs::read_to_string(report).expect("report"), "report");
}

/// A file of the repository, by its absolute path.
fn fixture(relative: &str) -> String {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join(relative)
        .display()
        .to_string()
}

/// A reader that stops early (`mohr rules show … | head`) is not an error:
/// exit 0, nothing on stderr.
#[test]
fn a_stdout_closed_early_is_not_an_error() {
    let mut child = Command::new(env!("CARGO_BIN_EXE_mohr"))
        .args(["rules", "show", "fibonacci:20000"])
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("mohr runs");
    let mut first = [0u8; 16];
    let mut stdout = child.stdout.take().expect("stdout");
    stdout.read_exact(&mut first).expect("a first line");
    drop(stdout);
    let o = child.wait_with_output().expect("mohr ends");
    assert!(o.status.success(), "{:?}: {}", o.status, stderr(&o));
    assert!(o.stderr.is_empty(), "{}", stderr(&o));
}
