//! The stress scale a step must meet besides the current state's ([`stress_scale`]):
//! fixed by the material and the path.

use super::path::{LoadPath, PathError, Resolved};
use crate::plasticity::Model;
use crate::tensor::mandel::{Dim, MandelDim};
use nalgebra::DMatrix;

#[cfg(doc)]
use super::{Options, drive};

/// The stress scale $S$ of [`Options::tolerance`] for `path` on `model`: the
/// largest prescribed stress and the smallest eigenvalue of the elastic
/// tangent times the largest prescribed strain (Mandel components, over all
/// segments). It depends on the material and the path, never on the
/// solution: on `Ok` of [`drive`] every stress-controlled component is met
/// to `tolerance` × $S$.
///
/// # Errors
/// [`PathError`] for an invalid path.
pub fn stress_scale<const D: usize, const M: usize>(
    model: &Model<D, M>,
    path: &LoadPath,
) -> Result<f64, PathError>
where
    Dim<D>: MandelDim<M>,
{
    Ok(path_scale(&path.resolve::<D, M>()?, least_stiffness(model)))
}

/// [`stress_scale`] of resolved `segments`, `stiffness` being the smallest
/// eigenvalue of the elastic tangent.
pub(super) fn path_scale<const M: usize>(segments: &[Resolved<M>], stiffness: f64) -> f64 {
    let (mut stress, mut strain) = (0.0f64, 0.0f64);
    for seg in segments {
        for a in 0..M {
            let v = seg.target[a].abs();
            if seg.stress_controlled[a] {
                stress = stress.max(v);
            } else {
                strain = strain.max(v);
            }
        }
    }
    stress.max(stiffness.max(0.0) * strain)
}

/// The smallest eigenvalue of the model's elastic tangent: the least stress
/// per unit strain the material point answers with.
pub(super) fn least_stiffness<const D: usize, const M: usize>(model: &Model<D, M>) -> f64
where
    Dim<D>: MandelDim<M>,
{
    DMatrix::from_column_slice(M, M, model.elastic_tangent().as_slice())
        .symmetric_eigenvalues()
        .min()
}
