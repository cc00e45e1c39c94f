//! Table 1 made executable, numerically: for every rule of mohr-quadrature's
//! registry (sphere and circle), an assembly with one contact per rule point,
//! multiplicity w·N (as w·N identical contacts in parallel, i.e. stiffnesses
//! scaled by w·N), equal radius r and the stiffnesses mapped by
//! k = D V/(4 N r²) · C (eqs. 24 vs 43; derived in `granular::Packing`)
//! reproduces the microplane tensor of eq. 47 on that rule.
//!
//! Every rule is checked once at a fixed case; the smallest and the largest
//! rule of each dimension and the paper's 21 directions are property-tested
//! over random (E, ν) with -1 < ν ≤ 1/4, random r, V and a uniformly random
//! rotation of the rule (quadrature's `randomly_rotated`).
//!
//! Tolerance 1e-13 relative (the bound): both sides are the same sum
//! D Σ w_c [...] of n_c O(1) terms (n_c ≤ 5810), evaluated by different algebra
//! (the granular fast path via v⊗v/|l|² and δ⊗B, the microplane one via the
//! projections), so they differ by rounding only. Rounding errors of random
//! sign grow like √n_c · ulp: √5810 · 2.2e-16 ≈ 1.7e-14, so 1e-13 is a ~6×
//! margin for the largest rule (the worst-case linear bound n_c · ulp, 1.3e-12,
//! is not reached by sums of this kind). The tests print the difference per
//! rule, and the worst over the 64 random cases (`-- --nocapture`).

use mohr_core::check::rel_err_slice;
use mohr_core::granular::{Assembly, ContactStiffness, Packing};
use mohr_core::microplane::elastic::homogenize;
use mohr_core::tensor::fabric::rule_points;
use mohr_core::tensor::mandel::{Dim, MandelDim};
use mohr_core::{Material, NormalTangential};
use mohr_quadrature::Rule;
use proptest::prelude::*;
use proptest::test_runner::{Config, TestRunner};
use std::cell::RefCell;
use std::collections::BTreeMap;

const TOL: f64 = 1e-13;

#[derive(Debug, Clone, Copy)]
struct Case {
    e: f64,
    nu: f64,
    r: f64,
    v: f64,
    seed: u64,
}

/// The relative difference of the two tensors on `rule` rotated by `case.seed`.
fn mismatch<const D: usize, const M: usize>(rule: &Rule<D>, case: &Case) -> f64
where
    Dim<D>: MandelDim<M>,
{
    let rule = rule.randomly_rotated(case.seed);
    // The elastic moduli only: the friction angle does not enter eqs. 43–44.
    let c = Material::new(case.e, case.nu, 30.0)
        .moduli_in::<D>()
        .expect("ν ≤ 1/4");
    let packing = Packing::new(rule.len(), case.r, case.v).expect("valid");
    let k = packing.from_microplane::<D>(&c);
    let granular = Assembly::on_rule(rule_points(&rule), case.r, case.v, &k)
        .expect("valid assembly")
        .voigt_tensor::<M>()
        .expect("stiffness");
    let microplane = homogenize::<D, M>(rule_points(&rule), &c);
    let a: Vec<f64> = granular.iter().copied().collect();
    let b: Vec<f64> = microplane.iter().copied().collect();
    rel_err_slice(&a, &b)
}

/// Every rule of the registry once, at one fixed case (ν = 0.2, a generic
/// rotation): the mapping holds rule by rule.
#[test]
fn granular_assembly_reproduces_the_microplane_tensor_of_every_rule() {
    let spheres = mohr_quadrature::sphere_rules();
    let circles = mohr_quadrature::circle_rules();
    assert!(spheres.len() >= 32 && !circles.is_empty());
    let case = Case {
        e: 30000.0,
        nu: 0.2,
        r: 0.7,
        v: 3.0,
        seed: 20,
    };
    println!("rule | relative difference at {case:?}");
    for rule in spheres {
        let m = mismatch::<3, 6>(rule, &case);
        println!("{} | {m:.2e}", rule.meta().name);
        assert!(m < TOL, "{}: {case:?} off by {m:e}", rule.meta().name);
    }
    for rule in circles {
        let m = mismatch::<2, 3>(rule, &case);
        println!("{} | {m:.2e}", rule.meta().name);
        assert!(m < TOL, "{}: {case:?} off by {m:e}", rule.meta().name);
    }
}

/// The smallest and the largest rule of each dimension (the largest sums the
/// most terms, the worst case for rounding) and the paper's 21 directions,
/// over 64 random cases.
#[test]
fn granular_assembly_reproduces_the_microplane_tensor_for_random_constants_and_rotations() {
    let by_len = |a: &&Rule<3>, b: &&Rule<3>| a.len().cmp(&b.len());
    let spheres = mohr_quadrature::sphere_rules();
    let paper = mohr_quadrature::sphere("bazant-oh:21").expect("built-in");
    let spheres: Vec<&Rule<3>> = [
        spheres.iter().min_by(by_len),
        spheres.iter().max_by(by_len),
        Some(&paper),
    ]
    .into_iter()
    .flatten()
    .collect();
    let circles = mohr_quadrature::circle_rules();
    let circles: Vec<&Rule<2>> = [
        circles.iter().min_by_key(|r| r.len()),
        circles.iter().max_by_key(|r| r.len()),
    ]
    .into_iter()
    .flatten()
    .collect();
    assert_eq!((spheres.len(), circles.len()), (3, 2));
    assert!(
        spheres[1].len() >= 5810,
        "the largest rule has {}",
        spheres[1].len()
    );
    let worst: RefCell<BTreeMap<String, f64>> = RefCell::new(BTreeMap::new());
    let config = Config {
        cases: 64,
        failure_persistence: None,
        ..Config::default()
    };
    let mut runner = TestRunner::new(config);
    let strategy = (
        0.0f64..5.0,
        -0.99f64..=0.25,
        0.01f64..10.0,
        0.1f64..100.0,
        any::<u64>(),
    );
    runner
        .run(&strategy, |(log_e, nu, r, v, seed)| {
            let case = Case {
                e: 10f64.powf(log_e),
                nu,
                r,
                v,
                seed,
            };
            for rule in &spheres {
                let m = mismatch::<3, 6>(rule, &case);
                let mut worst = worst.borrow_mut();
                let w = worst.entry(rule.meta().name.clone()).or_insert(0.0);
                *w = w.max(m);
                prop_assert!(m < TOL, "{}: {case:?} off by {m:e}", rule.meta().name);
            }
            for rule in &circles {
                let m = mismatch::<2, 3>(rule, &case);
                let mut worst = worst.borrow_mut();
                let w = worst.entry(rule.meta().name.clone()).or_insert(0.0);
                *w = w.max(m);
                prop_assert!(m < TOL, "{}: {case:?} off by {m:e}", rule.meta().name);
            }
            Ok(())
        })
        .unwrap_or_else(|e| panic!("{e}"));
    println!("rule | max relative difference over 64 cases");
    for (name, m) in worst.borrow().iter() {
        println!("{name} | {m:.2e}");
    }
}

/// The mapping must matter: with the 3-D factor in D = 2 (or the wrong
/// factor anywhere) the tensors differ.
#[test]
fn a_wrong_stiffness_map_is_caught() {
    let rule = mohr_quadrature::circle("circle:16").expect("built-in");
    let c = NormalTangential { c_n: 3.0, c_t: 1.0 };
    let (n, r, v) = (16usize, 0.5, 2.0);
    let wrong = 3.0 * v / (4.0 * n as f64 * r * r); // the 3-D factor
    let k = ContactStiffness {
        k_n: wrong * c.c_n,
        k_t: wrong * c.c_t,
    };
    let g = Assembly::on_rule(rule_points(&rule), r, v, &k)
        .expect("valid")
        .voigt_tensor::<3>()
        .expect("k");
    let mp = homogenize::<2, 3>(rule_points(&rule), &c);
    let a: Vec<f64> = g.iter().copied().collect();
    let b: Vec<f64> = mp.iter().copied().collect();
    assert!(rel_err_slice(&a, &b) > 0.1);
}
