//! Structural certification: unit points, weights summing to one, symmetry,
//! antipodality as claimed.

use mohr_quadrature::octahedral::symmetries;
use mohr_quadrature::{QuadratureError, Rule, circle_rules, sphere_rules};

use crate::common::{mass_tolerance, sum};

/// Exact `a·b + c` split: returns (hi, lo) with hi + lo = a·b exactly.
fn two_prod(a: f64, b: f64) -> (f64, f64) {
    let p = a * b;
    (p, a.mul_add(b, -p))
}

/// $|\mathbf n| - 1$ to within a small fraction of an ulp: $|n|^2 - 1$
/// summed from exact products, halved.
fn norm_defect<const D: usize>(n: &[f64; D]) -> f64 {
    let mut terms = vec![-1.0];
    for &x in n {
        let (hi, lo) = two_prod(x, x);
        terms.extend([hi, lo]);
    }
    sum(terms) / 2.0
}

fn check_basic<const D: usize>(rule: &Rule<D>) {
    let name = &rule.meta().name;
    for n in rule.points() {
        let d = norm_defect(n);
        assert!(d.abs() <= 2.0 * f64::EPSILON, "{name}: |{n:?}| − 1 = {d:e}");
    }
    let s = sum(rule.weights().iter().copied());
    assert!(
        (s - 1.0).abs() <= mass_tolerance(rule),
        "{name}: Σw − 1 = {:e}",
        s - 1.0
    );
    assert_eq!(
        rule.meta().antipodal,
        rule.is_antipodal(),
        "{name}: antipodality claim"
    );
    assert!(!rule.is_empty(), "{name}");
}

#[test]
fn every_built_in_rule_has_unit_points_and_unit_mass() {
    sphere_rules().iter().for_each(check_basic);
    circle_rules().iter().for_each(check_basic);
    for name in [
        "fibonacci:1",
        "fibonacci:7",
        "fibonacci:1000",
        "montecarlo:999:seed=4",
        "montecarlo:1000:antithetic",
    ] {
        check_basic(&mohr_quadrature::sphere(name).expect("valid name"));
    }
    for name in [
        "circle:1",
        "circle:7",
        "circle:1000",
        "montecarlo:502:seed=4:antithetic",
    ] {
        check_basic(&mohr_quadrature::circle(name).expect("valid name"));
    }
}

/// Every symmetry maps the rule onto itself, point for point with equal
/// weights, exactly (the orbits are expanded by exact sign flips and
/// permutations).
fn assert_invariant(rule: &Rule<3>, group: &[([usize; 3], [f64; 3])]) {
    let key = |p: &[f64; 3]| p.map(|x| (x + 0.0).to_bits());
    let index: std::collections::HashMap<[u64; 3], f64> =
        rule.iter().map(|(p, w)| (key(p), w)).collect();
    assert_eq!(
        index.len(),
        rule.len(),
        "{}: repeated points",
        rule.meta().name
    );
    for (perm, signs) in group {
        for (p, w) in rule.iter() {
            let q = [0, 1, 2].map(|k| signs[k] * p[perm[k]]);
            assert_eq!(
                index.get(&key(&q)),
                Some(&w),
                "{}: {p:?} ↦ {q:?}",
                rule.meta().name
            );
        }
    }
}

#[test]
fn octahedral_rules_are_invariant_under_the_cube_group() {
    let group = symmetries().collect::<Vec<_>>();
    let octahedral = sphere_rules()
        .iter()
        .filter(|r| matches!(r.meta().family, "lebedev" | "bazant-oh"));
    let mut count = 0;
    for rule in octahedral {
        assert_invariant(rule, &group);
        count += 1;
    }
    assert!(count >= 32, "only {count} octahedral rules checked");
}

/// Icosahedral rules contain the 24 symmetries that are exact in floating point
/// in the standard orientation (sign flips and cyclic permutations, the group
/// $T_h$), and the five-fold rotation about a vertex maps each point to within
/// rounding of another point of equal weight.
#[test]
fn icosahedral_rules_are_invariant_under_their_group() {
    let cyclic: Vec<_> = symmetries()
        .filter(|(p, _)| matches!(p, [0, 1, 2] | [1, 2, 0] | [2, 0, 1]))
        .collect();
    for rule in sphere_rules()
        .iter()
        .filter(|r| r.meta().family == "icosahedral")
    {
        assert_invariant(rule, &cyclic);
        let phi = (1.0 + 5f64.sqrt()) / 2.0;
        let axis = {
            let r = (1.0 + phi * phi).sqrt();
            [0.0, 1.0 / r, phi / r]
        };
        for (p, w) in rule.iter() {
            let q = rotate(p, &axis, std::f64::consts::TAU / 5.0);
            let near = rule
                .iter()
                .any(|(o, v)| v == w && o.iter().zip(&q).all(|(a, b)| (a - b).abs() < 1e-14));
            assert!(
                near,
                "{}: the five-fold rotation moves {p:?} off the rule",
                rule.meta().name
            );
        }
    }
}

/// Rodrigues' rotation of `p` by `angle` about the unit `axis`.
fn rotate(p: &[f64; 3], k: &[f64; 3], angle: f64) -> [f64; 3] {
    let (s, c) = angle.sin_cos();
    let kxp = [
        k[1] * p[2] - k[2] * p[1],
        k[2] * p[0] - k[0] * p[2],
        k[0] * p[1] - k[1] * p[0],
    ];
    let kp: f64 = k.iter().zip(p).map(|(a, b)| a * b).sum();
    [0, 1, 2].map(|i| p[i] * c + kxp[i] * s + k[i] * kp * (1.0 - c))
}

/// Equally spaced circle rules: reflection $y \mapsto -y$ and the rotation by
/// $2\pi/N$ map the set onto itself up to rounding of the angles.
#[test]
fn circle_rules_have_the_symmetry_of_the_regular_polygon() {
    for rule in circle_rules() {
        let n = rule.len();
        let (s, c) = (std::f64::consts::TAU / n as f64).sin_cos();
        for p in rule.points() {
            let images = [[p[0], -p[1]], [c * p[0] - s * p[1], s * p[0] + c * p[1]]];
            for q in images {
                let near = rule
                    .points()
                    .iter()
                    .any(|o| (o[0] - q[0]).abs() < 1e-15 && (o[1] - q[1]).abs() < 1e-15);
                assert!(near, "{}: {p:?} ↦ {q:?} is not a point", rule.meta().name);
            }
        }
    }
}

#[test]
fn direction_sets_are_half_the_rule_with_doubled_weights() {
    for rule in sphere_rules() {
        let half = rule
            .directions()
            .expect("built-in sphere rules are antipodal");
        assert_eq!(2 * half.len(), rule.len(), "{}", rule.meta().name);
        for (p, w) in half.iter() {
            let i = rule
                .points()
                .iter()
                .position(|q| q == p)
                .expect("direction is a point of the rule");
            let j = rule
                .points()
                .iter()
                .position(|q| q.iter().zip(p).all(|(a, b)| *a == -*b))
                .expect("its opposite too");
            assert_eq!(w, 2.0 * rule.weights()[i], "{}", rule.meta().name);
            assert_eq!(rule.weights()[i], rule.weights()[j], "{}", rule.meta().name);
        }
        assert!(!half.is_antipodal(), "{}", half.meta().name);
    }
    let odd = mohr_quadrature::circle("circle:7").expect("valid name");
    assert!(
        matches!(
            odd.directions(),
            Err(QuadratureError::NotAntipodal { ref name, points: 7 }) if name == "circle:7"
        ),
        "{:?}",
        odd.directions().map(|d| d.len())
    );
}
