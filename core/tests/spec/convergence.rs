//! Random isotropic assemblies converge to the continuum limit (eq. 16 → eq. 21)
//! as N^(-1/2): a least-squares fit of log(error) against log(N).
//!
//! **Tolerance, derived.** For i.i.d. uniform normals, C_N − C_∞ = (1/N) Σ_c (X_c − E X)
//! is, by the central limit theorem, a Gaussian tensor of covariance Σ/N, so
//! e_N² = ‖C_N − C_∞‖²/‖C_∞‖² = Q/N with Q = Σ_i λ_i χ²₁ (λ_i the eigenvalues
//! of the normalized covariance). Its relative variance is
//! 2 Σλ_i²/(Σλ_i)² ≤ 2 (equality for a single eigenvalue: the worst case).
//! Averaging e_N² over K independent seeds gives relative variance ≤ 2/K, so by
//! the delta method y = ½ ln(mean e_N²) = ½ ln(E Q) − ½ ln N + η with
//! sd(η) ≤ ½·√(2/K) = 1/√(2K). The least-squares slope over points x_i = ln N_i
//! has sd ≤ 1/√(2K · S_xx), S_xx = Σ(x_i − x̄)². We assert |slope + ½| ≤ 4 sd
//! (a false failure below 1e-4 for Gaussian η). With K = 16 and
//! N = 10², 10³, 10⁴, 10⁵: S_xx = 5 (ln 10)² = 26.5, sd ≤ 0.034, band ±0.137.
//! The seeds are fixed, so the run is deterministic; the band is what the
//! math allows, not a fit to this run.

use mohr_core::granular::{ContactStiffness, ConvergenceStudy, MonteCarlo, Radii};
use mohr_core::tensor::mandel::{Dim, MandelDim};

const SIZES: [usize; 4] = [100, 1_000, 10_000, 100_000];
const SEEDS: u64 = 16;

fn check<const D: usize, const M: usize>(radii: Radii)
where
    Dim<D>: MandelDim<M> + MonteCarlo<D>,
{
    let study = ConvergenceStudy {
        sizes: SIZES.to_vec(),
        seeds: SEEDS,
        seed_stride: 1000,
        radii,
        stiffness: ContactStiffness { k_n: 1.0, k_t: 0.3 },
    };
    let c = study.run::<D, M>().expect("valid");
    let (s, band) = (c.slope, 4.0 / (2.0 * SEEDS as f64 * c.sxx).sqrt());
    let errors: Vec<f64> = c.points.iter().map(|p| p.1).collect();
    println!(
        "D = {D}, {radii:?}: RMS errors {errors:.3?} at N = {SIZES:?}; slope {s:.4} (band ±{band:.3})"
    );
    assert!(
        (s + 0.5).abs() <= band,
        "D = {D}: slope {s} not within {band} of -1/2"
    );
}

#[test]
fn random_isotropic_assemblies_converge_as_inverse_square_root() {
    check::<3, 6>(Radii::Equal(0.5));
    check::<2, 3>(Radii::Equal(0.5));
    check::<3, 6>(Radii::Uniform { min: 0.3, max: 0.7 });
}
