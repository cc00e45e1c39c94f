//! The elastic microplane model: per-direction response (eq. 30), the stress
//! by virtual work (eqs. 36, 46), the homogenized tensor by a rule (eq. 47) and
//! analytically (eq. 40), for the N–T and the V–D–T splits, in Mandel form.
//!
//! A rule is any list of `(n, w)` pairs with weights summing to one, e.g.
//! [`crate::tensor::fabric::rule_points`] of a `mohr_quadrature::Rule`.

use crate::elasticity::moduli::{NormalTangential, VolumetricDeviatoricTangential};
use crate::tensor::mandel::{Dim, MandelDim, MandelMatrix, MandelVector, Projections};
use crate::tensor::tensor2::Vector;

/// The Mandel form of the unit tensor $\mathbf 1$.
pub fn unit_mandel<const D: usize, const M: usize>() -> MandelVector<M>
where
    Dim<D>: MandelDim<M>,
{
    MandelVector::<M>::from_fn(|a, _| if a < D { 1.0 } else { 0.0 })
}

/// The plane stresses of one microplane (eqs. 29–30):
/// $\sigma_N = C_N\,\mathbf N:\boldsymbol\varepsilon$, $\boldsymbol\sigma_T = C_T\,\mathbf T:\boldsymbol\varepsilon$,
/// for a Mandel strain `eps`.
pub fn plane_stresses<const D: usize, const M: usize>(
    c: &NormalTangential,
    p: &Projections<D, M>,
    eps: &MandelVector<M>,
) -> (f64, Vector<D>)
where
    Dim<D>: MandelDim<M>,
{
    (c.c_n * p.normal.dot(eps), p.tangential * eps * c.c_t)
}

/// The macroscopic stress of the elastic model by a rule (eqs. 36, 46):
/// $\boldsymbol\sigma \approx D\sum_c w_c\,[\mathbf N_c\,\sigma_N^c + \mathbf T_c^T\cdot\boldsymbol\sigma_T^c]$.
pub fn stress<const D: usize, const M: usize>(
    rule: impl IntoIterator<Item = (Vector<D>, f64)>,
    c: &NormalTangential,
    eps: &MandelVector<M>,
) -> MandelVector<M>
where
    Dim<D>: MandelDim<M>,
{
    let mut s = MandelVector::<M>::zeros();
    for (n, w) in rule {
        let p = Projections::<D, M>::new(&n);
        let (s_n, s_t) = plane_stresses(c, &p, eps);
        s += (p.normal * s_n + p.tangential.transpose() * s_t) * w;
    }
    s * D as f64
}

/// The homogenized tensor with direction-dependent moduli (eqs. 38, 47):
/// $\mathcal C \approx D\sum_c w_c\,[C_N^c\,\mathbf N_c\otimes\mathbf N_c + C_T^c\,\mathbf T_c^T\cdot\mathbf T_c]$.
pub fn homogenize_directional<const D: usize, const M: usize>(
    rule: impl IntoIterator<Item = (Vector<D>, f64)>,
    moduli: impl Fn(&Vector<D>) -> NormalTangential,
) -> MandelMatrix<M>
where
    Dim<D>: MandelDim<M>,
{
    homogenize_each(rule.into_iter().map(|(n, w)| (n, w, moduli(&n))))
}

/// [`homogenize_directional`] on `(n_c, w_c, moduli_c)` triples, e.g. the
/// directions of a calibrated model (eq. 47 with direction-dependent moduli).
pub fn homogenize_each<const D: usize, const M: usize>(
    points: impl IntoIterator<Item = (Vector<D>, f64, NormalTangential)>,
) -> MandelMatrix<M>
where
    Dim<D>: MandelDim<M>,
{
    let mut c = MandelMatrix::<M>::zeros();
    for (n, w, m) in points {
        let p = Projections::<D, M>::new(&n);
        c += (p.normal_normal() * m.c_n + p.tangential_tangential() * m.c_t) * w;
    }
    c * D as f64
}

/// The homogenized tensor of isotropic plane moduli by a rule (eq. 47),
/// $\mathcal C \approx D\sum_c w_c\,[C_N\,\mathbf N_c\otimes\mathbf N_c + C_T\,\mathbf T_c^T\cdot\mathbf T_c]$.
pub fn homogenize<const D: usize, const M: usize>(
    rule: impl IntoIterator<Item = (Vector<D>, f64)>,
    c: &NormalTangential,
) -> MandelMatrix<M>
where
    Dim<D>: MandelDim<M>,
{
    homogenize_directional(rule, |_| *c)
}

/// The analytic integral (eq. 40, general $D$ in [`crate::elasticity::moduli`]):
/// $\mathcal C = \frac{D(C_N - C_T)}{D+2}\mathcal I^{vol} + \frac{2C_N + DC_T}{D+2}\mathcal I$.
pub fn analytic<const D: usize, const M: usize>(c: &NormalTangential) -> MandelMatrix<M>
where
    Dim<D>: MandelDim<M>,
{
    c.to_isotropic_in::<D>().mandel::<D, M>()
}

/// How the deviatoric normal stress of the V–D–T split is summed back.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum VdtForm {
    /// Carol, Jirásek & Bažant (2001): from the free energy
    /// $\psi = \tfrac12C_V\varepsilon_V^2 + \langle\tfrac12C_D\varepsilon_D^2 + \tfrac12C_T\boldsymbol\varepsilon_T\cdot\boldsymbol\varepsilon_T\rangle$,
    /// $\boldsymbol\sigma = \sigma_V\mathbf 1 + D\sum_c w_c[\sigma_D^c(\mathbf N_c - \tfrac1D\mathbf 1) + \mathbf T_c^T\cdot\boldsymbol\sigma_T^c]$;
    /// the tensor is major-symmetric for every rule.
    EnergyConsistent,
    /// Bažant & Gambarova (1984), Bažant & Prat (1988):
    /// $\boldsymbol\sigma = \sigma_V\mathbf 1 + D\sum_c w_c[\sigma_D^c\,\mathbf N_c + \mathbf T_c^T\cdot\boldsymbol\sigma_T^c]$;
    /// equal to the energy-consistent form when the rule integrates $\mathbf N$
    /// exactly ($\sum_c w_c\mathbf N_c = \tfrac1D\mathbf 1$), not major-symmetric otherwise.
    BazantGambarova,
}

/// The homogenized tensor of the V–D–T split by a rule:
/// $\mathcal C = C_V\,\mathcal I^{vol} + D\sum_c w_c\,[C_D\,\mathbf A_c\otimes(\mathbf N_c - \tfrac1D\mathbf 1) + C_T\,\mathbf T_c^T\cdot\mathbf T_c]$
/// with $\mathbf A_c = \mathbf N_c - \tfrac1D\mathbf 1$ ([`VdtForm::EnergyConsistent`]) or $\mathbf A_c = \mathbf N_c$ ([`VdtForm::BazantGambarova`]).
pub fn homogenize_vdt<const D: usize, const M: usize>(
    rule: impl IntoIterator<Item = (Vector<D>, f64)>,
    c: &VolumetricDeviatoricTangential,
    form: VdtForm,
) -> MandelMatrix<M>
where
    Dim<D>: MandelDim<M>,
{
    let one = unit_mandel::<D, M>() * (1.0 / D as f64);
    let mut sum = MandelMatrix::<M>::zeros();
    for (n, w) in rule {
        let p = Projections::<D, M>::new(&n);
        let dev = p.normal - one;
        let left = match form {
            VdtForm::EnergyConsistent => dev,
            VdtForm::BazantGambarova => p.normal,
        };
        sum += (left * dev.transpose() * c.c_d + p.tangential_tangential() * c.c_t) * w;
    }
    let d = D as f64;
    one * one.transpose() * (d * c.c_v) + sum * d
}

/// The analytic V–D–T tensor,
/// $\mathcal C = C_V\,\mathcal I^{vol} + \frac{2C_D + DC_T}{D+2}\,\mathcal I^{dev}$.
pub fn analytic_vdt<const D: usize, const M: usize>(
    c: &VolumetricDeviatoricTangential,
) -> MandelMatrix<M>
where
    Dim<D>: MandelDim<M>,
{
    c.to_isotropic_in::<D>().mandel::<D, M>()
}
