//! The states of [`StateCheck::exact`] and [`StateCheck::rounding`]: rational or
//! `f64` frames of directions, the small vector helpers, and [`state`].

use mohr_core::plasticity::Flow;
use num_rational::BigRational;

use super::scalar::{Scalar, q};

#[cfg(doc)]
use super::StateCheck;

/// One direction of a state: one contact, one microplane.
#[derive(Debug, Clone)]
pub(super) struct Direction<T> {
    pub(super) n: Vec<T>,
    /// $\varepsilon_N^{pl}$, $\boldsymbol\varepsilon_T^{pl}$.
    pub(super) plastic_n: T,
    pub(super) plastic_t: Vec<T>,
    /// On the yield surface ($\Phi = 0$), so it slides under the rate.
    pub(super) sliding: bool,
}

/// A state of both models: material, strain, rate and one contact per direction.
#[derive(Debug, Clone)]
pub(super) struct State<T> {
    pub(super) dim: usize,
    pub(super) c: [T; 2],
    pub(super) tan_phi: T,
    pub(super) flow: Flow,
    pub(super) strain: Vec<Vec<T>>,
    pub(super) rate: Vec<Vec<T>>,
    pub(super) dirs: Vec<Direction<T>>,
    /// $(N, r, V)$ as exact values, to evaluate the factors.
    pub(super) packing: [BigRational; 3],
}

/// Orthonormal frames (columns) from parameters: for $D = 3$ the Cayley rotations of
/// $\mathbf w = (p_k, p_{k+1}, p_{k+2})$, rational for rational $\mathbf w$; for $D = 2$ the
/// rotations by $2\arctan p_k$, $\mathbf n = ((1 - p^2), 2p)/(1 + p^2)$.
pub(super) fn frames<T: Scalar>(dim: usize, params: &[T]) -> Vec<Vec<Vec<T>>> {
    let m = params.len();
    (0..m)
        .map(|k| {
            if dim == 2 {
                let p = params[k].clone();
                let s = T::one() + p.clone() * p.clone();
                let (c, t) = (
                    (T::one() - p.clone() * p.clone()) / s.clone(),
                    (p.clone() + p) / s,
                );
                vec![vec![c.clone(), t.clone()], vec![-t, c]]
            } else {
                let w: Vec<T> = (0..3).map(|i| params[(k + i) % m].clone()).collect();
                let ww = w
                    .iter()
                    .fold(T::zero(), |acc, x| acc + x.clone() * x.clone());
                let s = T::one() + ww.clone();
                // Q = ((1 − w·w) I + 2 w wᵀ + 2 [w]×) / (1 + w·w); column j.
                let cross = |i: usize, j: usize| match (i, j) {
                    (0, 1) => -w[2].clone(),
                    (1, 0) => w[2].clone(),
                    (0, 2) => w[1].clone(),
                    (2, 0) => -w[1].clone(),
                    (1, 2) => -w[0].clone(),
                    (2, 1) => w[0].clone(),
                    _ => T::zero(),
                };
                (0..3)
                    .map(|j| {
                        (0..3)
                            .map(|i| {
                                let diag = if i == j {
                                    T::one() - ww.clone()
                                } else {
                                    T::zero()
                                };
                                let two = T::one() + T::one();
                                (diag
                                    + two.clone() * w[i].clone() * w[j].clone()
                                    + two * cross(i, j))
                                    / s.clone()
                            })
                            .collect()
                    })
                    .collect()
            }
        })
        .collect()
}

pub(super) fn dot<T: Scalar>(a: &[T], b: &[T]) -> T {
    a.iter()
        .zip(b)
        .fold(T::zero(), |acc, (x, y)| acc + x.clone() * y.clone())
}

pub(super) fn scale<T: Scalar>(c: &T, a: &[T]) -> Vec<T> {
    a.iter().map(|x| c.clone() * x.clone()).collect()
}

pub(super) fn minus<T: Scalar>(a: &[T], b: &[T]) -> Vec<T> {
    a.iter()
        .zip(b)
        .map(|(x, y)| x.clone() - y.clone())
        .collect()
}

/// $\boldsymbol\varepsilon\cdot\mathbf n$.
fn apply<T: Scalar>(e: &[Vec<T>], n: &[T]) -> Vec<T> {
    e.iter().map(|row| dot(row, n)).collect()
}

/// $(\varepsilon_N, \boldsymbol\varepsilon_T) = (\mathbf N:\boldsymbol\varepsilon, \mathbf T:\boldsymbol\varepsilon)$ (eq. 29).
pub(super) fn project<T: Scalar>(e: &[Vec<T>], n: &[T]) -> (T, Vec<T>) {
    let en = apply(e, n);
    let normal = dot(n, &en);
    let tangential = minus(&en, &scale(&normal, n));
    (normal, tangential)
}

/// The state of [`StateCheck::exact`]/[`StateCheck::rounding`]: each frame column a
/// direction, its elastic tangential strain $e_k(\alpha\mathbf t_1 + \beta\mathbf t_2)$
/// along the frame's other columns, the elastic normal strain on the yield surface
/// (or inside it for every third direction), the plastic parts what is left of the strain.
pub(super) fn state<T: Scalar>(
    dim: usize,
    flow: Flow,
    tan_phi: T,
    frames: Vec<Vec<Vec<T>>>,
    [alpha, beta]: [T; 2],
) -> State<T> {
    let c: [T; 2] = [q(7, 1), q(3, 1)];
    // Small integers over 1000 and 700, symmetrized: a generic strain and rate.
    let strain = symmetric(
        &(0..dim)
            .map(|i| {
                (0..dim)
                    .map(|j| q(((i + 2 * j) % 5) as i64 - 2 + 3 * i64::from(i == j), 1000))
                    .collect()
            })
            .collect::<Vec<Vec<T>>>(),
    );
    let rate = symmetric(
        &(0..dim)
            .map(|i| {
                (0..dim)
                    .map(|j| q((3 * i + j) as i64 % 4 - 1, 700))
                    .collect()
            })
            .collect::<Vec<Vec<T>>>(),
    );
    let mut dirs = Vec::new();
    for frame in &frames {
        for i in 0..dim {
            let k = dirs.len();
            let n = frame[i].clone();
            let t1 = &frame[(i + 1) % dim];
            let tangent: Vec<T> = if dim == 2 {
                scale(&alpha, t1)
            } else {
                let t2 = &frame[(i + 2) % dim];
                scale(&alpha, t1)
                    .iter()
                    .zip(scale(&beta, t2))
                    .map(|(x, y)| x.clone() + y)
                    .collect()
            };
            let e = q::<T>(k as i64 % 4 + 1, 2000);
            let el_t = scale(&e, &tangent);
            let norm = dot(&el_t, &el_t).root().unwrap_or_else(T::zero);
            let sliding = k % 3 != 2;
            let depth: T = if sliding { T::one() } else { q(2, 1) };
            let el_n = -(depth * c[1].clone() * norm) / (tan_phi.clone() * c[0].clone());
            let (en, et) = project(&strain, &n);
            dirs.push(Direction {
                plastic_n: en - el_n,
                plastic_t: minus(&et, &el_t),
                n,
                sliding,
            });
        }
    }
    let r = |n: i64, d: i64| BigRational::new(n.into(), d.into());
    State {
        dim,
        c,
        tan_phi,
        flow,
        strain,
        rate,
        packing: [r(dirs.len() as i64, 1), r(3, 7), r(11, 2)],
        dirs,
    }
}

fn symmetric<T: Scalar>(a: &[Vec<T>]) -> Vec<Vec<T>> {
    let d = a.len();
    (0..d)
        .map(|i| {
            (0..d)
                .map(|j| (a[i][j].clone() + a[j][i].clone()) / (T::one() + T::one()))
                .collect()
        })
        .collect()
}
