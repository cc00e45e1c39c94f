//! The CLI-level property of `mohr drive` (issue 10): for arbitrary load
//! paths and materials, run by the real binary,
//! - exit 0 ⇒ in `STEM.history.csv`, at the last step of every segment,
//!   every strain-controlled component equals its target (to the rounding
//!   [`STRAIN_ROUNDING`]) and every
//!   stress-controlled one is within [`Options::tolerance`] ×
//!   [`stress_scale`] of it (both read from `mohr_core::driver`, the
//!   contract of [`mohr::core::driver::drive`]);
//! - exit ≠ 0 ⇒ exit 1 or 2, one line on stderr that names the cause, and no
//!   `STEM.history.csv` / `STEM.directions.csv` created or replaced.
//!
//! The paths mix strain- and stress-controlled components freely (1–3
//! segments, mean tension included, so cohesionless materials must refuse
//! what they cannot carry), with magnitudes from 1e-12 to 1e-1 of a strain
//! (stresses in units of E), now and then tiny (1e-300) or huge (up to
//! 1e306, whose stresses overflow), and materials up to the edges of their ranges
//! (ν → -1 and ν → 1/4, φ → 0° and 90°, E from 1e-3 to 1e9, negative
//! hardening), some just outside them. Seeded: the same [`CASES`] cases on
//! every run; the test prints how many exited 0 and how many were refused,
//! and requires both branches to be exercised.

use mohr::core::Material;
use mohr::core::driver::{LoadPath, Options, STRAIN_ROUNDING, Segment, stress_scale};
use mohr::core::plasticity::Model;
use mohr::quadrature::registry;
use proptest::prelude::*;
use proptest::test_runner::{Config, RngAlgorithm, TestCaseError, TestRng, TestRunner};
use std::cell::Cell;
use std::collections::BTreeMap;
use std::fs;
use std::path::{Path, PathBuf};
use std::process::Command;

/// Cases run (each one run of the binary).
const CASES: u32 = 400;

/// The seed of the cases.
const SEED: [u8; 32] = *b"mohr drive: exit 0 => targets me";

/// The component names of a 3-D path, as the path and the CSV write them.
const COMPONENTS: [&str; 6] = ["11", "22", "33", "23", "13", "12"];

/// One generated run: the `[material]` table's text, the path, the rule.
#[derive(Debug, Clone)]
struct Run {
    material: String,
    path: LoadPath,
    rule: &'static str,
}

/// A magnitude from 1e-12 to 1e-1, now and then one from 1e-300 to 1e-200
/// or from 1e100 to 1e306, or zero, with either sign.
fn magnitude() -> impl Strategy<Value = f64> {
    let exponent = prop_oneof![
        12 => -12.0f64..-1.0,
        1 => -300.0f64..-200.0,
        1 => 100.0f64..306.0,
    ];
    prop_oneof![
        1 => Just(0.0),
        6 => (exponent, any::<bool>())
            .prop_map(|(e, neg)| if neg { -(10f64.powf(e)) } else { 10f64.powf(e) }),
    ]
}

fn material() -> impl Strategy<Value = (String, f64)> {
    let young = prop_oneof![2 => Just(30000.0), 3 => (-3.0f64..9.0).prop_map(|e| 10f64.powf(e))];
    let poisson = prop_oneof![
        4 => -0.99f64..0.2499,
        1 => Just(0.2),
        1 => Just(-0.9999999999),
        1 => Just(0.2499999999),
        1 => Just(0.25),
    ];
    let friction = prop_oneof![
        4 => 0.5f64..89.5,
        1 => Just(1e-6),
        1 => Just(89.9999),
    ];
    // Y as a fraction of E: cohesionless (0) half of the time.
    let yield_ratio = prop_oneof![1 => Just(0.0), 1 => (-6.0f64..-2.0).prop_map(|e| 10f64.powf(e))];
    // H as a fraction of E: ideal plasticity, softening (some beyond -C_T) or hardening.
    let hardening = prop_oneof![2 => Just(0.0), 1 => -0.5f64..1.0];
    (young, poisson, friction, yield_ratio, any::<bool>(), hardening).prop_map(
        |(e, nu, phi, y, associated, h)| {
            let flow = if associated {
                "associated"
            } else {
                "non-associated"
            };
            let text = format!(
                "young = {e:?}\npoisson = {nu:?}\nfriction = {phi:?}\nyield = {:?}\nflow = \"{flow}\"\nhardening = {:?}\n",
                y * e,
                h * e
            );
            (text, e)
        },
    )
}

/// A segment: each component stress controlled or strain controlled, with
/// its target (stresses in units of `young`).
fn segment(young: f64) -> impl Strategy<Value = Segment> {
    (
        1usize..=6,
        prop::collection::vec((prop::bool::weighted(0.5), magnitude()), 6),
    )
        .prop_map(move |(steps, parts)| {
            let mut strain = BTreeMap::new();
            let mut stress = BTreeMap::new();
            for (name, (by_stress, m)) in COMPONENTS.iter().zip(parts) {
                if by_stress {
                    // In units of E, unless that overflows.
                    let sigma = if (m * young).is_finite() {
                        m * young
                    } else {
                        m
                    };
                    stress.insert((*name).to_string(), sigma);
                } else {
                    strain.insert((*name).to_string(), m);
                }
            }
            Segment {
                steps,
                strain,
                stress,
            }
        })
}

fn run() -> impl Strategy<Value = Run> {
    material().prop_flat_map(|(material, young)| {
        (
            prop::collection::vec(segment(young), 1..=3),
            prop::sample::select(vec!["bazant-oh:21", "lebedev:7", "lebedev:5"]),
        )
            .prop_map(move |(segments, rule)| Run {
                material: material.clone(),
                path: LoadPath {
                    name: "property".into(),
                    dim: None,
                    segments,
                },
                rule,
            })
    })
}

/// The rows of the history CSV: its header and its fields.
fn table(csv: &str) -> (Vec<String>, Vec<Vec<f64>>) {
    let mut lines = csv.lines();
    let header = lines
        .next()
        .unwrap_or_default()
        .split(',')
        .map(String::from)
        .collect();
    let rows = lines
        .map(|l| {
            l.split(',')
                .map(|x| x.parse::<f64>().expect("a number in the history"))
                .collect()
        })
        .collect();
    (header, rows)
}

/// The stated tolerance of the stress-controlled components of `run`:
/// [`Options::tolerance`] × [`stress_scale`] on the model the binary builds.
fn stress_tolerance(run: &Run) -> f64 {
    let material: Material = toml::from_str(&run.material).expect("the material table");
    let law = material.law().expect("a material the binary accepted");
    let rule = registry::sphere(run.rule).expect("a rule the binary accepted");
    let points = rule.directions().unwrap_or(&rule);
    let model = Model::microplane_on_rule(points, law).expect("a model the binary built");
    Options::default().tolerance * stress_scale(&model, &run.path).expect("a valid path")
}

/// Checks the history of a run that exited 0: every field finite, and the
/// targets met at the end of every segment.
fn check_history(run: &Run, csv: &str) -> Result<(), TestCaseError> {
    let (header, rows) = table(csv);
    let col = |name: &str| header.iter().position(|h| h == name).expect("a column");
    let (step, segment) = (col("step"), col("segment"));
    let steps: usize = run.path.segments.iter().map(|s| s.steps).sum();
    prop_assert_eq!(rows.len(), steps, "one row per step");
    for (k, row) in rows.iter().enumerate() {
        prop_assert!(
            row.iter().all(|x| x.is_finite()),
            "step {}: a non-finite field on exit 0: {:?}",
            k + 1,
            row
        );
    }
    let tolerance = stress_tolerance(run);
    let mut last = 0;
    for (s, seg) in run.path.segments.iter().enumerate() {
        let first = last;
        last += seg.steps;
        let row = &rows[last - 1];
        prop_assert_eq!(row[step], last as f64);
        prop_assert_eq!(row[segment], (s + 1) as f64);
        for (name, &target) in &seg.strain {
            let c = col(&format!("eps{name}"));
            let (got, start) = (row[c], if s == 0 { 0.0 } else { rows[first - 1][c] });
            let bound = STRAIN_ROUNDING * target.abs().max(start.abs());
            prop_assert!(
                (got - target).abs() <= bound,
                "segment {} strain {}: {:e} for target {:e}, off by {:e} > {:e}",
                s + 1,
                name,
                got,
                target,
                (got - target).abs(),
                bound
            );
        }
        for (name, &target) in &seg.stress {
            let got = row[col(&format!("sig{name}"))];
            prop_assert!(
                (got - target).abs() <= tolerance,
                "segment {} stress {}: {} for target {}, off by {:e} > {:e}",
                s + 1,
                name,
                got,
                target,
                (got - target).abs(),
                tolerance
            );
        }
    }
    Ok(())
}

/// Runs one case in `dir`: exit 0 checks the history; any other exit the
/// message and that the earlier files (written in every other case) are as
/// they were. Returns the exit code.
fn check(run: &Run, dir: &Path, case: u32) -> Result<usize, TestCaseError> {
    let _ = fs::remove_dir_all(dir);
    fs::create_dir_all(dir).expect("scratch dir");
    let file = dir.join("case.toml");
    let toml = run.path.to_toml().expect("finite targets");
    fs::write(&file, format!("{toml}\n[material]\n{}", run.material)).expect("write");
    let out = dir.join("out");
    let earlier = case.is_multiple_of(2);
    let outputs = ["case.history.csv", "case.directions.csv"].map(|n| out.join(n));
    if earlier {
        fs::create_dir_all(&out).expect("out");
        for f in &outputs {
            fs::write(f, "an earlier run's result\n").expect("write");
        }
    }
    let o = Command::new(env!("CARGO_BIN_EXE_mohr"))
        .arg("drive")
        .arg(&file)
        .args(["--rule", run.rule, "--out"])
        .arg(&out)
        .output()
        .expect("mohr runs");
    let err = String::from_utf8_lossy(&o.stderr);
    match o.status.code() {
        Some(0) => {
            let csv = fs::read_to_string(&outputs[0]).expect("a history on exit 0");
            check_history(run, &csv)?;
            prop_assert!(outputs[1].is_file());
            Ok(0)
        }
        Some(code @ (1 | 2)) => {
            prop_assert_eq!(err.lines().count(), 1, "one line: {}", err);
            prop_assert!(err.starts_with("mohr: "), "{}", err);
            // The cause: the input it comes from, or the step that failed.
            let cause = if code == 1 {
                "did not converge"
            } else {
                "case.toml"
            };
            prop_assert!(
                err.contains(cause),
                "exit {}: `{}` missing: {}",
                code,
                cause,
                err
            );
            for f in &outputs {
                if earlier {
                    prop_assert_eq!(
                        fs::read_to_string(f).expect("the earlier file"),
                        "an earlier run's result\n",
                        "{} replaced by a failed run",
                        f.display()
                    );
                } else {
                    prop_assert!(!f.exists(), "{} created by a failed run", f.display());
                }
            }
            Ok(if code == 1 { 1 } else { 2 })
        }
        other => Err(TestCaseError::fail(format!(
            "exit {other:?} (only 0, 1 and 2 here): {err}"
        ))),
    }
}

#[test]
fn exit_zero_means_every_prescribed_component_is_met() {
    let dir: PathBuf =
        std::env::temp_dir().join(format!("mohr-drive-property-{}", std::process::id()));
    let config = Config {
        cases: CASES,
        failure_persistence: None,
        rng_algorithm: RngAlgorithm::ChaCha,
        ..Config::default()
    };
    let mut runner =
        TestRunner::new_with_rng(config, TestRng::from_seed(RngAlgorithm::ChaCha, &SEED));
    let case = Cell::new(0u32);
    // Cases by exit code: 0, 1 (a step the material cannot carry), 2 (refused input).
    let exits: [Cell<u32>; 3] = Default::default();
    let result = runner.run(&run(), |r| {
        case.set(case.get() + 1);
        let code = check(&r, &dir, case.get())?;
        exits[code].set(exits[code].get() + 1);
        Ok(())
    });
    let _ = fs::remove_dir_all(&dir);
    if let Err(e) = result {
        panic!("{e}");
    }
    let [ok, diverged, refused] = exits.map(|c| c.get());
    println!(
        "drive property: {CASES} cases: {ok} exit 0, {diverged} exit 1 (did not converge), {refused} exit 2 (input refused)"
    );
    // Every branch is exercised (a generator gone all-valid or all-invalid is a defect).
    assert!(
        ok >= CASES / 5 && diverged >= CASES / 10 && refused >= CASES / 10,
        "{ok} exit 0, {diverged} exit 1, {refused} exit 2 of {CASES}"
    );
}
