//! Monte Carlo rules: the error of the fourth moment
//! $\langle\mathbf n\otimes\mathbf n\otimes\mathbf n\otimes\mathbf n\rangle$ falls as
//! $N^{-1/2}$, with the slope's tolerance derived from the estimator's variance;
//! same seed, same rule, bit for bit.

use mohr_quadrature::{Rule, circle, sphere};

use crate::common::{exponents, sphere_moment};

/// The 15 distinct components of a symmetric 4th-order tensor in 3-D, as
/// exponents (a, b, c) of $x^a y^b z^c$, with their multiplicities
/// $4!/(a!\,b!\,c!)$ in the full $3^4$ tensor.
fn components() -> Vec<([u32; 3], f64)> {
    let fact = |k: u32| (1..=k).product::<u32>() as f64;
    exponents(4)
        .map(|e| (e, fact(4) / (fact(e[0]) * fact(e[1]) * fact(e[2]))))
        .collect()
}

/// $\|\langle\mathbf n^{\otimes4}\rangle_{\text{rule}} - \langle\mathbf n^{\otimes4}\rangle\|_F^2$.
fn squared_error(rule: &Rule<3>, comps: &[([u32; 3], f64)]) -> f64 {
    let mono = |n: &[f64; 3], e: [u32; 3]| {
        n[0].powi(e[0] as i32) * n[1].powi(e[1] as i32) * n[2].powi(e[2] as i32)
    };
    let m: [f64; 15] = rule.integrate(|n| std::array::from_fn(|i| mono(n, comps[i].0)));
    comps
        .iter()
        .zip(m)
        .map(|((e, mult), v)| mult * (v - sphere_moment(*e)).powi(2))
        .sum()
}

/// Trace and squared Frobenius norm of the covariance $C$ of $X = \mathbf n^{\otimes4}$
/// (an $81\times81$ matrix), from exact 8th moments:
/// $C_{AB} = \langle X_A X_B\rangle - \langle X_A\rangle\langle X_B\rangle$.
fn covariance_trace_and_norm(comps: &[([u32; 3], f64)]) -> (f64, f64) {
    let (mut trace, mut norm2) = (0.0, 0.0);
    for (a, ma) in comps {
        for (b, mb) in comps {
            let ab = [a[0] + b[0], a[1] + b[1], a[2] + b[2]];
            let c = sphere_moment(ab) - sphere_moment(*a) * sphere_moment(*b);
            norm2 += ma * mb * c * c;
            if a == b {
                trace += ma * c;
            }
        }
    }
    (trace, norm2)
}

/// Derivation of the tolerance. For $N$ i.i.d. points the error
/// $E_N = \langle X\rangle_N - \langle X\rangle$ is a mean of $N$ i.i.d. centred
/// vectors with covariance $C/N$, so $\mathbb E\|E_N\|^2 = \operatorname{tr}C/N$
/// ($\operatorname{tr}C = \langle|X|^2\rangle - |\langle X\rangle|^2 = 1 - 1/5$), and, $E_N$
/// being nearly Gaussian, $\operatorname{Var}\|E_N\|^2 = 2\|C\|_F^2/N^2$: relative variance
/// $2/\nu$ with $\nu = (\operatorname{tr}C)^2/\|C\|_F^2$ effective degrees of freedom.
/// Averaging over $S$ seeds, $m_N = \overline{\|E_N\|^2}$ has relative variance $2/(\nu S)$,
/// and $y = \tfrac12\ln m_N$ (log RMS error) has variance $\sigma_y^2 = 1/(2\nu S)$ (delta
/// method). The least-squares slope over $x = \ln N$ at $K$ points then has
/// $\sigma_b = \sigma_y/\sqrt{\sum (x_i - \bar x)^2}$. We assert $|b + \tfrac12| \le 4\sigma_b$ (a
/// 4σ band: false alarms ≈ 6e-5), and each $N m_N / \operatorname{tr}C$ within
/// $1 \pm 4\sqrt{2/(\nu S)}$.
#[test]
fn fourth_moment_error_falls_as_inverse_sqrt_n() {
    const SEEDS: u64 = 6;
    let comps = components();
    let (trace, norm2) = covariance_trace_and_norm(&comps);
    assert!((trace - 0.8).abs() < 1e-15, "tr C = {trace}");
    let nu = trace * trace / norm2;
    let rel_sd = (2.0 / (nu * SEEDS as f64)).sqrt();
    let ns = [100usize, 1_000, 10_000, 100_000, 1_000_000];
    let mut xs = Vec::new();
    let mut ys = Vec::new();
    for n in ns {
        let m = (0..SEEDS)
            .map(|seed| {
                squared_error(
                    &Rule::<3>::monte_carlo(n, seed).expect("valid size"),
                    &comps,
                )
            })
            .sum::<f64>()
            / SEEDS as f64;
        let ratio = n as f64 * m / trace;
        println!("N = {n:>7}: mean squared error {m:.3e}, N·m/trC = {ratio:.3}");
        assert!(
            (ratio - 1.0).abs() <= 4.0 * rel_sd,
            "N = {n}: N·m/trC = {ratio}, band ±{:.3}",
            4.0 * rel_sd
        );
        xs.push((n as f64).ln());
        ys.push(0.5 * m.ln());
    }
    let k = xs.len() as f64;
    let (xm, ym) = (xs.iter().sum::<f64>() / k, ys.iter().sum::<f64>() / k);
    let sxx: f64 = xs.iter().map(|x| (x - xm).powi(2)).sum();
    let slope = xs
        .iter()
        .zip(&ys)
        .map(|(x, y)| (x - xm) * (y - ym))
        .sum::<f64>()
        / sxx;
    let sigma = (1.0 / (2.0 * nu * SEEDS as f64)).sqrt() / sxx.sqrt();
    println!(
        "ν = {nu:.3}, slope = {slope:.4}, σ_b = {sigma:.4}, tolerance 4σ_b = {:.4}",
        4.0 * sigma
    );
    assert!(
        (slope + 0.5).abs() <= 4.0 * sigma,
        "slope {slope}, expected −0.5 ± {}",
        4.0 * sigma
    );
}

/// Antithetic pairs: $N/2$ independent directions, so the even-moment error has
/// twice the variance of $N$ i.i.d. points, and odd moments vanish to rounding.
#[test]
fn antithetic_rule_kills_odd_moments() {
    let rule = sphere("montecarlo:10000:seed=3:antithetic").expect("valid name");
    let mean: [f64; 3] = rule.integrate(|n| *n);
    let third: f64 = rule.integrate(|n| n[0] * n[1] * n[2]);
    assert!(
        mean.iter().all(|m| m.abs() < 1e-15) && third.abs() < 1e-15,
        "{mean:?} {third}"
    );
    assert_eq!(rule.directions().map(Rule::len), Ok(5000));
}

#[test]
fn same_seed_gives_a_bit_identical_rule() {
    for name in [
        "montecarlo:1000:seed=7",
        "montecarlo:998:seed=7:antithetic",
        "fibonacci:500",
    ] {
        assert_eq!(
            sphere(name).expect("valid"),
            sphere(name).expect("valid"),
            "{name}"
        );
    }
    assert_eq!(
        circle("montecarlo:100:seed=1").expect("valid"),
        circle("montecarlo:100:seed=1").expect("valid")
    );
    let a = sphere("montecarlo:1000:seed=7").expect("valid");
    let b = sphere("montecarlo:1000:seed=8").expect("valid");
    assert_ne!(a.points(), b.points());
    assert_eq!(
        sphere("lebedev:17:rotated=5"),
        sphere("lebedev:17:rotated=5")
    );
    // A seed is a seed: montecarlo:N defaults to seed 0.
    assert_eq!(
        sphere("montecarlo:10").expect("valid").points(),
        sphere("montecarlo:10:seed=0").expect("valid").points()
    );
}

/// The Fibonacci set beats Monte Carlo: its per-degree errors $e_l$
/// ($l = 1..4$) at $N = 10^4$ are below a tenth of the Monte Carlo RMS value
/// $\sqrt{(2l+1)/N}$ (each of the $2l+1$ harmonics has variance one).
#[test]
fn fibonacci_beats_monte_carlo() {
    let n = 10_000;
    let rule = sphere(&format!("fibonacci:{n}")).expect("valid name");
    let e = mohr_quadrature::harmonics::sphere_errors(&rule, 4);
    for (l, el) in e.iter().enumerate().skip(1) {
        let mc = ((2 * l + 1) as f64 / n as f64).sqrt();
        assert!(*el < 0.1 * mc, "e_{l} = {el:e} vs Monte Carlo {mc:e}");
    }
}
