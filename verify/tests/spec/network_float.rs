//! The floating-point library (`mohr_core::network`) against the exact layer
//! (`mohr_verify::network`): on the same seeded random rational networks, the
//! deviatoric (Kanatani) expansions of order 2, 4 and 6 of the count, normal and
//! tangential weightings agree at every contact direction, in $D = 2$ and 3.
//!
//! **The bound.** The network reaches the library rounded to nearest (each
//! component and weight within a relative $u = \epsilon/2$). A moment entry is a
//! sum of $N$ products of at most $k + 1 \le 7$ rounded factors, so its error is at
//! most $\gamma_{N+8}\,M_0$ with $\gamma_n = nu/(1 - nu)$ and $M_0$ the sum of the
//! absolute weights (over $V$, or $N$ for the count); the traceless projection
//! combines at most $3^{k/2}$ traces of an entry with coefficients below 1 in
//! magnitude (its closed forms), the Kanatani factor $c_k$ scales it, and the
//! contraction with $\mathbf n$ ($|n_i| \le 1$) sums $D^k$ entries. So
//! $|f_{\text{f64}} - f| \le \gamma_{N+8+k}\,M_0\sum_k c_k\,3^{k/2}D^k\,(1 + 3^{k/2})$,
//! loose but far below the size of $f$ (a wrong coefficient or normalisation is off
//! by a multiple of $M_0$).

use mohr_core::Vector;
use mohr_core::granular::{Assembly, Contact};
use mohr_core::network::{Network, Order, expansion::coefficient};
use mohr_verify::network::{Expansion, RationalNetwork, Weighting};
use num_traits::ToPrimitive;

const SEEDS: u64 = 4;

fn gamma(n: usize) -> f64 {
    let nu = n as f64 * f64::EPSILON / 2.0;
    nu / (1.0 - nu)
}

fn agree<const D: usize>(seed: u64) -> usize {
    let exact = RationalNetwork::random(D, 5 + (seed as usize * 3) % 10, 7000 + seed)
        .expect("a valid random network");
    let float = exact.to_f64();
    let contacts: Vec<Contact<D>> = float
        .contacts
        .iter()
        .map(|(n, a, b)| {
            Contact::new(Vector::<D>::from_fn(|i, _| n[i]))
                .and_then(|c| c.with_stiffness(*a, *b))
                .expect("a unit normal, finite weights")
        })
        .collect();
    let assembly = Assembly::new(contacts, float.volume).expect("a positive volume");
    let fabric = Network::new(&assembly).expect("stiffnesses given").fabric();
    let mut checked = 0;
    for (weighting, moments, total) in [
        (Weighting::Count, &fabric.count, 1.0_f64),
        (
            Weighting::Normal,
            &fabric.normal,
            float.contacts.iter().map(|c| c.1.abs()).sum::<f64>() / float.volume,
        ),
        (
            Weighting::Tangential,
            &fabric.tangential,
            float.contacts.iter().map(|c| c.2.abs()).sum::<f64>() / float.volume,
        ),
    ] {
        for order in Order::ALL {
            let k_max = order.degree();
            let n = exact.contacts().len();
            let factor: f64 = (0..=k_max)
                .step_by(2)
                .map(|k| {
                    let t = 3f64.powi(k as i32 / 2);
                    coefficient(D, k) * t * (D as f64).powi(k as i32) * (1.0 + t)
                })
                .sum();
            let bound = gamma(n + 8 + k_max) * total * factor;
            let lib = mohr_core::network::Expansion::new(moments, order);
            let rational = Expansion::of(&exact, weighting, k_max).expect("an even order");
            for (c, (n_f, ..)) in exact.contacts().iter().zip(&float.contacts) {
                let want = rational
                    .value(&c.normal)
                    .expect("D components")
                    .to_f64()
                    .expect("a finite value");
                let n: [f64; D] = std::array::from_fn(|i| n_f[i]);
                let got = lib.eval(&n);
                assert!(
                    (got - want).abs() <= bound,
                    "D = {D}, seed {seed}, {weighting:?}, order {k_max}: {got} vs exact {want} (bound {bound:e})"
                );
                assert!(
                    bound < 1e-6 * want.abs().max(total),
                    "the bound is not vacuous"
                );
                checked += 1;
            }
        }
    }
    checked
}

#[test]
fn the_float_expansion_agrees_with_the_exact_one_in_two_and_three_dimensions() {
    let mut checked = 0;
    for seed in 0..SEEDS {
        checked += agree::<2>(seed) + agree::<3>(seed);
    }
    assert!(checked > 200, "{checked} values compared");
}
