//! The checks of `mohr_verify::evidence` asserted against their tolerances
//! on the standard cases the report prints, each with a planted fault that
//! shows the check can fail. On random laws, paths, rules and rotations the
//! same checks run in the battery (`battery.rs`).
//!
//! Tolerances are the measurements' own, derived from the math (see
//! `verify/src/evidence/`): finite differences $< 10^{-6}$ (truncation
//! $\lesssim 10^{-8}$, rounding $\approx 10^{-10}$), identities that hold in exact
//! arithmetic (symmetry, Table 2, Kuhn–Tucker) to $10^{-12}$ relative.

use mohr_core::granular::continuum::Packing;
use mohr_core::plasticity::{Flow, Law, Model3};
use mohr_verify::evidence::cases::{TABLE2_RULE, branches, microplane, mixed_path, moduli, run};
use mohr_verify::evidence::glance::{
    fd_cases, kuhn_tucker_cases, newton_cases, symmetry_cases, table2_cases, zero_step_cases,
};
use mohr_verify::evidence::kuhn_tucker::kuhn_tucker_step;
use mohr_verify::evidence::newton::{RESIDUAL_FLOOR, observed_order};
use mohr_verify::evidence::table2::table2_agreement;
use mohr_verify::evidence::tangent::{fd_error_of, fd_tangent_error, zero_step_limit};
use mohr_verify::{Bound, EvidenceError, Measurement};

#[test]
fn a_measurement_holds_only_on_its_side_of_the_tolerance() {
    let m = |value, bound| Measurement {
        value,
        bound,
        tolerance: 1.0,
        basis: "",
    };
    assert!(m(0.5, Bound::Below).holds() && !m(1.0, Bound::Below).holds());
    assert!(m(1.0, Bound::AtMost).holds() && !m(1.5, Bound::AtMost).holds());
    assert!(m(1.5, Bound::Above).holds() && !m(1.0, Bound::Above).holds());
    assert!(m(1.0, Bound::AtLeast).holds() && !m(0.5, Bound::AtLeast).holds());
    for b in [Bound::Below, Bound::AtMost, Bound::Above, Bound::AtLeast] {
        assert!(!m(f64::NAN, b).holds(), "{b:?}: NaN must fail");
    }
}

/// Mixed states (elastic, sliding and open directions together) under both
/// flow rules, with cohesion, hardening and softening; the 2-D assembly slides.
#[test]
fn algorithmic_tangent_matches_finite_differences() {
    let cases = fd_cases().unwrap();
    assert_eq!(cases.len(), 8);
    for c in &cases {
        let [el, sl, op] = c.value.branches;
        println!(
            "{}: branches {el}/{sl}/{op}, FD error {:.1e}",
            c.case, c.value.error.value
        );
        assert!(c.value.error.holds(), "{}: {:?}", c.case, c.value.error);
        assert!(
            el > 0 && sl > 0 && op > 0,
            "{}: branches {el} {sl} {op}",
            c.case
        );
    }
}

/// Planted fault: the elastic tangent in place of the algorithmic one on a sliding state.
#[test]
fn finite_differences_catch_a_wrong_tangent() {
    let m = microplane(Flow::NonAssociated, 0.0, 0.0).unwrap();
    let p = mixed_path();
    let (from, _) = run(&m, &p);
    assert!(fd_tangent_error(&m, &from, &p[3]).holds());
    let wrong = fd_error_of(&m, &from, &p[3], m.elastic_tangent());
    assert!(!wrong.holds(), "the elastic tangent passed: {wrong:?}");
}

#[test]
fn associated_tangents_are_symmetric_non_associated_are_not() {
    let cases = symmetry_cases().unwrap();
    assert_eq!(cases.len(), 4);
    for c in &cases {
        let s = &c.value;
        println!(
            "{}: asymmetry algorithmic {:.1e}, continuum {:.1e}",
            c.case, s.algorithmic.value, s.continuum.value
        );
        assert!(s.branches[1] > 0);
        assert!(s.algorithmic.holds(), "{}: {:?}", c.case, s.algorithmic);
        assert!(s.continuum.holds(), "{}: {:?}", c.case, s.continuum);
        // The bound is that of the flow rule: a symmetric tangent would fail
        // the non-associated check and the other way round.
        let expected = match c.flow {
            Flow::NonAssociated => (Bound::Above, 1e-2),
            Flow::Associated => (Bound::AtMost, 1e-12),
        };
        assert_eq!((s.algorithmic.bound, s.algorithmic.tolerance), expected);
        assert_eq!((s.continuum.bound, s.continuum.tolerance), expected);
    }
    // Planted fault: each model's tangent judged by the other flow rule's
    // bound fails (a symmetric non-associated tangent, or an asymmetric
    // associated one, would be caught).
    for pair in cases.chunks(2) {
        let [assoc, non] = pair else {
            panic!("cases come in pairs")
        };
        assert_eq!(
            (assoc.flow, non.flow),
            (Flow::Associated, Flow::NonAssociated)
        );
        for (a, n) in [
            (&assoc.value.algorithmic, &non.value.algorithmic),
            (&assoc.value.continuum, &non.value.continuum),
        ] {
            assert!(
                !Measurement {
                    value: a.value,
                    ..*n
                }
                .holds()
            );
            assert!(
                !Measurement {
                    value: n.value,
                    ..*a
                }
                .holds()
            );
        }
    }
}

/// The continuum tangent of eqs. 58/68 in the derived order is the zero-step
/// limit of the algorithmic one; the printed order (the planted fault the
/// paper made) misses it under non-associated flow.
#[test]
fn zero_step_limit_is_the_continuum_tangent_in_the_derived_order() {
    let cases = zero_step_cases().unwrap();
    assert_eq!(cases.len(), 6);
    for c in &cases {
        let z = &c.value;
        println!(
            "{}: derived {:.1e}, printed {:.1e}, branches {:?}",
            c.case, z.derived.value, z.printed.value, z.branches
        );
        // An open plane with H ≠ 0 would have been refused (see the next test).
        assert!(z.branches[1] > 0);
        assert!(z.derived.holds(), "{}: {:?}", c.case, z.derived);
        assert!(z.printed.holds(), "{}: {:?}", c.case, z.printed);
        assert!(z.transpose.holds(), "{}: {:?}", c.case, z.transpose);
        if c.flow == Flow::NonAssociated {
            // The printed order measured as the derived one must be: it fails.
            let as_derived = Measurement {
                value: z.printed.value,
                ..z.derived
            };
            assert!(!as_derived.holds(), "{}: printed order passed", c.case);
        }
    }
}

/// With H ≠ 0 an open plane's apex moves, which no rate form carries: the
/// check refuses such a state instead of reporting a meaningless figure.
#[test]
fn zero_step_limit_refuses_an_open_plane_with_hardening() {
    let m = microplane(Flow::Associated, 1.0, 2000.0).unwrap();
    let p = mixed_path();
    let (_, at) = run(&m, &p);
    assert!(branches(&at)[2] > 0);
    let e = zero_step_limit(&m, &at, &p[3], &(p[3] - p[2])).unwrap_err();
    assert!(matches!(
        e,
        EvidenceError::OpenWithHardening { hardening, .. } if hardening == 2000.0
    ));
}

/// Newton with the consistent tangent converges quadratically on every
/// plastic step that runs into its asymptotic range (three residuals above
/// the rounding floor); the iterations are printed, not bounded (see
/// `ITERATIONS_NOTE`).
#[test]
fn newton_converges_quadratically_on_plastic_steps() {
    for c in newton_cases().unwrap() {
        let orders: Vec<f64> = c
            .value
            .iter()
            .filter_map(|s| s.order.map(|o| o.value))
            .collect();
        let iterations: Vec<usize> = c.value.iter().map(|s| s.iterations).collect();
        println!(
            "{}: plastic steps {}, orders {orders:.2?}, iterations {iterations:?}",
            c.case,
            c.value.len()
        );
        assert!(!orders.is_empty(), "{}: no order observed", c.case);
        for s in &c.value {
            if let Some(o) = s.order {
                assert!(
                    o.holds(),
                    "{} step {}: order {}, {:?}",
                    c.case,
                    s.step,
                    o.value,
                    s.residuals
                );
            }
        }
    }
}

/// Planted fault: linear convergence shows order 1 and fails the check.
#[test]
fn observed_order_tells_linear_from_quadratic() {
    let quadratic = observed_order(&[1e-1, 1e-2, 1e-4, 1e-8, 1e-17], RESIDUAL_FLOOR).unwrap();
    assert!((quadratic - 2.0).abs() < 1e-12, "{quadratic}");
    let linear = observed_order(&[1e-1, 1e-2, 1e-3, 1e-4], RESIDUAL_FLOOR).unwrap();
    assert!((linear - 1.0).abs() < 1e-12 && linear < 1.8, "{linear}");
    assert_eq!(observed_order(&[1e-1, 1e-8, 1e-17], RESIDUAL_FLOOR), None);
}

/// Table 2: the contact assembly on a rule's directions (built by
/// `Model::assembly_on_rule`) and the microplanes with Y = 0 agree at every step.
#[test]
fn table_2_holds_step_by_step_through_assembly_on_rule() {
    for c in table2_cases().unwrap() {
        let t = &c.value;
        println!(
            "{}: stress {:.1e}, tangent {:.1e}, γ {:.1e}, seen {:?}",
            c.case, t.stress.value, t.tangent.value, t.gamma.value, t.seen
        );
        for m in [&t.stress, &t.tangent, &t.gamma, &t.branch_mismatches] {
            assert!(m.holds(), "{}: {m:?}", c.case);
        }
        assert!(
            t.seen.iter().all(|&s| s > 0),
            "{}: seen {:?}",
            c.case,
            t.seen
        );
    }
}

/// Planted fault: contacts with the microplane moduli as their stiffnesses
/// (the factor $\frac{3V}{4Nr^2}$ of eqs. 24 vs 43 dropped).
#[test]
fn table_2_check_catches_a_missing_mapping_factor() {
    let rule = mohr_quadrature::sphere(TABLE2_RULE).unwrap();
    let dirs = rule.directions().unwrap();
    let c = moduli(0.15).unwrap();
    let flow = Flow::NonAssociated;
    let micro =
        Model3::microplane_on_rule(dirs, Law::coulomb(c.c_n, c.c_t, 30.0, flow).unwrap()).unwrap();
    let packing = Packing {
        contacts: 5000.0,
        radius: 0.37,
        volume: 12.5,
    };
    let wrong = Model3::assembly_on_rule(
        dirs,
        &packing,
        Law::coulomb(c.c_n, c.c_t, 30.0, flow).unwrap(),
    )
    .unwrap();
    let t = table2_agreement(&micro, &wrong, 0.74, &mixed_path());
    assert!(!t.stress.holds() && !t.tangent.holds(), "{t:?}");
}

#[test]
fn kuhn_tucker_holds_after_every_step() {
    let cases = kuhn_tucker_cases().unwrap();
    assert_eq!(cases.len(), 2);
    for c in cases {
        let k = c.value;
        for m in [k.max_phi, k.min_dgamma, k.max_active_phi] {
            assert!(m.holds(), "{}: {m:?}", c.case);
        }
    }
}

/// Planted fault: the state before a plastic step, judged at the strain
/// after it, violates Φ ≤ 0 on the directions that slide.
#[test]
fn kuhn_tucker_check_catches_an_unreturned_state() {
    let m = microplane(Flow::NonAssociated, 2.0, 0.0).unwrap();
    let p = mixed_path();
    let (from, to) = run(&m, &p);
    assert!(branches(&to)[1] > 0);
    assert!(kuhn_tucker_step(&m, &to, &p[3]).max_phi.holds());
    assert!(!kuhn_tucker_step(&m, &from, &p[3]).max_phi.holds());
}
