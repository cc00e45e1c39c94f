//! The plastic response of calibrated anisotropic microplane models against
//! the discrete network (`mohr_verify::plastic`), on seeded random anisotropic
//! networks in D = 2 and 3: what the math guarantees is asserted (the first
//! step's identity for an exact calibration when the step is elastic, to the
//! bound 2κ·1e-12 derived in `first_step_tolerance`; finite figures;
//! Kuhn–Tucker of both models after every step, Φ to 1e-12 of the traction
//! scale as in `evidence::kuhn_tucker`), the rest is printed
//! (`cargo test -p mohr-verify --test spec plastic:: -- --nocapture`).

use mohr_core::driver::LoadPath;
use mohr_core::granular::Assembly;
use mohr_core::plasticity::Flow;
use mohr_core::{Dim, MandelDim};
use mohr_quadrature::{Rule, circle, sphere};
use mohr_verify::plastic::{
    Calibration, PlasticConvergence, anisotropic_network, compare, paths, render,
};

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

/// The rules called `names`, looked up by `get`.
fn rules<const D: usize>(names: &[&str], get: fn(&str) -> Rule<D>) -> Vec<Rule<D>> {
    names.iter().map(|n| get(n)).collect()
}

fn sphere_rule(name: &str) -> Rule<3> {
    sphere(name).expect("rule").into_owned()
}

fn circle_rule(name: &str) -> Rule<2> {
    circle(name).expect("rule").into_owned()
}

/// The generated networks' rules: the first four of each list (the last,
/// largest, only on the fixtures).
const SPHERE_RULES: &[&str] = paths::SPHERE_RULES.split_at(4).0;
const CIRCLE_RULES: &[&str] = paths::CIRCLE_RULES.split_at(4).0;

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
    let a = anisotropic_network::<3>(1000, 11).expect("a network");
    measured::<3, 6>(
        &a,
        &paths::spatial(stiffness::<3, 6>(&a), 20),
        &rules(SPHERE_RULES, sphere_rule),
    );
}

#[test]
fn calibrated_discs_against_the_network() {
    let a = anisotropic_network::<2>(800, 5).expect("a network");
    measured::<2, 3>(
        &a,
        &paths::planar(stiffness::<2, 3>(&a), 20),
        &rules(CIRCLE_RULES, circle_rule),
    );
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
                let r = rules(&paths::CIRCLE_RULES, circle_rule);
                measured::<2, 3>(&a, &paths::planar(stiffness::<2, 3>(&a), 40), &r);
            }
            DemAssembly::Three(a) => {
                let r = rules(&paths::SPHERE_RULES, sphere_rule);
                measured::<3, 6>(&a, &paths::spatial(stiffness::<3, 6>(&a), 40), &r);
            }
        }
    }
}

/// The law is scale-free (Y = 0, H = 0: Φ = ‖s_T‖ + tanφ s_N is positively
/// homogeneous of degree one), so a force law and a stress law are one law:
/// every stiffness of the network times 4 (a power of two, so the scaling
/// itself is exact) gives the same strains and branches and 4 times the
/// stresses, along every path, for the discrete model and for a calibrated one.
#[test]
fn the_law_is_scale_free() {
    use mohr_core::driver::{Options, drive};
    use mohr_core::granular::Contact;
    use mohr_core::network::{Network, Order, calibration};
    use mohr_core::plasticity::{Law, Model};
    let a = anisotropic_network::<3>(300, 2).expect("a network");
    let scaled = Assembly::new(
        a.contacts()
            .iter()
            .map(|c| {
                let (k_n, k_t) = c.stiffness().expect("stiffnesses");
                Contact::new(*c.branch()).and_then(|x| x.with_stiffness(4.0 * k_n, 4.0 * k_t))
            })
            .collect::<Result<Vec<_>, _>>()
            .expect("contacts"),
        a.volume(),
    )
    .expect("an assembly");
    let law = Law::coulomb(1.0, 1.0, 30.0, Flow::NonAssociated).expect("a law");
    let rule = sphere_rule("lebedev:11");
    let microplane = |a: &Assembly<3>| {
        let fabric = Network::new(a).expect("a network").fabric();
        let moduli = calibration::from_expansion(&fabric, Order::Four, &rule).expect("moduli");
        Model::<3, 6>::microplane_directional(moduli, law).expect("a model")
    };
    let models = [
        (
            Model::<3, 6>::from_network(&a, law).expect("a model"),
            Model::<3, 6>::from_network(&scaled, law).expect("a model"),
        ),
        (microplane(&a), microplane(&scaled)),
    ];
    for path in paths::spatial(stiffness::<3, 6>(&a), 10) {
        // The triaxial path's pressure is scaled with the stiffnesses.
        let mut path4 = path.clone();
        for s in &mut path4.segments {
            s.stress.values_mut().for_each(|x| *x *= 4.0);
        }
        for (one, four) in &models {
            let run = |m: &Model<3, 6>, p: &LoadPath| {
                let mut branches = Vec::new();
                let mut keep =
                    |_: &_, s: &mohr_core::plasticity::State<3>| branches.push(s.branch.clone());
                let h = drive(m, p, &Options::default(), Some(&mut keep)).expect("runs");
                (h, branches)
            };
            let ((h1, b1), (h4, b4)) = (run(one, &path), run(four, &path4));
            assert_eq!(b1, b4, "{}: branches", path.name);
            for (r1, r4) in h1.records.iter().zip(&h4.records) {
                let scale = r1.stress.norm().max(f64::MIN_POSITIVE);
                assert!(
                    (r4.stress - r1.stress * 4.0).norm() <= 1e-12 * 4.0 * scale,
                    "{}: stress",
                    path.name
                );
                assert!(
                    (r4.strain - r1.strain).norm() <= 1e-12 * r1.strain.norm(),
                    "{}: strain",
                    path.name
                );
            }
        }
    }
}

/// A path without steps is an error, not a panic.
#[test]
fn a_path_without_steps_is_refused() {
    let a = anisotropic_network::<2>(50, 1).expect("a network");
    let empty = LoadPath {
        name: "empty".to_string(),
        dim: Some(2),
        segments: Vec::new(),
    };
    let result = compare::<2, 3>(
        &a,
        30.0,
        Flow::NonAssociated,
        &[empty],
        &rules(CIRCLE_RULES, circle_rule),
        &Calibration::ALL,
    );
    println!("{result:?}");
    assert!(result.is_err());
}
