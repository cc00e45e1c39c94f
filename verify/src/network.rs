//! Random rational contact networks and the exact proof of the continuum half of
//! the calibration identity of issue 11: a microplane model whose moduli are the
//! order-$K$ deviatoric expansion of a network's contact distribution has the
//! network's Voigt tensor (eq. 16) when $K \ge 4$.
//!
//! **The network.** Contacts $c$ with exact rational unit directions $\mathbf n_c$
//! ([`stereographic_point`]), weights $a_c = |\mathbf l_c|^2k_{N,c}$ and
//! $b_c = |\mathbf l_c|^2k_{T,c}$, in a cell of volume $V$. Its weighted moments
//! ([`RationalNetwork::moment`]) are
//! $$\mathbf M_k^{(w)} = \tfrac1V\textstyle\sum_c w_c\,\mathbf n_c^{\otimes k},\qquad w_c \in \{a_c, b_c\},$$
//! or $\tfrac1N\sum_c \mathbf n_c^{\otimes k}$ for the unweighted fabric ([`Weighting`]), and
//! its Voigt tensor (eq. 16, with $\mathbf T^T\cdot\mathbf T = \operatorname{sym}(\mathbf n\,\delta\,\mathbf n) - \mathbf n^{\otimes 4}$ for $|\mathbf n| = 1$) is
//! $$\mathcal C = \tfrac1V\textstyle\sum_c \big[a_c\,\mathbf n_c^{\otimes 4} + b_c\,(\operatorname{sym}(\mathbf n_c\,\delta\,\mathbf n_c) - \mathbf n_c^{\otimes 4})\big],\quad
//! \operatorname{sym}(\mathbf n\,\delta\,\mathbf n)_{ijkl} = \tfrac14(\delta_{ik}n_jn_l + \delta_{il}n_jn_k + \delta_{jk}n_in_l + \delta_{jl}n_in_k).$$
//!
//! **The expansion** (Kanatani's fabric tensors of the third kind, [`Expansion`]):
//! $f(\mathbf n) = \sum_{k = 0, 2, \dots, K} \mathbf D_{(k)}\cdot\mathbf n^{\otimes k}$ with
//! $\mathbf D_{(k)} = \frac{D(D+2)\cdots(D+2k-2)}{k!}\operatorname{dev}\mathbf M_k$ ([`kanatani_factor`],
//! [`deviator`]) is the unique even polynomial of degree $\le K$ with
//! $\langle f\,g\rangle = \frac1V\sum_c w_c\,g(\mathbf n_c)$ for every even polynomial $g$ of degree $\le K$
//! (the mean $\langle\cdot\rangle$ over $S^{D-1}$, weights summing to one). Why: on the sphere
//! $g = \sum_k \mathbf H_k\cdot\mathbf n^{\otimes k}$ with traceless $\mathbf H_k$, the harmonics of different
//! degrees are orthogonal, $\frac1V\sum_c w_c\,\mathbf H_k\cdot\mathbf n_c^{\otimes k} = \mathbf H_k\cdot\operatorname{dev}\mathbf M_k$, and for
//! traceless $\mathbf D$, $\operatorname{dev}\langle(\mathbf D\cdot\mathbf n^{\otimes k})\,\mathbf n^{\otimes k}\rangle = \frac{k!}{D(D+2)\cdots(D+2k-2)}\mathbf D$.
//!
//! **The identity** ([`voigt_comparison`]). The anisotropic model with
//! $C_N(\mathbf n) = f_N(\mathbf n)/D$, $C_T(\mathbf n) = f_T(\mathbf n)/D$ ($f_N$ from the weights $a_c$,
//! $f_T$ from $b_c$) has, in the continuum (eq. 47 with $\sum_c w_c \to \langle\cdot\rangle$),
//! $$\mathcal C^{mp} = D\big\langle C_N\,\mathbf N\otimes\mathbf N + C_T\,\mathbf T^T\cdot\mathbf T\big\rangle
//!   = \langle f_N\,\mathbf n^{\otimes 4}\rangle + \langle f_T\,\mathbf T^T\cdot\mathbf T\rangle .$$
//! Every entry of $\mathbf N\otimes\mathbf N$ and of $\mathbf T^T\cdot\mathbf T$ is, on the sphere, an even polynomial of
//! degree $\le 4$, so for $K \ge 4$ both means equal the network's sums: $\mathcal C^{mp} = \mathcal C$
//! entry by entry, as rationals. For $K = 2$ the difference is exactly
//! $\langle f_N\mathbf n^{\otimes 4}\rangle - \mathbf M_4^{(a)} = -\operatorname{dev}\mathbf M_4^{(a)}$ and
//! $+\operatorname{dev}\mathbf M_4^{(b)}$ for the tangential part (the difference is traceless, its
//! contractions being second moments that agree, and $\operatorname{dev}\langle f\,\mathbf n^{\otimes 4}\rangle = 0$ when $f$
//! has no harmonic of degree 4): order 2 is exact if and only if the fourth-order
//! deviators vanish.
//!
//! **The rule half.** A rule $\{(\mathbf n_r, w_r)\}$ evaluates
//! $D\sum_r w_r\,C_N(\mathbf n_r)\,\mathbf N_r\otimes\mathbf N_r = \sum_r w_r\,f_N(\mathbf n_r)\,\mathbf n_r^{\otimes 4}$, the rule's value of an even
//! integrand of degree $K + 4$ (degree $K$ times degree 4; $\mathbf T^T\cdot\mathbf T$ also has degree 4 on the
//! sphere). A rule of certified degree $\ge K + 4$ (mohr-quadrature's
//! `Certificate`) integrates it exactly, so the model's Voigt tensor on the rule
//! equals the continuum model's to rounding, hence the network's for $K \ge 4$: degree
//! **6** for order 2 (where the continuum itself differs by $\operatorname{dev}\mathbf M_4$), **8** for
//! order 4, **10** for order 6 ([`required_rule_degree`]). The degree is needed, not only
//! sufficient: the integrand's top homogeneous part $(\mathbf D_{(K)}\cdot\mathbf n^{\otimes K})\,n_in_jn_kn_l$
//! has a non-zero harmonic of degree $K + 4$ for a generic network (shown exactly by
//! [`top_harmonic_is_present`]; it vanishes when $\mathbf D_{(K)} = 0$, e.g. for a network
//! isotropic to order $K$), so a rule certified only to $K + 3$ has no guarantee. A
//! particular lower rule may still be exact on these even integrands: `circle:N` with $N$ odd
//! aliases only at multiples of $N$, so it integrates even trigonometric polynomials of degree
//! $< 2N$ (e.g. `circle:5`, certified degree 4, reproduces order 2), while `circle:N` with $N$
//! even fails at degree $N$.
//!
//! ```
//! use mohr_verify::network::{RationalNetwork, voigt_comparison};
//!
//! let network = RationalNetwork::random(3, 5, 7)?;
//! assert!(voigt_comparison(&network, 4)?.holds());
//! // Order 2 misses the fourth-order anisotropy of five random contacts.
//! assert!(!voigt_comparison(&network, 2)?.holds());
//! # Ok::<(), mohr_verify::ExactError>(())
//! ```

use std::collections::BTreeMap;

use num_bigint::BigInt;
use num_rational::BigRational;
use num_traits::{One, Signed, ToPrimitive, Zero};
use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;

use crate::ExactError;
use crate::tensor::{ExactTensor, FullTensor, delta};

mod expansion;
mod identity;
mod traceless;

pub use expansion::{Expansion, MAX_ORDER, kanatani_factor};
pub use identity::{
    MomentPair, TensorPair, VoigtComparison, reproduced_moments, required_rule_degree,
    top_harmonic_is_present, voigt_comparison,
};
pub use traceless::{deviator, is_symmetric, trace};

/// The largest dimension $D$ a [`RationalNetwork`] accepts (the smallest is 2).
pub const MAX_NETWORK_DIM: usize = 8;

/// One contact of a [`RationalNetwork`]: an exact rational unit direction and its
/// two weights $|\mathbf l|^2k_N$, $|\mathbf l|^2k_T$ (eq. 16).
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct RationalContact {
    /// The unit direction $\mathbf n_c$, $|\mathbf n_c|^2 = 1$ exactly.
    pub normal: Vec<BigRational>,
    /// $a_c = |\mathbf l_c|^2 k_{N,c} \ge 0$.
    pub normal_weight: BigRational,
    /// $b_c = |\mathbf l_c|^2 k_{T,c} \ge 0$.
    pub tangential_weight: BigRational,
}

/// Which weight a moment of a network carries.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Weighting {
    /// Every contact counts 1, normalised by the number of contacts: $\frac1N\sum_c\mathbf n_c^{\otimes k}$.
    Count,
    /// $\frac1V\sum_c |\mathbf l_c|^2k_{N,c}\,\mathbf n_c^{\otimes k}$.
    Normal,
    /// $\frac1V\sum_c |\mathbf l_c|^2k_{T,c}\,\mathbf n_c^{\otimes k}$.
    Tangential,
}

/// A contact network with exact rational directions and weights in a cell of volume $V$.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct RationalNetwork {
    dim: usize,
    contacts: Vec<RationalContact>,
    volume: BigRational,
}

/// A network rounded to `f64`, to feed a floating-point library the same input.
#[derive(Debug, Clone, PartialEq)]
pub struct NetworkF64 {
    /// Per contact: $(\mathbf n_c, |\mathbf l_c|^2k_{N,c}, |\mathbf l_c|^2k_{T,c})$, each entry rounded to nearest.
    pub contacts: Vec<(Vec<f64>, f64, f64)>,
    /// The volume $V$.
    pub volume: f64,
}

impl RationalNetwork {
    /// The network of `contacts` in the volume `volume`, in dimension `dim`.
    ///
    /// # Errors
    /// [`ExactError::UnsupportedDim`] unless $2 \le D \le$ [`MAX_NETWORK_DIM`];
    /// [`ExactError::OutOfRange`] for no contacts, $V \le 0$, a direction of the wrong
    /// length or with $|\mathbf n|^2 \ne 1$, or a negative weight.
    pub fn new(
        dim: usize,
        contacts: Vec<RationalContact>,
        volume: BigRational,
    ) -> Result<Self, ExactError> {
        check_dim(dim)?;
        if contacts.is_empty() {
            return Err(out_of_range("the number of contacts", 0, "at least 1"));
        }
        if !volume.is_positive() {
            return Err(out_of_range("the volume V", volume, "V > 0"));
        }
        for c in &contacts {
            if c.normal.len() != dim {
                return Err(out_of_range(
                    "the length of a contact direction",
                    c.normal.len(),
                    "the network's dimension D",
                ));
            }
            let norm2 = c.normal.iter().fold(BigRational::zero(), |s, x| s + x * x);
            if !norm2.is_one() {
                return Err(out_of_range(
                    "|n|² of a contact direction",
                    norm2,
                    "exactly 1 (build directions with stereographic_point)",
                ));
            }
            for (name, w) in [("l²k_N", &c.normal_weight), ("l²k_T", &c.tangential_weight)] {
                if w.is_negative() {
                    return Err(out_of_range(name, w, "a weight ≥ 0"));
                }
            }
        }
        Ok(Self {
            dim,
            contacts,
            volume,
        })
    }

    /// A seeded random network of `contacts` contacts in dimension `dim`: each
    /// direction is [`stereographic_point`] of a point of $\mathbb Q^{D-1}$ with
    /// coordinates $p/q$, $|p| \le 6$, $1 \le q \le 4$, its components cyclically
    /// shifted by a random amount and its sign random; $|\mathbf l|^2k_N$ and $|\mathbf l|^2k_T$
    /// are $p/q$ with $1 \le p \le 20$, $1 \le q \le 9$; $V = p/q$ with $1 \le p \le 50$,
    /// $1 \le q \le 3$. The stream is a [`ChaCha8Rng`] from `seed_from_u64(seed)`.
    ///
    /// # Errors
    /// As [`RationalNetwork::new`] (e.g. `contacts = 0`).
    pub fn random(dim: usize, contacts: usize, seed: u64) -> Result<Self, ExactError> {
        check_dim(dim)?;
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        let mut list = Vec::with_capacity(contacts);
        for _ in 0..contacts {
            let point: Vec<BigRational> = (1..dim)
                .map(|_| random_ratio(&mut rng, -6..=6, 4))
                .collect();
            let mut normal = stereographic_point(&point);
            normal.rotate_left(rng.random_range(0..dim));
            if rng.random_bool(0.5) {
                normal.iter_mut().for_each(|x| *x = -x.clone());
            }
            list.push(RationalContact {
                normal,
                normal_weight: random_ratio(&mut rng, 1..=20, 9),
                tangential_weight: random_ratio(&mut rng, 1..=20, 9),
            });
        }
        let volume = random_ratio(&mut rng, 1..=50, 3);
        Self::new(dim, list, volume)
    }

    /// The dimension $D$.
    pub fn dim(&self) -> usize {
        self.dim
    }

    /// The contacts.
    pub fn contacts(&self) -> &[RationalContact] {
        &self.contacts
    }

    /// The volume $V$.
    pub fn volume(&self) -> &BigRational {
        &self.volume
    }

    /// The weighted moment $\mathbf M_k$ of [`Weighting`] (see the [module docs](self)), full index.
    ///
    /// # Errors
    /// [`ExactError::TooLarge`] if $D^k$ exceeds [`MAX_ENTRIES`](crate::tensor::MAX_ENTRIES).
    pub fn moment(&self, weighting: Weighting, order: usize) -> Result<ExactTensor, ExactError> {
        symmetric_from_fn(self.dim, order, |idx| {
            self.monomial_moment(weighting, &exponents(self.dim, idx))
        })
    }

    /// One entry of a moment by its monomial: $\frac1V\sum_c w_c\,\mathbf n_c^{\mathbf a}$
    /// ($\frac1N\sum_c$ for [`Weighting::Count`]), $\mathbf n^{\mathbf a} = n_1^{a_1}\cdots n_D^{a_D}$; exponents
    /// beyond $D$ are ignored.
    pub fn monomial_moment(&self, weighting: Weighting, exps: &[u32]) -> BigRational {
        // Summed as one unreduced fraction, reduced once: one gcd instead of one per contact.
        let (mut num, mut den) = (BigInt::zero(), BigInt::one());
        for c in &self.contacts {
            let w = match weighting {
                Weighting::Count => BigRational::one(),
                Weighting::Normal => c.normal_weight.clone(),
                Weighting::Tangential => c.tangential_weight.clone(),
            };
            let (mut p, mut q) = (w.numer().clone(), w.denom().clone());
            for (x, &a) in c.normal.iter().zip(exps) {
                p *= x.numer().pow(a);
                q *= x.denom().pow(a);
            }
            num = num * &q + p * &den;
            den *= q;
        }
        let sum = BigRational::new(num, den);
        match weighting {
            Weighting::Count => sum / BigRational::from_integer(self.contacts.len().into()),
            Weighting::Normal | Weighting::Tangential => sum / &self.volume,
        }
    }

    /// The normal part of the network's Voigt tensor (eq. 16), $\frac1V\sum_c a_c\,\mathbf n_c^{\otimes 4}$.
    ///
    /// # Errors
    /// As [`RationalNetwork::moment`].
    pub fn normal_voigt(&self) -> Result<ExactTensor, ExactError> {
        self.moment(Weighting::Normal, 4)
    }

    /// The tangential part of the network's Voigt tensor (eq. 16),
    /// $\frac1V\sum_c b_c\,\big(\operatorname{sym}(\mathbf n_c\,\delta\,\mathbf n_c) - \mathbf n_c^{\otimes 4}\big)$, from that
    /// closed form (not from $\mathbf T^T\cdot\mathbf T$ of eq. 5, which the model side uses).
    ///
    /// # Errors
    /// As [`RationalNetwork::moment`].
    pub fn tangential_voigt(&self) -> Result<ExactTensor, ExactError> {
        let quarter = BigRational::new(1.into(), 4.into());
        let sum = FullTensor::from_fn(self.dim, 4, |i| {
            let (a, b, k, l) = (i[0], i[1], i[2], i[3]);
            self.contacts.iter().fold(BigRational::zero(), |acc, c| {
                let n = &c.normal;
                let sym = (delta(a, k) * &n[b] * &n[l]
                    + delta(a, l) * &n[b] * &n[k]
                    + delta(b, k) * &n[a] * &n[l]
                    + delta(b, l) * &n[a] * &n[k])
                    * &quarter;
                acc + &c.tangential_weight * (sym - &n[a] * &n[b] * &n[k] * &n[l])
            })
        })?;
        Ok(sum.map(|x| x / &self.volume))
    }

    /// The network rounded to `f64`.
    pub fn to_f64(&self) -> NetworkF64 {
        let f = |x: &BigRational| x.to_f64().unwrap_or(f64::NAN);
        NetworkF64 {
            contacts: self
                .contacts
                .iter()
                .map(|c| {
                    (
                        c.normal.iter().map(f).collect(),
                        f(&c.normal_weight),
                        f(&c.tangential_weight),
                    )
                })
                .collect(),
            volume: f(&self.volume),
        }
    }
}

/// $p/q$ with $p$ uniform in `numerator` and $q$ uniform in $1..=$`max_denominator`.
fn random_ratio(
    rng: &mut ChaCha8Rng,
    numerator: std::ops::RangeInclusive<i64>,
    max_denominator: i64,
) -> BigRational {
    let p = rng.random_range(numerator);
    BigRational::new(p.into(), rng.random_range(1..=max_denominator).into())
}

/// The inverse stereographic projection of $\mathbf p \in \mathbb Q^{D-1}$ onto $S^{D-1}$,
/// $$\mathbf n = \frac{(2\mathbf p,\ |\mathbf p|^2 - 1)}{|\mathbf p|^2 + 1},$$
/// an exact rational unit vector ($|\mathbf n|^2 = \frac{4|\mathbf p|^2 + (|\mathbf p|^2-1)^2}{(|\mathbf p|^2+1)^2} = 1$); every
/// rational point of the sphere but the pole $(0,\dots,0,1)$ is one (e.g. $p = \tfrac12$ gives
/// the Pythagorean $(\tfrac45, -\tfrac35)$).
pub fn stereographic_point(p: &[BigRational]) -> Vec<BigRational> {
    let s = p.iter().fold(BigRational::zero(), |acc, x| acc + x * x);
    let one = BigRational::one();
    let den = &s + &one;
    let two = BigRational::from_integer(2.into());
    p.iter()
        .map(|x| &two * x / &den)
        .chain(std::iter::once((&s - &one) / &den))
        .collect()
}

/// The fully symmetric tensor whose entry at `idx` is `f(idx)`, `f` called once per
/// multiset of indices (its first index tuple in flat order) and copied to the others.
pub(crate) fn symmetric_from_fn(
    dim: usize,
    order: usize,
    mut f: impl FnMut(&[usize]) -> BigRational,
) -> Result<ExactTensor, ExactError> {
    let mut cache: BTreeMap<Vec<u32>, BigRational> = BTreeMap::new();
    FullTensor::from_fn(dim, order, |idx| {
        cache
            .entry(exponents(dim, idx))
            .or_insert_with(|| f(idx))
            .clone()
    })
}

/// The exponent array $\mathbf a$ of the monomial $n_{i_1}\cdots n_{i_k}$.
pub(crate) fn exponents(dim: usize, idx: &[usize]) -> Vec<u32> {
    let mut exps = vec![0_u32; dim];
    for &i in idx {
        exps[i] += 1;
    }
    exps
}

fn check_dim(dim: usize) -> Result<(), ExactError> {
    if !(2..=MAX_NETWORK_DIM).contains(&dim) {
        return Err(ExactError::UnsupportedDim {
            dim,
            allowed: "2 to 8",
        });
    }
    Ok(())
}

fn out_of_range(name: &'static str, value: impl ToString, allowed: &'static str) -> ExactError {
    ExactError::OutOfRange {
        name,
        value: value.to_string(),
        allowed,
    }
}
