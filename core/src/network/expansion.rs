//! The deviatoric expansion of a contact distribution (Kanatani's fabric
//! tensors of the third kind, Kanatani 1984):
//! $$f(\mathbf n) = D_0 + D_{ij}n_in_j + D_{ijkl}n_in_jn_kn_l + D_{ijklmn}n_in_jn_kn_ln_mn_n,$$
//! truncated at order $K\in\{2, 4, 6\}$, every $\mathbf D_{(k)}$ traceless, such that the
//! mean over the unit sphere (circle) reproduces the network's weighted sums,
//! $$\langle f\,g\rangle = \sum_c w_c\,g(\mathbf n^c)\quad\text{for every even polynomial } g \text{ of degree}\le K.$$
//!
//! **The coefficients.** Even polynomials of degree $\le K$ on $S^{D-1}$ are the sum of the
//! harmonic spaces $H_k$, $k = 0, 2, \dots, K$, orthogonal under $\langle\cdot\rangle$, so it suffices
//! to take $g = \mathbf H\cdot\mathbf n^{\otimes k}$ with $\mathbf H$ traceless of order $k$. The mean
//! of a product of $2k$ components is $\langle n_{i_1}\cdots n_{i_{2k}}\rangle = \frac{\sum_{\text{pairings}}\delta\cdots\delta}{D(D+2)\cdots(D+2k-2)}$;
//! against a traceless tensor only the $k!$ pairings that join an index of
//! $\mathbf D_{(k)}$ to one of $\mathbf H$ survive:
//! $\langle(\mathbf D_{(k)}\cdot\mathbf n^{\otimes k})(\mathbf H\cdot\mathbf n^{\otimes k})\rangle = \frac{k!}{D(D+2)\cdots(D+2k-2)}\,\mathbf D_{(k)}::\mathbf H$,
//! and the parts of other degrees vanish. The right side is
//! $\mathbf H::\mathbf F^{(k)} = \mathbf H::\operatorname{dev}\mathbf F^{(k)}$. Hence
//! $$\mathbf D_{(k)} = \frac{D(D+2)\cdots(D+2k-2)}{k!}\,\operatorname{dev}\mathbf F^{(k)},$$
//! ($D = 3$: $\tfrac{15}{2}$, $\tfrac{315}{8}$, $\tfrac{3003}{16}$; $D = 2$: $4$, $16$, $64$;
//! $D_0 = \sum_cw_c$), with $\operatorname{dev}$ the traceless part of
//! [`super::symmetric`] and $\mathbf F^{(k)}$ the moments of [`super::fabric`].
//! A rule of degree $p$ then gives $\sum_dw_d\,f(\mathbf n_d)\,g(\mathbf n_d) = \sum_cw_c\,g(\mathbf n^c)$
//! for $g$ of degree $\le\min(K, p - K)$.

use super::fabric::Moments;
use super::symmetric::SymmetricTensor;

/// The truncation order $K$ of an expansion.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Order {
    /// $K = 2$.
    Two,
    /// $K = 4$.
    Four,
    /// $K = 6$.
    Six,
}

impl Order {
    /// The three orders.
    pub const ALL: [Order; 3] = [Order::Two, Order::Four, Order::Six];

    /// $K$.
    pub fn degree(self) -> usize {
        match self {
            Order::Two => 2,
            Order::Four => 4,
            Order::Six => 6,
        }
    }
}

/// The coefficient $D(D+2)\cdots(D+2k-2)/k!$ of the harmonic part of degree $k$ (1 for $k = 0$).
pub fn coefficient(dim: usize, k: usize) -> f64 {
    (0..k)
        .map(|i| (dim + 2 * i) as f64 / (i + 1) as f64)
        .product()
}

/// A truncated deviatoric expansion (see the [module docs](self)).
#[derive(Debug, Clone, PartialEq)]
pub struct Expansion<const D: usize> {
    order: Order,
    /// $\mathbf D_{(0)}, \mathbf D_{(2)}, \dots$
    tensors: Vec<SymmetricTensor<D>>,
}

impl<const D: usize> Expansion<D> {
    /// The expansion of order `order` of the distribution with the moments `moments`.
    pub fn new(moments: &Moments<D>, order: Order) -> Self {
        let tensors = (0..=order.degree() / 2)
            .map(|j| {
                let k = 2 * j;
                moments.moment(k).map_or_else(
                    || SymmetricTensor::zeros(k),
                    |m| m.deviator().scaled(coefficient(D, k)),
                )
            })
            .collect();
        Self { order, tensors }
    }

    /// The order.
    pub fn order(&self) -> Order {
        self.order
    }

    /// $\mathbf D_{(k)}$ for even $k \le K$; `None` otherwise.
    pub fn tensor(&self, k: usize) -> Option<&SymmetricTensor<D>> {
        if k % 2 == 1 {
            return None;
        }
        self.tensors.get(k / 2)
    }

    /// $f(\mathbf n) = \sum_{k}\mathbf D_{(k)}\cdot\mathbf n^{\otimes k}$ at a unit `n`.
    pub fn eval(&self, n: &[f64; D]) -> f64 {
        self.tensors.iter().map(|t| t.contract(n)).sum()
    }
}
