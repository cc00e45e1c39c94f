//! A seeded random anisotropic network in $D = 2, 3$ (no random-number crate:
//! the stiffnesses come from a SplitMix64 hash).

use mohr_core::Dim;
use mohr_core::Vector;
use mohr_core::granular::{
    Assembly, Contact, ContactStiffness, GranularError, MonteCarlo, Radii, RandomIsotropic,
};

/// A uniform random number in [0, 1) from the contact's index (SplitMix64).
fn unit(i: u64, salt: u64) -> f64 {
    let mut z = i.wrapping_mul(0x9E37_79B9_7F4A_7C15) ^ salt;
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    (z ^ (z >> 31)) as f64 / 2f64.powi(64)
}

/// A seeded anisotropic network for the tests of the comparison (and any
/// other test that wants one): `contacts` contacts of
/// [`RandomIsotropic`] (radii uniform in [0.5, 1], volume = `contacts`), uniform directions mapped by the fixed
/// upper bidiagonal A (A_ii = 1 − 0.1 i, A_i,i+1 = 0.15; an angular central
/// Gaussian law of directions, lengths varying), k_N ∈ [0.5, 1.5),
/// k_T ∈ [0.2, 0.6) per contact from a SplitMix64 hash of its index and `seed`.
///
/// # Errors
/// [`GranularError`] from the generator (never for `contacts` ≥ 1).
pub fn anisotropic_network<const D: usize>(
    contacts: usize,
    seed: u64,
) -> Result<Assembly<D>, GranularError>
where
    Dim<D>: MonteCarlo<D>,
{
    let base = RandomIsotropic {
        contacts,
        radii: Radii::Uniform { min: 0.5, max: 1.0 },
        stiffness: ContactStiffness { k_n: 1.0, k_t: 0.4 },
        volume: contacts as f64,
        seed,
    }
    .generate::<D>()?;
    let list = base
        .contacts()
        .iter()
        .enumerate()
        .map(|(c, contact)| {
            let l = contact.branch();
            let mapped = Vector::<D>::from_fn(|i, _| {
                (1.0 - 0.1 * i as f64) * l[i] + if i + 1 < D { 0.15 * l[i + 1] } else { 0.0 }
            });
            let (k_n, k_t) = (
                0.5 + unit(c as u64, seed),
                0.2 + 0.4 * unit(c as u64, !seed),
            );
            Contact::new(mapped).and_then(|x| x.with_stiffness(k_n, k_t))
        })
        .collect::<Result<Vec<_>, _>>()?;
    Assembly::new(list, base.volume())
}
