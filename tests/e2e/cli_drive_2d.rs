//! `mohr drive` in two dimensions (issue 11, point 6): discs on a rule on
//! the circle, path components 11, 22, 12; the dimension from the rule or
//! from `dim = 2`, conflicts refused before anything is computed.

use crate::cli_drive::{column, drive_into, names, paths_dir, run_parts, scratch};
use mohr::core::driver::{Options, drive};
use mohr::core::plasticity::Model;
use std::fs;
use std::path::{Path, PathBuf};

/// A run file `name.toml` in `dir`: `head` (e.g. `dim = 2`), the material
/// E 30000, ν 0.2, φ 30°, and one segment.
fn run_file(dir: &Path, name: &str, head: &str, segment: &str) -> PathBuf {
    fs::create_dir_all(dir).expect("scratch dir");
    let file = dir.join(format!("{name}.toml"));
    fs::write(
        &file,
        format!(
            "name = \"{name}\"\n{head}\n[material]\nyoung = 30000.0\npoisson = 0.2\nfriction = 30.0\n[[segment]]\n{segment}\n"
        ),
    )
    .expect("write");
    file
}

/// The shipped simple shear of discs gives the library's 2-D run on the
/// same rule and material bit for bit: the CLI builds `Model<2, 3>` from
/// `Material::law_in::<2>` on one direction of each pair of circle:32.
#[test]
fn simple_shear_of_discs_is_the_library_run_bit_for_bit() {
    let out = scratch("shear");
    let file = paths_dir().join("simple-shear-2d.toml");
    let o = drive_into(&file, &out, &[]);
    let stdout = String::from_utf8_lossy(&o.stdout);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    assert!(
        stdout.contains("rule circle:32 (16 directions)")
            && stdout.contains("2-D discs in plane strain")
            && stdout.contains("final stress 11=")
            && !stdout.contains("33="),
        "{stdout}"
    );
    let history = fs::read_to_string(out.join("simple-shear-2d.history.csv")).expect("history");
    let dirs = fs::read_to_string(out.join("simple-shear-2d.directions.csv")).expect("dirs");

    let text = fs::read_to_string(&file).expect("file");
    let (path, material) = run_parts(&text);
    let rule = mohr::quadrature::registry::circle("circle:32").expect("rule");
    let model = Model::<2, 3>::microplane_on_rule(
        rule.directions().expect("pairs"),
        material.law_in::<2>().expect("law"),
    )
    .expect("model");
    let lib = drive(&model, &path, &Options::default(), None).expect("runs");
    assert_eq!(history, lib.to_csv());
    assert_eq!(dirs, lib.directions_csv());
    assert_eq!(
        names(&out),
        [
            "simple-shear-2d.directions.csv",
            "simple-shear-2d.history.csv"
        ]
    );
    let _ = fs::remove_dir_all(&out);
}

/// The disc model's elasticity is plane strain with the 3-D $(\lambda, \mu)$
/// of $(E, \nu)$: on a confined state that no plane can slide or open in
/// (normal strain $-10^{-3}$ everywhere, shear $\varepsilon_{12} = 10^{-5}$, so
/// $|s_T|/|s_N| \le (C_T/C_N)\,10^{-5}/(10^{-3} - 10^{-5}) \approx 0.002 < \tan 30°$),
/// $\sigma_{11} = \sigma_{22} = 2(\lambda + \mu)\varepsilon_{11}$ and
/// $\sigma_{12} = 2\mu\varepsilon_{12}$. The rule (degree 31) integrates the
/// degree-4 terms of eq. 47 exactly; what is left is the rounding of 16-term
/// sums, about $16\,\varepsilon_{mach} \approx 4\cdot10^{-15}$ relative; $10^{-13}$
/// leaves a margin of 25. The run is 2-D because of its rule alone.
#[test]
fn the_disc_model_is_plane_strain_elasticity() {
    let dir = scratch("elastic");
    let file = run_file(
        &dir,
        "confined",
        "rule = \"circle:32\"",
        "steps = 1\nstrain = { \"11\" = -1e-3, \"22\" = -1e-3, \"12\" = 1e-5 }",
    );
    let out = dir.join("out");
    let o = drive_into(&file, &out, &[]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let history = fs::read_to_string(out.join("confined.history.csv")).expect("history");
    let (e, nu) = (30000.0, 0.2);
    let lambda = e * nu / ((1.0 + nu) * (1.0 - 2.0 * nu));
    let mu = e / (2.0 * (1.0 + nu));
    let close = |got: f64, want: f64| (got - want).abs() <= 1e-13 * want.abs();
    for (name, want) in [
        ("sig11", 2.0 * (lambda + mu) * -1e-3),
        ("sig22", 2.0 * (lambda + mu) * -1e-3),
        ("sig12", 2.0 * mu * 1e-5),
    ] {
        let got = column(&history, name)[0];
        assert!(close(got, want), "{name} = {got}, plane strain {want}");
    }
    assert_eq!(column(&history, "sliding"), [0.0]);
    assert_eq!(column(&history, "open"), [0.0]);
    let _ = fs::remove_dir_all(&dir);
}

/// A 2-D run of a 3-D path, a sphere rule with `dim = 2`, a circle rule with
/// `dim = 3`, a `dim` that is neither: exit 2, one line naming the conflict
/// and the fix, and nothing written.
#[test]
fn dimension_conflicts_are_refused_with_the_fix_before_the_run() {
    let dir = scratch("conflicts");
    let plane = "steps = 2\nstrain = { \"11\" = -1e-3, \"22\" = 0.0, \"12\" = 0.0 }";
    let spatial = "steps = 2\nstrain = { \"11\" = -1e-3, \"22\" = 0.0, \"33\" = 0.0, \"23\" = 0.0, \"13\" = 0.0, \"12\" = 0.0 }";
    let cases: [(&str, &str, &[&str], &[&str]); 6] = [
        (
            "dim = 2",
            spatial,
            &[],
            &["\"13\"", "out of the x1x2 plane", "dim = 2", "3-D"],
        ),
        (
            "rule = \"circle:8\"",
            spatial,
            &[],
            &[
                "\"13\"",
                "2-D because the file's rule circle:8 is a rule on the circle",
            ],
        ),
        (
            "dim = 2",
            plane,
            &["--rule", "lebedev:59"],
            &["dim = 2", "lebedev:59", "sphere", "circle:32"],
        ),
        (
            "dim = 2\nrule = \"bazant-oh:21\"",
            plane,
            &[],
            &[
                "dim = 2",
                "the file's rule bazant-oh:21",
                "sphere",
                "circle",
            ],
        ),
        (
            "dim = 3",
            plane,
            &["--rule", "circle:8"],
            &["dim = 3", "circle:8", "circle (2-D)", "sphere"],
        ),
        ("dim = 4", plane, &[], &["dim = 4", "give 2 or 3"]),
    ];
    for (head, segment, extra, words) in cases {
        let file = run_file(&dir, "conflict", head, segment);
        let out = dir.join("out");
        let o = drive_into(&file, &out, extra);
        let err = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(2), "{head}: {err}");
        assert_eq!(err.trim_end().lines().count(), 1, "{head}: {err}");
        assert!(err.contains("conflict.toml"), "{head}: {err}");
        for w in words {
            assert!(err.contains(w), "{head}: no {w:?} in {err}");
        }
        assert!(!out.exists(), "{head}: output written");
    }
    // `dim = 2` alone picks the 2-D default rule; a name on both the sphere
    // and the circle (montecarlo) is 3-D unless the file says dim = 2; a 3-D
    // path with `dim = 3` runs as before.
    let runs = [
        (
            "plane",
            "dim = 2",
            plane,
            &[][..],
            "rule circle:32 (16 directions); 2-D",
        ),
        (
            "plane",
            "dim = 2",
            plane,
            &["--rule", "montecarlo:40"][..],
            "rule montecarlo:40 (40 directions); 2-D",
        ),
        (
            "spatial",
            "",
            spatial,
            &["--rule", "montecarlo:40"][..],
            "rule montecarlo:40 (40 directions); final stress 11=",
        ),
        (
            "spatial",
            "dim = 3",
            spatial,
            &[][..],
            "rule bazant-oh:21 (21 directions); final stress 11=",
        ),
    ];
    for (name, head, segment, extra, want) in runs {
        let file = run_file(&dir, name, head, segment);
        let o = drive_into(&file, &dir.join("out"), extra);
        let stdout = String::from_utf8_lossy(&o.stdout);
        assert!(
            o.status.success(),
            "{head}: {}",
            String::from_utf8_lossy(&o.stderr)
        );
        assert!(stdout.contains(want), "{head} {extra:?}: {stdout}");
    }
    let _ = fs::remove_dir_all(&dir);
}

/// The exit contract is the 3-D one: a mean tension that a cohesionless
/// disc material cannot carry exits 1, keeps nothing under the final names
/// and writes the steps done, with the 2-D columns, to `STEM.incomplete.*`.
#[test]
fn a_2d_run_that_fails_writes_the_steps_done_apart() {
    let dir = scratch("tension2d");
    let file = run_file(
        &dir,
        "pull",
        "dim = 2",
        "steps = 4\nstrain = { \"12\" = 0.0 }\nstress = { \"11\" = 1.0, \"22\" = 1.0 }",
    );
    let out = dir.join("out");
    let o = drive_into(&file, &out, &[]);
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(1), "{err}");
    assert!(
        err.contains("did not converge") && err.contains("incomplete"),
        "{err}"
    );
    assert_eq!(
        names(&out),
        [
            "pull.incomplete.directions.csv",
            "pull.incomplete.history.csv"
        ]
    );
    let partial = fs::read_to_string(out.join("pull.incomplete.history.csv")).expect("partial");
    assert!(
        partial.starts_with("step,segment,eps11,eps22,eps12,sig11,sig22,sig12,iterations,"),
        "{partial}"
    );
    let dirs = fs::read_to_string(out.join("pull.incomplete.directions.csv")).expect("dirs");
    assert!(dirs.starts_with("n1,n2,gamma,opening\n"), "{dirs}");
    let _ = fs::remove_dir_all(&dir);
}
