//! End-to-end tests of `mohr drive` on the shipped load files.

use crate::common::mohr;

use mohr::core::Material;
use mohr::core::driver::LoadPath;
use mohr::verify::example43::{Problem, run};
use std::fs;
use std::path::{Path, PathBuf};

pub(crate) fn paths_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("docs/paths")
}

pub(crate) fn scratch(tag: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("mohr-drive-{tag}-{}", std::process::id()));
    let _ = fs::remove_dir_all(&dir);
    dir
}

/// The numbers of column `name` of a CSV.
pub(crate) fn column(csv: &str, name: &str) -> Vec<f64> {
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
    assert_eq!(
        names(&out),
        [
            "uniaxial-compression.directions.csv",
            "uniaxial-compression.history.csv"
        ]
    );
    let _ = fs::remove_dir_all(&out);
}

/// Every shipped path, 2-D and 3-D, runs as written (its own rule, or the
/// default): exit 0, one summary line, one history row per step with the
/// columns of its dimension, one directions row per direction, and every
/// strain-controlled component of the last segment at its target.
#[test]
fn every_shipped_path_runs() {
    let out = scratch("all");
    let mut seen = [0, 0];
    for entry in fs::read_dir(paths_dir()).expect("docs/paths") {
        let path = entry.expect("entry").path();
        if path.extension().is_none_or(|e| e != "toml") {
            continue;
        }
        let o = drive_into(&path, &out, &[]);
        assert!(
            o.status.success(),
            "{}: {}",
            path.display(),
            String::from_utf8_lossy(&o.stderr)
        );
        assert_eq!(String::from_utf8_lossy(&o.stdout).lines().count(), 1);
        let text = fs::read_to_string(&path).expect("path file");
        let (load, _) = run_parts(&text);
        let stem = path
            .file_stem()
            .expect("stem")
            .to_string_lossy()
            .into_owned();
        let history = fs::read_to_string(out.join(format!("{stem}.history.csv"))).expect("history");
        let dirs = fs::read_to_string(out.join(format!("{stem}.directions.csv"))).expect("dirs");
        let two = load.dim == Some(2);
        let names: &[&str] = if two {
            &["11", "22", "12"]
        } else {
            &["11", "22", "33", "23", "13", "12"]
        };
        let header: Vec<String> = ["step", "segment"]
            .into_iter()
            .map(String::from)
            .chain(names.iter().map(|n| format!("eps{n}")))
            .chain(names.iter().map(|n| format!("sig{n}")))
            .chain(
                ["iterations", "substeps", "residual", "sliding", "open"]
                    .into_iter()
                    .map(String::from),
            )
            .collect();
        assert_eq!(history.lines().next(), Some(header.join(",").as_str()));
        assert_eq!(history.lines().count() - 1, load.steps(), "{stem}");
        let n_header = if two {
            "n1,n2,gamma,opening"
        } else {
            "n1,n2,n3,gamma,opening"
        };
        assert_eq!(dirs.lines().next(), Some(n_header));
        let rule = text
            .lines()
            .find_map(|l| l.strip_prefix("rule = \""))
            .map_or("bazant-oh:21", |r| r.trim_end_matches('"'));
        let directions = if two {
            mohr::quadrature::registry::circle(rule)
                .expect("rule")
                .directions()
                .expect("pairs")
                .len()
        } else {
            mohr::quadrature::registry::sphere(rule)
                .expect("rule")
                .directions()
                .expect("pairs")
                .len()
        };
        assert_eq!(dirs.lines().count() - 1, directions, "{stem}");
        // The last step's strain is start + (target - start)·1 in Mandel
        // components, scaled back by 1/√2 off the diagonal: a few roundings,
        // each ≤ ε_mach of the largest strain target of the path; 8 ε_mach
        // of it bounds them.
        let largest = load
            .segments
            .iter()
            .flat_map(|s| s.strain.values())
            .fold(0.0f64, |m, v| m.max(v.abs()));
        let last = load.segments.last().expect("a segment");
        for (key, target) in &last.strain {
            let got = *column(&history, &format!("eps{key}"))
                .last()
                .expect("a row");
            assert!(
                (got - target).abs() <= 8.0 * f64::EPSILON * largest,
                "{stem} eps{key}: {got}"
            );
        }
        seen[usize::from(two)] += 1;
    }
    assert!(
        seen[0] >= 4 && seen[1] >= 2,
        "expected 4 shipped 3-D and 2 shipped 2-D paths, found {seen:?}"
    );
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

/// The load path and the material of a run file (its `rule` and
/// `[material]` are not load-path fields).
pub(crate) fn run_parts(text: &str) -> (LoadPath, Material) {
    let mut table: toml::Table = toml::from_str(text).expect("toml");
    table.remove("rule");
    let material = table
        .remove("material")
        .expect("[material]")
        .try_into()
        .expect("material");
    (table.try_into().expect("a load path"), material)
}

/// `mohr drive FILE --out OUT EXTRA…`.
pub(crate) fn drive_into(file: &Path, out: &Path, extra: &[&str]) -> std::process::Output {
    let mut args = vec![
        "drive",
        file.to_str().expect("utf-8"),
        "--out",
        out.to_str().expect("utf-8"),
    ];
    args.extend_from_slice(extra);
    mohr(&args)
}

pub(crate) fn names(dir: &Path) -> Vec<String> {
    let mut names: Vec<String> = fs::read_dir(dir)
        .expect("dir")
        .map(|e| e.expect("entry").file_name().to_string_lossy().into_owned())
        .collect();
    names.sort();
    names
}

/// A path file `name.toml` in `dir` with one segment and E 30000, ν 0.2, φ 30, Y 0.
fn path_file(dir: &Path, name: &str, segment: &str) -> PathBuf {
    fs::create_dir_all(dir).expect("scratch dir");
    let file = dir.join(format!("{name}.toml"));
    fs::write(
        &file,
        format!(
            "name = \"{name}\"\n[material]\nyoung = 30000.0\npoisson = 0.2\nfriction = 30.0\n[[segment]]\n{segment}\n"
        ),
    )
    .expect("write path");
    file
}

const TENSION: &str = "steps = 20\nstrain = { \"12\" = 0.0, \"13\" = 0.0, \"23\" = 0.0 }\nstress = { \"11\" = 1.0, \"22\" = 1.0, \"33\" = 1.0 }";

fn shear(steps: u64) -> String {
    format!(
        "steps = {steps}\nstrain = {{ \"11\" = 0.0, \"22\" = 0.0, \"33\" = 0.0, \"12\" = 1e-3, \"13\" = 0.0, \"23\" = 0.0 }}"
    )
}

/// Issue 10, findings 1 and 5: a mean tension on a cohesionless material used
/// to exit 0 with a runaway strain; and a diverging run replaced a good
/// history of the same name by a header-only file. Now: exit 1, the user's
/// files untouched, the steps done in STEM.incomplete.*.
#[test]
fn a_run_that_fails_keeps_the_earlier_result_and_writes_the_steps_done_apart() {
    let dir = scratch("tension");
    let file = path_file(&dir, "tension", TENSION);
    let out = dir.join("out");
    fs::create_dir_all(&out).expect("out");
    fs::write(out.join("tension.history.csv"), "good history\n").expect("write");
    fs::write(out.join("tension.directions.csv"), "good directions\n").expect("write");
    let o = drive_into(&file, &out, &[]);
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(1), "{err}");
    assert!(
        err.contains("step 1 (segment 1) did not converge") && err.contains("incomplete"),
        "{err}"
    );
    assert_eq!(
        fs::read_to_string(out.join("tension.history.csv")).expect("kept"),
        "good history\n"
    );
    assert_eq!(
        fs::read_to_string(out.join("tension.directions.csv")).expect("kept"),
        "good directions\n"
    );
    let partial = fs::read_to_string(out.join("tension.incomplete.history.csv")).expect("partial");
    assert!(partial.starts_with("step,segment,"), "{partial}");
    assert_eq!(
        names(&out),
        [
            "tension.directions.csv",
            "tension.history.csv",
            "tension.incomplete.directions.csv",
            "tension.incomplete.history.csv"
        ]
    );
    let _ = fs::remove_dir_all(&dir);
}

/// Issue 10: a later successful run removes the `STEM.incomplete.*.csv` of an
/// earlier failed run of the same stem (superseded by the complete result),
/// and says so; other files in --out stay.
#[test]
fn a_successful_run_removes_the_stale_incomplete_files_and_says_so() {
    let dir = scratch("stale");
    let file = path_file(&dir, "point", TENSION);
    let out = dir.join("out");
    fs::create_dir_all(&out).expect("out");
    fs::write(out.join("other.incomplete.history.csv"), "not ours\n").expect("write");
    assert_eq!(drive_into(&file, &out, &[]).status.code(), Some(1));
    assert!(out.join("point.incomplete.history.csv").is_file());
    let file = path_file(&dir, "point", &shear(5));
    let o = drive_into(&file, &out, &[]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let said = String::from_utf8_lossy(&o.stdout);
    assert_eq!(said.lines().count(), 1, "one line: {said}");
    for kind in ["history", "directions"] {
        let stale = out.join(format!("point.incomplete.{kind}.csv"));
        assert!(
            said.contains(&format!(
                "removed {} of an earlier failed run",
                stale.display()
            )),
            "{said}"
        );
    }
    assert_eq!(
        names(&out),
        [
            "other.incomplete.history.csv",
            "point.directions.csv",
            "point.history.csv"
        ]
    );
    let _ = fs::remove_dir_all(&dir);
}

/// Issue 10, found by the property of `drive_property`: the Newton update
/// moved the strain-controlled components by the rounding of the linear
/// solve (ε11 ended 2.2e-16 off its target 1.1687931785228486e-3). They are
/// now set, not solved for: exactly the target at the end of a first segment.
#[test]
fn strain_controlled_components_end_exactly_at_their_targets() {
    let dir = scratch("exact");
    let segment = "steps = 1\nstrain = { \"11\" = 0.0011687931785228486, \"13\" = 3.757268204693335e-6, \"22\" = 0.0, \"23\" = 0.0, \"33\" = 0.0 }\nstress = { \"12\" = 3000.0 }";
    fs::create_dir_all(&dir).expect("scratch dir");
    let file = dir.join("exact.toml");
    fs::write(
        &file,
        format!(
            "name = \"exact\"\n[material]\nyoung = 30000.0\npoisson = 0.0\nfriction = 0.5\n[[segment]]\n{segment}\n"
        ),
    )
    .expect("write path");
    let out = dir.join("out");
    let o = drive_into(&file, &out, &["--rule", "bazant-oh:21"]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let history = fs::read_to_string(out.join("exact.history.csv")).expect("history");
    assert_eq!(column(&history, "eps11"), [0.0011687931785228486]);
    for zero in ["eps22", "eps33", "eps23"] {
        assert_eq!(column(&history, zero), [0.0], "{zero}");
    }
    let _ = fs::remove_dir_all(&dir);
}

/// Issue 10, found by the property of `drive_property`: a path with no
/// stress-controlled component and a strain whose stress overflows (ε33 =
/// 8.856e188 makes the yield function's squares overflow) ended exit 0
/// with NaN stresses: no residual to miss. A non-finite stress is no
/// solution: exit 1, nothing written but the (empty) steps done apart.
#[test]
fn a_stress_that_overflows_is_a_failure_not_exit_0() {
    let dir = scratch("overflow");
    let file = path_file(
        &dir,
        "overflow",
        "steps = 1\nstrain = { \"11\" = 0.0, \"22\" = 0.0, \"33\" = 8.85616926825544e188, \"12\" = 0.0, \"13\" = 0.0, \"23\" = 0.0 }",
    );
    let out = dir.join("out");
    let o = drive_into(&file, &out, &[]);
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(1), "{err}");
    assert!(err.contains("step 1 (segment 1) did not converge"), "{err}");
    assert!(!out.join("overflow.history.csv").exists());
    let _ = fs::remove_dir_all(&dir);
}

/// Issue 10, findings 5 and 8: outputs that cannot be written are refused
/// before the computation (a regular file as --out; a directory where one of
/// the two files goes, which left the history replaced and the directions
/// not), and a 2-D rule is named as such.
#[test]
fn outputs_and_rules_are_checked_before_the_run() {
    let dir = scratch("checks");
    let file = path_file(&dir, "shear", &shear(5));
    let regular = dir.join("regular");
    fs::write(&regular, "mine\n").expect("write");
    let o = drive_into(&file, &regular, &[]);
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(2), "{err}");
    assert!(err.contains("not a directory"), "{err}");
    assert_eq!(fs::read_to_string(&regular).expect("kept"), "mine\n");

    let out = dir.join("out");
    fs::create_dir_all(out.join("shear.directions.csv")).expect("dir in the way");
    fs::write(out.join("shear.history.csv"), "good\n").expect("write");
    let o = drive_into(&file, &out, &[]);
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(2), "{err}");
    assert!(err.contains("shear.directions.csv: a directory"), "{err}");
    assert_eq!(
        fs::read_to_string(out.join("shear.history.csv")).expect("kept"),
        "good\n"
    );
    assert_eq!(names(&out), ["shear.directions.csv", "shear.history.csv"]);

    let o = drive_into(&file, &dir.join("c"), &["--rule", "circle:3"]);
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(2), "{err}");
    assert!(
        err.contains("circle:3") && err.contains("2-D") && err.contains("sphere"),
        "{err}"
    );
    assert!(!dir.join("c").exists());
    let _ = fs::remove_dir_all(&dir);
}

/// Issue 10, finding 7: `steps = 999999999999` (a typo) used to run until
/// memory ran out. Refused at once, with the limit and the flag named.
#[test]
fn a_path_too_long_is_refused_unless_asked() {
    let dir = scratch("long");
    let file = path_file(&dir, "long", &shear(999_999_999_999));
    let out = dir.join("out");
    let o = drive_into(&file, &out, &[]);
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(2), "{err}");
    assert!(
        err.contains("999999999999 steps") && err.contains("--allow-large"),
        "{err}"
    );
    assert!(!out.exists());
    let _ = fs::remove_dir_all(&dir);
}

/// Issue 10, finding 6: SIGTERM while running used to leave a temporary of
/// the history behind and lose every step done. Now the steps done are kept
/// in STEM.incomplete.*, no temporary is left, and the exit code is 130.
#[cfg(unix)]
#[test]
fn sigterm_keeps_the_steps_done_and_leaves_no_temporary() {
    use std::process::{Command, Stdio};
    use std::time::{Duration, Instant};
    let dir = scratch("sigterm");
    let file = path_file(&dir, "shear", &shear(1_000_000));
    let out = dir.join("out");
    let mut child = Command::new(env!("CARGO_BIN_EXE_mohr"))
        .args([
            "drive",
            file.to_str().expect("utf-8"),
            "--out",
            out.to_str().expect("utf-8"),
        ])
        .stdout(Stdio::null())
        .stderr(Stdio::piped())
        .spawn()
        .expect("mohr starts");
    // Wait until steps are being written (the temporary has grown).
    let tmp = out.join(format!(".shear.history.csv.mohr-{}.tmp", child.id()));
    let start = Instant::now();
    while fs::metadata(&tmp).map_or(0, |m| m.len()) < 100_000 {
        assert!(start.elapsed() < Duration::from_secs(60), "no progress");
        assert!(child.try_wait().expect("wait").is_none(), "ended early");
        std::thread::sleep(Duration::from_millis(10));
    }
    let killed = Command::new("kill")
        .args(["-TERM", &child.id().to_string()])
        .status()
        .expect("kill runs");
    assert!(killed.success());
    let o = child.wait_with_output().expect("mohr ends");
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(130), "{err}");
    assert!(err.contains("interrupted after step"), "{err}");
    assert_eq!(
        names(&out),
        [
            "shear.incomplete.directions.csv",
            "shear.incomplete.history.csv"
        ]
    );
    let partial = fs::read_to_string(out.join("shear.incomplete.history.csv")).expect("partial");
    let rows = partial.lines().count() - 1;
    assert!(rows > 100, "{rows} steps kept");
    // Every step done is there, complete, in order.
    for (k, line) in partial.lines().skip(1).enumerate() {
        assert!(line.starts_with(&format!("{},1,", k + 1)), "{line}");
        assert_eq!(line.split(',').count(), 19, "{line}");
    }
    let _ = fs::remove_dir_all(&dir);
}
