//! The certified degree of every built-in rule is exactly right: with $Y_{lm}$
//! normalised to mean square one, $e_l \le 10^{-14}$ for $1 \le l \le p$ and
//! $e_{p+1} > 10^{-6}$ (`harmonics::sphere_errors`), decided by
//! [`Certificate::check`] (whose docs derive the thresholds). Run with
//! `--nocapture` to print the table.

use mohr_quadrature::harmonics::{circle_errors, sphere_errors};
use mohr_quadrature::{Certificate, Rule, circle_rules, sphere_rules};

use crate::common::mass_tolerance;

/// Checks the errors `errors` (e_0 … at least the first counted degree above
/// `p`) of `rule` against degree `p`; for direction sets only the even degrees
/// count. Returns (max e_l for the counted 1 ≤ l ≤ p, e at the next counted degree).
fn check<const D: usize>(rule: &Rule<D>, p: usize, errors: Vec<f64>, mass_tol: f64) -> (f64, f64) {
    let c = Certificate::from_errors(rule.meta(), errors);
    assert!(
        c.errors[0] <= mass_tol,
        "{}: Σw − 1 = {}",
        c.name,
        c.errors[0]
    );
    assert_eq!(c.check(), Ok(p as u32), "{}", c.name);
    let next = c.next().expect("checked");
    (c.max_exact_error().expect("checked"), c.errors[next])
}

fn certify_sphere(rules: impl Iterator<Item = &'static Rule<3>>) {
    for rule in rules {
        let p = rule.meta().degree.expect("built-in rules have a degree") as usize;
        let (max, next) = check(rule, p, sphere_errors(rule, p + 1), mass_tolerance(rule));
        println!(
            "{:<28} points {:>5}  degree {p:>3}  max e_l {max:.2e}  e_p+1 {next:.2e}",
            rule.meta().name,
            rule.len()
        );
    }
}

fn by_degree(range: std::ops::RangeInclusive<u32>) -> impl Iterator<Item = &'static Rule<3>> {
    sphere_rules()
        .iter()
        .filter(move |r| r.meta().degree.is_some_and(|p| range.contains(&p)))
}

// Split by cost (∝ points · degree²) so that the test harness runs them in parallel.
#[test]
fn sphere_rules_up_to_degree_59() {
    certify_sphere(by_degree(0..=59));
}
#[test]
fn sphere_rules_65_to_89() {
    certify_sphere(by_degree(65..=89));
}
#[test]
fn sphere_rules_95_to_113() {
    certify_sphere(by_degree(95..=113));
}
#[test]
fn sphere_rule_119() {
    certify_sphere(by_degree(119..=119));
}
#[test]
fn sphere_rule_125() {
    certify_sphere(by_degree(125..=125));
}
#[test]
fn sphere_rule_131() {
    certify_sphere(by_degree(131..=131));
}

#[test]
fn every_built_in_sphere_rule_is_certified_here() {
    let covered = [0..=59, 65..=89, 95..=113, 119..=119, 125..=125, 131..=131];
    for rule in sphere_rules() {
        let p = rule.meta().degree.expect("built-in rules have a degree");
        assert!(
            covered.iter().any(|r| r.contains(&p)),
            "{} (degree {p}) is not certified",
            rule.meta().name
        );
    }
}

/// The direction sets (antipodal halves, doubled weights) integrate even
/// harmonics to the rule's degree: checked on every antipodal rule up to
/// degree 41 (all microplane rules among them).
#[test]
fn direction_sets_are_exact_for_even_harmonics() {
    for rule in by_degree(0..=41) {
        let half = rule
            .directions()
            .expect("built-in sphere rules are antipodal");
        let p = rule.meta().degree.unwrap_or(0) as usize;
        check(half, p, sphere_errors(half, p + 2), mass_tolerance(half));
    }
    for rule in circle_rules() {
        let half = rule
            .directions()
            .expect("built-in circle rules have even N");
        let p = rule.meta().degree.unwrap_or(0) as usize;
        check(half, p, circle_errors(half, p + 2), 1e-15);
    }
}

/// Rotation keeps the degree: rounding the rotated points costs ≈ l·ε/√N.
#[test]
fn rotated_rules_keep_their_degree() {
    for name in ["lebedev:17", "lebedev:41", "lebedev:131"] {
        let rule = mohr_quadrature::sphere(name).expect("built-in");
        for seed in [1, 2] {
            let rotated = rule.randomly_rotated(seed);
            let p = rotated.meta().degree.unwrap_or(0) as usize;
            check(&rotated, p, sphere_errors(&rotated, p + 1), 1e-15);
        }
    }
    for n in [5, 16, 64] {
        let rotated =
            mohr_quadrature::circle(&format!("circle:{n}:rotated=3")).expect("valid name");
        check(&rotated, n - 1, circle_errors(&rotated, n), 1e-15);
    }
}

/// `circle:N` has degree exactly N − 1, for the built-ins and any other N.
#[test]
fn circle_rules_have_degree_n_minus_1() {
    let generated = [1, 2, 3, 5, 7, 9, 33, 100, 257].map(|n| {
        mohr_quadrature::circle(&format!("circle:{n}"))
            .expect("valid name")
            .into_owned()
    });
    for rule in circle_rules().iter().chain(&generated) {
        let p = rule.meta().degree.expect("circle rules have a degree") as usize;
        assert_eq!(p + 1, rule.len(), "{}", rule.meta().name);
        let (max, next) = check(rule, p, circle_errors(rule, p + 1), 1e-15);
        println!(
            "{:<28} points {:>5}  degree {p:>3}  max e_k {max:.2e}  e_p+1 {next:.2e}",
            rule.meta().name,
            rule.len()
        );
    }
}
