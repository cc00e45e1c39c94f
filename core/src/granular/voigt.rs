//! The Voigt stiffness of an assembly (eq. 16) and the one-pass homogenization
//! (stress, fabric, stiffness) in Mandel form.
//!
//! **Fast path.** With $\mathbf T^T\cdot\mathbf T = \mathbf E^T\mathbf E - \mathbf N\otimes\mathbf N$,
//! where $\mathbf E^T\mathbf E$ is the minor-symmetric part of $\delta_{ik}n_jn_l$
//! (from $(\boldsymbol\varepsilon\cdot\mathbf n)\cdot(\boldsymbol\delta\cdot\mathbf n)$),
//! and $\|\mathbf l\|^2\,\mathbf N\otimes\mathbf N = \mathbf v\otimes\mathbf v/\|\mathbf l\|^2$ with
//! $\mathbf v$ the Mandel vector of $\mathbf l\otimes\mathbf l$, eq. 16 becomes
//! $$\mathcal C = \frac1V\Big[\sum_c\frac{k_N^c - k_T^c}{\|\mathbf l^c\|^2}\,\mathbf v^c\otimes\mathbf v^c
//! \;+\; \big(\delta_{ik}B_{jl}\big)^{sym}\Big],\qquad \mathbf B = \sum_c k_T^c\,\mathbf l^c\otimes\mathbf l^c,$$
//! a rank-one update and a vector update per contact, with no square root and
//! no allocation. The full-index form of eq. 16 is the reference it is tested against.

use super::assembly::{Assembly, ForceStress, StressSum};
use crate::tensor::mandel::{self, Dim, MandelDim, MandelMatrix, MandelVector};
use crate::tensor::tensor2::{Tensor2, kronecker as d};
use crate::tensor::tensor4::Tensor4;

/// Everything the homogenization of an assembly gives, in one pass.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Homogenized<const D: usize, const M: usize> {
    /// Number of contacts $N_c$.
    pub contacts: usize,
    /// The volume $V$.
    pub volume: f64,
    /// The stress of eq. 12 from measured forces; `None` unless every contact has one.
    pub stress: Option<ForceStress<D>>,
    /// The fabric $\langle\mathbf n\otimes\mathbf n\rangle = \frac1{N_c}\sum_c\mathbf n^c\otimes\mathbf n^c$.
    pub fabric2: Tensor2<D>,
    /// The fabric $\langle\mathbf n\otimes\mathbf n\otimes\mathbf n\otimes\mathbf n\rangle$ in Mandel form.
    pub fabric4: MandelMatrix<M>,
    /// The Voigt tensor of eq. 16 in Mandel form; `None` unless every contact has stiffnesses.
    pub voigt: Option<MandelMatrix<M>>,
    /// The coordination number $Z = 2N_c/N_p$, when the particles are known.
    pub coordination: Option<f64>,
}

/// The Mandel matrix of the minor-symmetric part of $\delta_{ik}B_{jl}$, i.e.
/// $\mathbf E^T\mathbf E$ summed with the weights $\mathbf B = \sum_c k_T^c\mathbf l^c\otimes\mathbf l^c$.
pub(crate) fn delta_b<const D: usize, const M: usize>(b: &MandelVector<M>) -> MandelMatrix<M>
where
    Dim<D>: MandelDim<M>,
{
    let b: Tensor2<D> = mandel::to_tensor2::<D, M>(b);
    mandel::from_tensor4::<D, M>(&Tensor4::from_fn(|i, j, k, l| d(i, k) * b[(j, l)]))
}

impl<const D: usize> Assembly<D> {
    /// The discrete elastic tensor of eq. 16 in Mandel form,
    /// $\mathcal C = \frac1V\sum_c\|\mathbf l^c\|^2[k_N\mathbf N^c\otimes\mathbf N^c + k_T\mathbf T^{cT}\cdot\mathbf T^c]$;
    /// `None` unless every contact has stiffnesses.
    pub fn voigt_tensor<const M: usize>(&self) -> Option<MandelMatrix<M>>
    where
        Dim<D>: MandelDim<M>,
    {
        self.homogenize::<M>().voigt
    }

    /// Stress (eq. 12), fabric, Voigt tensor (eq. 16) and coordination number in
    /// one allocation-free pass over the contacts (see the [module docs](self)).
    pub fn homogenize<const M: usize>(&self) -> Homogenized<D, M>
    where
        Dim<D>: MandelDim<M>,
    {
        let mut stress = StressSum::<D>::new();
        let (mut all_forces, mut all_stiff) = (true, true);
        let mut f2 = MandelVector::<M>::zeros();
        let mut b = MandelVector::<M>::zeros();
        // Upper triangles of Σ v⊗v/|l|⁴ (fabric) and Σ (k_N − k_T) v⊗v/|l|² (eq. 16):
        // v⊗v is symmetric, so half the products suffice.
        let mut f4 = [[0.0; M]; M];
        let mut rank1 = [[0.0; M]; M];
        for c in self.contacts() {
            let l = c.branch();
            let inv = 1.0 / l.norm_squared();
            let v = mandel::dyad::<D, M>(l);
            let (w4, wr) = match c.stiffness() {
                Some((k_n, k_t)) => {
                    b += v * k_t;
                    (inv * inv, (k_n - k_t) * inv)
                }
                None => {
                    all_stiff = false;
                    (inv * inv, 0.0)
                }
            };
            for x in 0..M {
                for y in x..M {
                    let p = v[x] * v[y];
                    f4[x][y] += p * w4;
                    rank1[x][y] += p * wr;
                }
            }
            f2 += v * inv;
            match c.force() {
                Some(f) => stress.add(&f, l),
                None => all_forces = false,
            }
        }
        let symmetric = |u: &[[f64; M]; M]| {
            MandelMatrix::<M>::from_fn(|x, y| if x <= y { u[x][y] } else { u[y][x] })
        };
        let (f4, rank1) = (symmetric(&f4), symmetric(&rank1));
        let n = self.contacts().len() as f64;
        let volume = self.volume();
        Homogenized {
            contacts: self.contacts().len(),
            volume,
            stress: all_forces.then(|| stress.finish(volume)),
            fabric2: mandel::to_tensor2::<D, M>(&(f2 / n)),
            fabric4: f4 / n,
            voigt: all_stiff.then(|| (rank1 + delta_b::<D, M>(&b)) / volume),
            coordination: self.coordination_number(),
        }
    }
}
