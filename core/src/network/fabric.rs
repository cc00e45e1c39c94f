//! The weighted fabric tensors of a contact network: moments of order 0, 2, 4
//! and 6 of the contact direction $\mathbf n^c$,
//! $$\mathbf F^{(k)}_w = \sum_c w_c\,(\mathbf n^c)^{\otimes k},\qquad
//! w_c = \frac1{N_c}\ \text{(count)},\quad \frac{\|\mathbf l^c\|^2k_N^c}{V}\ \text{(normal)},\quad
//! \frac{\|\mathbf l^c\|^2k_T^c}{V}\ \text{(tangential)},$$
//! in one pass over the contacts.
//!
//! **Eq. 16 in terms of them.** With $\mathbf N\otimes\mathbf N = \mathbf n^{\otimes4}$ and
//! $\mathbf T^T\cdot\mathbf T = \operatorname{sym}(\mathbf n\,\boldsymbol\delta\,\mathbf n) - \mathbf n^{\otimes4}$
//! (the minor-symmetric part of $\delta_{ik}n_jn_l$ less $\mathbf n^{\otimes4}$, see
//! [`crate::granular::voigt`]), the Voigt tensor of the network is linear in the weights:
//! $$\mathcal C = \frac1V\sum_c\|\mathbf l^c\|^2\big[k_N^c\,\mathbf N^c\otimes\mathbf N^c + k_T^c\,\mathbf T^{cT}\cdot\mathbf T^c\big]
//! = \mathbf F^{(4)}_N + \operatorname{sym}\big(\delta_{ik}F^{(2)}_{T,jl}\big) - \mathbf F^{(4)}_T$$
//! ([`NetworkFabric::voigt`]).

use super::error::{NetworkError, Weighting};
use super::symmetric::{SymmetricTensor, multi_indices};
use crate::granular::Assembly;
use crate::granular::voigt::delta_b;
use crate::tensor::mandel::{self, Dim, MandelDim, MandelMatrix, MandelVector};
use crate::tensor::tensor2::{Tensor2, Vector};
use crate::tensor::tensor4::Tensor4;

/// The highest order of the fabric tensors.
pub const MAX_ORDER: usize = 6;

/// The tolerance on the length of a given contact normal, $|\,\|\mathbf n\| - 1| \le 10^{-6}$:
/// a CSV printed with 7 or more significant digits rounds each component by
/// at most $5\cdot10^{-7}$ relative, so a unit normal read back has a length
/// within $\sqrt D\cdot5\cdot10^{-7} < 10^{-6}$ of one; a wrong column (not a
/// normal) is far outside. Accepted normals are normalised.
pub const NORMAL_TOLERANCE: f64 = 1e-6;

/// Where the contact directions come from.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum DirectionSource {
    /// The branch directions $\mathbf n = \mathbf l/\|\mathbf l\|$ (spheres, discs).
    Branch,
    /// Given contact normals (non-spherical particles).
    ContactNormals,
}

/// A contact network: an assembly whose contacts all have stiffnesses,
/// with its contact directions.
#[derive(Debug, Clone)]
pub struct Network<'a, const D: usize> {
    assembly: &'a Assembly<D>,
    stiffness: Vec<[f64; 2]>,
    normals: Option<Vec<[f64; D]>>,
}

/// One contact as the network statistics see it.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Sample<const D: usize> {
    pub n: [f64; D],
    /// $\|\mathbf l\|^2k_N/V$.
    pub w_n: f64,
    /// $\|\mathbf l\|^2k_T/V$.
    pub w_t: f64,
}

impl<'a, const D: usize> Network<'a, D> {
    /// The network of `assembly`, directions along the branch vectors.
    ///
    /// # Errors
    /// [`NetworkError::MissingStiffness`] for a contact without $k_N$, $k_T$.
    pub fn new(assembly: &'a Assembly<D>) -> Result<Self, NetworkError> {
        let stiffness = assembly
            .contacts()
            .iter()
            .enumerate()
            .map(|(index, c)| {
                c.stiffness()
                    .map(|(n, t)| [n, t])
                    .ok_or(NetworkError::MissingStiffness { index })
            })
            .collect::<Result<_, _>>()?;
        Ok(Self {
            assembly,
            stiffness,
            normals: None,
        })
    }

    /// With given contact normals, one per contact, each of unit length within
    /// [`NORMAL_TOLERANCE`] (then normalised). The weights keep $\|\mathbf l\|^2$
    /// of the branch vector.
    ///
    /// # Errors
    /// [`NetworkError::NormalCount`], [`NetworkError::NotUnit`].
    pub fn with_normals(mut self, normals: &[Vector<D>]) -> Result<Self, NetworkError> {
        let contacts = self.assembly.contacts().len();
        if normals.len() != contacts {
            return Err(NetworkError::NormalCount {
                given: normals.len(),
                contacts,
            });
        }
        let unit = normals
            .iter()
            .enumerate()
            .map(|(index, n)| {
                let length = n.norm();
                if (length - 1.0).abs() <= NORMAL_TOLERANCE {
                    Ok(std::array::from_fn(|i| n[i] / length))
                } else {
                    Err(NetworkError::NotUnit { index, length })
                }
            })
            .collect::<Result<_, _>>()?;
        self.normals = Some(unit);
        Ok(self)
    }

    /// The assembly.
    pub fn assembly(&self) -> &Assembly<D> {
        self.assembly
    }

    /// Where the directions come from.
    pub fn directions(&self) -> DirectionSource {
        if self.normals.is_some() {
            DirectionSource::ContactNormals
        } else {
            DirectionSource::Branch
        }
    }

    /// The contacts' directions and weights.
    pub(crate) fn samples(&self) -> impl ExactSizeIterator<Item = Sample<D>> + '_ {
        let inv_v = 1.0 / self.assembly.volume();
        self.assembly
            .contacts()
            .iter()
            .zip(&self.stiffness)
            .enumerate()
            .map(move |(i, (c, &[k_n, k_t]))| {
                let l = c.branch();
                let l2 = l.norm_squared();
                let n = match &self.normals {
                    Some(normals) => normals[i],
                    None => {
                        let inv = 1.0 / l2.sqrt();
                        std::array::from_fn(|j| l[j] * inv)
                    }
                };
                Sample {
                    n,
                    w_n: l2 * k_n * inv_v,
                    w_t: l2 * k_t * inv_v,
                }
            })
    }

    /// The weighted fabric tensors of order 0–6, in one pass.
    pub fn fabric(&self) -> NetworkFabric<D> {
        // All multi-indices of the even orders 0..=6, concatenated.
        let orders: Vec<Vec<[usize; D]>> = (0..=MAX_ORDER / 2)
            .map(|j| multi_indices::<D>(2 * j))
            .collect();
        let all: Vec<[usize; D]> = orders.iter().flatten().copied().collect();
        let mut sums = vec![[0.0; 3]; all.len()];
        for s in self.samples() {
            let mut pw = [[1.0; MAX_ORDER + 1]; D];
            for (p, &x) in pw.iter_mut().zip(&s.n) {
                for e in 1..=MAX_ORDER {
                    p[e] = p[e - 1] * x;
                }
            }
            for (acc, a) in sums.iter_mut().zip(&all) {
                let m: f64 = (0..D).map(|i| pw[i][a[i]]).product();
                acc[0] += m;
                acc[1] += m * s.w_n;
                acc[2] += m * s.w_t;
            }
        }
        let contacts = self.assembly.contacts().len();
        let inv_n = 1.0 / contacts as f64;
        let moments = |which: usize, scale: f64| {
            let mut start = 0;
            let tensors = orders
                .iter()
                .enumerate()
                .map(|(j, o)| {
                    let c = sums[start..start + o.len()]
                        .iter()
                        .map(|s| s[which] * scale)
                        .collect();
                    start += o.len();
                    SymmetricTensor::from_components(2 * j, c)
                        .unwrap_or_else(|| SymmetricTensor::zeros(2 * j))
                })
                .collect();
            Moments { tensors }
        };
        NetworkFabric {
            contacts,
            volume: self.assembly.volume(),
            directions: self.directions(),
            count: moments(0, inv_n),
            normal: moments(1, 1.0),
            tangential: moments(2, 1.0),
        }
    }
}

/// The moments $\mathbf F^{(k)}_w$ of one weighting, $k = 0, 2, 4, 6$.
#[derive(Debug, Clone, PartialEq)]
pub struct Moments<const D: usize> {
    tensors: Vec<SymmetricTensor<D>>,
}

impl<const D: usize> Moments<D> {
    /// $\mathbf F^{(k)}_w = \sum_cw_c(\mathbf n^c)^{\otimes k}$ for even $k\le6$; `None` otherwise.
    pub fn moment(&self, k: usize) -> Option<&SymmetricTensor<D>> {
        if k % 2 == 1 {
            return None;
        }
        self.tensors.get(k / 2)
    }

    /// The total weight $\sum_c w_c$ (the moment of order 0).
    pub fn total(&self) -> f64 {
        self.tensors.first().map_or(0.0, |t| t.components()[0])
    }
}

/// The weighted fabric tensors of a network (see the [module docs](self)).
#[derive(Debug, Clone, PartialEq)]
pub struct NetworkFabric<const D: usize> {
    /// Number of contacts $N_c$.
    pub contacts: usize,
    /// The volume $V$.
    pub volume: f64,
    /// Where the directions came from.
    pub directions: DirectionSource,
    /// Weights $1/N_c$: $\mathbf F^{(2)}$ is the fabric $\langle\mathbf n\otimes\mathbf n\rangle$ of trace one.
    pub count: Moments<D>,
    /// Weights $\|\mathbf l^c\|^2k_N^c/V$.
    pub normal: Moments<D>,
    /// Weights $\|\mathbf l^c\|^2k_T^c/V$.
    pub tangential: Moments<D>,
}

impl<const D: usize> NetworkFabric<D> {
    /// The moments of one weighting.
    pub fn weighted(&self, w: Weighting) -> &Moments<D> {
        match w {
            Weighting::Count => &self.count,
            Weighting::Normal => &self.normal,
            Weighting::Tangential => &self.tangential,
        }
    }

    /// The Voigt tensor of eq. 16 from the fabric tensors, in Mandel form:
    /// $\mathcal C = \mathbf F^{(4)}_N + \operatorname{sym}(\delta_{ik}F^{(2)}_{T,jl}) - \mathbf F^{(4)}_T$
    /// (see the [module docs](self)); equal to [`Assembly::voigt_tensor`] for branch directions.
    pub fn voigt<const M: usize>(&self) -> MandelMatrix<M>
    where
        Dim<D>: MandelDim<M>,
    {
        let f4 = |m: &Moments<D>| {
            m.moment(4)
                .map_or(MandelMatrix::<M>::zeros(), mandel4::<D, M>)
        };
        let b = self
            .tangential
            .moment(2)
            .map_or(MandelVector::<M>::zeros(), mandel2::<D, M>);
        f4(&self.normal) + delta_b::<D, M>(&b) - f4(&self.tangential)
    }
}

/// A symmetric tensor of order 2 in Mandel form (zero for another order).
pub fn mandel2<const D: usize, const M: usize>(t: &SymmetricTensor<D>) -> MandelVector<M>
where
    Dim<D>: MandelDim<M>,
{
    let t2 = Tensor2::<D>::from_fn(|i, j| t.get(&[i, j]).unwrap_or(0.0));
    mandel::from_tensor2::<D, M>(&t2)
}

/// A symmetric tensor of order 4 in Mandel form (zero for another order).
pub fn mandel4<const D: usize, const M: usize>(t: &SymmetricTensor<D>) -> MandelMatrix<M>
where
    Dim<D>: MandelDim<M>,
{
    let t4 = Tensor4::<D>::from_fn(|i, j, k, l| t.get(&[i, j, k, l]).unwrap_or(0.0));
    mandel::from_tensor4::<D, M>(&t4)
}
