//! The fabric identities of eqs. 6–7 for every registered rule of degree
//! $\ge 4$, on $S^1$ and $S^2$, as property tests over uniformly random
//! rotations of the rule (the rotation seed is the random input):
//! $\sum_c w_c\,\mathbf n_c\otimes\mathbf n_c = \tfrac1D\mathbf 1$,
//! $\sum_c w_c\,\mathbf N_c\otimes\mathbf N_c = \langle\mathbf N\otimes\mathbf N\rangle$ and
//! $\sum_c w_c\,\mathbf T_c^T\cdot\mathbf T_c = \langle\mathbf T^T\cdot\mathbf T\rangle$, with the
//! exact right-hand sides of mohr-verify, checked twice: by
//! [`check_fabric`] (full index) and by mohr-core's Mandel
//! [`projection_means`]. A rule of degree 3 (`lebedev:3`, `circle:4`) must
//! fail the same comparison.
//!
//! **Tolerance** (derived, not tuned). With $|\mathbf n| = 1$,
//! $|T_{ikl}| \le \tfrac12(|n_k| + |n_l|) + |n_in_kn_l| \le 2$, so every entry of
//! $\mathbf N\otimes\mathbf N$ and $\mathbf T^T\cdot\mathbf T = \sum_m T^T_{ijm}T_{mkl}$ is bounded
//! by $F = 4D$. Recursive summation of $N$ terms $w_c f_c$, each evaluated with
//! a few roundings, errs by at most $\gamma_{N+k}\sum_c|w_c||f_c|$ (Higham, Thm. 4.1);
//! the random rotation moves each point by $\le (D+5)\varepsilon$ (a $D$-term dot
//! product and the $10^{-15}$ orthogonality of [`mohr_quadrature::random_rotation`]),
//! changing a degree-4 integrand by $\le 4(D+5)\varepsilon F$. Hence
//! $$\text{tol} = (N + 40)\,\varepsilon\,F\sum_c|w_c| + |{\textstyle\sum_c} w_c - 1|\,\max|\text{exact}|,$$
//! the last term for the mass defect. It is at the rounding level (below
//! $2\varepsilon$) for every rule but `icosahedral:61:as_published`, whose
//! printed weights sum to $1 \pm 1.6\cdot10^{-12}$: by icosahedral symmetry
//! (no invariant harmonic of degree 2 or 4) its fourth-order fabric is exactly
//! $(\sum_c w_c)$ times the exact one, so the mass term is its whole error. That
//! defect is asserted separately, so it cannot hide a defect elsewhere. The
//! Mandel matrix scales entries by $s_as_b \le 2$, so the core comparison uses
//! twice the tolerance.

use std::sync::LazyLock;

use mohr_core::tensor::fabric::projection_means;
use mohr_core::tensor::mandel::from_tensor4;
use mohr_core::{Dim, MandelDim, MandelMatrix, Tensor4, Vector};
use mohr_quadrature::{Rule, circle, circle_rules, sphere, sphere_rules};
use mohr_verify::{check_fabric, mean_nn, mean_tt};
use proptest::prelude::*;

/// The one rule with a known mass defect, from its printed digits.
const AS_PUBLISHED: &str = "icosahedral:61:as_published";
/// Its bound: $|\sum_c w_c - 1| \le 1.6\cdot10^{-12}$.
const AS_PUBLISHED_MASS: f64 = 1.6e-12;
/// Every other rule sums to one within $10^{-15}$ (certified with a compensated
/// sum by mohr-quadrature's structural tests); the plain sum here adds up to
/// $(N-1)\varepsilon\sum_c|w_c|$.
const MASS: f64 = 1e-15;
/// Proptest cases (random rotations) per rule family.
const CASES: u32 = 32;

/// The exact ⟨N⊗N⟩ and ⟨TᵀT⟩ of the verify layer in Mandel form, rounded once.
struct Exact<const M: usize> {
    nn: MandelMatrix<M>,
    tt: MandelMatrix<M>,
    /// The largest exact full-index entry of these and of ⟨n⊗n⟩.
    max_entry: f64,
}

fn exact<const D: usize, const M: usize>() -> Exact<M>
where
    Dim<D>: MandelDim<M>,
{
    let full = |t: Vec<f64>| {
        assert_eq!(t.len(), D * D * D * D, "exact tensor of order 4 in D = {D}");
        Tensor4::<D>::from_fn(|i, j, k, l| t[((i * D + j) * D + k) * D + l])
    };
    let nn = full(mean_nn(D).expect("exact ⟨N⊗N⟩").to_f64());
    let tt = full(mean_tt(D).expect("exact ⟨TᵀT⟩").to_f64());
    let entries = nn.0.iter().chain(tt.0.iter()).flatten().flatten().flatten();
    Exact {
        nn: from_tensor4::<D, M>(&nn),
        tt: from_tensor4::<D, M>(&tt),
        // ⟨n⊗n⟩ = 1/D·1 is compared too.
        max_entry: entries.fold(1.0 / D as f64, |m, x| m.max(x.abs())),
    }
}

static EXACT2: LazyLock<Exact<3>> = LazyLock::new(exact::<2, 3>);
static EXACT3: LazyLock<Exact<6>> = LazyLock::new(exact::<3, 6>);

/// The deviations of one rule and the tolerance they are held to.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Deviation {
    /// Largest entry-wise deviation of the full-index check ([`check_fabric`]).
    verify: f64,
    /// Largest entry-wise deviation of the core's Mandel matrices.
    core: f64,
    /// The tolerance of the module docs (full index; the core gets twice it).
    tol: f64,
}

impl Deviation {
    fn passes(&self) -> bool {
        self.verify <= self.tol && self.core <= 2.0 * self.tol
    }
}

fn max_abs_diff<const M: usize>(a: &MandelMatrix<M>, b: &MandelMatrix<M>) -> f64 {
    (a - b).iter().fold(0.0, |m, x| m.max(x.abs()))
}

/// $\sum_c |w_c|$ (one for positive rules).
fn abs_sum<const D: usize>(rule: &Rule<D>) -> f64 {
    rule.weights().iter().map(|w| w.abs()).sum()
}

/// The comparison of both numeric paths with the exact layer.
fn deviation<const D: usize, const M: usize>(rule: &Rule<D>, exact: &Exact<M>) -> Deviation
where
    Dim<D>: MandelDim<M>,
{
    let check = check_fabric(rule.iter().map(|(n, w)| (*n, w)));
    let (nn, tt) = projection_means::<D, M>(rule.iter().map(|(n, w)| (Vector::<D>::from(*n), w)));
    let f = 4.0 * D as f64;
    let rounding = (rule.len() as f64 + 40.0) * f64::EPSILON * f * abs_sum(rule);
    Deviation {
        verify: check.max_deviation(),
        core: max_abs_diff(&nn, &exact.nn).max(max_abs_diff(&tt, &exact.tt)),
        tol: rounding + check.weight_sum_error * exact.max_entry,
    }
}

/// Asserts the mass bound of the rule, then that both paths pass.
fn assert_identities<const D: usize, const M: usize>(
    rule: &Rule<D>,
    exact: &Exact<M>,
) -> Result<Deviation, TestCaseError>
where
    Dim<D>: MandelDim<M>,
{
    let name = &rule.meta().name;
    let mass = (rule.weights().iter().sum::<f64>() - 1.0).abs();
    let certified = if name.starts_with(AS_PUBLISHED) {
        AS_PUBLISHED_MASS
    } else {
        MASS
    };
    let bound = certified + rule.len() as f64 * f64::EPSILON * abs_sum(rule);
    prop_assert!(mass <= bound, "{name}: |Σw − 1| = {mass:e} > {bound:e}");
    let d = deviation(rule, exact);
    prop_assert!(d.passes(), "{name}: {d:?}");
    Ok(d)
}

fn sphere_family(family: &str) -> Vec<&'static Rule<3>> {
    let rules: Vec<_> = sphere_rules()
        .iter()
        .filter(|r| r.meta().family == family && r.meta().degree.is_some_and(|p| p >= 4))
        .collect();
    assert!(!rules.is_empty(), "no {family} rule of degree ≥ 4");
    rules
}

/// Checks every rule of a family rotated by `seed`; returns the largest
/// deviations (full index, Mandel) and the largest deviation / tolerance.
fn sphere_family_rotated(family: &str, seed: u64) -> Result<[f64; 3], TestCaseError> {
    let mut worst = [0.0_f64; 3];
    for rule in sphere_family(family) {
        let d = assert_identities(&rule.randomly_rotated(seed), &EXACT3)?;
        let ratio = (d.verify / d.tol).max(d.core / (2.0 * d.tol));
        worst = [
            worst[0].max(d.verify),
            worst[1].max(d.core),
            worst[2].max(ratio),
        ];
    }
    Ok(worst)
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(CASES))]

    #[test]
    fn lebedev_rules_satisfy_eqs_6_7_in_any_orientation(seed in any::<u64>()) {
        sphere_family_rotated("lebedev", seed)?;
    }

    #[test]
    fn bazant_oh_rules_satisfy_eqs_6_7_in_any_orientation(seed in any::<u64>()) {
        sphere_family_rotated("bazant-oh", seed)?;
    }

    #[test]
    fn icosahedral_rules_satisfy_eqs_6_7_in_any_orientation(seed in any::<u64>()) {
        sphere_family_rotated("icosahedral", seed)?;
    }

    #[test]
    fn circle_rules_satisfy_eqs_6_7_in_any_orientation(seed in any::<u64>()) {
        let rules: Vec<_> = circle_rules()
            .iter()
            .filter(|r| r.meta().degree.is_some_and(|p| p >= 4))
            .collect();
        prop_assert!(!rules.is_empty());
        for rule in rules {
            assert_identities(&rule.randomly_rotated(seed), &EXACT2)?;
        }
    }

    /// The comparison can fail: degree-3 rules do not integrate ⟨N⊗N⟩, in any
    /// orientation, and both paths see it by many orders of magnitude.
    #[test]
    fn degree_3_rules_are_rejected_in_any_orientation(seed in any::<u64>()) {
        let lebedev3 = sphere("lebedev:3").map_err(|e| TestCaseError::fail(e.to_string()))?;
        prop_assert_eq!(lebedev3.meta().degree, Some(3));
        let d = deviation(&lebedev3.randomly_rotated(seed), &EXACT3);
        prop_assert!(!d.passes());
        prop_assert!(d.verify > 1e6 * d.tol && d.core > 1e6 * d.tol, "{:?}", d);
        let circle4 = circle("circle:4").map_err(|e| TestCaseError::fail(e.to_string()))?;
        let d = deviation(&circle4.randomly_rotated(seed), &EXACT2);
        prop_assert!(d.verify > 1e6 * d.tol && d.core > 1e6 * d.tol, "{:?}", d);
    }
}

/// Unrotated, `lebedev:3` (the 6 axis points, weight 1/6) misses
/// $\langle x^4\rangle = 1/5$ by $1/3 - 1/5 = 2/15$: the rejection measures the
/// true error, not noise.
#[test]
fn lebedev_3_misses_the_fourth_moment_by_two_fifteenths() {
    let rule = sphere("lebedev:3").expect("built-in rule");
    let d = deviation(&rule, &EXACT3);
    assert!((d.verify - 2.0 / 15.0).abs() < 1e-15, "{d:?}");
    assert!(!d.passes());
}

/// Prints the worst deviation / tolerance per family for one rotation
/// (`--nocapture`), and checks that the as-published rule's error is the mass
/// defect the tolerance allows for, not more.
#[test]
fn worst_ratio_per_family_and_the_as_published_defect() {
    for family in ["lebedev", "bazant-oh", "icosahedral"] {
        let [verify, core, ratio] = sphere_family_rotated(family, 1).expect("passes");
        println!(
            "{family:<12} max deviation {verify:.2e} (verify) {core:.2e} (core), \
             worst deviation / tolerance {ratio:.2e}"
        );
    }
    let circle_max = circle_rules()
        .iter()
        .filter(|r| r.meta().degree.is_some_and(|p| p >= 4))
        .map(|r| deviation(&r.randomly_rotated(1), &EXACT2))
        .fold(0.0_f64, |m, d| m.max(d.verify).max(d.core));
    println!("circle       max deviation {circle_max:.2e} (verify and core)");
    let rule = sphere(AS_PUBLISHED).expect("built-in rule");
    let d = deviation(&rule, &EXACT3);
    let mass = (rule.weights().iter().sum::<f64>() - 1.0).abs();
    println!("{AS_PUBLISHED}: |Σw − 1| = {mass:.2e}, {d:?}");
    assert!(mass > 1e-13, "the printed weights do not sum to 1 exactly");
    assert!(d.passes(), "{d:?}");
    // Its largest deviation is the mass defect times ⟨n_x²⟩ = 1/3, to rounding.
    let rounding = d.tol - mass * EXACT3.max_entry;
    assert!(
        (d.verify - mass / 3.0).abs() <= rounding,
        "{d:?}: not the mass defect"
    );
}
