//! Exact rational moments of the unit sphere $S^{D-1}$, the building block of
//! the fabric tensors of the paper's eqs. 6–7.

use num_bigint::BigInt;
use num_rational::BigRational;
use num_traits::{One, Zero};

use crate::ExactError;

/// The exact mean of a monomial over the unit sphere $S^{D-1}$, with
/// $D$ = `exponents.len()`:
///
/// $$\langle n_1^{a_1}\cdots n_D^{a_D}\rangle
///   = \frac{\prod_i (a_i-1)!!}{D(D+2)\cdots(D+|a|-2)},\qquad |a| = \sum_i a_i,$$
///
/// and zero if any $a_i$ is odd (the sphere is symmetric under $n_i \mapsto -n_i$);
/// $(-1)!! = 1$, and the empty product (all $a_i = 0$) gives $\langle 1\rangle = 1$.
///
/// "Mean" means the weights sum to one: the paper's $\frac{3}{4\pi}\int_\Omega d\Omega$
/// is $D\langle\cdot\rangle$ (eq. 6). The formula follows from
/// $\int_{S^{D-1}} n^a\,d\Omega = 2\prod_i\Gamma(\tfrac{a_i+1}{2})/\Gamma(\tfrac{|a|+D}{2})$
/// divided by the area $2\pi^{D/2}/\Gamma(\tfrac D2)$, with
/// $\Gamma(\tfrac{a+1}{2}) = (a-1)!!\,\sqrt\pi/2^{a/2}$ for even $a$.
///
/// # Errors
/// [`ExactError::UnsupportedDim`] if `exponents` is empty ($D = 0$ has no sphere).
pub fn sphere_moment(exponents: &[u32]) -> Result<BigRational, ExactError> {
    if exponents.is_empty() {
        return Err(ExactError::UnsupportedDim {
            dim: 0,
            allowed: "at least 1 (one exponent per component of n)",
        });
    }
    Ok(moment(exponents))
}

/// [`sphere_moment`] for a non-empty exponent list (checked by the callers).
pub(crate) fn moment(exponents: &[u32]) -> BigRational {
    if exponents.iter().any(|a| a % 2 == 1) {
        return BigRational::zero();
    }
    let numerator = exponents
        .iter()
        .fold(BigInt::one(), |acc, &a| acc * double_factorial_odd(a));
    let half_degree: u64 = exponents.iter().map(|&a| u64::from(a / 2)).sum();
    let dim = exponents.len() as u64;
    let denominator = (0..half_degree).fold(BigInt::one(), |acc, j| acc * (dim + 2 * j));
    BigRational::new(numerator, denominator)
}

/// $(a-1)!! = 1\cdot 3\cdots(a-1)$ for even $a \ge 0$, with $(-1)!! = 1$.
fn double_factorial_odd(a: u32) -> BigInt {
    (1..a)
        .step_by(2)
        .fold(BigInt::one(), |acc, k| acc * BigInt::from(k))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::test_util::r;
    use proptest::prelude::*;

    #[test]
    fn known_values_in_two_and_three_dimensions() {
        for d in [2_i64, 3] {
            let x2 = if d == 2 { vec![2, 0] } else { vec![2, 0, 0] };
            let x4 = if d == 2 { vec![4, 0] } else { vec![4, 0, 0] };
            let x2y2 = if d == 2 { vec![2, 2] } else { vec![2, 2, 0] };
            assert_eq!(sphere_moment(&x2), Ok(r(1, d)), "<x^2> in D={d}");
            assert_eq!(sphere_moment(&x4), Ok(r(3, d * (d + 2))), "<x^4> in D={d}");
            assert_eq!(
                sphere_moment(&x2y2),
                Ok(r(1, d * (d + 2))),
                "<x^2 y^2> in D={d}"
            );
        }
        // <x^2 y^2 z^2> on S^2 = 1/(3*5*7).
        assert_eq!(sphere_moment(&[2, 2, 2]), Ok(r(1, 105)));
        // <x^6> on S^1 = 15/(2*4*6) = 5/16.
        assert_eq!(sphere_moment(&[6, 0]), Ok(r(5, 16)));
    }

    #[test]
    fn mean_of_one_is_one_and_odd_exponents_vanish() {
        assert_eq!(sphere_moment(&[0, 0, 0]), Ok(BigRational::one()));
        assert_eq!(sphere_moment(&[1, 0]), Ok(BigRational::zero()));
        assert_eq!(sphere_moment(&[2, 3, 2]), Ok(BigRational::zero()));
    }

    #[test]
    fn the_zero_sphere_s0_is_the_two_points_plus_minus_one() {
        // S^0 = {-1, 1}: every even power has mean 1.
        for a in [0, 2, 4, 10] {
            assert_eq!(sphere_moment(&[a]), Ok(BigRational::one()));
        }
    }

    #[test]
    fn an_empty_exponent_list_is_a_typed_error() {
        assert!(matches!(
            sphere_moment(&[]),
            Err(ExactError::UnsupportedDim { dim: 0, .. })
        ));
    }

    #[test]
    fn circle_moments_agree_with_an_equally_spaced_rule() {
        // 64 equally spaced points integrate trigonometric polynomials of
        // degree < 64 exactly; the comparison is to rounding (1e-14).
        let m = 64;
        for a in 0..8_u32 {
            for b in 0..8_u32 {
                let numeric: f64 = (0..m)
                    .map(|k| {
                        let t = 2.0 * std::f64::consts::PI * f64::from(k) / f64::from(m);
                        t.cos().powi(a as i32) * t.sin().powi(b as i32)
                    })
                    .sum::<f64>()
                    / f64::from(m);
                let exact = num_traits::ToPrimitive::to_f64(&moment(&[a, b])).unwrap_or(f64::NAN);
                assert!(
                    (numeric - exact).abs() < 1e-14,
                    "a={a} b={b}: {numeric} vs {exact}"
                );
            }
        }
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(256))]
        /// $\sum_i \langle n_i^2\, m\rangle = \langle m\rangle$ because $|n| = 1$.
        #[test]
        fn squares_sum_to_one_under_the_mean(exps in prop::collection::vec(0_u32..7, 1..6)) {
            let lhs = (0..exps.len()).fold(BigRational::zero(), |acc, i| {
                let mut e = exps.clone();
                e[i] += 2;
                acc + moment(&e)
            });
            prop_assert_eq!(lhs, moment(&exps));
        }
    }
}
