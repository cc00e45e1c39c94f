//! Full-index tensors stored flat, and the exact isotropic tensors
//! $\mathbf 1$, $\mathcal I$ and $\mathcal I^{vol}$ of the paper's eqs. 5–7.

use num_rational::BigRational;
use num_traits::{One, ToPrimitive, Zero};

use crate::ExactError;

/// The largest number of entries a [`FullTensor`] may have ($2^{20}$).
pub const MAX_ENTRIES: usize = 1 << 20;

/// A tensor of order $k$ over $\mathbb R^D$ with every index stored: $D^k$
/// entries, flat, the multi-index $(i_1,\dots,i_k)$ read as a base-$D$ number
/// with $i_1$ the most significant digit.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct FullTensor<T> {
    dim: usize,
    order: usize,
    entries: Vec<T>,
}

/// A full-index tensor with exact rational entries.
pub type ExactTensor = FullTensor<BigRational>;

impl<T> FullTensor<T> {
    /// The tensor whose entry at each multi-index `idx` is `f(idx)`.
    ///
    /// # Errors
    /// [`ExactError::TooLarge`] if $D^k$ exceeds [`MAX_ENTRIES`].
    pub fn from_fn(
        dim: usize,
        order: usize,
        mut f: impl FnMut(&[usize]) -> T,
    ) -> Result<Self, ExactError> {
        let len = u32::try_from(order)
            .ok()
            .and_then(|k| dim.checked_pow(k))
            .filter(|&n| n <= MAX_ENTRIES)
            .ok_or(ExactError::TooLarge {
                dim,
                order,
                max: MAX_ENTRIES,
            })?;
        let mut idx = vec![0; order];
        let mut entries = Vec::with_capacity(len);
        for flat in 0..len {
            let mut rest = flat;
            for slot in idx.iter_mut().rev() {
                *slot = rest % dim;
                rest /= dim;
            }
            entries.push(f(&idx));
        }
        Ok(Self {
            dim,
            order,
            entries,
        })
    }

    /// The dimension $D$.
    pub fn dim(&self) -> usize {
        self.dim
    }

    /// The order $k$ (number of indices).
    pub fn order(&self) -> usize {
        self.order
    }

    /// All $D^k$ entries in flat (base-$D$) order.
    pub fn entries(&self) -> &[T] {
        &self.entries
    }

    /// The entry at the multi-index `idx`, or `None` if `idx` has the wrong
    /// length or an index $\ge D$.
    pub fn get(&self, idx: &[usize]) -> Option<&T> {
        if idx.len() != self.order || idx.iter().any(|&i| i >= self.dim) {
            return None;
        }
        self.entries.get(self.flat(idx))
    }

    /// The entry at a multi-index the caller built in range (crate-internal).
    pub(crate) fn at(&self, idx: &[usize]) -> &T {
        &self.entries[self.flat(idx)]
    }

    fn flat(&self, idx: &[usize]) -> usize {
        idx.iter().fold(0, |acc, &i| acc * self.dim + i)
    }

    /// The same tensor with `f` applied to every entry.
    pub fn map<U>(&self, f: impl FnMut(&T) -> U) -> FullTensor<U> {
        FullTensor {
            dim: self.dim,
            order: self.order,
            entries: self.entries.iter().map(f).collect(),
        }
    }
}

impl ExactTensor {
    /// The entries rounded to the nearest `f64` (NaN if one cannot be represented).
    pub fn to_f64(&self) -> Vec<f64> {
        self.entries
            .iter()
            .map(|x| x.to_f64().unwrap_or(f64::NAN))
            .collect()
    }

    /// The Frobenius inner product $\mathbf A :: \mathbf B = \sum A_{i\dots}B_{i\dots}$,
    /// or `None` if the shapes differ.
    pub fn inner(&self, other: &Self) -> Option<BigRational> {
        (self.dim == other.dim && self.order == other.order).then(|| {
            self.entries
                .iter()
                .zip(&other.entries)
                .fold(BigRational::zero(), |acc, (a, b)| acc + a * b)
        })
    }

    /// Whether every entry is exactly zero.
    pub fn is_zero(&self) -> bool {
        self.entries.iter().all(Zero::is_zero)
    }
}

/// The Kronecker delta $\delta_{ij}$ as an exact rational.
pub fn delta(i: usize, j: usize) -> BigRational {
    if i == j {
        BigRational::one()
    } else {
        BigRational::zero()
    }
}

/// The second-order unit tensor $\mathbf 1$, $1_{ij} = \delta_{ij}$ (eq. 6).
///
/// # Errors
/// [`ExactError::TooLarge`] if $D^2$ exceeds [`MAX_ENTRIES`].
pub fn unit(dim: usize) -> Result<ExactTensor, ExactError> {
    FullTensor::from_fn(dim, 2, |i| delta(i[0], i[1]))
}

/// The symmetric fourth-order unit tensor of eq. 5,
/// $\mathcal I_{ijkl} = \tfrac12(\delta_{ik}\delta_{jl} + \delta_{il}\delta_{jk})$.
///
/// # Errors
/// [`ExactError::TooLarge`] if $D^4$ exceeds [`MAX_ENTRIES`].
pub fn identity_sym(dim: usize) -> Result<ExactTensor, ExactError> {
    let half = BigRational::new(1.into(), 2.into());
    FullTensor::from_fn(dim, 4, |i| {
        (delta(i[0], i[2]) * delta(i[1], i[3]) + delta(i[0], i[3]) * delta(i[1], i[2])) * &half
    })
}

/// The volumetric fourth-order unit tensor of eq. 6,
/// $\mathcal I^{vol} = \tfrac1D\,\mathbf 1\otimes\mathbf 1$.
///
/// # Errors
/// [`ExactError::TooLarge`] if $D^4$ exceeds [`MAX_ENTRIES`], and
/// [`ExactError::UnsupportedDim`] for $D = 0$.
pub fn identity_vol(dim: usize) -> Result<ExactTensor, ExactError> {
    if dim == 0 {
        return Err(ExactError::UnsupportedDim {
            dim,
            allowed: "at least 1",
        });
    }
    let inv_dim = BigRational::new(1.into(), dim.into());
    FullTensor::from_fn(dim, 4, |i| delta(i[0], i[1]) * delta(i[2], i[3]) * &inv_dim)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn flat_index_is_base_d_with_the_first_index_most_significant() {
        let t = FullTensor::from_fn(3, 3, |i| i[0] * 100 + i[1] * 10 + i[2]).unwrap();
        assert_eq!(t.entries().len(), 27);
        assert_eq!(t.entries()[5], 12); // 5 = 0*9 + 1*3 + 2
        assert_eq!(t.get(&[2, 1, 0]), Some(&210));
        assert_eq!(t.get(&[2, 1]), None);
        assert_eq!(t.get(&[3, 0, 0]), None);
    }

    #[test]
    fn order_zero_has_one_entry_and_oversized_tensors_are_refused() {
        let t = FullTensor::from_fn(3, 0, |_| 7).unwrap();
        assert_eq!(t.entries(), &[7]);
        assert_eq!(t.get(&[]), Some(&7));
        assert_eq!(
            FullTensor::from_fn(3, 13, |_| 0),
            Err(ExactError::TooLarge {
                dim: 3,
                order: 13,
                max: MAX_ENTRIES
            })
        );
        assert!(FullTensor::from_fn(2, usize::MAX, |_| 0).is_err());
    }

    #[test]
    fn unit_tensors_have_their_defining_traces() {
        for d in 1..=4_usize {
            let one = unit(d).unwrap();
            let vol = identity_vol(d).unwrap();
            let sym = identity_sym(d).unwrap();
            let n = BigRational::from_integer(d.into());
            // 1:1 = D, I_vol::I_vol = 1, I_vol::I = 1, I::I = D(D+1)/2.
            assert_eq!(one.inner(&one), Some(n.clone()));
            assert_eq!(vol.inner(&vol), Some(BigRational::one()));
            assert_eq!(vol.inner(&sym), Some(BigRational::one()));
            assert_eq!(
                sym.inner(&sym),
                Some(&n * (&n + BigRational::one()) / BigRational::from_integer(2.into()))
            );
            assert_eq!(one.inner(&sym), None);
        }
    }
}
