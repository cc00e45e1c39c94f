//! Table 2 as a fact: contacts on a rule's directions with
//! $k = \frac{3V}{4Nr^2}C$ (eqs. 24 vs 43) and Drucker–Prager microplanes with
//! $Y = 0$ on the same rule are one model — the same stress, tangent and
//! branches at every step, the multiplier of a contact that of its plane
//! times $\lVert\mathbf l\rVert = 2r$.

use super::cases::branches;
use super::{Bound, EvidenceError, Measurement};
use mohr_core::check::rel_err_slice;
use mohr_core::granular::continuum::Packing;
use mohr_core::plasticity::{Flow, Law, Model};
use mohr_core::{Dim, MandelDim, MandelMatrix, MandelVector, NormalTangential};
use mohr_quadrature::Rule;

/// Basis of the Table 2 tolerances.
pub const TABLE2_BASIS: &str = "the same return map on scaled data: equal in exact arithmetic, a few hundred roundings of O(1) data apart";
/// Basis of the branch comparison.
pub const BRANCH_BASIS: &str = "one model: every direction takes the same branch at every step";

/// The Table 2 pair on `rule`: microplanes with moduli `c` and Coulomb
/// friction ($Y = 0$, angle `phi_degrees`), and the assembly of
/// `packing.contacts` spheres of radius `packing.radius` in `packing.volume`
/// on the same points with the mapped stiffnesses
/// ([`Packing::from_microplane`]).
///
/// # Errors
/// [`EvidenceError::Law`] or [`EvidenceError::Geometry`] for invalid data.
pub fn table2_models<const D: usize, const M: usize>(
    rule: &Rule<D>,
    c: &NormalTangential,
    phi_degrees: f64,
    flow: Flow,
    packing: &Packing,
) -> Result<(Model<D, M>, Model<D, M>), EvidenceError>
where
    Dim<D>: MandelDim<M>,
{
    let micro = Model::microplane_on_rule(rule, Law::coulomb(c.c_n, c.c_t, phi_degrees, flow)?)?;
    let ks = packing.from_microplane::<D>(c);
    let asm = Model::assembly_on_rule(
        rule,
        packing,
        Law::coulomb(ks.k_n, ks.k_t, phi_degrees, flow)?,
    )?;
    Ok((micro, asm))
}

/// The largest disagreement of the two models over a path.
#[derive(Debug, Clone, PartialEq)]
pub struct Table2Agreement {
    /// Stress, relative to the microplanes' stress, largest over the steps.
    pub stress: Measurement,
    /// Tangent, relative to the microplanes' tangent.
    pub tangent: Measurement,
    /// $|\gamma_a - 2r\gamma_m| / \max(2r|\gamma_m|, 10^{-3})$, largest over
    /// directions and steps (the floor: a multiplier of a plane that barely slid).
    pub gamma: Measurement,
    /// Steps at which some direction took different branches (must be 0).
    pub branch_mismatches: Measurement,
    /// Elastic, sliding and open directions of the microplanes, summed over the steps.
    pub seen: [usize; 3],
}

/// Runs `path` on the microplanes `micro` and the assembly `asm` (branch
/// length `length` $= 2r$) side by side and measures their disagreement.
pub fn table2_agreement<const D: usize, const M: usize>(
    micro: &Model<D, M>,
    asm: &Model<D, M>,
    length: f64,
    path: &[MandelVector<M>],
) -> Table2Agreement
where
    Dim<D>: MandelDim<M>,
{
    let (mut fm, mut tm) = (micro.initial_state(), micro.initial_state());
    let (mut fa, mut ta) = (asm.initial_state(), asm.initial_state());
    let (mut stress, mut tangent, mut gamma, mut mismatches) = (0.0f64, 0.0f64, 0.0f64, 0usize);
    let mut seen = [0; 3];
    for eps in path {
        let (mut cm, mut ca) = (MandelMatrix::<M>::zeros(), MandelMatrix::<M>::zeros());
        let sm = micro.stress_tangent(&fm, eps, &mut tm, &mut cm);
        let sa = asm.stress_tangent(&fa, eps, &mut ta, &mut ca);
        stress = stress.max(rel_err_slice(sa.as_slice(), sm.as_slice()));
        tangent = tangent.max(rel_err_slice(ca.as_slice(), cm.as_slice()));
        if ta.branch != tm.branch {
            mismatches += 1;
        }
        for (ga, gm) in ta.gamma.iter().zip(&tm.gamma) {
            gamma = gamma.max((ga - length * gm).abs() / (length * gm.abs()).max(1e-3));
        }
        let b = branches(&tm);
        (0..3).for_each(|i| seen[i] += b[i]);
        std::mem::swap(&mut fm, &mut tm);
        std::mem::swap(&mut fa, &mut ta);
    }
    let exact = |value| Measurement {
        value,
        bound: Bound::Below,
        tolerance: 1e-12,
        basis: TABLE2_BASIS,
    };
    Table2Agreement {
        stress: exact(stress),
        tangent: exact(tangent),
        gamma: Measurement {
            bound: Bound::AtMost,
            ..exact(gamma)
        },
        branch_mismatches: Measurement {
            value: mismatches as f64,
            bound: Bound::AtMost,
            tolerance: 0.0,
            basis: BRANCH_BASIS,
        },
        seen,
    }
}
