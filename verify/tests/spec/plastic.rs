//! The plastic response of calibrated anisotropic microplane models against
//! the discrete network (`mohr_verify::plastic`), on seeded random anisotropic
//! networks in D = 2 and 3: what the math guarantees is asserted (the first
//! step's identity for an exact calibration when the step is elastic, to the
//! bound 2κ·1e-12 derived in `first_step_tolerance`; finite figures;
//! Kuhn–Tucker of both models after every step, Φ to 1e-12 of the traction
//! scale as in `evidence::kuhn_tucker`), the rest is printed
//! (`cargo test -p mohr-verify --test spec plastic:: -- --nocapture`).

use mohr_core::driver::LoadPath;
use mohr_core::granular::{
    Assembly, Contact, ContactStiffness, MonteCarlo, Radii, RandomIsotropic,
};
use mohr_core::plasticity::Flow;
use mohr_core::{Dim, MandelDim, Vector};
use mohr_quadrature::{Rule, circle, sphere};
use mohr_verify::plastic::{Calibration, PlasticConvergence, compare, paths, render};

/// A uniform random number in [0, 1) from the contact's index (SplitMix64).
fn unit(i: u64, salt: u64) -> f64 {
    let mut z = i.wrapping_mul(0x9E37_79B9_7F4A_7C15) ^ salt;
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    (z ^ (z >> 31)) as f64 / 2f64.powi(64)
}

/// A seeded anisotropic network: uniform directions mapped by the fixed
/// upper bidiagonal A (A_ii = 1 − 0.1 i, A_i,i+1 = 0.15; an angular central
/// Gaussian law of directions, lengths varying), k_N ∈ [0.5, 1.5),
/// k_T ∈ [0.2, 0.6) per contact.
fn anisotropic<const D: usize>(contacts: usize, seed: u64) -> Assembly<D>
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
    .generate::<D>()
    .expect("valid spec");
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
            Contact::new(mapped)
                .and_then(|x| x.with_stiffness(k_n, k_t))
                .expect("valid contact")
        })
        .collect();
    Assembly::new(list, base.volume()).expect("valid assembly")
}

/// The mean diagonal of the network's Voigt tensor, the paths' stress scale.
fn stiffness<const D: usize, const M: usize>(a: &Assembly<D>) -> f64
where
    Dim<D>: MandelDim<M>,
{
    a.voigt_tensor::<M>().expect("stiffnesses").trace() / M as f64
}

/// Asserts what the math guarantees on every row.
fn check(table: &PlasticConvergence) {
    for p in &table.paths {
        assert!(
            p.kuhn_tucker.max_phi.holds(),
            "{}: discrete Φ {:?}",
            p.path,
            p.kuhn_tucker.max_phi
        );
        assert!(p.kuhn_tucker.min_dgamma.holds(), "{}: discrete Δγ", p.path);
        assert!(
            p.kuhn_tucker.max_active_phi.holds(),
            "{}: discrete consistency",
            p.path
        );
        for r in &p.rows {
            let at = format!("{} on {}, {}", r.calibration.label(), r.rule, p.path);
            let m = match &r.outcome {
                Ok(m) => m,
                // Only a negative truncated expansion may be refused here.
                Err(why) => {
                    assert!(
                        matches!(r.calibration, Calibration::Expansion(_))
                            && why.contains("negative"),
                        "{at}: {why}"
                    );
                    continue;
                }
            };
            for (name, x) in [
                ("first step", m.first_step),
                ("stress", m.stress),
                ("strain", m.strain),
                ("sliding", m.sliding),
                ("open", m.open),
                ("cells sliding", m.cells_sliding),
                ("cells open", m.cells_open),
            ] {
                assert!(x.is_finite() && x >= 0.0, "{at}: {name} = {x}");
            }
            // An L1 distance of two measures of total mass ≤ 1 each (relative).
            assert!(
                m.cells_sliding <= 2.0 + 1e-12 && m.cells_open <= 2.0 + 1e-12,
                "{at}"
            );
            assert!(
                m.kuhn_tucker.max_phi.holds(),
                "{at}: Φ {:?}",
                m.kuhn_tucker.max_phi
            );
            assert!(m.kuhn_tucker.min_dgamma.holds(), "{at}: Δγ");
            assert!(m.kuhn_tucker.max_active_phi.holds(), "{at}: consistency");
            if r.calibration.is_exact_on(r.degree) && m.first_step_elastic {
                let tol = m.first_step_tolerance.expect("exact and elastic");
                assert!(
                    m.first_step <= tol,
                    "{at}: first step {:e} > {tol:e}",
                    m.first_step
                );
            }
        }
    }
}

fn rules3() -> Vec<Rule<3>> {
    ["lebedev:7", "lebedev:9", "lebedev:11", "lebedev:17"]
        .iter()
        .map(|n| sphere(n).expect("rule").into_owned())
        .collect()
}

fn rules2() -> Vec<Rule<2>> {
    ["circle:8", "circle:12", "circle:16", "circle:32"]
        .iter()
        .map(|n| circle(n).expect("rule").into_owned())
        .collect()
}

/// Runs the comparison, prints it and asserts [`check`]; the last path starts
/// with an isotropic stress step, elastic in every model on these networks,
/// so the identity is asserted on every exact calibration there.
fn measured<const D: usize, const M: usize>(a: &Assembly<D>, paths: &[LoadPath], rules: &[Rule<D>])
where
    Dim<D>: MandelDim<M>,
{
    let table = compare::<D, M>(
        a,
        30.0,
        Flow::NonAssociated,
        paths,
        rules,
        &Calibration::ALL,
    )
    .expect("the discrete model runs");
    println!("{}", render(&table));
    check(&table);
    let last = table.paths.last().expect("paths");
    let exact = last
        .rows
        .iter()
        .filter(|r| r.calibration.is_exact_on(r.degree) && r.outcome.is_ok())
        .count();
    assert!(exact > 0, "{}: no exact calibration", last.path);
    let covered = last
        .rows
        .iter()
        .filter(|r| {
            r.outcome
                .as_ref()
                .is_ok_and(|m| m.first_step_tolerance.is_some())
        })
        .count();
    assert_eq!(
        covered, exact,
        "{}: an exact calibration's first step was not elastic",
        last.path
    );
}

#[test]
fn calibrated_spheres_against_the_network() {
    let a = anisotropic::<3>(1000, 11);
    measured::<3, 6>(&a, &paths::spatial(stiffness::<3, 6>(&a), 20), &rules3());
}

#[test]
fn calibrated_discs_against_the_network() {
    let a = anisotropic::<2>(800, 5);
    measured::<2, 3>(&a, &paths::planar(stiffness::<2, 3>(&a), 20), &rules2());
}

/// The comparison on the LAMMPS fixtures of a directory (`*-contacts.csv`
/// with its `*-cell.json`), not committed here: run with
/// `MOHR_LAMMPS_FIXTURES=DIR cargo test -p mohr-verify --test spec plastic:: -- --ignored --nocapture`.
/// Branch directions (as the discrete model's), 40 steps per leg.
#[test]
#[ignore = "needs MOHR_LAMMPS_FIXTURES, a directory of LAMMPS fixtures"]
fn lammps_fixtures() {
    use mohr_core::dem::{CellVectors, DemAssembly, Volume, read};
    let dir = std::path::PathBuf::from(
        std::env::var("MOHR_LAMMPS_FIXTURES").expect("MOHR_LAMMPS_FIXTURES names a directory"),
    );
    let mut names: Vec<String> = std::fs::read_dir(&dir)
        .expect("a directory")
        .filter_map(|e| e.ok()?.file_name().into_string().ok())
        .filter_map(|n| n.strip_suffix("-contacts.csv").map(str::to_string))
        .collect();
    names.sort();
    for name in names {
        let cell = dir.join(format!("{name}-cell.json"));
        let text = std::fs::read_to_string(&cell).expect("the cell sidecar");
        let volume = Volume::Cell(
            CellVectors::from_json(&text, &cell.display().to_string()).expect("a cell"),
        );
        let data =
            read(&dir.join(format!("{name}-contacts.csv")), None, &volume).expect("a contact file");
        println!("## {name}\n");
        match data.assembly {
            DemAssembly::Two(a) => {
                let rules: Vec<Rule<2>> = [
                    "circle:8",
                    "circle:12",
                    "circle:16",
                    "circle:32",
                    "circle:64",
                ]
                .iter()
                .map(|n| circle(n).expect("rule").into_owned())
                .collect();
                measured::<2, 3>(&a, &paths::planar(stiffness::<2, 3>(&a), 40), &rules);
            }
            DemAssembly::Three(a) => {
                let rules: Vec<Rule<3>> = [
                    "lebedev:7",
                    "lebedev:9",
                    "lebedev:11",
                    "lebedev:17",
                    "lebedev:29",
                ]
                .iter()
                .map(|n| sphere(n).expect("rule").into_owned())
                .collect();
                measured::<3, 6>(&a, &paths::spatial(stiffness::<3, 6>(&a), 40), &rules);
            }
        }
    }
}
