//! Exact rational fabric tensors (eq. 6) and the exact means of the products
//! of the projection tensors $\mathbf N$ and $\mathbf T$ (eqs. 5, 7), built by
//! expanding each entry into a polynomial in $\mathbf n$ and averaging it with
//! the exact sphere moments.

use crate::ExactError;
use crate::poly::Poly;
use crate::tensor::{ExactTensor, FullTensor, identity_sym};

/// The exact fabric tensor of order $k$,
/// $\langle \mathbf n^{\otimes k}\rangle_{i_1\dots i_k} = \langle n_{i_1}\cdots n_{i_k}\rangle$,
/// the mean over $S^{D-1}$ (eq. 6: the paper's $\frac{3}{4\pi}\int_\Omega$ is $D\langle\cdot\rangle$).
/// Odd orders are zero.
///
/// # Errors
/// [`ExactError::UnsupportedDim`] for $D = 0$ or $D > 2^{20}$; [`ExactError::TooLarge`] if
/// $D^k$ exceeds [`MAX_ENTRIES`](crate::tensor::MAX_ENTRIES).
pub fn fabric_tensor(dim: usize, order: usize) -> Result<ExactTensor, ExactError> {
    check_dim(dim)?;
    let mut exps = vec![0_u32; dim];
    FullTensor::from_fn(dim, order, |idx| {
        exps.fill(0);
        for &i in idx {
            exps[i] += 1;
        }
        crate::moments::moment(&exps)
    })
}

/// The exact mean $\langle\mathbf N\otimes\mathbf N\rangle$ with $\mathbf N = \mathbf n\otimes\mathbf n$
/// (eqs. 5, 7a): $\langle N_{ij}N_{kl}\rangle$.
///
/// # Errors
/// [`ExactError::UnsupportedDim`] for $D = 0$ or $D > 2^{20}$; [`ExactError::TooLarge`] if
/// $D^4$ exceeds [`MAX_ENTRIES`](crate::tensor::MAX_ENTRIES).
pub fn mean_nn(dim: usize) -> Result<ExactTensor, ExactError> {
    check_dim(dim)?;
    Ok(normal_product(dim)?.map(Poly::sphere_mean))
}

/// The exact mean $\langle\mathbf T^T\cdot\mathbf T\rangle$ (eqs. 5, 7b):
/// $\langle (\mathbf T^T\cdot\mathbf T)_{ijkl}\rangle = \langle\sum_m T^T_{ijm}T_{mkl}\rangle$,
/// with $T_{ikl} = \sum_j n_j\,\mathcal I_{jikl} - n_i n_k n_l$ (eq. 5) and the
/// paper's transpose $T^T_{ijk} = \sum_l \mathcal I_{ijkl}\,n_l - n_i n_j n_k$ (note to eq. 7),
/// both expanded from $\mathcal I$ and $\mathbf n$, not typed in simplified.
///
/// # Errors
/// [`ExactError::UnsupportedDim`] for $D = 0$ or $D > 2^{20}$; [`ExactError::TooLarge`] if
/// $D^4$ exceeds [`MAX_ENTRIES`](crate::tensor::MAX_ENTRIES).
pub fn mean_tt(dim: usize) -> Result<ExactTensor, ExactError> {
    check_dim(dim)?;
    Ok(tangential_product(dim)?.map(Poly::sphere_mean))
}

/// $\mathbf N\otimes\mathbf N$ (eqs. 5, 7a), $N_{ij}N_{kl} = n_in_jn_kn_l$, as polynomials in $\mathbf n$.
pub(crate) fn normal_product(dim: usize) -> Result<FullTensor<Poly>, ExactError> {
    let n = normal_projection(dim)?;
    FullTensor::from_fn(dim, 4, |i| n.at(&[i[0], i[1]]) * n.at(&[i[2], i[3]]))
}

/// $\mathbf T^T\cdot\mathbf T$ (eqs. 5, 7b), $\sum_m T^T_{ijm}T_{mkl}$, as polynomials in $\mathbf n$
/// (of degree 6; on the sphere it is $\operatorname{sym}(\mathbf n\,\delta\,\mathbf n) - \mathbf n^{\otimes 4}$).
pub(crate) fn tangential_product(dim: usize) -> Result<FullTensor<Poly>, ExactError> {
    let t = tangential_projection(dim)?;
    let tt = tangential_transpose(dim)?;
    FullTensor::from_fn(dim, 4, |i| {
        (0..dim).fold(Poly::zero(dim), |acc, m| {
            &acc + &(tt.at(&[i[0], i[1], m]) * t.at(&[m, i[2], i[3]]))
        })
    })
}

/// $1 \le D \le$ [`MAX_ENTRIES`](crate::tensor::MAX_ENTRIES) (the exponent array has $D$ slots).
fn check_dim(dim: usize) -> Result<(), ExactError> {
    if dim == 0 || dim > crate::tensor::MAX_ENTRIES {
        return Err(ExactError::UnsupportedDim {
            dim,
            allowed: "1 to 1048576",
        });
    }
    Ok(())
}

fn components(dim: usize) -> Vec<Poly> {
    (0..dim).map(|i| Poly::component(dim, i)).collect()
}

/// $\mathbf N(\mathbf n) = \mathbf n\otimes\mathbf n$ (eq. 5) as polynomials in $\mathbf n$.
pub(crate) fn normal_projection(dim: usize) -> Result<FullTensor<Poly>, ExactError> {
    let n = components(dim);
    FullTensor::from_fn(dim, 2, |i| &n[i[0]] * &n[i[1]])
}

/// $\mathbf T(\mathbf n) = \mathbf n\cdot\mathcal I - \mathbf n\otimes\mathbf n\otimes\mathbf n$ (eq. 5),
/// $T_{ikl} = \sum_j n_j\,\mathcal I_{jikl} - n_i n_k n_l
///          = \tfrac12(n_k\delta_{il} + n_l\delta_{ik}) - n_i n_k n_l$,
/// as polynomials in $\mathbf n$; the contraction with $\mathcal I$ is carried out, not typed in.
pub(crate) fn tangential_projection(dim: usize) -> Result<FullTensor<Poly>, ExactError> {
    contract_identity_minus_nnn(dim, |j, [i, k, l]| [j, i, k, l])
}

/// The paper's transpose (note to eq. 7)
/// $\mathbf T^T = \mathcal I\cdot\mathbf n - \mathbf n\otimes\mathbf n\otimes\mathbf n$,
/// $T^T_{ijk} = \sum_l \mathcal I_{ijkl}\,n_l - n_i n_j n_k
///            = \tfrac12(\delta_{ik}n_j + \delta_{jk}n_i) - n_i n_j n_k$,
/// as polynomials in $\mathbf n$. It equals $T_{kij}$ (tested).
pub(crate) fn tangential_transpose(dim: usize) -> Result<FullTensor<Poly>, ExactError> {
    contract_identity_minus_nnn(dim, |l, [i, j, k]| [i, j, k, l])
}

/// The third-order tensor $\sum_s \mathcal I_{\mathrm{slot}(s, ijk)}\,n_s - n_i n_j n_k$, where
/// `slot` places the summed index $s$ among the free indices $ijk$ of $\mathcal I$.
fn contract_identity_minus_nnn(
    dim: usize,
    slot: impl Fn(usize, [usize; 3]) -> [usize; 4],
) -> Result<FullTensor<Poly>, ExactError> {
    let n = components(dim);
    let id = identity_sym(dim)?;
    FullTensor::from_fn(dim, 3, |idx| {
        let free = [idx[0], idx[1], idx[2]];
        let contracted = (0..dim).fold(Poly::zero(dim), |acc, s| {
            &acc + &n[s].scale(id.at(&slot(s, free)))
        });
        &contracted - &(&(&n[free[0]] * &n[free[1]]) * &n[free[2]])
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::tensor::{delta, unit};
    use crate::test_util::r;
    use num_rational::BigRational;
    use num_traits::{One, Zero};

    #[test]
    fn second_fabric_is_one_over_d_times_unit_and_zeroth_is_one() {
        for d in 1..=5_usize {
            let inv = r(1, d as i64);
            assert_eq!(
                fabric_tensor(d, 2).unwrap(),
                unit(d).unwrap().map(|x| x * &inv)
            );
            assert_eq!(
                fabric_tensor(d, 0).unwrap().entries(),
                &[BigRational::one()]
            );
        }
    }

    #[test]
    fn odd_fabric_tensors_vanish() {
        for (d, k) in [(2, 1), (2, 3), (3, 3), (3, 5)] {
            assert!(fabric_tensor(d, k).unwrap().is_zero(), "D={d} k={k}");
        }
    }

    #[test]
    fn sixth_fabric_is_the_symmetrised_delta_product() {
        // <n_i n_j n_k n_l n_p n_q> = (sum of the 15 pairings of deltas) / (D(D+2)(D+4)).
        for d in 2..=3_usize {
            let six = fabric_tensor(d, 6).unwrap();
            let scale = r(1, (d * (d + 2) * (d + 4)) as i64);
            let expected = FullTensor::from_fn(d, 6, |i| pairings(i) * &scale).unwrap();
            assert_eq!(six, expected, "D={d}");
        }
    }

    /// Sum over the perfect matchings of the index slots of the product of deltas.
    fn pairings(idx: &[usize]) -> BigRational {
        if idx.is_empty() {
            return BigRational::one();
        }
        (1..idx.len()).fold(BigRational::zero(), |acc, p| {
            let rest: Vec<usize> = idx[1..]
                .iter()
                .enumerate()
                .filter(|&(q, _)| q + 1 != p)
                .map(|(_, &v)| v)
                .collect();
            acc + delta(idx[0], idx[p]) * pairings(&rest)
        })
    }

    #[test]
    fn nn_mean_equals_the_fourth_fabric_tensor() {
        for d in 1..=4 {
            assert_eq!(mean_nn(d).unwrap(), fabric_tensor(d, 4).unwrap(), "D={d}");
        }
    }

    #[test]
    fn t_transpose_is_t_with_its_last_index_moved_first() {
        for d in 2..=3 {
            let t = tangential_projection(d).unwrap();
            let tt = tangential_transpose(d).unwrap();
            let moved = FullTensor::from_fn(d, 3, |i| t.at(&[i[2], i[0], i[1]]).clone()).unwrap();
            assert_eq!(tt, moved, "D={d}");
        }
    }

    #[test]
    fn t_contracted_with_a_symmetric_strain_is_the_tangential_strain_exactly() {
        // eq. 4: T:eps = eps.n - (n.eps.n) n, as polynomial identities in n,
        // for a fixed symmetric rational eps with all entries distinct.
        for d in 2..=3_usize {
            let eps = |k: usize, l: usize| r((1 + k.min(l) * 3 + k.max(l) * 7) as i64, 5);
            let n = components(d);
            let t = tangential_projection(d).unwrap();
            let nen = (0..d * d).fold(Poly::zero(d), |acc, kl| {
                let (k, l) = (kl / d, kl % d);
                &acc + &(&n[k] * &n[l]).scale(&eps(k, l))
            });
            let mut dot_n = Poly::zero(d);
            for i in 0..d {
                let lhs = (0..d * d).fold(Poly::zero(d), |acc, kl| {
                    let (k, l) = (kl / d, kl % d);
                    &acc + &t.at(&[i, k, l]).scale(&eps(k, l))
                });
                let eps_n = (0..d).fold(Poly::zero(d), |acc, k| &acc + &n[k].scale(&eps(i, k)));
                let rhs = &eps_n - &(&nen * &n[i]);
                assert_eq!(lhs, rhs, "D={d} i={i}");
                dot_n = &dot_n + &(&lhs * &n[i]);
            }
            // (T:eps).n = (n.eps.n)(1 - |n|^2) as polynomials, which vanishes on the sphere.
            let norm2 = n.iter().fold(Poly::zero(d), |acc, ni| &acc + &(ni * ni));
            assert_eq!(dot_n, &nen - &(&nen * &norm2), "D={d}");
            assert!((&dot_n * &dot_n).sphere_mean().is_zero(), "D={d}");
        }
    }

    #[test]
    fn dimension_zero_is_refused() {
        assert!(matches!(
            fabric_tensor(0, 2),
            Err(ExactError::UnsupportedDim { dim: 0, .. })
        ));
        assert!(mean_nn(0).is_err());
        assert!(matches!(
            fabric_tensor(usize::MAX, 0),
            Err(ExactError::UnsupportedDim { .. })
        ));
        assert!(mean_tt(0).is_err());
    }
}
