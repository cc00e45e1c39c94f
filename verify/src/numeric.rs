//! The numeric side of the fabric identities: integrate $\langle\mathbf n\otimes\mathbf n\rangle$,
//! $\langle\mathbf N\otimes\mathbf N\rangle$ and $\langle\mathbf T^T\cdot\mathbf T\rangle$ (eqs. 5–7)
//! with any list of (direction, weight) pairs and compare with the exact tensors.
//!
//! $\mathbf N$ and $\mathbf T$ are written here directly from their index
//! formulas, independently of mohr-core, so that the two can be cross-checked.

use crate::ExactError;
use crate::fabric::{fabric_tensor, mean_nn, mean_tt};
use crate::tensor::ExactTensor;
use mohr_core::tensor::tensor2::kronecker;

/// How far a (direction, weight) rule is from the exact fabric integrals.
/// Deviations are the largest absolute entry-wise difference; a NaN anywhere
/// makes the deviation NaN.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FabricCheck {
    /// Number of (direction, weight) pairs read.
    pub points: usize,
    /// $|\sum_c w_c - 1|$.
    pub weight_sum_error: f64,
    /// $\max_c \big|\,|\mathbf n_c| - 1\big|$.
    pub norm_error: f64,
    /// Deviation of $\sum_c w_c\,\mathbf n_c\otimes\mathbf n_c$ from $\tfrac1D\mathbf 1$ (eq. 6b).
    pub second: f64,
    /// Deviation of $\sum_c w_c\,\mathbf N_c\otimes\mathbf N_c$ from the exact $\langle\mathbf N\otimes\mathbf N\rangle$ (eq. 7a).
    pub nn: f64,
    /// Deviation of $\sum_c w_c\,\mathbf T_c^T\cdot\mathbf T_c$ from the exact $\langle\mathbf T^T\cdot\mathbf T\rangle$ (eq. 7b).
    pub ttt: f64,
}

impl FabricCheck {
    /// The largest of the three tensor deviations (NaN if any is NaN).
    pub fn max_deviation(&self) -> f64 {
        nan_max([self.second, self.nn, self.ttt])
    }
}

/// Integrates the fabric tensors of eqs. 6–7 with the rule `points_weights`
/// (weights meant to sum to one, directions meant to be unit) and reports the
/// deviation from the exact tensors of [`crate::fabric`], rounded to `f64`.
/// Directions are used as given, not normalised: [`FabricCheck::norm_error`] says how far off they are.
///
/// `D` must lie in `1..=MAX_CHECK_DIM` (checked at compile time), so the exact
/// side cannot fail; were it ever to, its entries would be NaN and so would the
/// deviation, never a silent pass.
pub fn check_fabric<const D: usize>(
    points_weights: impl IntoIterator<Item = ([f64; D], f64)>,
) -> FabricCheck {
    const {
        assert!(
            D >= 1 && D <= MAX_CHECK_DIM,
            "check_fabric needs 1 <= D <= MAX_CHECK_DIM"
        )
    };
    let exact_second = as_f64(fabric_tensor(D, 2), D * D);
    let exact_nn = as_f64(mean_nn(D), D * D * D * D);
    let exact_ttt = as_f64(mean_tt(D), D * D * D * D);

    let mut second = vec![0.0; D * D];
    let mut nn = vec![0.0; exact_nn.len()];
    let mut ttt = vec![0.0; exact_ttt.len()];
    let (mut points, mut weight_sum, mut norm_error) = (0, 0.0, 0.0_f64);
    for (n, w) in points_weights {
        points += 1;
        weight_sum += w;
        let norm = n.iter().map(|x| x * x).sum::<f64>().sqrt();
        norm_error = nan_max([norm_error, (norm - 1.0).abs()]);
        for (flat, s) in second.iter_mut().enumerate() {
            *s += w * n[flat / D] * n[flat % D];
        }
        for (flat, (a, b)) in nn.iter_mut().zip(ttt.iter_mut()).enumerate() {
            let [i, j, k, l] = digits::<D>(flat);
            *a += w * n_otimes_n(&n, i, j, k, l);
            *b += w * t_transpose_dot_t(&n, i, j, k, l);
        }
    }
    FabricCheck {
        points,
        weight_sum_error: (weight_sum - 1.0).abs(),
        norm_error,
        second: max_abs_diff(&second, &exact_second),
        nn: max_abs_diff(&nn, &exact_nn),
        ttt: max_abs_diff(&ttt, &exact_ttt),
    }
}

/// The tangential strain of eq. 4, $(\mathbf T:\boldsymbol\varepsilon)_i = \sum_{kl}T_{ikl}\,\varepsilon_{kl}$,
/// summed from the index form of $\mathbf T$ (eq. 5). For symmetric $\boldsymbol\varepsilon$
/// it equals $\boldsymbol\varepsilon\cdot\mathbf n - (\mathbf n\cdot\boldsymbol\varepsilon\cdot\mathbf n)\,\mathbf n$.
/// A reference for cross-checking mohr-core.
pub fn tangential_strain<const D: usize>(n: &[f64; D], eps: &[[f64; D]; D]) -> [f64; D] {
    std::array::from_fn(|i| {
        (0..D)
            .flat_map(|k| (0..D).map(move |l| (k, l)))
            .map(|(k, l)| t(n, i, k, l) * eps[k][l])
            .sum()
    })
}

/// The largest `D` [`check_fabric`] accepts: $D^4$ entries stay within
/// [`MAX_ENTRIES`](crate::tensor::MAX_ENTRIES).
pub const MAX_CHECK_DIM: usize = 32;

/// The exact tensor rounded to `f64`, or `len` NaNs if it could not be built.
fn as_f64(exact: Result<ExactTensor, ExactError>, len: usize) -> Vec<f64> {
    exact.map_or_else(|_| vec![f64::NAN; len], |t| t.to_f64())
}

/// $T_{ikl} = (\mathbf n\cdot\mathcal I)_{ikl} - n_i n_k n_l = \sum_j n_j\mathcal I_{jikl} - n_in_kn_l
///          = \tfrac12(n_k\delta_{il} + n_l\delta_{ik}) - n_i n_k n_l$ (eq. 5).
fn t<const D: usize>(n: &[f64; D], i: usize, k: usize, l: usize) -> f64 {
    0.5 * (n[k] * kronecker(i, l) + n[l] * kronecker(i, k)) - n[i] * n[k] * n[l]
}

/// $T^T_{ijk} = (\mathcal I\cdot\mathbf n)_{ijk} - n_i n_j n_k = \sum_l\mathcal I_{ijkl}n_l - n_in_jn_k
///            = \tfrac12(\delta_{ik}n_j + \delta_{jk}n_i) - n_i n_j n_k$ (note to eq. 7).
fn t_transpose<const D: usize>(n: &[f64; D], i: usize, j: usize, k: usize) -> f64 {
    0.5 * (kronecker(i, k) * n[j] + kronecker(j, k) * n[i]) - n[i] * n[j] * n[k]
}

/// $(\mathbf N\otimes\mathbf N)_{ijkl} = n_i n_j n_k n_l$.
fn n_otimes_n<const D: usize>(n: &[f64; D], i: usize, j: usize, k: usize, l: usize) -> f64 {
    n[i] * n[j] * n[k] * n[l]
}

/// $(\mathbf T^T\cdot\mathbf T)_{ijkl} = \sum_m T^T_{ijm}\,T_{mkl}$.
fn t_transpose_dot_t<const D: usize>(n: &[f64; D], i: usize, j: usize, k: usize, l: usize) -> f64 {
    (0..D)
        .map(|m| t_transpose(n, i, j, m) * t(n, m, k, l))
        .sum()
}

/// The four base-$D$ digits of a flat 4th-order index (first most significant).
fn digits<const D: usize>(flat: usize) -> [usize; 4] {
    [
        flat / (D * D * D),
        flat / (D * D) % D,
        flat / D % D,
        flat % D,
    ]
}

fn nan_max<const N: usize>(xs: [f64; N]) -> f64 {
    xs.into_iter()
        .try_fold(
            0.0_f64,
            |m, x| if x.is_nan() { None } else { Some(m.max(x)) },
        )
        .unwrap_or(f64::NAN)
}

fn max_abs_diff(a: &[f64], b: &[f64]) -> f64 {
    a.iter()
        .zip(b)
        .map(|(x, y)| (x - y).abs())
        .try_fold(
            0.0_f64,
            |m, x| if x.is_nan() { None } else { Some(m.max(x)) },
        )
        .unwrap_or(f64::NAN)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::moments::sphere_moment;
    use num_traits::ToPrimitive;
    use proptest::prelude::*;

    /// Exact rules integrate degree-4 polynomials to rounding: 1e-13 absolute
    /// on entries of size at most 1.
    const EXACT_TOL: f64 = 1e-13;

    fn moment(e: &[u32]) -> f64 {
        sphere_moment(e)
            .ok()
            .and_then(|m| m.to_f64())
            .unwrap_or(f64::NAN)
    }

    /// 6 axis points (weight w1) and 8 cube corners (weight w2) on S^2, with the
    /// weights solved from the exact moments: corners alone carry <x²y²>, so
    /// 8 w2 (1/3)² = <x²y²>; then 6 w1 + 8 w2 = 1.
    fn axes_and_corners() -> Vec<([f64; 3], f64)> {
        let w2 = moment(&[2, 2, 0]) / (8.0 / 9.0);
        let w1 = (1.0 - 8.0 * w2) / 6.0;
        // The remaining degree-4 condition, <x⁴> = 2 w1 + 8 w2/9, is then a check, not an input.
        assert!((2.0 * w1 + 8.0 * w2 / 9.0 - moment(&[4, 0, 0])).abs() < 1e-15);
        let mut rule = Vec::new();
        for axis in 0..3 {
            for s in [-1.0, 1.0] {
                let mut n = [0.0; 3];
                n[axis] = s;
                rule.push((n, w1));
            }
        }
        let c = 1.0 / 3.0_f64.sqrt();
        for bits in 0..8 {
            let sign = |b: u32| if bits >> b & 1 == 1 { -c } else { c };
            rule.push(([sign(0), sign(1), sign(2)], w2));
        }
        rule
    }

    fn circle(m: u32) -> Vec<([f64; 2], f64)> {
        (0..m)
            .map(|k| {
                let t = 2.0 * std::f64::consts::PI * f64::from(k) / f64::from(m);
                ([t.cos(), t.sin()], 1.0 / f64::from(m))
            })
            .collect()
    }

    fn assert_exact(check: &FabricCheck) {
        assert!(check.weight_sum_error < 1e-15, "{check:?}");
        assert!(check.norm_error < 1e-15, "{check:?}");
        assert!(check.max_deviation() < EXACT_TOL, "{check:?}");
    }

    #[test]
    fn the_degree_5_rule_on_the_sphere_passes() {
        let check = check_fabric(axes_and_corners());
        assert_eq!(check.points, 14);
        assert_exact(&check);
    }

    #[test]
    fn eight_points_on_the_circle_pass() {
        let check = check_fabric(circle(8));
        assert_eq!(check.points, 8);
        assert_exact(&check);
    }

    #[test]
    fn rules_of_too_low_degree_fail_the_fourth_order_checks() {
        // 6 axis points, weight 1/6: degree 3, so <x⁴> = 1/3 instead of 1/5.
        let axes: Vec<([f64; 3], f64)> = axes_and_corners()
            .into_iter()
            .take(6)
            .map(|(n, _)| (n, 1.0 / 6.0))
            .collect();
        let check = check_fabric(axes);
        assert!(check.second < EXACT_TOL, "{check:?}");
        assert!((check.nn - 2.0 / 15.0).abs() < 1e-15, "{check:?}");
        assert!(check.ttt > 0.01, "{check:?}");
        // 4 points on the circle: degree 3, so <x⁴> = 1/2 instead of 3/8.
        let check = check_fabric(circle(4));
        assert!(check.second < EXACT_TOL, "{check:?}");
        assert!((check.nn - 1.0 / 8.0).abs() < 1e-15, "{check:?}");
        assert!(check.ttt > 0.01, "{check:?}");
    }

    #[test]
    fn bad_weights_norms_and_nans_are_reported() {
        let check = check_fabric([([2.0, 0.0], 0.5)]);
        assert_eq!(check.weight_sum_error, 0.5);
        assert_eq!(check.norm_error, 1.0);
        let check = check_fabric([([f64::NAN, 0.0], 1.0)]);
        assert!(check.max_deviation().is_nan());
        assert!(check.norm_error.is_nan());
    }

    #[test]
    fn an_exact_side_that_cannot_be_built_is_nan_not_a_pass() {
        let err = ExactError::TooLarge {
            dim: 40,
            order: 4,
            max: 0,
        };
        let exact = as_f64(Err(err), 3);
        assert_eq!(exact.len(), 3);
        assert!(max_abs_diff(&[0.0; 3], &exact).is_nan());
    }

    #[test]
    fn t_transpose_is_t_with_its_last_index_moved_first() {
        let n = [0.36, 0.48, 0.8];
        for flat in 0..27 {
            let (i, j, k) = (flat / 9, flat / 3 % 3, flat % 3);
            // Same terms, multiplied in another order: equal to a few ulps.
            let (a, b) = (t_transpose(&n, i, j, k), t(&n, k, i, j));
            assert!((a - b).abs() <= 4.0 * f64::EPSILON, "{i}{j}{k}: {a} vs {b}");
        }
    }

    fn unit<const D: usize>(v: [f64; D]) -> [f64; D] {
        let norm = v.iter().map(|x| x * x).sum::<f64>().sqrt();
        v.map(|x| x / norm)
    }

    fn symmetric<const D: usize>(a: [[f64; D]; D]) -> [[f64; D]; D] {
        std::array::from_fn(|i| std::array::from_fn(|j| 0.5 * (a[i][j] + a[j][i])))
    }

    /// eq. 4: T:ε = ε·n − (n·ε·n) n and (T:ε)·n = 0. With |n| = 1 and |ε_ij| ≤ 1
    /// every sum has at most D² terms of size ≤ 1, so 8 D² ε_mach bounds the rounding.
    fn tangential_identity<const D: usize>(
        v: [f64; D],
        a: [[f64; D]; D],
    ) -> Result<(), TestCaseError> {
        let n = unit(v);
        let eps = symmetric(a);
        let tol = 8.0 * (D * D) as f64 * f64::EPSILON;
        let et = tangential_strain(&n, &eps);
        let eps_n: [f64; D] = std::array::from_fn(|i| (0..D).map(|k| eps[i][k] * n[k]).sum());
        let nen: f64 = (0..D).map(|i| n[i] * eps_n[i]).sum();
        for i in 0..D {
            let expected = eps_n[i] - nen * n[i];
            prop_assert!(
                (et[i] - expected).abs() <= tol,
                "component {i}: {} vs {expected}",
                et[i]
            );
        }
        let dot: f64 = (0..D).map(|i| et[i] * n[i]).sum();
        prop_assert!(dot.abs() <= tol, "(T:ε)·n = {dot}");
        Ok(())
    }

    fn direction<const D: usize>() -> impl Strategy<Value = [f64; D]> {
        prop::array::uniform::<_, D>(-1.0..1.0_f64)
            .prop_filter("direction must not be near zero", |v| {
                v.iter().map(|x| x * x).sum::<f64>() > 1e-2
            })
    }

    fn matrix<const D: usize>() -> impl Strategy<Value = [[f64; D]; D]> {
        prop::array::uniform::<_, D>(prop::array::uniform::<_, D>(-1.0..1.0_f64))
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(256))]
        #[test]
        fn tangential_strain_2d(v in direction::<2>(), a in matrix::<2>()) {
            tangential_identity(v, a)?;
        }

        #[test]
        fn tangential_strain_3d(v in direction::<3>(), a in matrix::<3>()) {
            tangential_identity(v, a)?;
        }
    }
}
