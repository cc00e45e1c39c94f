//! The record of a driven path: per step strain, stress, Newton iterations
//! and the fractions of sliding and open directions; at the end, the
//! per-direction multiplier $\gamma$ and opening.

use crate::plasticity::{Model, State};
use crate::tensor::mandel::{
    Dim, MandelDim, MandelVector, component_names, from_mandel, to_tensor2,
};
use crate::tensor::projection::normal_tangential_parts;
use crate::tensor::tensor2::{Tensor2, Vector};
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
    /// current state's stress scale (the second scale of
    /// [`Options::tolerance`](super::Options::tolerance); the first norm is
    /// that of the initial guess).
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
    /// An empty history for `model`: no steps, virgin directions.
    /// [`drive`](super::drive) fills one; an observer of it can fill another
    /// with [`History::push`].
    pub fn empty(model: &Model<D, M>, name: &str) -> Self {
        Self {
            name: name.to_string(),
            records: Vec::new(),
            directions: model.directions().map(|n| n.into()).collect(),
            gamma: vec![0.0; model.len()],
            opening: vec![0.0; model.len()],
        }
    }

    /// Appends a converged step and makes `state`, the per-direction state it
    /// ends in, the history's final $\gamma$ and opening.
    ///
    /// # Panics
    /// If `state` has another number of directions than the history: a
    /// programming error (a state of another model), not a user input.
    pub fn push(&mut self, record: Record<M>, state: &State<D>) {
        self.records.push(record);
        self.set_final_state(state);
    }

    /// Makes `state` the history's final per-direction $\gamma$ and opening,
    /// without a record (as [`stream`](super::stream) keeps a history whose
    /// records went elsewhere).
    ///
    /// # Panics
    /// As [`History::push`].
    pub fn set_final_state(&mut self, state: &State<D>) {
        self.gamma.copy_from_slice(&state.gamma);
        self.opening.copy_from_slice(&state.opening);
    }

    /// The step history as CSV: `step,segment,eps11,…,sig11,…,iterations,substeps,residual,sliding,open`,
    /// strains and stresses as tensor components (not Mandel-scaled): the
    /// [`History::csv_header`] and one [`History::csv_row`] per record.
    pub fn to_csv(&self) -> String {
        let mut out = Self::csv_header();
        for r in &self.records {
            Self::write_csv_row(&mut out, r);
        }
        out
    }

    /// The header line of [`History::to_csv`], with its newline.
    pub fn csv_header() -> String {
        let names = component_names::<D, M>();
        let mut out = String::from("step,segment");
        for prefix in ["eps", "sig"] {
            for n in &names {
                let _ = write!(out, ",{prefix}{n}");
            }
        }
        out.push_str(",iterations,substeps,residual,sliding,open\n");
        out
    }

    /// The line of [`History::to_csv`] for `record`, with its newline: to
    /// write a history as its steps converge ([`stream`](super::stream)).
    pub fn csv_row(record: &Record<M>) -> String {
        let mut out = String::new();
        Self::write_csv_row(&mut out, record);
        out
    }

    fn write_csv_row(out: &mut String, r: &Record<M>) {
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

    /// The strain tensor after the last step (tensor components; zero for a
    /// history without steps).
    pub fn final_strain(&self) -> Tensor2<D> {
        self.records
            .last()
            .map_or_else(Tensor2::<D>::zeros, |r| to_tensor2::<D, M>(&r.strain))
    }

    /// The final strain vector $\boldsymbol\varepsilon\cdot\mathbf n$ of direction
    /// `n` split as in eq. 29: $(\varepsilon_N, \lVert\boldsymbol\varepsilon_T\rVert)$.
    pub fn strain_split(&self, n: &[f64; D]) -> (f64, f64) {
        let n = Vector::<D>::from(*n);
        let v = self.final_strain() * n;
        let (e_n, e_t) = normal_tangential_parts(&n, &v);
        (e_n, e_t.norm())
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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_strain_split_is_normal_and_tangential() {
        // ε = diag(1, −1) + 2·sym(e1⊗e2)·½: on e1, ε·n = (1, 0.5).
        let mut strain = MandelVector::<3>::zeros();
        strain[0] = 1.0;
        strain[1] = -1.0;
        strain[2] = crate::tensor::mandel::to_mandel::<2, 3>(2, 0.5);
        let history = History::<2, 3> {
            name: "one step".into(),
            records: vec![Record {
                step: 1,
                segment: 1,
                strain,
                stress: MandelVector::<3>::zeros(),
                iterations: 1,
                substeps: 1,
                residuals: Vec::new(),
                sliding: 0.0,
                open: 0.0,
            }],
            directions: Vec::new(),
            gamma: Vec::new(),
            opening: Vec::new(),
        };
        let (e_n, e_t) = history.strain_split(&[1.0, 0.0]);
        assert_eq!(e_n, 1.0);
        assert!((e_t - 0.5).abs() < 1e-15, "{e_t}");
        let (e_n, e_t) = history.strain_split(&[0.0, 1.0]);
        assert_eq!(e_n, -1.0);
        assert!((e_t - 0.5).abs() < 1e-15, "{e_t}");
    }
}
