//! Driving one model along one path and measuring it against the discrete
//! run: the figures of the [module docs](super).

use super::cells::Cells;
use super::{Measures, first_step_tolerance};
use crate::evidence::kuhn_tucker::{DGAMMA_BASIS, KuhnTuckerResiduals, PHI_BASIS};
use crate::evidence::{Bound, Measurement};
use mohr_core::driver::{DriveError, LoadPath, Options, Record, drive};
use mohr_core::microplane::DirectionalModuli;
use mohr_core::plasticity::{Branch, KuhnTucker, Law, Model, State};
use mohr_core::{Dim, MandelDim, MandelMatrix, MandelVector};

/// The condition number $\lambda_{\max}/\lambda_{\min}$ of a symmetric positive
/// definite matrix, by power iteration on $\mathcal C$ and on
/// $\lambda_{\max}\mathbf 1 - \mathcal C$ (Rayleigh quotients; a few digits are enough for a bound's factor).
pub(super) fn condition_number<const M: usize>(c: &MandelMatrix<M>) -> f64 {
    let largest = |a: &MandelMatrix<M>| {
        let mut x = MandelVector::<M>::from_fn(|i, _| 1.0 + 0.1 * i as f64);
        for _ in 0..2000 {
            x = (a * x).normalize();
        }
        x.dot(&(a * x))
    };
    let max = largest(c);
    let min = max - largest(&(MandelMatrix::<M>::identity() * max - c));
    max / min
}

/// One model driven along one path: the records, and per step which
/// directions slid and which are open.
pub(super) struct Run<const M: usize> {
    pub(super) records: Vec<Record<M>>,
    pub(super) sliding: Vec<Vec<bool>>,
    pub(super) open: Vec<Vec<bool>>,
    pub(super) kuhn_tucker: Option<KuhnTuckerResiduals>,
}

/// The Kuhn–Tucker residuals of one step in units of `scale`.
pub(super) fn residuals(kt: KuhnTucker, scale: f64) -> KuhnTuckerResiduals {
    let phi = |x: f64| Measurement {
        value: relative(x, scale),
        bound: Bound::AtMost,
        tolerance: 1e-12,
        basis: PHI_BASIS,
    };
    KuhnTuckerResiduals {
        max_phi: phi(kt.max_phi),
        min_dgamma: Measurement {
            value: kt.min_dgamma,
            bound: Bound::AtLeast,
            tolerance: 0.0,
            basis: DGAMMA_BASIS,
        },
        max_active_phi: phi(kt.max_active_phi),
    }
}

/// Drives `model` along `path` from the virgin state; `traction` is
/// $\max_c a_ck_N^c$, the Kuhn–Tucker scale per unit strain.
pub(super) fn run<const D: usize, const M: usize>(
    model: &Model<D, M>,
    path: &LoadPath,
    traction: f64,
) -> Result<Run<M>, DriveError>
where
    Dim<D>: MandelDim<M>,
{
    let mut sliding = Vec::new();
    let mut open = Vec::new();
    let mut kuhn_tucker: Option<KuhnTuckerResiduals> = None;
    let mut observe = |record: &Record<M>, state: &State<D>| {
        sliding.push(state.branch.iter().map(|&b| b == Branch::Sliding).collect());
        open.push((0..state.len()).map(|i| state.is_open(i)).collect());
        let r = residuals(
            model.kuhn_tucker(state, &record.strain),
            traction * record.strain.norm(),
        );
        kuhn_tucker = Some(kuhn_tucker.map_or(r, |w| w.worst(r)));
    };
    let history = drive(model, path, &Options::default(), Some(&mut observe))?;
    Ok(Run {
        records: history.records,
        sliding,
        open,
        kuhn_tucker,
    })
}

/// The stiffness weights $(w_N, w_T)$ of each direction of a model (module docs).
pub(super) struct Weights {
    pub(super) normal: Vec<f64>,
    pub(super) tangential: Vec<f64>,
}

impl Weights {
    /// The weighted fractions of `flags` (tangential for sliding, normal for opening).
    fn fraction(weights: &[f64], flags: &[bool]) -> f64 {
        // Folds from +0.0 (an empty `sum` of f64 is -0.0).
        let total = weights.iter().fold(0.0, |s, w| s + w);
        let on = weights
            .iter()
            .zip(flags)
            .filter(|(_, f)| **f)
            .fold(0.0, |s, (w, _)| s + w);
        on / total
    }

    pub(super) fn fractions(&self, sliding: &[bool], open: &[bool]) -> [f64; 2] {
        [
            Self::fraction(&self.tangential, sliding),
            Self::fraction(&self.normal, open),
        ]
    }
}

pub(super) fn relative_history<const M: usize>(
    model: &[Record<M>],
    discrete: &[Record<M>],
    pick: fn(&Record<M>) -> &MandelVector<M>,
) -> f64 {
    let scale = discrete.iter().map(|r| pick(r).norm()).fold(0.0, f64::max);
    let diff = model
        .iter()
        .zip(discrete)
        .map(|(m, d)| (pick(m) - pick(d)).norm())
        .fold(0.0, f64::max);
    relative(diff, scale)
}

/// `diff / scale`, or `diff` itself where the scale is zero (a zero response).
fn relative(diff: f64, scale: f64) -> f64 {
    if scale > 0.0 { diff / scale } else { diff }
}

/// The calibrated model of `moduli` driven along `path` and measured against the discrete run `d`.
pub(super) fn measure<const D: usize, const M: usize>(
    d: &Run<M>,
    weights: &Weights,
    cells: &Cells,
    moduli: &[DirectionalModuli<D>],
    law: Law,
    path: &LoadPath,
    condition: f64,
) -> Result<Measures, String>
where
    Dim<D>: MandelDim<M>,
{
    let model = Model::<D, M>::microplane_directional(moduli.iter().copied(), law)
        .map_err(|e| e.to_string())?;
    let own = Weights {
        normal: moduli.iter().map(|p| D as f64 * p.weight * p.c_n).collect(),
        tangential: moduli.iter().map(|p| D as f64 * p.weight * p.c_t).collect(),
    };
    let traction = moduli.iter().map(|p| p.c_n).fold(0.0, f64::max);
    let m = run(&model, path, traction).map_err(|e| format!("the calibrated model: {e}"))?;
    let (first_m, first_d) = (&m.records[0], &d.records[0]);
    let first_step = relative(
        (first_m.stress - first_d.stress).norm(),
        first_d.stress.norm(),
    )
    .max(relative(
        (first_m.strain - first_d.strain).norm(),
        first_d.strain.norm(),
    ));
    let elastic = |run: &Run<M>| !run.sliding[0].iter().chain(&run.open[0]).any(|&f| f);
    let (mut sliding, mut open, mut cells_sliding, mut cells_open) =
        (0.0_f64, 0.0_f64, 0.0_f64, 0.0_f64);
    for k in 0..d.records.len() {
        let fd = weights.fractions(&d.sliding[k], &d.open[k]);
        let fm = own.fractions(&m.sliding[k], &m.open[k]);
        sliding = sliding.max((fm[0] - fd[0]).abs());
        open = open.max((fm[1] - fd[1]).abs());
        cells_sliding = cells_sliding.max(cells.distance(
            &weights.tangential,
            &d.sliding[k],
            &own.tangential,
            &m.sliding[k],
        ));
        cells_open =
            cells_open.max(cells.distance(&weights.normal, &d.open[k], &own.normal, &m.open[k]));
    }
    let last = m.records.len() - 1;
    Ok(Measures {
        first_step,
        first_step_elastic: elastic(d) && elastic(&m),
        first_step_tolerance: Some(first_step_tolerance(condition)),
        stress: relative_history(&m.records, &d.records, |r| &r.stress),
        strain: relative_history(&m.records, &d.records, |r| &r.strain),
        sliding,
        open,
        cells_sliding,
        cells_open,
        final_fractions: own.fractions(&m.sliding[last], &m.open[last]),
        kuhn_tucker: m.kuhn_tucker.expect("a path has at least one step"),
    })
}
