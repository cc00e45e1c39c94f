//! Subsection: the exact equivalence of the calibrated model with the network
//! (eq. 16), per fixture, rule and order, with the degree the identity needs.

use super::{Packing, Part};
use crate::report::ReportError;
use mohr_core::dem::DemAssembly;
use mohr_core::granular::Assembly;
use mohr_core::network::{
    Calibration, Network, NetworkError, Order, model_voigt, relative_difference, required_degree,
};
use mohr_core::{Dim, MandelDim};
use mohr_quadrature::{Rule, registry};
use std::fmt::Write as _;

/// The bound of the identity where the rule's degree suffices: a sum of
/// $\sim 10^3$ rule points of products of order one, relative rounding
/// $\sim 10^{-16}$ each, stays far below it.
pub const EXACT: f64 = 1e-12;

/// The circle rules of the table, by increasing size.
const CIRCLE_RULES: &[&str] = &[
    "circle:4",
    "circle:6",
    "circle:8",
    "circle:10",
    "circle:12",
    "circle:16",
    "montecarlo:1000:seed=7",
];
/// The sphere rules of the table.
const SPHERE_RULES: &[&str] = &[
    "lebedev:5",
    "lebedev:7",
    "lebedev:9",
    "lebedev:11",
    "lebedev:17",
    "icosahedral:61",
    "montecarlo:1000:seed=7",
];

/// One cell of the table.
#[derive(Debug, Clone, PartialEq)]
pub struct Row {
    /// The fixture.
    pub fixture: &'static str,
    /// The rule's name.
    pub rule: String,
    /// Its certified degree (`None` for a random rule).
    pub degree: Option<u32>,
    /// The calibration.
    pub calibration: Calibration,
    /// $\lVert\mathcal C_{mp} - \mathcal C\rVert/\lVert\mathcal C\rVert$ (Mandel, Frobenius), or the
    /// calibration's refusal.
    pub relative: Result<f64, NetworkError>,
}

impl Row {
    /// Whether the identity must hold: an expansion of order $K \ge 4$ on a
    /// rule of degree $\ge K + 4$ ([`required_degree`]).
    pub fn exact(&self) -> bool {
        self.calibration.is_exact_on(self.degree)
    }
}

fn fail(e: impl ToString) -> ReportError {
    ReportError::section("anisotropic", e)
}

fn rows_of<const D: usize, const M: usize>(
    fixture: &'static str,
    a: &Assembly<D>,
    rules: &[Rule<D>],
) -> Result<Vec<Row>, ReportError>
where
    Dim<D>: MandelDim<M>,
{
    let network = Network::new(a).map_err(fail)?;
    let fabric = network.fabric();
    let voigt = a
        .voigt_tensor::<M>()
        .ok_or_else(|| fail(format!("{fixture}: a contact without stiffness")))?;
    let relative = |moduli: Result<_, NetworkError>| {
        moduli.map(|m: Vec<_>| relative_difference(&model_voigt::<D, M>(&m), &voigt))
    };
    let mut rows = Vec::new();
    for rule in rules {
        for calibration in Calibration::ALL {
            let moduli = calibration.moduli(&network, &fabric, rule);
            rows.push(Row {
                fixture,
                rule: rule.meta().name.clone(),
                degree: rule.meta().degree,
                calibration,
                relative: relative(moduli),
            });
        }
    }
    Ok(rows)
}

/// The rows of `packings`: each fixture, each rule of its dimension, each calibration.
///
/// # Errors
/// [`ReportError::Section`] for an unknown rule or a contact without stiffness.
pub fn rows(packings: &[Packing]) -> Result<Vec<Row>, ReportError> {
    let circles = CIRCLE_RULES
        .iter()
        .map(|n| registry::circle(n).map(|r| r.into_owned()).map_err(fail))
        .collect::<Result<Vec<_>, _>>()?;
    let spheres = SPHERE_RULES
        .iter()
        .map(|n| registry::sphere(n).map(|r| r.into_owned()).map_err(fail))
        .collect::<Result<Vec<_>, _>>()?;
    let mut rows = Vec::new();
    for p in packings {
        rows.extend(match &p.data.assembly {
            DemAssembly::Two(a) => rows_of::<2, 3>(p.stem, a, &circles)?,
            DemAssembly::Three(a) => rows_of::<3, 6>(p.stem, a, &spheres)?,
        });
    }
    Ok(rows)
}

fn cell(row: &Row) -> String {
    match &row.relative {
        Ok(x) if row.exact() => format!("**{x:.1e}**"),
        Ok(x) => format!("{x:.1e}"),
        Err(NetworkError::NegativeExpansion { .. }) => "refused: f < 0".into(),
        Err(e) => format!("refused: {e}"),
    }
}

pub(super) fn add(packings: &[Packing], part: &mut Part) -> Result<(), ReportError> {
    let rows = rows(packings)?;
    part.subsection("The calibrated model against eq. 16");
    let _ = write!(
        part.body,
        "The relative difference $\\lVert\\mathcal C_{{mp}} - \\mathcal C\\rVert/\\lVert\\mathcal C\\rVert$ \
         (Mandel form) between the Voigt tensor of the calibrated microplane model, \
         $\\mathcal C_{{mp}} = D\\sum_d w_d[C_N(\\mathbf n_d)\\mathbf N_d\\otimes\\mathbf N_d + C_T(\\mathbf n_d)\\mathbf T_d^T\\cdot\\mathbf T_d]$ \
         (eq. 47 with direction-dependent moduli), and the network's, eq. 16 summed over \
         every contact. Calibrations: the deviatoric expansion of order $K$ of the \
         $\\lVert\\mathbf l\\rVert^2k_N/V$- and $\\lVert\\mathbf l\\rVert^2k_T/V$-weighted distributions \
         at the rule's points, $C = f/D$; and the Voronoi binning, $C(\\mathbf n_d) = W_d/(D w_d)$. \
         The identity $\\mathcal C_{{mp}} = \\mathcal C$ is exact for $K \\ge 4$ on a rule of degree \
         $\\ge K + 4$ (`network::required_degree`; {} for $K = 4$, {} for $K = 6$): those cells \
         are in **bold**, each below {EXACT:e}. Below that degree, for $K = 2$ (which keeps \
         only $\\operatorname{{dev}}\\mathbf F^{{(2)}}$) and for the binning (every contact moved to \
         its cell's direction) the difference is the calibration's error. A negative truncated \
         expansion is refused, never clipped.\n\n\
         | packing | rule | degree | K = 2 | K = 4 | K = 6 | binning |\n\
         |---|---|---|---|---|---|---|\n",
        required_degree(Order::Four),
        required_degree(Order::Six)
    );
    for chunk in rows.chunks(Order::ALL.len() + 1) {
        let Some(first) = chunk.first() else {
            continue;
        };
        let degree = first.degree.map_or("random".into(), |d| d.to_string());
        let cells: Vec<String> = chunk.iter().map(cell).collect();
        let _ = writeln!(
            part.body,
            "| `{}` | `{}` | {degree} | {} |",
            first.fixture,
            first.rule,
            cells.join(" | ")
        );
    }
    Ok(())
}
