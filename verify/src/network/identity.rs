//! The exact comparison of the calibrated model's continuum Voigt tensor with the
//! network's (eq. 16), and of the expansion's moments with the network's.

use std::collections::BTreeMap;

use num_bigint::BigInt;
use num_rational::BigRational;
use num_traits::{One, Zero};

use super::{Expansion, RationalNetwork, Weighting, deviator, exponents, symmetric_from_fn};
use crate::ExactError;
use crate::fabric::{normal_product, tangential_product};
use crate::poly::Poly;
use crate::tensor::{ExactTensor, FullTensor};

/// The degree a rule must integrate exactly for the order-$K$ calibration to carry the
/// continuum identity to the rule: $K + 4$ (6 for order 2, 8 for order 4, 10 for order 6),
/// the degree of $f(\mathbf n)\,\mathbf n^{\otimes 4}$ and of $f(\mathbf n)\,\mathbf T^T\cdot\mathbf T$ on the sphere
/// (see the [module docs](super)).
pub const fn required_rule_degree(order: usize) -> usize {
    order + 4
}

/// Whether the entry $(i,j,k,l)$ = `slots` of the order-$K$ integrand $f(\mathbf n)\,\mathbf n^{\otimes 4}$ has a
/// non-zero spherical harmonic of degree $K + 4$, which makes degree $K + 4$ necessary, not only
/// sufficient, for a rule to reproduce it. Only the top homogeneous part
/// $(\mathbf D_{(K)}\cdot\mathbf n^{\otimes K})\,n_in_jn_kn_l = \mathbf Q\cdot\mathbf n^{\otimes(K+4)}$ can carry that degree (the lower
/// terms of $f$ give degrees $\le K + 2$), and its degree-$(K+4)$ harmonic is
/// $\operatorname{dev}\mathbf Q\cdot\mathbf n^{\otimes(K+4)}$, zero if and only if $\operatorname{dev}\mathbf Q = 0$. Here
/// $Q_{\mathbf a} = \binom{K}{\mathbf a-\mathbf e}D_{(K),\mathbf a-\mathbf e}\big/\binom{K+4}{\mathbf a}$ (multinomials; $\mathbf e$ the exponents of
/// $n_in_jn_kn_l$, zero unless $\mathbf a \ge \mathbf e$). The top part of $f\,\mathbf T^T\cdot\mathbf T$ is
/// $-(\mathbf D_{(K)}\cdot\mathbf n^{\otimes K})\,n_in_jn_kn_l$ on the sphere, so the answer holds for it too.
///
/// # Errors
/// [`ExactError::OutOfRange`] if a slot is $\ge D$; as [`deviator`](super::deviator).
pub fn top_harmonic_is_present(f: &Expansion, slots: [usize; 4]) -> Result<bool, ExactError> {
    let dim = f.dim();
    if slots.iter().any(|&s| s >= dim) {
        return Err(ExactError::OutOfRange {
            name: "an index of the integrand entry",
            value: format!("{slots:?}"),
            allowed: "indices below the dimension D",
        });
    }
    let top = f.coefficient(f.order()).ok_or(ExactError::WrongOrder {
        expected: f.order(),
        found: 0,
    })?;
    let e = exponents(dim, &slots);
    let q = symmetric_from_fn(dim, f.order() + 4, |idx| {
        let a = exponents(dim, idx);
        if a.iter().zip(&e).any(|(x, y)| x < y) {
            return BigRational::zero();
        }
        let b: Vec<u32> = a.iter().zip(&e).map(|(x, y)| x - y).collect();
        let tuple: Vec<usize> = b
            .iter()
            .enumerate()
            .flat_map(|(i, &n)| std::iter::repeat_n(i, n as usize))
            .collect();
        top.at(&tuple) * multinomial(&b) / multinomial(&a)
    })?;
    Ok(!deviator(&q)?.is_zero())
}

/// $\binom{|\mathbf a|}{\mathbf a} = |\mathbf a|!/\prod_i a_i!$.
fn multinomial(a: &[u32]) -> BigRational {
    let fact = |n: u32| (1..=n).fold(BigInt::one(), |p, k| p * k);
    let total: u32 = a.iter().sum();
    BigRational::new(
        fact(total),
        a.iter().fold(BigInt::one(), |p, &k| p * fact(k)),
    )
}

/// The model's tensor and the network's, entry by entry.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct TensorPair {
    /// The continuum model's side, a mean over the sphere.
    pub model: ExactTensor,
    /// The network's side, a sum over the contacts.
    pub network: ExactTensor,
}

impl TensorPair {
    /// Whether the two are equal, every entry as a rational.
    pub fn holds(&self) -> bool {
        self.model == self.network
    }

    /// model − network.
    pub fn defect(&self) -> ExactTensor {
        difference(&self.model, &self.network)
    }
}

/// The continuum Voigt tensor of the model calibrated with the order-$K$ expansion
/// against the network's (eq. 16), split into its normal and tangential parts.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct VoigtComparison {
    /// The expansion order $K$.
    pub order: usize,
    /// $\langle f_N\,\mathbf N\otimes\mathbf N\rangle$ against $\frac1V\sum_c|\mathbf l_c|^2k_{N,c}\,\mathbf n_c^{\otimes 4}$.
    pub normal: TensorPair,
    /// $\langle f_T\,\mathbf T^T\cdot\mathbf T\rangle$ ($\mathbf T$ from eq. 5) against
    /// $\frac1V\sum_c|\mathbf l_c|^2k_{T,c}\,(\operatorname{sym}(\mathbf n_c\,\delta\,\mathbf n_c) - \mathbf n_c^{\otimes 4})$.
    pub tangential: TensorPair,
}

impl VoigtComparison {
    /// Whether both parts agree exactly.
    pub fn holds(&self) -> bool {
        self.normal.holds() && self.tangential.holds()
    }

    /// The model's Voigt tensor $\mathcal C^{mp} = D\langle C_N\,\mathbf N\otimes\mathbf N + C_T\,\mathbf T^T\cdot\mathbf T\rangle$.
    pub fn model_voigt(&self) -> ExactTensor {
        sum(&self.normal.model, &self.tangential.model)
    }

    /// The network's Voigt tensor (eq. 16).
    pub fn network_voigt(&self) -> ExactTensor {
        sum(&self.normal.network, &self.tangential.network)
    }
}

/// Both sides of the identity for the order-$K$ calibration of `network`:
/// $f_N$, $f_T$ are the [`Expansion`]s of the [`Weighting::Normal`] and
/// [`Weighting::Tangential`] moments, the model side the exact sphere means of $f_N$
/// times the entries of $\mathbf N\otimes\mathbf N$ and of $f_T$ times those of $\mathbf T^T\cdot\mathbf T$, both
/// expanded from eq. 5 as polynomials in $\mathbf n$.
///
/// # Errors
/// As [`Expansion::of`].
pub fn voigt_comparison(
    network: &RationalNetwork,
    order: usize,
) -> Result<VoigtComparison, ExactError> {
    let dim = network.dim();
    let f_n = Expansion::of(network, Weighting::Normal, order)?;
    let f_t = Expansion::of(network, Weighting::Tangential, order)?;
    Ok(VoigtComparison {
        order,
        normal: TensorPair {
            model: voigt_means(&normal_product(dim)?, &f_n)?,
            network: network.normal_voigt()?,
        },
        tangential: TensorPair {
            model: voigt_means(&tangential_product(dim)?, &f_t)?,
            network: network.tangential_voigt()?,
        },
    })
}

/// $\langle f\,p_{ijkl}\rangle$ for a fourth-order tensor of polynomials with the symmetries
/// of a Voigt tensor, $p_{ijkl} = p_{jikl} = p_{ijlk} = p_{klij}$ (true of $\mathbf N\otimes\mathbf N$ and,
/// with $T^T_{ijm} = T_{mij}$, of $\mathbf T^T\cdot\mathbf T$): each mean once, for the sorted key.
fn voigt_means(p: &FullTensor<Poly>, f: &Expansion) -> Result<ExactTensor, ExactError> {
    let mut cache: BTreeMap<[usize; 4], BigRational> = BTreeMap::new();
    FullTensor::from_fn(p.dim(), 4, |i| {
        let first = (i[0].min(i[1]), i[0].max(i[1]));
        let second = (i[2].min(i[3]), i[2].max(i[3]));
        let (a, b) = (first.min(second), first.max(second));
        cache
            .entry([a.0, a.1, b.0, b.1])
            .or_insert_with(|| f.mean_times(p.at(&[a.0, a.1, b.0, b.1])))
            .clone()
    })
}

/// One monomial moment of the expansion against the network's.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct MomentPair {
    /// The exponents $\mathbf a$ of $\mathbf n^{\mathbf a}$.
    pub exponents: Vec<u32>,
    /// $\langle f\,\mathbf n^{\mathbf a}\rangle$.
    pub model: BigRational,
    /// $\frac1V\sum_c w_c\,\mathbf n_c^{\mathbf a}$ (or $\frac1N\sum_c$, [`Weighting::Count`]).
    pub network: BigRational,
}

impl MomentPair {
    /// Whether the two agree exactly.
    pub fn holds(&self) -> bool {
        self.model == self.network
    }
}

/// Every monomial $\mathbf n^{\mathbf a}$ of even degree $|\mathbf a| \le K$: the mean $\langle f\,\mathbf n^{\mathbf a}\rangle$ of the
/// order-$K$ expansion of `weighting` against the network's moment. All agree (the
/// expansion reproduces every even moment up to its order); the count is
/// $\sum_{j \le K/2}\binom{2j + D - 1}{D - 1}$.
///
/// # Errors
/// As [`Expansion::of`].
pub fn reproduced_moments(
    network: &RationalNetwork,
    weighting: Weighting,
    order: usize,
) -> Result<Vec<MomentPair>, ExactError> {
    let dim = network.dim();
    let f = Expansion::of(network, weighting, order)?;
    let mut out = Vec::new();
    for degree in (0..=order).step_by(2) {
        for exponents in compositions(dim, degree) {
            out.push(MomentPair {
                model: f.mean_monomial(&exponents),
                network: network.monomial_moment(weighting, &exponents),
                exponents,
            });
        }
    }
    Ok(out)
}

/// Every exponent array of length `dim` summing to `degree`.
fn compositions(dim: usize, degree: usize) -> Vec<Vec<u32>> {
    if dim == 1 {
        return vec![vec![degree as u32]];
    }
    (0..=degree)
        .flat_map(|first| {
            compositions(dim - 1, degree - first)
                .into_iter()
                .map(move |mut rest| {
                    rest.insert(0, first as u32);
                    rest
                })
        })
        .collect()
}

fn zip(
    a: &ExactTensor,
    b: &ExactTensor,
    f: impl Fn(&BigRational, &BigRational) -> BigRational,
) -> ExactTensor {
    let entries: Vec<&BigRational> = b.entries().iter().collect();
    let mut k = 0;
    a.map(|x| {
        let y = f(x, entries[k]);
        k += 1;
        y
    })
}

fn difference(a: &ExactTensor, b: &ExactTensor) -> ExactTensor {
    zip(a, b, |x, y| x - y)
}

fn sum(a: &ExactTensor, b: &ExactTensor) -> ExactTensor {
    zip(a, b, |x, y| x + y)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn compositions_are_counted_by_binomials() {
        assert_eq!(compositions(3, 4).len(), 15);
        assert_eq!(compositions(2, 6).len(), 7);
        assert!(
            compositions(3, 2)
                .iter()
                .all(|e| e.iter().sum::<u32>() == 2)
        );
    }

    #[test]
    fn the_rule_degree_is_the_order_plus_four() {
        assert_eq!([2, 4, 6].map(required_rule_degree), [6, 8, 10]);
    }
}
