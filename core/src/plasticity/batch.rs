//! Many material points updated in parallel (rayon): one model, one
//! committed state, one strain and one output slot per point.

use super::{Model, State};
use crate::tensor::mandel::{Dim, MandelDim, MandelMatrix, MandelVector};
use rayon::prelude::*;

impl<const D: usize, const M: usize> Model<D, M>
where
    Dim<D>: MandelDim<M>,
{
    /// [`Model::stress`] for every point `i`: from `from[i]` to `eps[i]`,
    /// new state into `to[i]`, stress into `stress[i]`, in parallel.
    ///
    /// # Panics
    /// If the slices differ in length (a programming error, not user input).
    pub fn stress_batch(
        &self,
        from: &[State<D>],
        eps: &[MandelVector<M>],
        to: &mut [State<D>],
        stress: &mut [MandelVector<M>],
    ) {
        assert!(from.len() == eps.len() && eps.len() == to.len() && to.len() == stress.len());
        (from, eps, to, stress)
            .into_par_iter()
            .for_each(|(f, e, t, s)| *s = self.stress(f, e, t));
    }

    /// [`Model::stress_tangent`] for every point, in parallel.
    ///
    /// # Panics
    /// If the slices differ in length (a programming error, not user input).
    pub fn stress_tangent_batch(
        &self,
        from: &[State<D>],
        eps: &[MandelVector<M>],
        to: &mut [State<D>],
        stress: &mut [MandelVector<M>],
        tangent: &mut [MandelMatrix<M>],
    ) {
        assert!(from.len() == eps.len() && eps.len() == to.len() && to.len() == stress.len());
        assert_eq!(stress.len(), tangent.len());
        (from, eps, to, stress, tangent)
            .into_par_iter()
            .for_each(|(f, e, t, s, c)| *s = self.stress_tangent(f, e, t, c));
    }
}
