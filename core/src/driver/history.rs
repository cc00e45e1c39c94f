//! The record of a driven path: per step strain, stress, Newton iterations
//! and the fractions of sliding and open directions; at the end, the
//! per-direction multiplier $\gamma$ and opening.

use crate::tensor::mandel::{Dim, MandelDim, MandelVector, component_names, from_mandel};
use serde::Serialize;
use std::fmt::Write;

/// One converged step.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Record<const M: usize> {
    /// Step number (1-based, over all segments).
    pub step: usize,
    /// Segment number (1-based).
    pub segment: usize,
    /// Strain, Mandel components.
    #[serde(serialize_with = "as_slice")]
    pub strain: MandelVector<M>,
    /// Stress, Mandel components.
    #[serde(serialize_with = "as_slice")]
    pub stress: MandelVector<M>,
    /// Newton iterations, summed over sub-steps.
    pub iterations: usize,
    /// Sub-steps the step was cut into (1: not cut).
    pub substeps: usize,
    /// Residual norms of the last sub-step's iterations, in units of the
    /// stress scale (the first is that of the initial guess).
    pub residuals: Vec<f64>,
    /// Fraction of directions sliding in the step.
    pub sliding: f64,
    /// Fraction of directions open after the step (both fractions as
    /// [`State::fractions`](crate::plasticity::State::fractions) counts them).
    pub open: f64,
}

fn as_slice<const M: usize, S: serde::Serializer>(
    v: &MandelVector<M>,
    s: S,
) -> Result<S::Ok, S::Error> {
    s.collect_seq(v.iter())
}

fn rows<const D: usize, S: serde::Serializer>(v: &[[f64; D]], s: S) -> Result<S::Ok, S::Error> {
    s.collect_seq(v.iter().map(|n| n.as_slice()))
}

/// The history of a driven path.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct History<const D: usize, const M: usize> {
    /// The path's name.
    pub name: String,
    /// One record per step.
    pub records: Vec<Record<M>>,
    /// The model's directions.
    #[serde(serialize_with = "rows")]
    pub directions: Vec<[f64; D]>,
    /// Final accumulated multiplier $\gamma$ per direction.
    pub gamma: Vec<f64>,
    /// Final opening $g$ per direction.
    pub opening: Vec<f64>,
}

impl<const D: usize, const M: usize> History<D, M>
where
    Dim<D>: MandelDim<M>,
{
    /// The step history as CSV: `step,segment,eps11,…,sig11,…,iterations,substeps,residual,sliding,open`,
    /// strains and stresses as tensor components (not Mandel-scaled).
    pub fn to_csv(&self) -> String {
        let names = component_names::<D, M>();
        let mut out = String::from("step,segment");
        for prefix in ["eps", "sig"] {
            for n in &names {
                let _ = write!(out, ",{prefix}{n}");
            }
        }
        out.push_str(",iterations,substeps,residual,sliding,open\n");
        for r in &self.records {
            let _ = write!(out, "{},{}", r.step, r.segment);
            for v in [&r.strain, &r.stress] {
                for (a, x) in v.iter().enumerate() {
                    let _ = write!(out, ",{:e}", from_mandel::<D, M>(a, *x));
                }
            }
            let residual = r.residuals.last().copied().unwrap_or(0.0);
            let _ = writeln!(
                out,
                ",{},{},{:e},{},{}",
                r.iterations, r.substeps, residual, r.sliding, r.open
            );
        }
        out
    }

    /// The final per-direction state as CSV: `n1,…,gamma,opening`.
    pub fn directions_csv(&self) -> String {
        let mut out = String::new();
        for i in 1..=D {
            let _ = write!(out, "n{i},");
        }
        out.push_str("gamma,opening\n");
        for ((n, g), o) in self.directions.iter().zip(&self.gamma).zip(&self.opening) {
            for x in n {
                let _ = write!(out, "{x:e},");
            }
            let _ = writeln!(out, "{g:e},{o:e}");
        }
        out
    }
}
