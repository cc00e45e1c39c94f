//! End-to-end tests of `mohr drive` on the shipped load files.

use crate::common::mohr;

use mohr::verify::example43::{Problem, run};
use std::fs;
use std::path::{Path, PathBuf};

fn paths_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("docs/paths")
}

fn scratch(tag: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("mohr-drive-{tag}-{}", std::process::id()));
    let _ = fs::remove_dir_all(&dir);
    dir
}

fn column(csv: &str, name: &str) -> Vec<f64> {
    let mut lines = csv.lines();
    let header: Vec<&str> = lines.next().expect("header").split(',').collect();
    let k = header.iter().position(|h| *h == name).expect("column");
    lines
        .map(|l| l.split(',').nth(k).expect("field").parse().expect("number"))
        .collect()
}

#[test]
fn uniaxial_compression_file_writes_history_and_directions_equal_to_the_library_run() {
    let out = scratch("uniaxial");
    let file = paths_dir().join("uniaxial-compression.toml");
    let o = mohr(&[
        "drive",
        file.to_str().expect("utf-8 path"),
        "--out",
        out.to_str().expect("utf-8 path"),
    ]);
    let stdout = String::from_utf8_lossy(&o.stdout);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    assert_eq!(stdout.lines().count(), 1, "summary is one line: {stdout}");
    assert!(
        stdout.contains("20 steps") && stdout.contains("lebedev:59"),
        "{stdout}"
    );

    let history =
        fs::read_to_string(out.join("uniaxial-compression.history.csv")).expect("history");
    let dirs = fs::read_to_string(out.join("uniaxial-compression.directions.csv")).expect("dirs");
    // The same path, material (ν = 0.2) and rule as the §4.3 study: same numbers, exactly
    // (the CSV writes shortest round-trip floats).
    let rule = mohr::quadrature::registry::sphere("lebedev:59").expect("rule");
    let case = run(Problem::UniaxialCompression, 0.2, &rule).expect("study runs");
    let sig11 = column(&history, "sig11");
    let sig22 = column(&history, "sig22");
    assert_eq!(sig11.len(), case.history.records.len());
    for (k, r) in case.history.records.iter().enumerate() {
        assert_eq!(sig11[k], r.stress[0], "step {}", k + 1);
        assert_eq!(sig22[k], r.stress[1], "step {}", k + 1);
    }
    assert_eq!(column(&dirs, "gamma"), case.distribution.gamma);
    assert_eq!(column(&dirs, "opening"), case.distribution.opening);
    // Nothing but the two files: no temporary left behind.
    let mut names: Vec<String> = fs::read_dir(&out)
        .expect("out dir")
        .map(|e| e.expect("entry").file_name().to_string_lossy().into_owned())
        .collect();
    names.sort();
    assert_eq!(
        names,
        [
            "uniaxial-compression.directions.csv",
            "uniaxial-compression.history.csv"
        ]
    );
    let _ = fs::remove_dir_all(&out);
}

#[test]
fn every_shipped_path_runs() {
    let out = scratch("all");
    let mut seen = 0;
    for entry in fs::read_dir(paths_dir()).expect("docs/paths") {
        let path = entry.expect("entry").path();
        if path.extension().is_some_and(|e| e == "toml") {
            let o = mohr(&[
                "drive",
                path.to_str().expect("utf-8"),
                "--rule",
                "bazant-oh:21",
                "--out",
                out.to_str().expect("utf-8"),
            ]);
            assert!(
                o.status.success(),
                "{}: {}",
                path.display(),
                String::from_utf8_lossy(&o.stderr)
            );
            seen += 1;
        }
    }
    assert!(seen >= 4, "expected the four shipped paths, found {seen}");
    let _ = fs::remove_dir_all(&out);
}

#[test]
fn bad_material_exits_2_naming_file_and_field_and_writes_nothing() {
    let out = scratch("bad");
    fs::create_dir_all(&out).expect("scratch dir");
    let text = fs::read_to_string(paths_dir().join("uniaxial-compression.toml")).expect("file");
    for (from, to, field) in [
        ("poisson = 0.2 ", "poisson = 0.3 ", "material.poisson"),
        ("friction = 30.0 ", "friction = 95.0 ", "material.friction"),
        ("young = 30000.0 ", "young = -1.0 ", "material.young"),
        ("yield = 0.0 ", "yield = -1.0 ", "material.yield"),
        ("friction = 30.0 ", "fricton = 30.0 ", "fricton"),
        ("\"12\" = 0.0 }", "}", "\"12\""),
    ] {
        assert!(text.contains(from), "{from}");
        let bad = out.join("bad.toml");
        fs::write(&bad, text.replacen(from, to, 1)).expect("write");
        let o = mohr(&[
            "drive",
            bad.to_str().expect("utf-8"),
            "--out",
            out.join("res").to_str().expect("utf-8"),
        ]);
        let err = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(2), "{err}");
        assert_eq!(err.trim_end().lines().count(), 1, "not one line: {err}");
        assert!(
            err.contains("bad.toml") && err.contains(field),
            "{field}: {err}"
        );
        assert!(!out.join("res").exists(), "output written on bad input");
    }
    let _ = fs::remove_dir_all(&out);
}
