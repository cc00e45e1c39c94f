//! The material-point driver: mixed control, step cutting and typed
//! errors, load paths as data. Newton's quadratic convergence on plastic
//! steps is measured by `mohr_verify::evidence::newton` and asserted in
//! `verify/tests/spec/evidence.rs` (and printed by the report).

use mohr_core::driver::{
    DriveError, History, LoadPath, Options, OptionsError, PathError, Segment, drive, standard,
    stream, stress_scale,
};
use mohr_core::plasticity::{Flow, Model, Model3};
use mohr_core::tensor::mandel::from_mandel;
use mohr_core::{Material, Vector};

fn model(flow: Flow, y: f64) -> Model3 {
    let law = Material::new(30000.0, 0.2, 30.0)
        .with_yield(y)
        .with_flow(flow)
        .law()
        .unwrap();
    // 61 directions: at ν = 0.2 enough that some lie in the narrow sliding
    // band of plane-strain compression with Y = 0 (with 21 or 37 directions at
    // this ν they only open or stay elastic; at ν = 0 or 0.1 they slide too).
    let rule = mohr_quadrature::sphere("icosahedral:61").unwrap();
    let pts = rule.directions().unwrap();
    Model::microplane(pts.iter().map(|(n, w)| (Vector::<3>::from(*n), w)), law).unwrap()
}

/// The stress scale of the convergence test (`Options::tolerance`):
/// $\max(\lVert\boldsymbol\sigma\rVert_\infty, |\text{prescribed}|, \max|\mathcal C^{el}|\,\lVert\boldsymbol\varepsilon\rVert_\infty)$.
fn scale(m: &Model3, r: &mohr_core::driver::Record<6>, prescribed: f64) -> f64 {
    r.stress
        .amax()
        .max(prescribed)
        .max(m.elastic_tangent().amax() * r.strain.amax())
}

fn tensor(h: &History<3, 6>, step: usize, stress: bool, a: usize) -> f64 {
    let r = &h.records[step];
    from_mandel::<3, 6>(a, if stress { r.stress[a] } else { r.strain[a] })
}

#[test]
fn plane_strain_compression_meets_every_prescribed_component() {
    let m = model(Flow::NonAssociated, 0.0);
    let path = standard::plane_strain_uniaxial_compression(-2e-3, 20, 0);
    let h = drive(&m, &path, &Options::default(), None).unwrap();
    assert_eq!(h.records.len(), 20);
    for (k, r) in h.records.iter().enumerate() {
        let scale = scale(&m, r, 0.0);
        // Mandel order 11, 22, 33, 23, 13, 12.
        assert!((tensor(&h, k, false, 0) - (-2e-3) * (k + 1) as f64 / 20.0).abs() < 1e-18);
        for a in [2, 3, 4] {
            assert_eq!(r.strain[a], 0.0);
        }
        for a in [1, 5] {
            assert!(
                r.stress[a].abs() <= 1e-10 * scale,
                "σ[{a}] = {}",
                r.stress[a]
            );
        }
        assert!(r.stress[0] < 0.0);
        // Lateral expansion under compression.
        assert!(r.strain[1] > 0.0);
    }
    let last = h.records.last().unwrap();
    assert!(last.sliding > 0.0, "no direction slides");
    assert!(h.gamma.iter().any(|&g| g > 0.0));
    assert_eq!(h.gamma.len(), m.len());
}

#[test]
fn triaxial_compression_holds_the_confining_stress() {
    let m = model(Flow::NonAssociated, 0.0);
    let path = standard::triaxial_compression(10.0, -2e-3, 10, 1);
    let h = drive(&m, &path, &Options::default(), None).unwrap();
    assert_eq!(h.records.len(), path.steps());
    let tol = Options::default().tolerance;
    for (k, r) in h.records.iter().enumerate().skip(10) {
        for a in [1, 2] {
            assert!(
                (tensor(&h, k, true, a) + 10.0).abs() <= tol * scale(&m, r, 10.0),
                "step {}",
                r.step
            );
        }
    }
    // The isotropic stage ends isotropic.
    let iso = &h.records[9];
    for a in 0..3 {
        assert!((iso.stress[a] + 10.0).abs() <= tol * scale(&m, iso, 10.0));
    }
    // Deviatoric loading with friction: axial stress exceeds the confinement.
    assert!(h.records[19].stress[0] < -10.0);
}

#[test]
fn cyclic_simple_shear_dissipates() {
    // At ν = 0.2 with 61 directions and Y = 0, no compressed plane of confined
    // shear lies in the sliding band |tan 2θ| < C_T/(tanφ C_N), so the loop
    // dissipates nothing (at ν = 0 or 0.1 it does); a small cohesion makes it
    // dissipate at this ν.
    let m = model(Flow::NonAssociated, 2.0);
    let path = standard::confined_simple_shear(4e-3, 10, 1);
    let h = drive(&m, &path, &Options::default(), None).unwrap();
    assert_eq!(h.records.len(), 50);
    // Closed cycle from the end of the first leg back to it: positive work ∮σ:dε.
    let mut work = 0.0;
    for w in h.records[9..].windows(2) {
        work += 0.5 * (w[0].stress + w[1].stress).dot(&(w[1].strain - w[0].strain));
    }
    assert!(work > 0.0, "work {work}");
    assert!(
        h.records.iter().all(|r| r.iterations == 0),
        "pure strain control needs no Newton step"
    );
}

#[test]
fn csv_has_a_header_and_one_row_per_step() {
    let m = model(Flow::NonAssociated, 0.0);
    let h = drive(
        &m,
        &standard::confined_simple_shear(1e-3, 5, 0),
        &Options::default(),
        None,
    )
    .unwrap();
    let csv = h.to_csv();
    let lines: Vec<_> = csv.lines().collect();
    assert_eq!(lines.len(), 6);
    assert!(lines[0].starts_with("step,segment,eps11,eps22,eps33,eps23,eps13,eps12,sig11"));
    assert!(lines[0].ends_with("iterations,substeps,residual,sliding,open"));
    assert_eq!(lines[1].split(',').count(), lines[0].split(',').count());
    // ε12 is written as a tensor component: γ/2 at the end.
    let e12: f64 = lines[5].split(',').nth(7).unwrap().parse().unwrap();
    assert!((e12 - 0.5e-3).abs() < 1e-18);
    let dirs = h.directions_csv();
    assert_eq!(dirs.lines().count(), m.len() + 1);
    assert!(serde_json::to_string(&h).unwrap().contains("\"gamma\""));
}

#[test]
fn paths_read_from_toml_and_json() {
    let text = r#"
name = "plane-strain uniaxial compression"
[[segment]]
steps = 4
strain = { "11" = -1e-3, "33" = 0.0, "23" = 0.0, "13" = 0.0 }
stress = { "22" = 0.0, "12" = 0.0 }
"#;
    let p = LoadPath::from_toml(text).unwrap();
    let std = standard::plane_strain_uniaxial_compression(-1e-3, 4, 0);
    assert_eq!(p, std);
    assert_eq!(LoadPath::from_toml(&std.to_toml().unwrap()).unwrap(), std);
    let json = serde_json::to_string(&std).unwrap();
    assert_eq!(LoadPath::from_json(&json).unwrap(), std);
}

#[test]
fn bad_paths_name_the_segment_and_component() {
    let m = model(Flow::NonAssociated, 0.0);
    let key = |k: &str| k.to_string();
    let cases = [
        (
            "name='x'\n[[segment]]\nsteps=2\nstrain={'11'=0.0,'22'=0.0,'33'=0.0,'23'=0.0,'13'=0.0}\n",
            Some(PathError::Missing {
                segment: 1,
                key: key("12"),
            }),
        ),
        (
            "name='x'\n[[segment]]\nsteps=2\nstrain={'11'=0.0,'22'=0.0,'33'=0.0,'23'=0.0,'13'=0.0,'12'=0.0}\nstress={'11'=1.0}\n",
            Some(PathError::Twice {
                segment: 1,
                key: key("11"),
            }),
        ),
        (
            "name='x'\n[[segment]]\nsteps=0\n",
            Some(PathError::NoSteps { segment: 1 }),
        ),
        ("name='x'\nsegment=[]\n", Some(PathError::Empty)),
        // Variants whose other fields are checked below.
        ("name='x'\n[[segment]]\nsteps=2\nstrain={'14'=0.0}\n", None),
        ("name='x'\n[[segment]]\nstep=1\n", None),
    ];
    for (text, want) in cases {
        let err = LoadPath::from_toml(text).and_then(|p| p.resolve::<3, 6>().map(|_| p));
        let e = match err {
            Err(e) => e,
            Ok(p) => match drive(&m, &p, &Options::default(), None) {
                Err(DriveError::Path(e)) => e,
                other => panic!("{text}: {other:?}"),
            },
        };
        match (&e, want) {
            (e, Some(want)) => assert_eq!(e, &want),
            (
                PathError::UnknownComponent {
                    segment, key, dim, ..
                },
                None,
            ) => {
                assert_eq!((*segment, key.as_str(), *dim), (1, "14", 3));
            }
            (PathError::Parse(_), None) => {}
            (e, None) => panic!("{text}: {e:?}"),
        }
        // The message names the segment of every error that has one.
        if !matches!(e, PathError::Parse(_) | PathError::Empty) {
            assert!(e.to_string().starts_with("segment 1: "), "{e}");
        }
    }
}

/// A cohesionless material cannot carry a mean tension ($\mathrm{tr}\,\boldsymbol\sigma = D\sum_c w_c s_N^c$
/// and $s_N \le 0$ when $Y = 0$): prescribing one must end in the typed error
/// naming the step, after cutting, with the converged steps kept — never a
/// panic or a silently wrong state.
#[test]
fn impossible_stress_ends_in_a_typed_error_after_cutting() {
    let m = model(Flow::NonAssociated, 0.0);
    let mut path = standard::triaxial_compression(1.0, -1e-3, 5, 0);
    // Then pull to a hydrostatic tension of +1: impossible with Y = 0.
    let mut pull = path.segments[0].clone();
    for k in ["11", "22", "33"] {
        pull.stress.insert(k.into(), 1.0);
    }
    path.segments.push(pull);
    let options = Options {
        max_cuts: 3,
        ..Options::default()
    };
    // The steps done, kept through the observer.
    let mut h = History::empty(&m, "pull");
    let err = drive(
        &m,
        &path,
        &options,
        Some(&mut |record, state| h.push(record.clone(), state)),
    )
    .unwrap_err();
    match err {
        DriveError::Diverged {
            step,
            segment,
            substeps,
            residual,
            ..
        } => {
            assert_eq!(segment, 3);
            assert!(step > 10);
            assert_eq!(substeps, 8);
            assert!(residual.is_nan() || residual > options.tolerance);
            assert_eq!(h.records.len(), step - 1);
            // ... and they are those of the path without the pull.
            let alone = drive(
                &m,
                &standard::triaxial_compression(1.0, -1e-3, 5, 0),
                &options,
                None,
            )
            .unwrap();
            assert_eq!(h.records[..alone.records.len()], alone.records[..]);
            assert!(err.to_string().contains(&format!("step {step}")));
        }
        other => panic!("{other:?}"),
    }
}

fn on_rule(material: Material, rule: &str) -> Model3 {
    let rule = mohr_quadrature::sphere(rule).unwrap();
    Model::microplane_on_rule(rule.directions().unwrap(), material.law().unwrap()).unwrap()
}

fn one_segment(steps: usize, strain: &[(&str, f64)], stress: &[(&str, f64)]) -> LoadPath {
    let map = |v: &[(&str, f64)]| v.iter().map(|&(k, x)| (k.to_string(), x)).collect();
    LoadPath {
        name: "one segment".into(),
        dim: None,
        segments: vec![Segment {
            steps,
            strain: map(strain),
            stress: map(stress),
        }],
    }
}

/// Every stress-controlled component of every record within `tolerance` ×
/// [`stress_scale`], the scale that cannot grow with the solution.
fn assert_prescribed_stresses_met(m: &Model3, path: &LoadPath, h: &History<3, 6>) {
    let resolved = path.resolve::<3, 6>().unwrap();
    let bound = Options::default().tolerance * stress_scale(m, path).unwrap();
    let mut at = 0;
    for seg in &resolved {
        let start = if at == 0 {
            mohr_core::tensor::mandel::MandelVector::<6>::zeros()
        } else {
            h.records[at - 1].stress
        };
        for k in 1..=seg.steps {
            let r = &h.records[at];
            for a in (0..6).filter(|&a| seg.stress_controlled[a]) {
                let want = start[a] + (seg.target[a] - start[a]) * (k as f64 / seg.steps as f64);
                assert!(
                    (r.stress[a] - want).abs() <= bound,
                    "step {}: σ[{a}] = {} where {want} is prescribed (bound {bound:e})",
                    r.step,
                    r.stress[a]
                );
            }
            at += 1;
        }
    }
    assert_eq!(at, h.records.len());
}

/// Issue 10, finding 1: a cohesionless material pulled to a hydrostatic
/// tension of +1 from the virgin state used to end with exit 0, "20 steps",
/// a residual of 2e-16, a compressive stress and strains near 1e11 (the
/// residual was measured against $\max|\mathcal C|\,\lVert\boldsymbol\varepsilon\rVert$, which
/// grows as the strain runs away). It must be the typed error.
#[test]
fn a_mean_tension_on_a_cohesionless_material_is_an_error_not_a_runaway() {
    let m = on_rule(Material::new(30000.0, 0.2, 30.0), "bazant-oh:21");
    let path = one_segment(
        20,
        &[],
        &[
            ("11", 1.0),
            ("22", 1.0),
            ("33", 1.0),
            ("23", 0.0),
            ("13", 0.0),
            ("12", 0.0),
        ],
    );
    match drive(&m, &path, &Options::default(), None) {
        Err(DriveError::Diverged { step, residual, .. }) => {
            assert_eq!(step, 1);
            assert!(residual.is_nan() || residual > Options::default().tolerance);
        }
        Ok(h) => panic!(
            "exit 0 with final stress {:?}",
            h.records.last().map(|r| r.stress)
        ),
        Err(e) => panic!("{e}"),
    }
}

/// Issue 10, finding 1, second case: at ν = -0.9999999999 the largest
/// elastic stiffness is ~1e14, and the uniaxial path used to end with σ22 =
/// -1.7 where 0 is prescribed (relative to 1e14 × strain, a small residual).
/// Now either every prescribed stress is met in the path's scale, or the
/// run is an error.
#[test]
fn near_nu_minus_one_the_prescribed_lateral_stress_is_met_or_the_run_fails() {
    let m = on_rule(Material::new(30000.0, -0.9999999999, 30.0), "bazant-oh:21");
    let path = standard::plane_strain_uniaxial_compression(-2e-3, 20, 0);
    match drive(&m, &path, &Options::default(), None) {
        Ok(h) => assert_prescribed_stresses_met(&m, &path, &h),
        Err(DriveError::Diverged { .. }) => {}
        Err(e) => panic!("{e}"),
    }
}

#[test]
fn the_shipped_kinds_of_path_meet_their_prescribed_stresses_in_the_fixed_scale() {
    let m = model(Flow::NonAssociated, 0.0);
    for path in [
        standard::plane_strain_uniaxial_compression(-2e-3, 20, 1),
        standard::triaxial_compression(10.0, -2e-3, 10, 1),
    ] {
        let h = drive(&m, &path, &Options::default(), None).unwrap();
        assert_prescribed_stresses_met(&m, &path, &h);
    }
}

/// Issue 10, finding 2: `max_iterations: 0` or a large `max_cuts` used to
/// return `Ok` with all-zero records (the sub-step count wrapped to 0).
#[test]
fn options_out_of_range_are_typed_errors() {
    let m = model(Flow::NonAssociated, 0.0);
    let path = standard::triaxial_compression(1.0, -1e-3, 5, 0);
    let with = |o: Options| drive(&m, &path, &o, None).map(|h| h.records.len());
    let d = Options::default();
    for (options, want) in [
        (
            Options {
                max_iterations: 0,
                ..d
            },
            OptionsError::Iterations(0),
        ),
        (
            Options {
                max_iterations: usize::MAX,
                ..d
            },
            OptionsError::Iterations(usize::MAX),
        ),
        (Options { max_cuts: 64, ..d }, OptionsError::Cuts(64)),
        (
            Options {
                max_cuts: u32::MAX,
                ..d
            },
            OptionsError::Cuts(u32::MAX),
        ),
        (
            Options {
                tolerance: 0.0,
                ..d
            },
            OptionsError::Tolerance(0.0),
        ),
        (
            Options {
                tolerance: -1e-10,
                ..d
            },
            OptionsError::Tolerance(-1e-10),
        ),
        (
            Options {
                tolerance: 1.0,
                ..d
            },
            OptionsError::Tolerance(1.0),
        ),
    ] {
        assert_eq!(with(options), Err(DriveError::Options(want)), "{options:?}");
        assert!(
            DriveError::Options(want)
                .to_string()
                .starts_with("Options::"),
            "{want}"
        );
    }
    let nan = Options {
        tolerance: f64::NAN,
        ..d
    };
    assert!(matches!(
        with(nan),
        Err(DriveError::Options(OptionsError::Tolerance(t))) if t.is_nan()
    ));
    // The largest number of cuts allowed runs (cuts are only used on failure).
    let most = Options {
        max_cuts: Options::MAX_CUTS,
        ..d
    };
    assert_eq!(with(most), Ok(path.steps()));
}

/// A path whose steps add up past `usize::MAX` counts `usize::MAX` steps.
#[test]
fn the_step_count_saturates() {
    let mut path = standard::confined_simple_shear(1e-3, usize::MAX / 2 + 1, 0);
    path.segments.push(path.segments[0].clone());
    assert_eq!(path.steps(), usize::MAX);
}

/// [`stream`] hands over the steps [`drive`] keeps, bit for bit, and stops
/// when its sink says so.
#[test]
fn stream_gives_the_records_of_drive_and_stops_on_request() {
    let m = model(Flow::NonAssociated, 0.0);
    let path = standard::triaxial_compression(10.0, -2e-3, 10, 1);
    let kept = drive(&m, &path, &Options::default(), None).unwrap();
    let mut streamed = Vec::new();
    let end = stream(&m, &path, &Options::default(), &mut |r, _| {
        streamed.push(r.clone());
        std::ops::ControlFlow::Continue(())
    })
    .unwrap();
    assert!(end.records.is_empty());
    assert_eq!(streamed, kept.records);
    let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
    assert_eq!(bits(&end.gamma), bits(&kept.gamma));
    assert_eq!(bits(&end.opening), bits(&kept.opening));
    let mut seen = 0;
    let stopped = stream(&m, &path, &Options::default(), &mut |_, _| {
        seen += 1;
        if seen == 3 {
            std::ops::ControlFlow::Break(())
        } else {
            std::ops::ControlFlow::Continue(())
        }
    });
    assert_eq!(stopped.unwrap_err(), DriveError::Stopped { step: 3 });
}

/// The CSV written row by row is the CSV of the history.
#[test]
fn csv_rows_make_the_csv() {
    let m = model(Flow::NonAssociated, 0.0);
    let h = drive(
        &m,
        &standard::plane_strain_uniaxial_compression(-1e-3, 5, 0),
        &Options::default(),
        None,
    )
    .unwrap();
    let mut csv = History::<3, 6>::csv_header();
    for r in &h.records {
        csv.push_str(&History::<3, 6>::csv_row(r));
    }
    assert_eq!(csv, h.to_csv());
}

proptest::proptest! {
    #![proptest_config(proptest::prelude::ProptestConfig::with_cases(64))]
    /// For arbitrary one-segment paths (each component stress or strain
    /// controlled, targets of a few N/mm² or 1e-3), `Ok` means every
    /// prescribed stress is met in the fixed scale, and anything else is
    /// the typed error of a step that could not be solved.
    #[test]
    fn ok_means_every_prescribed_stress_is_met(
        control in proptest::array::uniform6(proptest::bool::ANY),
        stress in proptest::array::uniform6(-20.0f64..5.0),
        strain in proptest::array::uniform6(-3e-3f64..3e-3),
        steps in 1usize..8,
        y in 0.0f64..3.0,
        nu in proptest::sample::select(vec![0.0, 0.2]),
    ) {
        let m = on_rule(Material::new(30000.0, nu, 30.0).with_yield(y), "bazant-oh:21");
        let names = ["11", "22", "33", "23", "13", "12"];
        let pick = |stressed: bool| -> Vec<(&str, f64)> {
            (0..6)
                .filter(|&a| control[a] == stressed)
                .map(|a| (names[a], if stressed { stress[a] } else { strain[a] }))
                .collect()
        };
        let path = one_segment(steps, &pick(false), &pick(true));
        match drive(&m, &path, &Options::default(), None) {
            Ok(h) => assert_prescribed_stresses_met(&m, &path, &h),
            Err(DriveError::Diverged { step, .. }) => proptest::prop_assert!(step <= steps),
            Err(e) => proptest::prop_assert!(false, "{e}"),
        }
    }
}

/// The case the property above shrank to on the old criterion (which
/// accepted σ11 = -22.4 where 0.14 was prescribed): kept as a fixed case.
#[test]
fn the_mixed_path_the_property_found_meets_its_stresses() {
    let m = on_rule(
        Material::new(30000.0, 0.2, 30.0).with_yield(2.077917568404918),
        "bazant-oh:21",
    );
    let path = one_segment(
        1,
        &[
            ("22", -0.002799004725218488),
            ("23", 0.002366051338565977),
            ("12", 0.0007716564182113853),
        ],
        &[
            ("11", 0.20904106020843122),
            ("33", -5.504403535408563),
            ("13", -13.203267545098765),
        ],
    );
    match drive(&m, &path, &Options::default(), None) {
        Ok(h) => assert_prescribed_stresses_met(&m, &path, &h),
        Err(e) => assert!(matches!(e, DriveError::Diverged { .. }), "{e}"),
    }
}
