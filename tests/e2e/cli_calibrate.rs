//! `mohr calibrate` (issue 11, point 5) and the material card it writes,
//! read back by `mohr drive` (`[material] card = …`), in 2-D and 3-D.

use crate::cli_drive::{column, scratch};
use crate::common::mohr;
use serde_json::Value;
use std::fs;
use std::path::{Path, PathBuf};

/// A deterministic uniform number in [0, 1) (a 64-bit LCG, Knuth's MMIX constants).
struct Lcg(u64);

impl Lcg {
    fn next(&mut self) -> f64 {
        self.0 = self
            .0
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (self.0 >> 11) as f64 / (1u64 << 53) as f64
    }
}

/// A random anisotropic network of `contacts` contacts in `dim` dimensions:
/// branch directions of a Gaussian stretched by `stretch` along the last
/// axis, lengths in [0.8, 1.6), kn in [0.5, 1.5), kt in [0.2, 0.6); written
/// as the CSV `lx,ly[,lz],kn,kt` (`{:?}`, round-trip exact).
fn network(dir: &Path, name: &str, dim: usize, contacts: usize, stretch: f64) -> PathBuf {
    fs::create_dir_all(dir).expect("scratch dir");
    let mut rng = Lcg(0x5eed + dim as u64);
    let mut gauss = || {
        // Box–Muller.
        let (u, v) = (rng.next().max(1e-300), rng.next());
        (-2.0 * u.ln()).sqrt() * (std::f64::consts::TAU * v).cos()
    };
    let axes = ["lx", "ly", "lz"];
    let mut csv = format!("{},kn,kt\n", axes[..dim].join(","));
    let mut lengths = Lcg(7 + dim as u64);
    for _ in 0..contacts {
        let v: Vec<f64> = (0..dim)
            .map(|i| gauss() * if i + 1 == dim { stretch } else { 1.0 })
            .collect();
        let norm = v.iter().map(|x| x * x).sum::<f64>().sqrt().max(1e-9);
        let l = 0.8 + 0.8 * lengths.next();
        let row: Vec<String> = v.iter().map(|x| format!("{:?}", x / norm * l)).collect();
        csv += &format!(
            "{},{:?},{:?}\n",
            row.join(","),
            0.5 + lengths.next(),
            0.2 + 0.4 * lengths.next()
        );
    }
    let file = dir.join(format!("{name}.csv"));
    fs::write(&file, csv).expect("write network");
    file
}

fn calibrate(file: &Path, extra: &[&str]) -> std::process::Output {
    let mut args = vec!["calibrate", file.to_str().expect("utf-8")];
    args.extend_from_slice(extra);
    mohr(&args)
}

fn json(o: &std::process::Output) -> Value {
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    serde_json::from_slice(&o.stdout).expect("JSON")
}

fn stderr(o: &std::process::Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

/// The `mandel` array of `v[key]` as rows.
fn mandel(v: &Value, key: &str) -> Vec<Vec<f64>> {
    v[key]["mandel"]
        .as_array()
        .expect("mandel rows")
        .iter()
        .map(|r| {
            r.as_array()
                .expect("row")
                .iter()
                .map(|x| x.as_f64().expect("number"))
                .collect()
        })
        .collect()
}

/// $\|A - B\|_F / \|B\|_F$.
fn relative(a: &[Vec<f64>], b: &[Vec<f64>]) -> f64 {
    let (mut d, mut n) = (0.0, 0.0);
    for (ra, rb) in a.iter().zip(b) {
        for (x, y) in ra.iter().zip(rb) {
            d += (x - y) * (x - y);
            n += y * y;
        }
    }
    (d / n).sqrt()
}

/// Order 4 on a rule of degree ≥ 8 reproduces eq. 16 to rounding; a rule of
/// degree 5 does not, and the warning says why and which rules suffice.
#[test]
fn order_four_identity_holds_on_a_rule_of_degree_eight_and_warns_below() {
    let dir = scratch("calibrate-identity");
    for (dim, good, low, volume) in [
        (3, "lebedev:9", "lebedev:5", "100"),
        (2, "circle:16", "circle:6", "50"),
    ] {
        let file = network(&dir, &format!("net{dim}"), dim, 400, 2.0);
        let o = calibrate(
            &file,
            &[
                "--volume", volume, "--rule", good, "--order", "4", "--format", "json",
            ],
        );
        let v = json(&o);
        assert!(!stderr(&o).contains("warning"), "{}", stderr(&o));
        let (net, model) = (mandel(&v, "network_voigt"), mandel(&v, "model_voigt"));
        let m = if dim == 3 { 6 } else { 3 };
        assert_eq!((net.len(), net[0].len()), (m, m));
        let rel = relative(&model, &net);
        assert!(rel <= 1e-12, "D = {dim}, {good}: {rel:e}");
        assert!(v["relative_difference"].as_f64().expect("diff") <= 1e-12);
        assert_eq!(v["dim"], dim);
        assert_eq!(v["required_degree"], 8);
        assert_eq!(v["directions"], "branch vectors lx,ly[,lz]");
        let aniso = v["fabric"]["count"]["dev_F2_relative"]
            .as_f64()
            .expect("measure");
        assert!(aniso > 0.1, "the network is anisotropic: {aniso}");

        let o = calibrate(
            &file,
            &[
                "--volume", volume, "--rule", low, "--order", "4", "--format", "json",
            ],
        );
        let v = json(&o);
        let rel = relative(&mandel(&v, "model_voigt"), &mandel(&v, "network_voigt"));
        assert!(rel > 1e-6, "D = {dim}, {low}: {rel:e}");
        let e = stderr(&o);
        assert!(
            e.contains("warning")
                && e.contains("quadrature error")
                && e.contains("needs degree 8")
                && e.contains("rules that suffice"),
            "{e}"
        );
    }
}

#[test]
fn text_output_names_the_directions_fabric_and_both_tensors() {
    let dir = scratch("calibrate-text");
    let file = network(&dir, "net", 3, 200, 1.5);
    let o = calibrate(
        &file,
        &["--volume", "80", "--rule", "lebedev:11", "--order", "6"],
    );
    assert!(o.status.success(), "{}", stderr(&o));
    let t = String::from_utf8_lossy(&o.stdout);
    for s in [
        "D = 3, 200 contacts, V = 80; directions: branch vectors",
        "rule lebedev:11 (50 points, certified degree 11); calibration: order-6 expansion",
        "|dev F2|/|F2| = ",
        "|dev F4|/|F4| = ",
        "Kanatani D0 = ",
        "network Voigt tensor (eq. 16)",
        "model Voigt tensor (eq. 47",
        "relative difference |C_model - C_network|/|C_network| (Frobenius) = ",
    ] {
        assert!(t.contains(s), "missing {s:?} in\n{t}");
    }
    // Order 6 needs degree 10: lebedev:11 suffices, no warning.
    assert!(!stderr(&o).contains("warning"), "{}", stderr(&o));
}

#[test]
fn bins_calibrate_and_state_the_discretisation() {
    let dir = scratch("calibrate-bins");
    for (dim, rule, volume) in [(3, "lebedev:11", "100"), (2, "circle:32", "50")] {
        let file = network(&dir, &format!("net{dim}"), dim, 300, 2.0);
        let o = calibrate(
            &file,
            &[
                "--volume", volume, "--rule", rule, "--bins", "--format", "json",
            ],
        );
        let v = json(&o);
        assert_eq!(v["calibration"]["kind"], "bins");
        assert!(v["required_degree"].is_null());
        let rel = relative(&mandel(&v, "model_voigt"), &mandel(&v, "network_voigt"));
        assert!(rel > 0.0 && rel < 0.5, "D = {dim}: {rel}");
        assert!(stderr(&o).contains("discretisation"), "{}", stderr(&o));
    }
}

/// A path file `name.toml` in `dir` naming `card` with the plastic
/// parameters, plus `extra` lines in `[material]` and a `head`.
fn card_path(dir: &Path, name: &str, head: &str, extra: &str, segment: &str) -> PathBuf {
    let file = dir.join(format!("{name}.toml"));
    fs::write(
        &file,
        format!(
            "name = \"{name}\"\n{head}\n[material]\ncard = \"card.toml\"\nfriction = 30.0\nyield = 1e6\n{extra}\n[[segment]]\n{segment}\n"
        ),
    )
    .expect("write path");
    file
}

/// calibrate → card → drive: exit 0, and the first (elastic) step's stress
/// is `model_voigt · ε`. Tolerance: both sides sum N direction terms
/// (and the matrix product M more), each term bounded by
/// $S = \sum_d D\,w_d(C_N + C_T)\,\|\boldsymbol\varepsilon\|_F$, so each
/// computed component is within $(N + M)\,u\,S$ of the exact one ($u$ the
/// unit roundoff, recursive summation); twice that, times 4 for the √2 of
/// the Mandel scaling and the products inside a term, bounds the difference.
#[test]
fn card_round_trip_drive_starts_on_the_calibrated_tensor() {
    for (dim, rule, volume, segment, eps) in [
        (
            3,
            "lebedev:9",
            "100",
            "steps = 4\nstrain = { \"11\" = -1e-3, \"22\" = 2e-4, \"33\" = 0.0, \"12\" = 5e-4, \"13\" = 1e-4, \"23\" = -2e-4 }",
            [-1e-3, 2e-4, 0.0, -2e-4, 1e-4, 5e-4].to_vec(),
        ),
        (
            2,
            "circle:16",
            "50",
            "steps = 4\nstrain = { \"11\" = -1e-3, \"22\" = 2e-4, \"12\" = 5e-4 }",
            [-1e-3, 2e-4, 5e-4].to_vec(),
        ),
    ] {
        let dir = scratch(&format!("calibrate-card{dim}"));
        let file = network(&dir, "net", dim, 300, 2.0);
        let card = dir.join("card.toml");
        let (f, c) = (file.to_str().expect("utf-8"), card.to_str().expect("utf-8"));
        let o = mohr(&cal(
            f,
            volume,
            rule,
            &["--order", "4", "--format", "json", "--out", c],
        ));
        let v = json(&o);
        let text = fs::read_to_string(&card).expect("card written");
        assert!(text.starts_with("# mohr material card"), "{text}");
        assert!(
            text.contains(&format!("dim = {dim}")) && text.contains(rule),
            "{text}"
        );
        assert!(
            text.contains("order-4 expansion") && text.contains("net.csv"),
            "{text}"
        );
        // Recalibrating replaces the card mohr wrote.
        let o2 = mohr(&cal(f, volume, rule, &["--order", "4", "--out", c]));
        assert!(o2.status.success(), "{}", stderr(&o2));
        assert_eq!(fs::read_to_string(&card).expect("card"), text);

        let path = card_path(&dir, "run", "", "", segment);
        let out = dir.join("out");
        let o = mohr(&[
            "drive",
            path.to_str().expect("utf-8"),
            "--out",
            out.to_str().expect("utf-8"),
        ]);
        assert!(o.status.success(), "{}", stderr(&o));
        let stdout = String::from_utf8_lossy(&o.stdout);
        assert!(
            stdout.contains("card ") && stdout.contains("card.toml"),
            "{stdout}"
        );
        let history = fs::read_to_string(out.join("run.history.csv")).expect("history");
        assert_eq!(column(&history, "sliding")[0], 0.0, "elastic first step");

        // model_voigt · ε (Mandel), in tensor components.
        let c = mandel(&v, "model_voigt");
        let names: Vec<String> = v["mandel_order"]
            .as_array()
            .expect("order")
            .iter()
            .map(|x| x.as_str().expect("name").to_string())
            .collect();
        let m = names.len();
        let step = 0.25; // the first of 4 steps
        let scale: Vec<f64> = (0..m)
            .map(|a| if a < dim { 1.0 } else { 2f64.sqrt() })
            .collect();
        let e: Vec<f64> = (0..m).map(|a| eps[a] * step * scale[a]).collect();
        let card_v: toml::Value = toml::from_str(&text).expect("card TOML");
        let dirs = card_v["direction"].as_array().expect("directions");
        let n = dirs.len() as f64;
        let strain_norm = e.iter().map(|x| x * x).sum::<f64>().sqrt();
        let s: f64 = dirs
            .iter()
            .map(|d| {
                let f = |k: &str| d[k].as_float().expect("number");
                dim as f64 * f("w") * (f("c_n") + f("c_t"))
            })
            .sum::<f64>()
            * strain_norm;
        let tol = 8.0 * (n + m as f64) * f64::EPSILON / 2.0 * s;
        for a in 0..m {
            let expected: f64 = (0..m).map(|b| c[a][b] * e[b]).sum::<f64>() / scale[a];
            let got = column(&history, &format!("sig{}", names[a]))[0];
            assert!(
                (got - expected).abs() <= tol,
                "D = {dim}, sig{}: {got:e} vs {expected:e} (tol {tol:e})",
                names[a]
            );
        }
    }
}

#[test]
fn refusals_exit_two_with_the_fix() {
    let dir = scratch("calibrate-refuse");
    let file = network(&dir, "net", 3, 200, 2.0);
    let f = file.to_str().expect("utf-8");
    let refused = |args: &[&str], needles: &[&str]| {
        let o = mohr(args);
        let e = stderr(&o);
        assert_eq!(o.status.code(), Some(2), "{args:?}: {e}");
        for s in needles {
            assert!(e.contains(s), "{args:?}: missing {s:?} in {e}");
        }
        assert_eq!(e.lines().count(), 1, "{e}");
    };
    // A rule of the other dimension.
    refused(
        &cal(f, "100", "circle:16", &["--order", "4"]),
        &[
            "on the circle (2-D)",
            "network is 3-D",
            "give a rule on the sphere",
        ],
    );
    let discs = network(&dir, "discs", 2, 100, 2.0);
    refused(
        &cal(
            discs.to_str().expect("utf-8"),
            "50",
            "lebedev:9",
            &["--order", "4"],
        ),
        &[
            "on the sphere (3-D)",
            "network is 2-D",
            "give a rule on the circle",
        ],
    );
    // Both calibrations, or none.
    refused(
        &cal(f, "100", "lebedev:9", &["--order", "4", "--bins"]),
        &["cannot be used with"],
    );
    refused(&cal(f, "100", "lebedev:9", &[]), &["required"]);
    // A CSV written in the scratch directory, calibrated on lebedev:9.
    let refused_csv = |name: &str, csv: &str, volume: &str, order: &str, needles: &[&str]| {
        let path = dir.join(name);
        fs::write(&path, csv).expect("write");
        refused(
            &cal(
                path.to_str().expect("utf-8"),
                volume,
                "lebedev:9",
                &["--order", order],
            ),
            needles,
        );
    };
    // A negative order-2 expansion: every contact along z.
    let mut axial = String::from("lx,ly,lz,kn,kt\n");
    for i in 0..50 {
        let t = 1e-3 * f64::from(i);
        axial += &format!("{:?},0.0,{:?},1.0,0.5\n", t.sin(), t.cos());
    }
    refused_csv(
        "axial.csv",
        &axial,
        "10",
        "2",
        &["order-2 expansion", "negative", "--bins"],
    );
    // No stiffnesses.
    refused_csv(
        "bare.csv",
        "lx,ly,lz\n1.0,0.0,0.0\n0.0,1.0,0.0\n",
        "10",
        "4",
        &["kn,kt"],
    );
    // Overflowing weights: not a finite number.
    let huge = "lx,ly,lz,kn,kt\n1.0,0.0,0.0,1e308,1e308\n0.0,1.0,0.0,1e308,1e308\n0.0,0.0,1.0,1e308,1e308\n";
    refused_csv("huge.csv", huge, "1e-10", "4", &["not a finite number"]);
    // A rule with negative weights cannot make a card.
    let card = dir.join("card.toml");
    let c = card.to_str().expect("utf-8");
    refused(
        &cal(f, "100", "lebedev:13", &["--order", "4", "--out", c]),
        &["weights are positive"],
    );
    assert!(!card.exists());
    // --out onto a file mohr did not write.
    fs::write(&card, "mine\n").expect("write");
    refused(
        &cal(f, "100", "lebedev:9", &["--order", "4", "--out", c]),
        &["not a material card mohr wrote", "give another --out"],
    );
    assert_eq!(fs::read_to_string(&card).expect("kept"), "mine\n");
    fs::remove_file(&card).expect("remove");
    let o = calibrate(
        &file,
        &[
            "--volume",
            "100",
            "--rule",
            "lebedev:9",
            "--order",
            "4",
            "--out",
            c,
        ],
    );
    assert!(o.status.success(), "{}", stderr(&o));

    // drive with the card: the refusals.
    let seg = "steps = 2\nstrain = { \"11\" = -1e-3, \"22\" = 0.0, \"33\" = 0.0, \"12\" = 0.0, \"13\" = 0.0, \"23\" = 0.0 }";
    let out = dir.join("out");
    let o_ = out.to_str().expect("utf-8");
    let p = card_path(&dir, "young", "", "young = 30000.0", seg);
    refused(
        &["drive", p.to_str().expect("utf-8"), "--out", o_],
        &[
            "material.young beside material.card",
            "remove young and poisson",
        ],
    );
    let plain = card_path(&dir, "plain", "", "", seg);
    let pl = plain.to_str().expect("utf-8");
    refused(
        &["drive", pl, "--rule", "lebedev:9", "--out", o_],
        &["--rule lebedev:9 beside material.card", "remove --rule"],
    );
    let p = card_path(&dir, "filerule", "rule = \"lebedev:9\"", "", seg);
    refused(
        &["drive", p.to_str().expect("utf-8"), "--out", o_],
        &["rule = \"lebedev:9\" beside material.card", "remove `rule`"],
    );
    let p = card_path(
        &dir,
        "dim2",
        "dim = 2",
        "",
        "steps = 2\nstrain = { \"11\" = -1e-3, \"22\" = 0.0, \"12\" = 0.0 }",
    );
    refused(
        &["drive", p.to_str().expect("utf-8"), "--out", o_],
        &["dim = 2, but the card", "has dim = 3"],
    );
    // A card that does not validate: the weights, a normal.
    let good = fs::read_to_string(&card).expect("card");
    let first_w = good
        .lines()
        .find(|l| l.starts_with("w = "))
        .expect("a weight")
        .to_string();
    fs::write(&card, good.replacen(&first_w, "w = 0.5", 1)).expect("write");
    refused(
        &["drive", pl, "--out", o_],
        &["card", "the weights w sum to", "summing to 1"],
    );
    fs::write(
        &card,
        good.replacen("n = [1.0, 0.0, 0.0]", "n = [1.1, 0.0, 0.0]", 1),
    )
    .expect("write");
    refused(
        &["drive", pl, "--out", o_],
        &["direction 1", "|n| = 1.1", "unit normal"],
    );
    fs::write(&card, good.replacen("c_n = ", "c_n = -", 1)).expect("write");
    refused(
        &["drive", pl, "--out", o_],
        &["direction 1", "c_n = -", "positive finite"],
    );
    fs::remove_file(&card).expect("remove");
    refused(
        &["drive", pl, "--out", o_],
        &[
            "the card ",
            "cannot read it",
            "relative to that file's directory",
        ],
    );
}

/// The arguments `calibrate FILE --volume V --rule RULE EXTRA…`.
fn cal<'a>(file: &'a str, volume: &'a str, rule: &'a str, extra: &[&'a str]) -> Vec<&'a str> {
    let mut args = vec!["calibrate", file, "--volume", volume, "--rule", rule];
    args.extend_from_slice(extra);
    args
}

/// With contact-normal columns the directions are those normals (here
/// rotated away from the branch vectors by a fixed small angle about z, so
/// they differ), and the order-4 identity still holds on them.
#[test]
fn contact_normals_replace_the_branch_directions() {
    let dir = scratch("calibrate-normals");
    let file = network(&dir, "net", 3, 200, 2.0);
    let csv = fs::read_to_string(&file).expect("network");
    let (c, s) = (0.3f64.cos(), 0.3f64.sin());
    let mut out = String::from("lx,ly,lz,kn,kt,nx,ny,nz\n");
    for line in csv.lines().skip(1) {
        let x: Vec<f64> = line
            .split(',')
            .map(|v| v.parse().expect("number"))
            .collect();
        let norm = (x[0] * x[0] + x[1] * x[1] + x[2] * x[2]).sqrt();
        let n = [
            (c * x[0] - s * x[1]) / norm,
            (s * x[0] + c * x[1]) / norm,
            x[2] / norm,
        ];
        out += &format!("{line},{:?},{:?},{:?}\n", n[0], n[1], n[2]);
    }
    let normals = dir.join("normals.csv");
    fs::write(&normals, out).expect("write");
    let run = |f: &Path| {
        json(&mohr(&cal(
            f.to_str().expect("utf-8"),
            "100",
            "lebedev:9",
            &["--order", "4", "--format", "json"],
        )))
    };
    let (branch, given) = (run(&file), run(&normals));
    assert_eq!(given["directions"], "contact normals nx,ny[,nz]");
    assert_ne!(given["network_voigt"], branch["network_voigt"]);
    let rel = relative(
        &mandel(&given, "model_voigt"),
        &mandel(&given, "network_voigt"),
    );
    assert!(rel <= 1e-12, "{rel:e}");
}

/// The adversarial review's findings, each a regression test: measures that
/// do not depend on the units at extreme volumes; empty bins refused with or
/// without `--out`; a user's file beside the card, or one whose first line
/// only begins like a card's, never replaced; non-positive stiffnesses and
/// an `--out` that is a directory or in a missing one refused before
/// computing; a 3-D card on a 2-D path says why the run is 3-D; a card of
/// directions that do not span every strain is refused.
#[test]
fn the_review_findings_stay_fixed() {
    let dir = scratch("calibrate-review");
    let file = network(&dir, "net", 3, 200, 2.0);
    let f = file.to_str().expect("utf-8");
    // Extreme volumes: the measures are those of V = 100 (scaled norms).
    let measures = |v: &str| {
        let o = mohr(&cal(
            f,
            v,
            "lebedev:9",
            &["--order", "4", "--format", "json"],
        ));
        assert!(o.status.success(), "V = {v}: {}", stderr(&o));
        let s = json(&o);
        (
            s["fabric"]["normal"]["dev_F2_relative"]
                .as_f64()
                .expect("a number"),
            s["relative_difference"].as_f64().expect("a number"),
        )
    };
    let (a, d) = measures("100");
    for v in ["1e170", "1e-148"] {
        let (b, e) = measures(v);
        assert!((a - b).abs() <= 1e-12 * a, "V = {v}: {b} vs {a}");
        assert!(
            e > 0.0 && e < 1e-12,
            "V = {v}: difference {e} (at V = 100: {d})"
        );
    }
    let refused = |args: &[&str], needle: &str| {
        let o = mohr(args);
        let e = stderr(&o);
        assert_eq!(o.status.code(), Some(2), "{args:?}: {e}");
        assert!(e.contains(needle), "{args:?}: missing {needle:?} in {e}");
    };
    // Empty cells: 200 contacts on the 1202 points of lebedev:59.
    let card = dir.join("card.toml");
    let c = card.to_str().expect("utf-8");
    refused(
        &cal(f, "100", "lebedev:59", &["--bins"]),
        "receive no contact",
    );
    refused(
        &cal(f, "100", "lebedev:59", &["--bins", "--out", c]),
        "receive no contact",
    );
    assert!(!card.exists());
    // A user's file with the old fixed temporary name survives.
    let theirs = dir.join(".card.toml.tmp");
    fs::write(&theirs, "my backup\n").expect("write");
    let o = mohr(&cal(f, "100", "lebedev:9", &["--order", "4", "--out", c]));
    assert!(o.status.success(), "{}", stderr(&o));
    assert_eq!(fs::read_to_string(&theirs).expect("kept"), "my backup\n");
    // A first line that only begins like a card's is not a card.
    let notes = dir.join("notes.txt");
    let text = "# mohr material cards I rejected, do not delete\nimportant\n";
    fs::write(&notes, text).expect("write");
    refused(
        &cal(
            f,
            "100",
            "lebedev:9",
            &["--order", "4", "--out", notes.to_str().expect("utf-8")],
        ),
        "not a material card mohr wrote",
    );
    assert_eq!(fs::read_to_string(&notes).expect("kept"), text);
    // --out a directory, or in a missing one: refused before computing.
    let d = dir.to_str().expect("utf-8");
    refused(
        &cal(f, "100", "lebedev:9", &["--order", "4", "--out", d]),
        "a directory",
    );
    let missing = dir.join("nowhere").join("card.toml");
    refused(
        &cal(
            f,
            "100",
            "lebedev:9",
            &["--order", "4", "--out", missing.to_str().expect("utf-8")],
        ),
        "its directory does not exist",
    );
    // Non-positive stiffnesses.
    let negative = dir.join("negative.csv");
    let csv = fs::read_to_string(&file).expect("network");
    let mut lines: Vec<String> = csv.lines().map(str::to_string).collect();
    let row: Vec<&str> = lines[3].split(',').collect();
    let n = row.len();
    lines[3] = format!("{},-1.0,{}", row[..n - 2].join(","), row[n - 1]);
    fs::write(&negative, lines.join("\n") + "\n").expect("write");
    refused(
        &cal(
            negative.to_str().expect("utf-8"),
            "100",
            "lebedev:9",
            &["--bins"],
        ),
        "contact 3 (data row 3) has k_N = -1",
    );
    // A 3-D card on a 2-D path.
    let path = card_path(
        &dir,
        "planar",
        "",
        "",
        "steps = 2\nstrain = { \"11\" = 1e-6, \"22\" = 0.0, \"12\" = 0.0 }",
    );
    let out = dir.join("runs");
    refused(
        &[
            "drive",
            path.to_str().expect("utf-8"),
            "--out",
            out.to_str().expect("utf-8"),
        ],
        "the run is 3-D because the card",
    );
    // A card of one direction: its elastic tensor is singular (no stiffness
    // in 22 or 12), refused before the run instead of failing to converge.
    fs::write(
        &card,
        "dim = 2\n[[direction]]\nn = [1.0, 0.0]\nw = 1.0\nc_n = 1.0\nc_t = 0.4\n",
    )
    .expect("write");
    let single = card_path(
        &dir,
        "single",
        "",
        "",
        "steps = 2\nstrain = { \"11\" = 1e-6 }\nstress = { \"22\" = 0.0, \"12\" = 0.0 }",
    );
    refused(
        &[
            "drive",
            single.to_str().expect("utf-8"),
            "--out",
            out.to_str().expect("utf-8"),
        ],
        "singular elastic tensor",
    );
    assert!(!out.join("single.history.csv").exists());
}
