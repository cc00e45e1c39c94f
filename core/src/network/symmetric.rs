//! Totally symmetric tensors of any order $k$ in $D$ dimensions, stored by
//! their distinct components: one per multi-index $\alpha\in\mathbb N^D$,
//! $|\alpha| = k$ ($\alpha_i$ = how often index $i$ occurs), $\binom{k+D-1}{D-1}$
//! of them (28 for $k = 6$, $D = 3$).
//!
//! **Tensors as polynomials.** $\mathbf A \mapsto p_{\mathbf A}(\mathbf x) = \mathbf A\cdot\mathbf x^{\otimes k}
//! = \sum_{|\alpha| = k}\binom{k}{\alpha}A_\alpha\,\mathbf x^\alpha$ is a bijection onto the
//! homogeneous polynomials of degree $k$, under which
//! $\operatorname{tr}\mathbf A \mapsto \Delta p_{\mathbf A}/(k(k-1))$ and
//! $\operatorname{sym}(\boldsymbol\delta\otimes\mathbf B)\mapsto|\mathbf x|^2p_{\mathbf B}$.
//! A traceless tensor is a harmonic polynomial.
//!
//! **The traceless (deviatoric) part** is the harmonic part of $p_{\mathbf A}$
//! in $p = h_k + |\mathbf x|^2h_{k-2} + |\mathbf x|^4h_{k-4} + \dots$ (Axler, Bourdon & Ramey,
//! *Harmonic Function Theory*, Thm. 5.18):
//! $$h_k = \sum_{j=0}^{\lfloor k/2\rfloor}\frac{(-1)^j\,|\mathbf x|^{2j}\,\Delta^jp}{2^j\,j!\,\prod_{i=1}^{j}(D + 2k - 2 - 2i)},$$
//! e.g. $\operatorname{dev}\mathbf A = \mathbf A - \tfrac1D(\operatorname{tr}\mathbf A)\boldsymbol\delta$ for $k = 2$.
//! It is the one tensor that is traceless and differs from $\mathbf A$ by a
//! $\operatorname{sym}(\boldsymbol\delta\otimes\cdot)$ term, so it is orthogonal to
//! $\mathbf A - \operatorname{dev}\mathbf A$ and $\mathbf H:\mathbf A = \mathbf H:\operatorname{dev}\mathbf A$
//! for every traceless $\mathbf H$.

/// The multi-indices $\alpha$, $|\alpha| = k$, in the storage order of
/// [`SymmetricTensor`]: lexicographically decreasing ($x^k$ first).
pub fn multi_indices<const D: usize>(k: usize) -> Vec<[usize; D]> {
    fn fill<const D: usize>(i: usize, rest: usize, a: &mut [usize; D], out: &mut Vec<[usize; D]>) {
        if i + 1 >= D {
            a[D - 1] = rest;
            out.push(*a);
            return;
        }
        for x in (0..=rest).rev() {
            a[i] = x;
            fill(i + 1, rest - x, a, out);
        }
    }
    let mut out = Vec::new();
    if D > 0 {
        fill::<D>(0, k, &mut [0; D], &mut out);
    }
    out
}

fn factorial(n: usize) -> f64 {
    (1..=n).map(|i| i as f64).product()
}

/// The multinomial coefficient $\binom{k}{\alpha} = k!/\prod_i\alpha_i!$: how
/// many index tuples share the multi-index $\alpha$.
pub fn multinomial<const D: usize>(alpha: &[usize; D]) -> f64 {
    let k: usize = alpha.iter().sum();
    factorial(k) / alpha.iter().map(|&a| factorial(a)).product::<f64>()
}

/// A totally symmetric tensor of order $k$ in $D$ dimensions (see the
/// [module docs](self)).
#[derive(Debug, Clone, PartialEq)]
pub struct SymmetricTensor<const D: usize> {
    order: usize,
    components: Vec<f64>,
}

impl<const D: usize> SymmetricTensor<D> {
    /// The zero tensor of order `order`.
    pub fn zeros(order: usize) -> Self {
        Self {
            order,
            components: vec![0.0; multi_indices::<D>(order).len()],
        }
    }

    /// The tensor with the distinct components `components`, in the order of
    /// [`multi_indices`]; `None` if their number is not $\binom{k+D-1}{D-1}$.
    pub fn from_components(order: usize, components: Vec<f64>) -> Option<Self> {
        (components.len() == multi_indices::<D>(order).len()).then_some(Self { order, components })
    }

    /// The order $k$.
    pub fn order(&self) -> usize {
        self.order
    }

    /// The distinct components $A_\alpha$, in the order of [`multi_indices`].
    pub fn components(&self) -> &[f64] {
        &self.components
    }

    /// The component $A_{i_1\dots i_k}$ (indices from 0); `None` unless there
    /// are $k$ indices, each below $D$.
    pub fn get(&self, indices: &[usize]) -> Option<f64> {
        if indices.len() != self.order || indices.iter().any(|&i| i >= D) {
            return None;
        }
        let mut alpha = [0; D];
        indices.iter().for_each(|&i| alpha[i] += 1);
        self.at(&alpha)
    }

    fn at(&self, alpha: &[usize; D]) -> Option<f64> {
        let i = multi_indices::<D>(self.order)
            .iter()
            .position(|a| a == alpha)?;
        Some(self.components[i])
    }

    /// The full contraction $\mathbf A\cdot\mathbf n^{\otimes k} = \sum_{|\alpha|=k}\binom{k}{\alpha}A_\alpha\mathbf n^\alpha$.
    pub fn contract(&self, n: &[f64; D]) -> f64 {
        multi_indices::<D>(self.order)
            .iter()
            .zip(&self.components)
            .map(|(a, &x)| multinomial(a) * x * monomial(a, n))
            .sum()
    }

    /// The full contraction $\mathbf A::\mathbf B = \sum_{|\alpha|=k}\binom{k}{\alpha}A_\alpha B_\alpha$;
    /// `None` for different orders.
    pub fn dot(&self, other: &Self) -> Option<f64> {
        (self.order == other.order).then(|| {
            multi_indices::<D>(self.order)
                .iter()
                .zip(self.components.iter().zip(&other.components))
                .map(|(a, (&x, &y))| multinomial(a) * x * y)
                .sum()
        })
    }

    /// The Frobenius norm $\sqrt{\mathbf A::\mathbf A}$, summed on the
    /// components divided by the largest magnitude (so that the squares
    /// neither overflow nor underflow: the norm of a finite tensor is finite
    /// and zero only for the zero tensor).
    pub fn norm(&self) -> f64 {
        let s = self.components.iter().fold(0.0_f64, |m, x| m.max(x.abs()));
        if s == 0.0 || !s.is_finite() {
            return s;
        }
        let sum: f64 = multi_indices::<D>(self.order)
            .iter()
            .zip(&self.components)
            .map(|(a, &x)| multinomial(a) * (x / s) * (x / s))
            .sum();
        sum.sqrt() * s
    }

    /// The relative size of the deviator, $\lVert\operatorname{dev}\mathbf A\rVert/\lVert\mathbf A\rVert$
    /// (0 for the zero tensor): the anisotropy measure of a fabric tensor.
    pub fn relative_deviator(&self) -> f64 {
        let n = self.norm();
        if n == 0.0 {
            0.0
        } else {
            self.deviator().norm() / n
        }
    }

    /// $s\,\mathbf A$.
    pub fn scaled(&self, s: f64) -> Self {
        Self {
            order: self.order,
            components: self.components.iter().map(|x| x * s).collect(),
        }
    }

    /// The trace over one pair of indices, $(\operatorname{tr}\mathbf A)_{i_3\dots i_k} = A_{ii\,i_3\dots i_k}$
    /// (order $k-2$; the zero tensor of order 0 for $k < 2$).
    pub fn trace(&self) -> Self {
        if self.order < 2 {
            return Self::zeros(0);
        }
        let lower = multi_indices::<D>(self.order - 2);
        let components = lower
            .iter()
            .map(|b| {
                (0..D)
                    .map(|i| {
                        let mut a = *b;
                        a[i] += 2;
                        self.at(&a).unwrap_or(0.0)
                    })
                    .sum()
            })
            .collect();
        Self {
            order: self.order - 2,
            components,
        }
    }

    /// The traceless (deviatoric) part, the harmonic projection of the
    /// [module docs](self).
    pub fn deviator(&self) -> Self {
        let (k, d) = (self.order, D as f64);
        let mut out = self.clone();
        let mut tr = self.clone();
        let mut c = 1.0;
        for j in 1..=k / 2 {
            tr = tr.trace();
            // Δ^j p = k!/(k−2j)! · p of tr^j A; the coefficient c_j of the harmonic part.
            c *= -1.0 / (2.0 * j as f64 * (d + 2.0 * k as f64 - 2.0 - 2.0 * j as f64));
            let falling = factorial(k) / factorial(k - 2 * j);
            let term = tr.delta_power(j);
            for (o, t) in out.components.iter_mut().zip(&term.components) {
                *o += c * falling * t;
            }
        }
        out
    }

    /// $\operatorname{sym}(\boldsymbol\delta^{\otimes j}\otimes\mathbf A)$, of order $k + 2j$: the tensor of the
    /// polynomial $|\mathbf x|^{2j}p_{\mathbf A}$.
    pub fn delta_power(&self, j: usize) -> Self {
        let mut poly: Vec<f64> = multi_indices::<D>(self.order)
            .iter()
            .zip(&self.components)
            .map(|(a, x)| multinomial(a) * x)
            .collect();
        let mut order = self.order;
        for _ in 0..j {
            let lower = multi_indices::<D>(order);
            let upper = multi_indices::<D>(order + 2);
            poly = upper
                .iter()
                .map(|a| {
                    (0..D)
                        .filter(|&i| a[i] >= 2)
                        .map(|i| {
                            let mut b = *a;
                            b[i] -= 2;
                            lower.iter().position(|x| *x == b).map_or(0.0, |p| poly[p])
                        })
                        .sum()
                })
                .collect();
            order += 2;
        }
        let components = multi_indices::<D>(order)
            .iter()
            .zip(&poly)
            .map(|(a, p)| p / multinomial(a))
            .collect();
        Self { order, components }
    }
}

/// The monomial $\mathbf n^\alpha = \prod_i n_i^{\alpha_i}$.
pub fn monomial<const D: usize>(alpha: &[usize; D], n: &[f64; D]) -> f64 {
    (0..D).map(|i| n[i].powi(alpha[i] as i32)).product()
}
