//! The spherical harmonics used to certify degrees are checked against closed
//! forms, against exact monomial moments, and by the addition theorem to l = 135.

use mohr_quadrature::certificate::INEXACT;
use mohr_quadrature::harmonics::{SphericalHarmonics, index, sphere_errors};
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use rand_distr::{Distribution, UnitSphere};

use crate::common::{exponents, mass_tolerance, rule_moment, sphere_moment};

fn random_points(n: usize, seed: u64) -> Vec<[f64; 3]> {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    (0..n).map(|_| UnitSphere.sample(&mut rng)).collect()
}

#[test]
fn low_degrees_match_closed_forms() {
    let h = SphericalHarmonics::new(2);
    let (s3, s5, s15) = (3f64.sqrt(), 5f64.sqrt(), 15f64.sqrt());
    let mut y = Vec::new();
    for [x, yy, z] in random_points(100, 1) {
        h.eval(&[x, yy, z], &mut y);
        let want = [
            (index(0, 0), 1.0),
            (index(1, 0), s3 * z),
            (index(1, 1), s3 * x),
            (index(1, -1), s3 * yy),
            (index(2, 0), s5 * (3.0 * z * z - 1.0) / 2.0),
            (index(2, 1), s15 * x * z),
            (index(2, -1), s15 * yy * z),
            (index(2, 2), s15 * (x * x - yy * yy) / 2.0),
            (index(2, -2), s15 * x * yy),
        ];
        for (i, w) in want {
            assert!(
                (y[i] - w).abs() < 1e-14,
                "Y[{i}] = {} vs closed form {w}",
                y[i]
            );
        }
    }
}

/// lebedev:131 reproduces every exact monomial moment up to degree 24, so it
/// integrates every polynomial of degree ≤ 24 exactly; the products
/// $Y_{lm}Y_{l'm'}$ with $l, l' \le 12$ are such polynomials, and their means
/// must form the identity matrix: the harmonics are orthonormal in the exact
/// inner product, independently of the harmonic certification itself.
#[test]
fn harmonics_are_orthonormal_under_exact_moments() {
    let rule = mohr_quadrature::sphere("lebedev:131").expect("built-in rule");
    for d in 0..=24 {
        for e in exponents(d) {
            let (got, want) = (rule_moment(&rule, e), sphere_moment(e));
            assert!(
                (got - want).abs() < 1e-15,
                "⟨x^{e:?}⟩ = {got}, exact {want}"
            );
        }
    }
    let lmax = 12;
    let size = (lmax + 1) * (lmax + 1);
    let h = SphericalHarmonics::new(lmax);
    let mut gram = vec![0.0; size * size];
    let mut y = Vec::new();
    for (n, w) in rule.iter() {
        h.eval(n, &mut y);
        for i in 0..size {
            for j in 0..size {
                gram[i * size + j] += w * y[i] * y[j];
            }
        }
    }
    for i in 0..size {
        for j in 0..size {
            let want = if i == j { 1.0 } else { 0.0 };
            let g = gram[i * size + j];
            assert!((g - want).abs() < 1e-13, "⟨Y_{i} Y_{j}⟩ = {g}");
        }
    }
}

/// Addition theorem: $\sum_m Y_{lm}(\mathbf n)Y_{lm}(\mathbf n') = (2l+1)P_l(\mathbf n\cdot\mathbf n')$,
/// with $P_l$ from Bonnet's recurrence, for every $l \le 135$ — a check of the
/// recurrence's stability far beyond where monomials can see anything. The
/// tolerance is $10^{-13}(2l+1)$: each $Y_{lm}$ carries a relative rounding
/// error of order $l\,\varepsilon$ and the sum has $2l+1$ terms of size
/// $\le 2l+1$ at worst.
#[test]
fn addition_theorem_holds_to_degree_135() {
    let lmax = 135;
    let h = SphericalHarmonics::new(lmax);
    let (mut ya, mut yb) = (Vec::new(), Vec::new());
    let points = random_points(40, 2);
    // Include the poles and the equator, where sin θ or cos θ vanish.
    let special = [
        [0.0, 0.0, 1.0],
        [0.0, 0.0, -1.0],
        [1.0, 0.0, 0.0],
        [0.6, 0.8, 0.0],
    ];
    for pair in points
        .chunks(2)
        .map(|c| [c[0], c[1]])
        .chain(special.iter().map(|&s| [s, points[0]]))
    {
        let [a, b] = pair;
        h.eval(&a, &mut ya);
        h.eval(&b, &mut yb);
        let t: f64 = a.iter().zip(&b).map(|(x, y)| x * y).sum();
        let (mut p0, mut p1) = (1.0, t);
        for l in 0..=lmax {
            let pl = if l == 0 { 1.0 } else { p1 };
            let sum: f64 = (-(l as isize)..=l as isize)
                .map(|m| ya[index(l, m)] * yb[index(l, m)])
                .sum();
            let want = (2 * l + 1) as f64 * pl;
            assert!(
                (sum - want).abs() < 1e-13 * (2 * l + 1) as f64,
                "l = {l}: {sum} vs {want}"
            );
            let diag: f64 = (-(l as isize)..=l as isize)
                .map(|m| ya[index(l, m)].powi(2))
                .sum();
            assert!(
                (diag - (2 * l + 1) as f64).abs() < 1e-13 * (2 * l + 1) as f64,
                "l = {l}: {diag}"
            );
            if l >= 1 {
                let lf = l as f64;
                let p2 = ((2.0 * lf + 1.0) * t * p1 - lf * p0) / (lf + 1.0);
                (p0, p1) = (p1, p2);
            }
        }
    }
}

/// At low degree the harmonic verdict agrees with the monomial one: a rule of
/// degree $p$ reproduces every exact moment of degree $\le p$, and some moment
/// of degree $p + 1$ (or $p + 2$, the next even degree) is wrong.
#[test]
fn harmonic_verdict_matches_monomials_at_low_degree() {
    for rule in mohr_quadrature::sphere_rules()
        .iter()
        .filter(|r| r.meta().degree.is_some_and(|p| p <= 11))
    {
        let p = rule.meta().degree.unwrap_or(0);
        for d in 0..=p {
            for e in exponents(d) {
                let (got, want) = (rule_moment(rule, e), sphere_moment(e));
                assert!(
                    (got - want).abs() < 1e-15 + mass_tolerance(rule) * want,
                    "{}: ⟨x^{e:?}⟩ = {got}, exact {want}",
                    rule.meta().name
                );
            }
        }
        let worst = (p + 1..=p + 2)
            .flat_map(exponents)
            .map(|e| (rule_moment(rule, e) - sphere_moment(e)).abs())
            .fold(0.0, f64::max);
        assert!(
            worst > INEXACT,
            "{}: no monomial of degree {} or {} is wrong",
            rule.meta().name,
            p + 1,
            p + 2
        );
        let e = sphere_errors(rule, p as usize + 1);
        assert!(e[p as usize + 1] > INEXACT, "{}", rule.meta().name);
    }
}
