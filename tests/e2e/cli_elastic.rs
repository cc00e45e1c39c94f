//! End-to-end tests of `mohr moduli` and `mohr homogenize`: a round trip of the
//! conversions, the out-of-range ν message, homogenization of a lattice
//! fixture in text and JSON, and malformed CSVs naming file, line and column.

use crate::common::mohr;

use std::path::{Path, PathBuf};
use std::process::Output;

fn stdout(o: &Output) -> String {
    String::from_utf8_lossy(&o.stdout).into_owned()
}

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

fn json(o: &Output) -> serde_json::Value {
    assert!(o.status.success(), "failed: {}", stderr(o));
    serde_json::from_slice(&o.stdout).expect("valid JSON")
}

fn fixture(name: &str) -> String {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("core/tests/fixtures/dem")
        .join(name)
        .display()
        .to_string()
}

fn close(a: f64, b: f64) -> bool {
    (a - b).abs() <= 1e-12 * b.abs().max(1.0)
}

#[test]
fn moduli_microplane_matches_eq_44() {
    let o = mohr(&[
        "moduli",
        "--E",
        "30000",
        "--nu",
        "0.2",
        "--to",
        "microplane",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    // C_N = E/(1-2ν) = 50000, C_T = E/(1+ν)·(1-4ν)/(1-2ν) = 8333.33…
    assert!(
        stdout(&o).contains("C_N = 50000, C_T = 8333.33333333"),
        "{}",
        stdout(&o)
    );
}

#[test]
fn moduli_round_trip_through_every_representation() {
    let (e, nu) = (30000.0, 0.2);
    let v = json(&mohr(&[
        "moduli", "--E", "30000", "--nu", "0.2", "--N", "5000", "--r", "0.5", "--V", "1000",
        "--format", "json",
    ]));
    let g = |k: &str, f: &str| v[k][f].as_f64().unwrap_or_else(|| panic!("{k}.{f} in {v}"));
    let back = |args: Vec<String>| {
        let mut all = vec!["moduli".to_string()];
        all.extend(args);
        all.extend(["--to", "engineering", "--format", "json"].map(String::from));
        let refs: Vec<&str> = all.iter().map(String::as_str).collect();
        let w = json(&mohr(&refs));
        (
            w["engineering"]["E"].as_f64().expect("E"),
            w["engineering"]["nu"].as_f64().expect("ν"),
        )
    };
    let s = |x: f64| format!("{x:e}");
    let inputs = [
        vec![
            "--lambda".into(),
            s(g("lame", "lambda")),
            "--mu".into(),
            s(g("lame", "mu")),
        ],
        vec![
            "--K".into(),
            s(g("bulk-shear", "K")),
            "--G".into(),
            s(g("bulk-shear", "G")),
        ],
        vec![
            "--CN".into(),
            s(g("microplane", "C_N")),
            "--CT".into(),
            s(g("microplane", "C_T")),
        ],
        vec![
            "--CV".into(),
            s(g("vdt", "C_V")),
            "--CD".into(),
            s(g("vdt", "C_D")),
            "--CT".into(),
            s(g("vdt", "C_T")),
        ],
        vec![
            "--kN".into(),
            s(g("contact", "k_N")),
            "--kT".into(),
            s(g("contact", "k_T")),
            "--N".into(),
            "5000".into(),
            "--r".into(),
            "0.5".into(),
            "--V".into(),
            "1000".into(),
        ],
    ];
    for args in inputs {
        let (e2, nu2) = back(args.clone());
        assert!(
            close(e2, e) && close(nu2, nu),
            "{args:?}: E = {e2}, ν = {nu2}"
        );
    }
    // The contact stiffnesses of eq. 25: k = 3V/(4Nr²)·C with 3·1000/(4·5000·0.25) = 0.6.
    assert!(close(g("contact", "k_N"), 0.6 * 50000.0));
}

#[test]
fn out_of_range_nu_exits_2_with_one_line_pointing_to_vdt() {
    let o = mohr(&[
        "moduli",
        "--E",
        "30000",
        "--nu",
        "0.3",
        "--to",
        "microplane",
    ]);
    assert_eq!(o.status.code(), Some(2));
    let err = stderr(&o);
    assert_eq!(err.trim_end().lines().count(), 1, "not one line: {err}");
    for part in ["ν = 0.3 ", "-1 ≤ ν ≤ 1/4", "V–D–T"] {
        assert!(err.contains(part), "`{part}` missing: {err}");
    }
    // The V–D–T split covers it.
    let o = mohr(&["moduli", "--E", "30000", "--nu", "0.3", "--to", "vdt"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let o = mohr(&["moduli", "--E", "30000", "--nu", "0.5"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("(-1, 1/2)"), "{}", stderr(&o));
}

#[test]
fn homogenize_a_lattice_in_text_and_json() {
    let file = fixture("square-lattice.csv");
    let o = mohr(&["homogenize", &file, "--volume", "16"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let t = stdout(&o);
    for part in [
        "D = 2, 32 contacts, V = 16",
        "Z = 2 Nc/Np = 4",
        "[            -2           -0.5]",
        "component order (11, 22, 12)",
        "C_N = 100, C_T = 25",
        "columns not used: overlap",
    ] {
        assert!(t.contains(part), "`{part}` missing:\n{t}");
    }
    let v = json(&mohr(&[
        "homogenize",
        &file,
        "--cell",
        &fixture("square-lattice-cell.json"),
        "--format",
        "json",
    ]));
    assert_eq!(v["dim"], 2);
    assert_eq!(v["volume"], 16.0);
    assert_eq!(
        v["stress"]["sym"],
        serde_json::json!([[-2.0, -0.5], [-0.5, -3.0]])
    );
    // √2 scaling of the shear pair: exact up to rounding.
    assert!(close(v["voigt"]["mandel"][2][2].as_f64().expect("C"), 25.0));
    assert_eq!(v["coordination_number"], 4.0);
    let iso = &v["voigt"]["nearest_isotropic"];
    assert!(close(iso["G"].as_f64().expect("G"), 31.25), "{iso}");
    // The same lattice from ids, positions and the cell vectors as flags.
    let v2 = json(&mohr(&[
        "homogenize",
        &fixture("square-lattice-ids.csv"),
        "--positions",
        &fixture("square-lattice-positions.csv"),
        "--cell-vector",
        "4,0",
        "--cell-vector",
        "0,4",
        "--format",
        "json",
    ]));
    assert_eq!(v2["stress"], v["stress"]);
    assert_eq!(v2["voigt"]["mandel"], v["voigt"]["mandel"]);
}

fn malformed(name: &str, text: &str) -> (PathBuf, Output) {
    let dir = std::env::temp_dir().join(format!("mohr-cli-elastic-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");
    let path = dir.join(name);
    std::fs::write(&path, text).expect("written");
    let o = mohr(&["homogenize", &path.display().to_string(), "--volume", "1"]);
    (path, o)
}

#[test]
fn malformed_csvs_exit_2_naming_file_line_and_column() {
    let cases = [
        (
            "non-numeric.csv",
            "lx,ly,fx,fy\n1,0,1,0\n0,1,1.5,x7\n",
            "line 3, column 4 (fy): `x7` is not a number",
        ),
        (
            "short-row.csv",
            "lx,ly,lz,fx,fy,fz\n1,0,0,1,0,0\n0,1,0,0,1\n",
            "line 3, column 6 (fz): the row has 5 fields but the header has 6",
        ),
    ];
    for (name, text, want) in cases {
        let (path, o) = malformed(name, text);
        assert_eq!(o.status.code(), Some(2), "{name}");
        let err = stderr(&o);
        assert_eq!(err.trim_end().lines().count(), 1, "not one line: {err}");
        assert!(
            err.contains(&format!("{}, {want}", path.display())),
            "{name}: {err}"
        );
        let _ = std::fs::remove_file(path);
    }
}

#[test]
fn homogenize_needs_a_volume_and_refuses_a_bad_one() {
    let file = fixture("square-lattice.csv");
    let o = mohr(&["homogenize", &file]);
    assert_eq!(o.status.code(), Some(2));
    let o = mohr(&["homogenize", &file, "--volume", "-1"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(
        stderr(&o).contains("--volume: volume V = -1 must be positive"),
        "{}",
        stderr(&o)
    );
}

/// A run of `mohr` that must fail with exit 2 and name every one of `parts`.
fn refused(args: &[&str], parts: &[&str]) {
    let o = mohr(args);
    let err = stderr(&o);
    assert_eq!(o.status.code(), Some(2), "{args:?}: {}{err}", stdout(&o));
    for p in parts {
        assert!(err.contains(p), "{args:?}: `{p}` missing in {err}");
    }
}

/// Overflow and subnormal inputs were printed as `E = inf` or ν = 0.2002
/// with exit 0; conflicting groups silently dropped --CN; ν = 0.3 came back
/// as 0.30000000000000004.
#[test]
fn moduli_refuse_what_they_cannot_represent() {
    refused(
        &["moduli", "--E", "1e308", "--nu", "0.2"],
        &["not a representable result", "E = 1e308, ν = 0.2"],
    );
    refused(
        &["moduli", "--E", "1e-320", "--nu", "0.2"],
        &["--E = 1e-320 is subnormal", "2.2250738585072014e-308"],
    );
    refused(
        &["moduli", "--CN", "5", "--CV", "1", "--CD", "1", "--CT", "1"],
        &["--CN/--CT and --CV/--CD/--CT"],
    );
    let o = mohr(&["moduli", "--E", "30000", "--nu", "0.3", "--format", "json"]);
    let v = json(&o);
    assert_eq!(v["engineering"]["nu"].as_f64(), Some(0.3), "{v}");
    assert_eq!(v["engineering"]["E"].as_f64(), Some(30000.0), "{v}");
}

/// Writes `text` to a file of its own in the temporary directory.
fn temp_csv(name: &str, text: &str) -> PathBuf {
    let path = std::env::temp_dir().join(format!("mohr-{}-{name}", std::process::id()));
    std::fs::write(&path, text).expect("temp file");
    path
}

/// A force of 1e308 printed σ11 as `null`, k_N = 1e308 every isotropic
/// constant, with exit 0; a degenerate fabric reported E, ν without a word.
#[test]
fn homogenize_refuses_overflow_and_warns_of_a_singular_fabric() {
    let forces = temp_csv("forces.csv", "lx,ly,fx,fy\n1,0,1e308,0\n1,0,1e308,0\n");
    let stiff = temp_csv(
        "stiff.csv",
        "lx,ly,kn,kt\n1,0,1e308,1e308\n0,1,1e308,1e308\n",
    );
    let flat = temp_csv("flat.csv", "lx,ly,lz,kn,kt\n1,0,0,1,1\n0,1,0,1,1\n");
    for (file, parts) in [
        (&forces, ["the stress (eq. 12) is -inf", "the forces"]),
        (&stiff, ["not a finite number", "the stiffnesses kn,kt"]),
    ] {
        for format in ["text", "json"] {
            let f = file.to_str().expect("utf-8 path");
            refused(
                &["homogenize", f, "--volume", "1", "--format", format],
                &parts,
            );
        }
    }
    let o = mohr(&["homogenize", flat.to_str().expect("utf-8"), "--volume", "1"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let text = stdout(&o);
    let warning = text
        .find("warning: the fabric <n⊗n> is singular")
        .expect(&text);
    assert!(
        warning < text.find("nearest isotropic").expect(&text),
        "{text}"
    );
    for p in [forces, stiff, flat] {
        let _ = std::fs::remove_file(p);
    }
}
