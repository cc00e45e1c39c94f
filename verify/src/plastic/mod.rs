//! The plastic response of calibrated anisotropic microplane models against
//! the discrete network they were calibrated from, measured (issue 11, point 4).
//!
//! For a network ([`Assembly`], every contact with its $k_N$, $k_T$), a friction
//! angle and a flow rule, [`compare`] drives along each load path
//!
//! - **the discrete model** with every contact ([`Model::from_network`],
//!   eqs. 48–57: $a_c = \lVert\mathbf l^c\rVert$, $b_c = \lVert\mathbf l^c\rVert/V$,
//!   the contact's own stiffnesses), and
//! - **the calibrated microplane model** ([`Model::microplane_directional`],
//!   eqs. 59–67 with $C_N(\mathbf n_d)$, $C_T(\mathbf n_d)$) for each
//!   [`Calibration`] on each rule: the deviatoric expansion of order
//!   $K = 2, 4, 6$ ([`calibration::from_expansion`]) and the Voronoi binning
//!   ([`calibration::from_bins`]).
//!
//! **One law for both.** Both models obey Coulomb friction with $Y = 0$, $H = 0$
//! and the same $\varphi$ and flow rule: the yield function of every direction is
//! $\Phi = \lVert\mathbf s_T\rVert + \tan\varphi\,s_N$ ([`Law`], eqs. 50, 61), positively
//! homogeneous of degree one in $(s_N, \mathbf s_T)$, and its return map commutes with
//! a common positive scaling of the tractions and stiffnesses. So it does not matter
//! that a contact's $s$ is a force ($k\,\lVert\mathbf l\rVert\,\boldsymbol\varepsilon$-projections)
//! and a microplane's a stress ($C\,\boldsymbol\varepsilon$-projections): the contact
//! law and the microplane law are the same law under Table 2 (with $Y > 0$ or $H \ne 0$
//! they would not be, $Y$ and $H$ carrying units). The law's own stiffnesses are
//! not used by either model (each direction has its own).
//!
//! **Virgin start.** Both models start from the virgin state ([`Model::initial_state`]:
//! no plastic strain, no opening, no initial contact forces); the network's
//! recorded forces, if any, are not used.
//!
//! # The measures (one [`Measures`] per calibration, rule and path)
//! With $(\boldsymbol\varepsilon_k, \boldsymbol\sigma_k)$ the converged strain and stress
//! of step $k$ (Mandel vectors, Euclidean norm), "d" the discrete model, "m" the
//! microplane model:
//!
//! - **stress history** $\max_k\lVert\boldsymbol\sigma^m_k - \boldsymbol\sigma^d_k\rVert / \max_k\lVert\boldsymbol\sigma^d_k\rVert$,
//!   and the same for the strain (under stress control the stress difference is
//!   only the Newton tolerance; the strain carries the response);
//! - **first step** $\max(\lVert\Delta\boldsymbol\sigma_1\rVert/\lVert\boldsymbol\sigma^d_1\rVert,
//!   \lVert\Delta\boldsymbol\varepsilon_1\rVert/\lVert\boldsymbol\varepsilon^d_1\rVert)$, with whether
//!   every direction of both models stayed elastic in it. See [`first_step_tolerance`]
//!   for what the identity guarantees there.
//! - **sliding and opening, stiffness weighted**: a direction's tangential weight is
//!   $w_T = \lVert\mathbf l^c\rVert^2k_T^c/V$ for a contact and $w_T = D\,w_d\,C_T(\mathbf n_d)$
//!   for a microplane, its normal weight the same with $k_N$, $C_N$ (the two models'
//!   contributions to eq. 16 and to eq. 47; the binning's cell sums are exactly these).
//!   The sliding fraction of a step is $\sum_{\text{sliding}}w_T/\sum w_T$ (the share of
//!   tangential stiffness that slides in the step), the open fraction
//!   $\sum_{\text{open}}w_N/\sum w_N$ (normal stiffness lost to opening, $g > 0$);
//!   measured: $\max_k|f^m_k - f^d_k|$.
//! - **per direction**: each contact's two ends $\pm\mathbf n^c$ go, with half its weights,
//!   to the nearest rule point (its spherical Voronoi cell, ties to the lower index:
//!   the policy of [`mohr_core::network::binning`]); cell $d$ collects the discrete
//!   sliding weight $S^d_d = \sum_{\text{ends in }d,\ \text{sliding}}\tfrac12w_T^c$ and
//!   the model has $S^m_d = w_T^d$ if direction $d$ slides, else 0. The measure is the
//!   $L^1$ distance of the two distributions over the cells relative to the total,
//!   $\max_k\sum_d|S^m_d - S^d_d| / \sum_cw_T^c \in [0, 2]$; the same for opening with $w_N$.
//! - **Kuhn–Tucker** (eqs. 53, 64) of both models after every step
//!   ([`Model::kuhn_tucker`]), $\Phi$ in units of the traction scale
//!   $\max_c(a_ck_N^c)\,\lVert\boldsymbol\varepsilon\rVert$.
//!
//! **Where the identity shows.** With $Y = 0$ no direction has an elastic range in
//! tension: on the compression and shear paths some directions open or slide in the
//! very first step, and the first step is not elastic (the table says so). The
//! triaxial (biaxial in $D = 2$) path starts with an isotropic stress step, under which
//! a moderately anisotropic network stays closed and stuck: there the exact
//! calibrations (order $K \ge 4$ on a rule of certified degree $\ge K + 4$) give the
//! network's first step to rounding, [`first_step_tolerance`]; the others show their
//! elastic error (order 2: the missing $\operatorname{dev}\mathbf F^{(4)}$; order 6 on a rule of
//! degree below 10; the binning: contacts moved to their cell's direction).
//!
//! A calibration that cannot be built (a negative truncated expansion, refused by
//! [`calibration::from_expansion`]; a rule with a non-positive weight) or a path the
//! calibrated model cannot be driven along gives a row with the reason instead of
//! figures. These are measurements, not claims: nothing here asserts a trend
//! with the order or the rule's degree.

mod cells;
mod markdown;
mod measure;
mod network;
pub mod paths;

pub use markdown::{FRICTION_DEGREES, plastic_convergence_markdown, render};
pub use network::anisotropic_network;

use crate::evidence::kuhn_tucker::KuhnTuckerResiduals;
use cells::Cells;
use measure::{Weights, condition_number, measure, run};
use mohr_core::driver::{DriveError, LoadPath};
use mohr_core::granular::Assembly;
use mohr_core::network::{Network, NetworkError};
use mohr_core::plasticity::{Flow, GeometryError, Law, LawError, Model};
use mohr_core::{Dim, MandelDim};
use mohr_quadrature::Rule;
use thiserror::Error;

pub use mohr_core::network::Calibration;

/// Why a comparison could not be made at all (a calibrated model that cannot be
/// built or driven is a row of the table instead, [`Row::outcome`]).
#[derive(Debug, Clone, PartialEq, Error)]
pub enum PlasticError {
    /// The friction angle makes no Coulomb law.
    #[error("the friction law: {0}")]
    Law(#[from] LawError),
    /// The network has no contact distribution (e.g. a contact without stiffnesses).
    #[error("the network: {0}")]
    Network(#[from] NetworkError),
    /// The network makes no discrete model.
    #[error("the discrete model: {0}")]
    Geometry(#[from] GeometryError),
    /// A path without steps: nothing to compare.
    #[error("the path `{0}` has no steps; give it at least one")]
    EmptyPath(String),
    /// The discrete model could not be driven along a path.
    #[error("the discrete model on the path `{path}`: {source}")]
    Drive {
        /// The path's name.
        path: String,
        /// Why.
        source: DriveError,
    },
}

/// The figures of one calibrated model against the discrete one on one path
/// (defined in the [module docs](self)).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Measures {
    /// First step: the larger of the relative stress and strain differences.
    pub first_step: f64,
    /// Whether every direction of both models stayed elastic (and closed) in the first step.
    pub first_step_elastic: bool,
    /// The bound the identity gives the first step when it is elastic and the
    /// calibration exact on the rule ([`first_step_tolerance`]); `None` otherwise.
    pub first_step_tolerance: Option<f64>,
    /// $\max_k\lVert\Delta\boldsymbol\sigma_k\rVert / \max_k\lVert\boldsymbol\sigma^d_k\rVert$.
    pub stress: f64,
    /// $\max_k\lVert\Delta\boldsymbol\varepsilon_k\rVert / \max_k\lVert\boldsymbol\varepsilon^d_k\rVert$.
    pub strain: f64,
    /// $\max_k$ of the difference of the stiffness-weighted sliding fractions.
    pub sliding: f64,
    /// $\max_k$ of the difference of the stiffness-weighted open fractions.
    pub open: f64,
    /// $\max_k$ of the per-cell $L^1$ distance of the sliding weights.
    pub cells_sliding: f64,
    /// $\max_k$ of the per-cell $L^1$ distance of the open weights.
    pub cells_open: f64,
    /// The model's final sliding and open fractions (stiffness weighted).
    pub final_fractions: [f64; 2],
    /// The model's worst Kuhn–Tucker residuals over the path.
    pub kuhn_tucker: KuhnTuckerResiduals,
}

/// One calibration on one rule along one path.
#[derive(Debug, Clone, PartialEq)]
pub struct Row {
    /// The calibration.
    pub calibration: Calibration,
    /// The rule's name.
    pub rule: String,
    /// The rule's certified degree (`None` for a random rule).
    pub degree: Option<u32>,
    /// The rule's number of points.
    pub points: usize,
    /// The figures, or why the model could not be built or driven.
    pub outcome: Result<Measures, String>,
}

/// The discrete model along one path, and every calibrated model against it.
#[derive(Debug, Clone, PartialEq)]
pub struct PathComparison {
    /// The path's name.
    pub path: String,
    /// Its number of steps.
    pub steps: usize,
    /// The discrete model's final sliding and open fractions (stiffness weighted).
    pub final_fractions: [f64; 2],
    /// The discrete model's worst Kuhn–Tucker residuals over the path.
    pub kuhn_tucker: KuhnTuckerResiduals,
    /// One row per rule and calibration, rules outermost.
    pub rows: Vec<Row>,
}

/// The comparison of [`compare`]: the network and, per path, the rows.
#[derive(Debug, Clone, PartialEq)]
pub struct PlasticConvergence {
    /// The dimension $D$.
    pub dim: usize,
    /// The network's number of contacts.
    pub contacts: usize,
    /// The friction angle, in degrees.
    pub friction_degrees: f64,
    /// The flow rule.
    pub flow: Flow,
    /// The condition number $\kappa$ of the network's Voigt tensor (eq. 16).
    pub condition: f64,
    /// One entry per path.
    pub paths: Vec<PathComparison>,
}

/// The bound on the first step's relative difference that the identity gives
/// when the calibration is exact on the rule and the step is elastic in both
/// models: $2\kappa\,\tau$ with $\tau = 10^{-12}$ the identity's tolerance
/// ($\lVert\mathcal C_{mp} - \mathcal C\rVert \le \tau\lVert\mathcal C\rVert$, rounding of
/// sums of O(1) terms; the network tests' tolerance) and $\kappa$ the condition number
/// of the network's Voigt tensor $\mathcal C$.
///
/// Derivation: an elastic step solves the linear mixed problem $\boldsymbol\sigma_t =
/// \mathcal C_{ts}\boldsymbol\varepsilon_s + \mathcal C_{tt}\boldsymbol\varepsilon_t$ for the
/// free strains $\boldsymbol\varepsilon_t$ ($s$: strain-controlled, $t$: stress-controlled
/// components), then $\boldsymbol\sigma_s$. A perturbation $\delta$ of $\mathcal C$ moves the
/// solution by at most $\kappa(\mathcal C_{tt})\lVert\delta\rVert/\lVert\mathcal C_{tt}\rVert$
/// relative (the perturbation bound of a linear system, to first order) and the stress by
/// $\lVert\delta\rVert/\lVert\mathcal C\rVert$ more; $\kappa(\mathcal C_{tt}) \le \kappa(\mathcal C)$ and
/// $\lVert\mathcal C_{tt}\rVert \ge \lambda_{\min}$ by interlacing ($\mathcal C$ symmetric positive
/// definite). Newton solves a linear step in one iteration, to rounding
/// ($\sim\kappa\epsilon$, far below $\kappa\tau$).
pub fn first_step_tolerance(condition: f64) -> f64 {
    2.0 * condition * 1e-12
}

/// Runs the comparison of the [module docs](self) on `assembly` along every
/// path of `paths`, for every calibration of `calibrations` on every rule of
/// `rules` (rules outermost), with Coulomb friction of angle
/// `friction_degrees` and flow rule `flow` for both models.
///
/// # Errors
/// [`PlasticError`] when the law, the network or the discrete model cannot be
/// made, a path has no steps, or the discrete model cannot be driven along a path.
pub fn compare<const D: usize, const M: usize>(
    assembly: &Assembly<D>,
    friction_degrees: f64,
    flow: Flow,
    paths: &[LoadPath],
    rules: &[Rule<D>],
    calibrations: &[Calibration],
) -> Result<PlasticConvergence, PlasticError>
where
    Dim<D>: MandelDim<M>,
{
    // The stiffnesses are placeholders: every direction of both models has its own.
    let law = Law::coulomb(1.0, 1.0, friction_degrees, flow)?;
    let network = Network::new(assembly)?;
    let discrete = Model::<D, M>::from_network(assembly, law)?;
    let voigt = discrete.elastic_tangent();
    let condition = condition_number(voigt);
    let v = assembly.volume();
    let contacts = assembly.contacts();
    let weights = Weights {
        normal: (0..contacts.len())
            .map(|c| discrete.law_of(c).k_n() * contacts[c].length().powi(2) / v)
            .collect(),
        tangential: (0..contacts.len())
            .map(|c| discrete.law_of(c).k_t() * contacts[c].length().powi(2) / v)
            .collect(),
    };
    let traction = (0..contacts.len())
        .map(|c| discrete.law_of(c).k_n() * contacts[c].length())
        .fold(0.0, f64::max);
    let cells: Vec<Cells> = rules.iter().map(|r| Cells::new(assembly, r)).collect();
    let mut out = Vec::with_capacity(paths.len());
    for path in paths {
        let d = run(&discrete, path, traction).map_err(|source| PlasticError::Drive {
            path: path.name.clone(),
            source,
        })?;
        let Some(last) = d.records.len().checked_sub(1) else {
            return Err(PlasticError::EmptyPath(path.name.clone()));
        };
        let mut rows = Vec::new();
        for (rule, cells) in rules.iter().zip(&cells) {
            for &calibration in calibrations {
                let outcome = calibration
                    .moduli(&network, &network.fabric(), rule)
                    .map_err(|e| e.to_string())
                    .and_then(|moduli| {
                        measure(&d, &weights, cells, &moduli, law, path, condition).map(|mut m| {
                            if !(calibration.is_exact_on(rule.meta().degree)
                                && m.first_step_elastic)
                            {
                                m.first_step_tolerance = None;
                            }
                            m
                        })
                    });
                rows.push(Row {
                    calibration,
                    rule: rule.meta().name.clone(),
                    degree: rule.meta().degree,
                    points: rule.len(),
                    outcome,
                });
            }
        }
        out.push(PathComparison {
            path: path.name.clone(),
            steps: d.records.len(),
            final_fractions: weights.fractions(&d.sliding[last], &d.open[last]),
            kuhn_tucker: d.kuhn_tucker.expect("a path has at least one step"),
            rows,
        });
    }
    Ok(PlasticConvergence {
        dim: D,
        contacts: contacts.len(),
        friction_degrees,
        flow,
        condition,
        paths: out,
    })
}
