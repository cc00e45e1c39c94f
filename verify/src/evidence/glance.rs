//! Every check on the standard [`cases`](super::cases), as the report's
//! section "Verification at a glance" prints them and the tests assert them.

use super::cases::{
    DRIVER_RULE, FRICTION, RULE, TABLE2_RULE, assembly2, branches, compressed_path, driver_model,
    microplane, mixed_path, moduli, path, path2, run,
};
use super::kuhn_tucker::{KuhnTuckerResiduals, kuhn_tucker_path};
use super::newton::{PlasticStep, newton_evidence};
use super::table2::{Table2Agreement, table2_agreement, table2_models};
use super::tangent::{
    Symmetry, ZeroStepLimit, fd_tangent_error, tangent_symmetry, zero_step_limit,
};
use super::{EvidenceError, Measurement};
use mohr_core::driver::standard;
use mohr_core::granular::continuum::Packing;
use mohr_core::plasticity::Flow;

/// A result on a named case.
#[derive(Debug, Clone, PartialEq)]
pub struct Labelled<T> {
    /// The model and path, in words.
    pub case: String,
    /// The flow rule of the case's model.
    pub flow: Flow,
    /// The result.
    pub value: T,
}

/// The finite-difference check of one case.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FdCase {
    /// The error of the algorithmic tangent ([`fd_tangent_error`]).
    pub error: Measurement,
    /// Elastic, sliding and open directions after the step.
    pub branches: [usize; 3],
}

fn flow_name(flow: Flow) -> &'static str {
    match flow {
        Flow::Associated => "associated",
        Flow::NonAssociated => "non-associated",
    }
}

const FLOWS: [Flow; 2] = [Flow::Associated, Flow::NonAssociated];

/// The algorithmic tangent against central differences at the last step of
/// [`mixed_path`] on microplanes ([`RULE`]) with $(Y, H)$ = (0, 0), (5, 2000),
/// (5, −1500) under both flow rules, and at the last step of [`path2`] on the
/// 2-D assembly of 16 contacts.
///
/// # Errors
/// [`EvidenceError`] if a model cannot be built.
pub fn fd_cases() -> Result<Vec<Labelled<FdCase>>, EvidenceError> {
    let mut out = Vec::new();
    for flow in FLOWS {
        for (y, h) in [(0.0, 0.0), (5.0, 2000.0), (5.0, -1500.0)] {
            let m = microplane(flow, y, h)?;
            let p = mixed_path();
            let (from, to) = run(&m, &p);
            out.push(Labelled {
                flow,
                case: format!("{RULE} microplanes, {}, Y = {y}, H = {h}", flow_name(flow)),
                value: FdCase {
                    error: fd_tangent_error(&m, &from, &p[3]),
                    branches: branches(&to),
                },
            });
        }
    }
    for flow in FLOWS {
        let m = assembly2(flow, 16)?;
        let p = path2();
        let (from, to) = run(&m, &p);
        out.push(Labelled {
            flow,
            case: format!(
                "2-D assembly of 16 contacts (k_N = 2e5, k_T = 6e4), {}",
                flow_name(flow)
            ),
            value: FdCase {
                error: fd_tangent_error(&m, &from, &p[3]),
                branches: branches(&to),
            },
        });
    }
    Ok(out)
}

/// The symmetry of the tangents at the last step of [`mixed_path`] on
/// microplanes ($Y = H = 0$) and of [`path2`] on the 2-D assembly, both flow rules.
///
/// # Errors
/// [`EvidenceError`] if a model cannot be built or nothing slides.
pub fn symmetry_cases() -> Result<Vec<Labelled<Symmetry>>, EvidenceError> {
    let mut out = Vec::new();
    for flow in FLOWS {
        let m = microplane(flow, 0.0, 0.0)?;
        let p = mixed_path();
        let (from, _) = run(&m, &p);
        out.push(Labelled {
            flow,
            case: format!("{RULE} microplanes, {}, Y = 0", flow_name(flow)),
            value: tangent_symmetry(&m, &from, &p[3])?,
        });
    }
    for flow in FLOWS {
        let m = assembly2(flow, 16)?;
        let p = path2();
        let (from, _) = run(&m, &p);
        out.push(Labelled {
            flow,
            case: format!(
                "2-D assembly of 16 contacts (k_N = 2e5, k_T = 6e4), {}",
                flow_name(flow)
            ),
            value: tangent_symmetry(&m, &from, &p[3])?,
        });
    }
    Ok(out)
}

/// The zero-step limit on microplanes with $Y = 1$ under both flow rules:
/// with $H = 0$ at the end of [`mixed_path`] (sliding and open directions),
/// with $H$ = 2000 and −1500 at the end of [`compressed_path`] (sliding,
/// nothing open).
///
/// # Errors
/// [`EvidenceError`] if a model cannot be built or a case does not fit the check.
pub fn zero_step_cases() -> Result<Vec<Labelled<ZeroStepLimit>>, EvidenceError> {
    let mut out = Vec::new();
    for flow in FLOWS {
        for h in [0.0, 2000.0, -1500.0] {
            let p = if h == 0.0 {
                mixed_path()
            } else {
                compressed_path()
            };
            let m = microplane(flow, 1.0, h)?;
            let (_, at) = run(&m, &p);
            let which = if h == 0.0 { "mixed" } else { "compressed" };
            out.push(Labelled {
                flow,
                case: format!(
                    "{RULE} microplanes, {}, Y = 1, H = {h}, {which} path",
                    flow_name(flow)
                ),
                value: zero_step_limit(&m, &at, &p[3], &(p[3] - p[2]))?,
            });
        }
    }
    Ok(out)
}

/// Newton on plane-strain uniaxial compression to $\varepsilon_{11} = -2\cdot10^{-3}$
/// in 10 steps, microplanes on [`DRIVER_RULE`] with $Y = 0$, both flow rules.
///
/// # Errors
/// [`EvidenceError`] if the path cannot be driven or shows no order.
pub fn newton_cases() -> Result<Vec<Labelled<Vec<PlasticStep>>>, EvidenceError> {
    let path = standard::plane_strain_uniaxial_compression(-2e-3, 10, 0);
    FLOWS
        .into_iter()
        .map(|flow| {
            Ok(Labelled {
                flow,
                case: format!(
                    "{DRIVER_RULE} microplanes, {}, Y = 0, plane-strain compression",
                    flow_name(flow)
                ),
                value: newton_evidence(&driver_model(flow, 0.0)?, &path)?,
            })
        })
        .collect()
}

/// Table 2 on [`TABLE2_RULE`] at $\nu = 0.15$, $N = 5000$, $r = 0.37$,
/// $V = 12.5$, along [`mixed_path`] followed by a path of tension and
/// shear, both flow rules.
///
/// # Errors
/// [`EvidenceError`] if a model cannot be built.
pub fn table2_cases() -> Result<Vec<Labelled<Table2Agreement>>, EvidenceError> {
    let rule = mohr_quadrature::sphere(TABLE2_RULE)?;
    let dirs = rule.directions()?;
    let c = moduli(0.15)?;
    let packing = Packing {
        contacts: 5000.0,
        radius: 0.37,
        volume: 12.5,
    };
    let steps: Vec<_> = mixed_path()
        .into_iter()
        .chain(path(
            0.8,
            [0.3, -0.2, 0.5, -0.4, 0.2, 0.1],
            [0.5, -0.6, 0.1, 0.2, -0.4, 0.3],
            3,
        ))
        .collect();
    FLOWS
        .into_iter()
        .map(|flow| {
            let (micro, asm) = table2_models::<3, 6>(dirs, &c, FRICTION, flow, &packing)?;
            Ok(Labelled {
                flow,
                case: format!(
                    "{TABLE2_RULE}, ν = 0.15, N = 5000, r = 0.37, V = 12.5, {}, 8 steps",
                    flow_name(flow)
                ),
                value: table2_agreement(&micro, &asm, 2.0 * packing.radius, &steps),
            })
        })
        .collect()
}

/// Kuhn–Tucker after every step of [`mixed_path`] and of
/// [`compressed_path`] on microplanes with $Y = 2$, the worst over
/// $H$ = 0, 3000, −2000, both flow rules.
///
/// # Errors
/// [`EvidenceError`] if a model cannot be built.
pub fn kuhn_tucker_cases() -> Result<Vec<Labelled<KuhnTuckerResiduals>>, EvidenceError> {
    let mut out = Vec::new();
    for flow in FLOWS {
        let mut worst: Option<KuhnTuckerResiduals> = None;
        for h in [0.0, 3000.0, -2000.0] {
            let m = microplane(flow, 2.0, h)?;
            for p in [mixed_path(), compressed_path()] {
                if let Some(r) = kuhn_tucker_path(&m, &p) {
                    worst = Some(worst.map_or(r, |w| w.worst(r)));
                }
            }
        }
        if let Some(value) = worst {
            out.push(Labelled {
                flow,
                case: format!(
                    "{RULE} microplanes, {}, Y = 2, H ∈ {{0, 3000, -2000}}",
                    flow_name(flow)
                ),
                value,
            });
        }
    }
    Ok(out)
}
