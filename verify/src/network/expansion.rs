//! The deviatoric expansion of a network's contact distribution (Kanatani's fabric
//! tensors of the third kind), exactly in rationals.

use std::collections::BTreeMap;

use num_bigint::BigInt;
use num_rational::BigRational;
use num_traits::{One, Zero};

use super::{RationalNetwork, Weighting, deviator, exponents};
use crate::ExactError;
use crate::poly::Poly;
use crate::tensor::ExactTensor;

/// The largest expansion order [`Expansion::of`] accepts.
pub const MAX_ORDER: usize = 8;

/// $\dfrac{D(D+2)\cdots(D+2k-2)}{k!}$, the factor between $\operatorname{dev}\mathbf M_k$ and $\mathbf D_{(k)}$
/// (1 for $k = 0$; e.g. $\frac{15}{2}$ for $D = 3$, $k = 2$ and $\frac{315}{8}$ for $k = 4$).
pub fn kanatani_factor(dim: usize, k: usize) -> BigRational {
    let num = (0..k).fold(BigInt::one(), |p, i| p * BigInt::from(dim + 2 * i));
    let den = (1..=k).fold(BigInt::one(), |p, i| p * BigInt::from(i));
    BigRational::new(num, den)
}

/// The order-$K$ expansion $f(\mathbf n) = \sum_{k=0,2,\dots,K}\mathbf D_{(k)}\cdot\mathbf n^{\otimes k}$,
/// $\mathbf D_{(k)} = $ [`kanatani_factor`]$(D, k)\,\operatorname{dev}\mathbf M_k$, of one weighting of a network
/// (see the [module docs](super)); for [`Weighting::Normal`], $C_N(\mathbf n) = f(\mathbf n)/D$.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Expansion {
    dim: usize,
    order: usize,
    weighting: Weighting,
    /// $\mathbf D_{(0)}, \mathbf D_{(2)}, \dots, \mathbf D_{(K)}$.
    terms: Vec<ExactTensor>,
    /// $f$ as a polynomial in $\mathbf n$.
    density: Poly,
}

impl Expansion {
    /// The expansion of order `order` of `network`'s moments with `weighting`.
    ///
    /// # Errors
    /// [`ExactError::OutOfRange`] unless `order` is even and $\le$ [`MAX_ORDER`];
    /// [`ExactError::TooLarge`] as [`RationalNetwork::moment`].
    pub fn of(
        network: &RationalNetwork,
        weighting: Weighting,
        order: usize,
    ) -> Result<Self, ExactError> {
        if order % 2 == 1 || order > MAX_ORDER {
            return Err(ExactError::OutOfRange {
                name: "the expansion order",
                value: order.to_string(),
                allowed: "an even order from 0 to 8 (2, 4 or 6 for a calibration)",
            });
        }
        let dim = network.dim();
        let mut terms = Vec::with_capacity(order / 2 + 1);
        let mut coefficients: BTreeMap<Vec<u32>, BigRational> = BTreeMap::new();
        for k in (0..=order).step_by(2) {
            let factor = kanatani_factor(dim, k);
            let d = deviator(&network.moment(weighting, k)?)?.map(|x| x * &factor);
            let mut idx = vec![0; k];
            for (flat, c) in d.entries().iter().enumerate() {
                let mut rest = flat;
                for slot in idx.iter_mut().rev() {
                    *slot = rest % dim;
                    rest /= dim;
                }
                *coefficients
                    .entry(exponents(dim, &idx))
                    .or_insert_with(BigRational::zero) += c;
            }
            terms.push(d);
        }
        let density = coefficients.iter().fold(Poly::zero(dim), |acc, (e, c)| {
            &acc + &monomial(dim, e).scale(c)
        });
        Ok(Self {
            dim,
            order,
            weighting,
            terms,
            density,
        })
    }

    /// The dimension $D$.
    pub fn dim(&self) -> usize {
        self.dim
    }

    /// The order $K$.
    pub fn order(&self) -> usize {
        self.order
    }

    /// The weighting the moments carried.
    pub fn weighting(&self) -> Weighting {
        self.weighting
    }

    /// $\mathbf D_{(k)}$ (full index, symmetric and traceless) for even $k \le K$, else `None`.
    pub fn coefficient(&self, k: usize) -> Option<&ExactTensor> {
        if k % 2 == 1 {
            return None;
        }
        self.terms.get(k / 2)
    }

    /// $(k, \mathbf D_{(k)})$ for $k = 0, 2, \dots, K$, each tensor's $D^k$ entries rounded to
    /// nearest `f64` in flat order ($i_1$ most significant, as
    /// [`FullTensor`](crate::tensor::FullTensor)): the reference for a floating-point
    /// implementation of the same expansion.
    pub fn coefficients_f64(&self) -> Vec<(usize, Vec<f64>)> {
        self.terms
            .iter()
            .enumerate()
            .map(|(j, t)| (2 * j, t.to_f64()))
            .collect()
    }

    /// $f(\mathbf n) = \sum_k \mathbf D_{(k)}\cdot\mathbf n^{\otimes k}$ at a rational point (any point of
    /// $\mathbb Q^D$; on the sphere it is the density).
    ///
    /// # Errors
    /// [`ExactError::OutOfRange`] if `n` does not have $D$ components.
    pub fn value(&self, n: &[BigRational]) -> Result<BigRational, ExactError> {
        if n.len() != self.dim {
            return Err(ExactError::OutOfRange {
                name: "the number of components of n",
                value: n.len().to_string(),
                allowed: "the expansion's dimension D",
            });
        }
        Ok(self
            .terms
            .iter()
            .fold(BigRational::zero(), |acc, d| acc + contract(d, n)))
    }

    /// The exact mean $\langle f\,\mathbf n^{\mathbf a}\rangle$ over $S^{D-1}$ (with
    /// [`sphere_moment`](crate::sphere_moment)); exponents beyond $D$ are ignored, missing ones are 0.
    pub fn mean_monomial(&self, exps: &[u32]) -> BigRational {
        let mut a = exps.to_vec();
        a.resize(self.dim, 0);
        self.mean_times(&monomial(self.dim, &a))
    }

    /// The exact mean $\langle f\,p\rangle$ over $S^{D-1}$.
    pub(crate) fn mean_times(&self, p: &Poly) -> BigRational {
        self.density.mean_product(p)
    }
}

/// $\mathbf D\cdot\mathbf n^{\otimes k} = \sum_{i_1\dots i_k} D_{i_1\dots i_k}n_{i_1}\cdots n_{i_k}$.
fn contract(d: &ExactTensor, n: &[BigRational]) -> BigRational {
    let dim = d.dim();
    let mut total = BigRational::zero();
    for (flat, c) in d.entries().iter().enumerate() {
        let mut rest = flat;
        let mut product = c.clone();
        for _ in 0..d.order() {
            product *= &n[rest % dim];
            rest /= dim;
        }
        total += product;
    }
    total
}

/// The monomial $\mathbf n^{\mathbf a}$ as a polynomial.
fn monomial(dim: usize, exps: &[u32]) -> Poly {
    let one = Poly::constant(dim, BigRational::one());
    exps.iter().enumerate().fold(one, |acc, (i, &a)| {
        let x = Poly::component(dim, i);
        (0..a).fold(acc, |p, _| &p * &x)
    })
}
