//! Real packings made by LAMMPS (`tools/lammps/packings.py`, issue 11 point 1):
//! on every fixture in `tests/fixtures/lammps/`, mohr's eq. 12 stress equals
//! LAMMPS's own virial stress to a tolerance derived from the printed
//! precision, and the packing is in the state its provenance claims (number of
//! particles, radius ratio, coordination number, static equilibrium, fabric
//! anisotropy).
//!
//! # The tolerance of the stress comparison
//! The script prints every float of the contact CSV as `%.9e` (ten significant
//! digits; the test checks that format), so each printed number is
//! $\tilde x = x(1+\delta)$ with $|\delta| \le p = \tfrac12 10^{-9}$, and
//! parsing it to a double adds $\varepsilon/2$. A term of eq. 12 is a product
//! $l_a f_b$ of two such numbers, so its relative error is at most
//! $2p + p^2 + 2\varepsilon$. mohr sums the $N_c$ terms in one order and
//! LAMMPS in another, each within $\gamma_{N_c}\sum_c|l_a f_b|$
//! ($\gamma_n = n\varepsilon/(1-n\varepsilon)$); LAMMPS's virial force and the
//! force it reports per pair (`compute pair/local`, normal plus tangential
//! part, added in the script) come from two evaluations of the same formula, a
//! difference of a few $\varepsilon$ per term, bounded here by $16\varepsilon$.
//! The volume is the product of the cell lengths in both codes (printed
//! exactly, as shortest round-trip decimals), a rounding or two apart, and
//! serde_json's default parser may read LAMMPS's stored stress one ulp off:
//! $4\varepsilon|\sigma_{ab}|$ covers both. Hence, with
//! $S_{ab} = \frac1V\sum_c|\tilde l_a\tilde f_b|$ from the file (the factor
//! $1+3p$ turns it into a bound on the exact sum),
//! $$|\sigma^{\rm mohr}_{ab} - \sigma^{\rm LAMMPS}_{ab}| \le
//! \bigl(2p + p^2 + 18\varepsilon + 2\gamma_{N_c}\bigr)(1+3p)\,S_{ab}
//! + 4\varepsilon|\sigma^{\rm LAMMPS}_{ab}|.$$
//!
//! # Which component
//! LAMMPS tallies the virial with `ev_tally_xyz`: its off-diagonal $P_{ab}$
//! ($a<b$) is $\frac1V\sum_c l_a f_{2,b}$ (not the symmetric part), and the
//! script stores $\sigma^{\rm LAMMPS}_{ab} = -P_{ab}$ (tension positive). In
//! mohr's unsymmetrized sum $\frac1V\sum_c\mathbf f\otimes\mathbf l$ with
//! $\mathbf f = -\mathbf f_2$ that is the entry $(b, a)$; the diagonal is the
//! same in both and in the symmetric stress of eq. 12. The skew part is the
//! net torque of the contacts over $V$, zero in static equilibrium: it is
//! checked to be small on its own.

use mohr_core::Tensor2;
use mohr_core::dem::{self, CellVectors, DemAssembly, DemData, Volume};
use mohr_core::granular::Assembly;
use serde_json::Value;
use std::collections::HashMap;
use std::path::{Path, PathBuf};

/// The four packings (used by `network.rs` too).
pub(crate) const FIXTURES: [&str; 4] = ["spheres-iso", "spheres-tri", "discs-iso", "discs-tri"];

fn dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/fixtures/lammps")
}

fn json(path: &Path) -> Value {
    let text = std::fs::read_to_string(path).expect("fixture JSON");
    serde_json::from_str(&text).expect("valid JSON")
}

/// The fixture `name`: the contacts read with their cell, LAMMPS's record, and
/// the provenance of its dimension.
pub(crate) fn load(name: &str) -> (DemData, Value, Value) {
    let cell = dir().join(format!("{name}-cell.json"));
    let cell = CellVectors::from_json(
        &std::fs::read_to_string(&cell).expect("cell sidecar"),
        &cell.display().to_string(),
    )
    .expect("cell");
    let csv = dir().join(format!("{name}-contacts.csv"));
    let data = dem::read(&csv, None, &Volume::Cell(cell)).expect("contacts read");
    let lammps = json(&dir().join(format!("{name}-lammps.json")));
    let stem = name.split('-').next().expect("stem");
    let provenance = json(&dir().join(format!("{stem}-provenance.json")));
    (data, lammps, provenance)
}

fn num(v: &Value) -> f64 {
    v.as_f64().expect("a number")
}

/// `(LAMMPS component name, row, column)` of mohr's unsymmetrized stress
/// that equals it (see the module docs).
fn components(dim: usize) -> Vec<(&'static str, usize, usize)> {
    if dim == 2 {
        vec![("xx", 0, 0), ("yy", 1, 1), ("xy", 1, 0)]
    } else {
        vec![
            ("xx", 0, 0),
            ("yy", 1, 1),
            ("zz", 2, 2),
            ("xy", 1, 0),
            ("xz", 2, 0),
            ("yz", 2, 1),
        ]
    }
}

/// The bound of the module docs on $|\sigma^{\rm mohr}_{ab} - \sigma^{\rm LAMMPS}_{ab}|$.
fn tolerance<const D: usize>(a: &Assembly<D>, row: usize, col: usize, lammps: f64, p: f64) -> f64 {
    let eps = f64::EPSILON;
    let n = a.contacts().len() as f64;
    let gamma = n * eps / (1.0 - n * eps);
    let s: f64 = a
        .contacts()
        .iter()
        .map(|c| (c.branch()[col] * c.force_on_particle2().expect("force")[row]).abs())
        .sum::<f64>()
        / a.volume();
    (2.0 * p + p * p + 18.0 * eps + 2.0 * gamma) * (1.0 + 3.0 * p) * s + 4.0 * eps * lammps.abs()
}

/// Compares mohr's stress with LAMMPS's; returns the largest ratio
/// error/tolerance and the largest error relative to $\max_{ab}|\sigma^{\rm LAMMPS}_{ab}|$.
fn compare<const D: usize>(name: &str, a: &Assembly<D>, lammps: &Value) -> (f64, f64) {
    let p = num(&lammps["printed_relative_precision"]);
    assert_eq!(p, 5e-10, "{name}: the CSV is printed as %.9e");
    let v = num(&lammps["volume"]);
    assert!(
        (v - a.volume()).abs() <= 4.0 * f64::EPSILON * v,
        "{name}: V {v} vs {}",
        a.volume()
    );
    let stress = a.stress().expect("every contact has a force");
    let (mut worst, mut largest, mut scale) = (0.0_f64, 0.0_f64, 0.0_f64);
    for (comp, row, col) in components(D) {
        let theirs = num(&lammps["stress"][comp]);
        let ours = stress.full[(row, col)];
        let tol = tolerance(a, row, col, theirs, p);
        let err = (ours - theirs).abs();
        assert!(
            err <= tol,
            "{name} σ_{comp}: mohr {ours:e}, LAMMPS {theirs:e}, |Δ| {err:e} > {tol:e}"
        );
        if row == col {
            assert_eq!(stress.sym[(row, col)], ours, "{name}: diagonal of eq. 12");
        }
        worst = worst.max(err / tol);
        largest = largest.max(err);
        scale = scale.max(theirs.abs());
    }
    // Compressed: every normal stress negative (tension positive).
    for i in 0..D {
        assert!(
            stress.sym[(i, i)] < 0.0,
            "{name}: σ_{i}{i} = {}",
            stress.sym[(i, i)]
        );
    }
    (worst, largest / scale)
}

#[test]
fn mohr_stress_equals_lammps_stress_on_every_fixture() {
    for name in FIXTURES {
        let (data, lammps, _) = load(name);
        assert_eq!(num(&lammps["dimension"]) as usize, data.dim(), "{name}");
        let (worst, relative) = match &data.assembly {
            DemAssembly::Two(a) => compare(name, a, &lammps),
            DemAssembly::Three(a) => compare(name, a, &lammps),
        };
        eprintln!("{name}: largest |Δσ| = {relative:.2e}·max|σ|, {worst:.3e} of its tolerance");
    }
}

#[test]
fn every_float_of_the_fixtures_is_printed_with_ten_significant_digits() {
    for name in FIXTURES {
        let csv = std::fs::read_to_string(dir().join(format!("{name}-contacts.csv"))).expect("csv");
        let mut lines = csv.lines();
        let header: Vec<&str> = lines.next().expect("header").split(',').collect();
        for line in lines {
            for (field, col) in line.split(',').zip(&header) {
                if matches!(*col, "id1" | "id2" | "kn" | "kt") {
                    continue;
                }
                let mantissa = field.split('e').next().expect("mantissa");
                let digits = mantissa.trim_start_matches('-').split('.').nth(1);
                assert_eq!(
                    digits.map(str::len),
                    Some(9),
                    "{name}: `{field}` in column {col} is not %.9e"
                );
            }
        }
    }
}

/// The force balance $\max_p|\sum_{c\ni p}\mathbf f_c| / \overline{|\mathbf f|}$
/// from the CSV (`id1,id2` given: the force on particle 2 is $\mathbf f_2$, on
/// particle 1 $-\mathbf f_2$), and $\max_p\sum_{c\ni p}|\mathbf f_c| / \overline{|\mathbf f|}$,
/// which bounds how far the printing moves it: each printed force is off by at
/// most $p|\mathbf f|$ (and $\varepsilon$ from the sum), so the ratio moves by at
/// most $2p$ times this second number (numerator and mean both move).
fn balance<const D: usize>(a: &Assembly<D>) -> (f64, f64) {
    let mut net: HashMap<u64, (mohr_core::Vector<D>, f64)> = HashMap::new();
    let mut total = 0.0;
    for c in a.contacts() {
        let [i, j] = c.ids().expect("ids");
        let f = *c.force_on_particle2().expect("force");
        let (fj, sj) = net
            .entry(j)
            .or_insert((mohr_core::Vector::<D>::zeros(), 0.0));
        *fj += f;
        *sj += f.norm();
        let (fi, si) = net
            .entry(i)
            .or_insert((mohr_core::Vector::<D>::zeros(), 0.0));
        *fi -= f;
        *si += f.norm();
        total += f.norm();
    }
    let mean = total / a.contacts().len() as f64;
    let max =
        |g: fn(&(mohr_core::Vector<D>, f64)) -> f64| net.values().map(g).fold(0.0, f64::max) / mean;
    (max(|(v, _)| v.norm()), max(|(_, s)| *s))
}

/// $\|\operatorname{dev}\mathbf F\|$ of the fabric $\mathbf F = \frac1{N_c}\sum_c\mathbf n\otimes\mathbf n$ (eq. 6 over the contacts).
fn fabric_deviator<const D: usize>(a: &Assembly<D>) -> f64 {
    let n = a.contacts().len() as f64;
    let f = a.contacts().iter().fold(Tensor2::<D>::zeros(), |acc, c| {
        let n = c.normal();
        acc + n * n.transpose()
    }) / n;
    let dev = f - Tensor2::<D>::identity() * (f.trace() / D as f64);
    dev.norm()
}

fn state<const D: usize>(
    name: &str,
    a: &Assembly<D>,
    data: &DemData,
    lammps: &Value,
    prov: &Value,
) {
    let params = &prov["parameters"];
    let particles = num(&params["particles"]) as usize;
    assert_eq!(num(&lammps["particles"]) as usize, particles, "{name}");
    assert_eq!(
        num(&lammps["contacts"]) as usize,
        a.contacts().len(),
        "{name}"
    );
    // Every id is a particle of the packing; those with contacts are the ones claimed.
    for c in a.contacts() {
        let [i, j] = c.ids().expect("ids");
        assert!((1..=particles as u64).contains(&i) && (1..=particles as u64).contains(&j));
    }
    let touching = a.particles().expect("ids given");
    assert_eq!(
        touching,
        num(&lammps["particles_with_contacts"]) as usize,
        "{name}"
    );
    assert!(touching <= particles);
    // Z = 2 N_c / N_p over all particles (rattlers included), as claimed.
    let z = 2.0 * a.contacts().len() as f64 / particles as f64;
    assert_eq!(z, num(&lammps["coordination_number"]), "{name}: Z");
    // The polydispersity: radius ratio at least 2, inside the generated range.
    let [_, r_min, r_max] = data.radii.expect("r1,r2 given");
    let p = num(&lammps["printed_relative_precision"]);
    assert!(
        r_max / r_min >= 2.0,
        "{name}: radius ratio {}",
        r_max / r_min
    );
    assert!(
        r_min >= num(&params["radius_min"]) * (1.0 - p),
        "{name}: r_min {r_min}"
    );
    assert!(
        r_max <= num(&params["radius_max"]) * (1.0 + p),
        "{name}: r_max {r_max}"
    );
    assert!(
        (r_min / num(&lammps["radius_min"]) - 1.0).abs() <= p,
        "{name}"
    );
    assert!(
        (r_max / num(&lammps["radius_max"]) - 1.0).abs() <= p,
        "{name}"
    );
    // Static equilibrium: the criterion of the provenance, from the printed
    // forces (their rounding moves the ratio by ~p·Z, far below it).
    let (b, spread) = balance(a);
    let criterion = num(&params["balance_criterion"]);
    assert!(b < criterion, "{name}: force balance {b:e} ≥ {criterion:e}");
    let claimed = num(&lammps["balance"]);
    let slack = 2.0 * (p + 4.0 * f64::EPSILON) * spread;
    assert!(
        (b - claimed).abs() <= slack,
        "{name}: balance {b:e} vs {claimed:e} (±{slack:e})"
    );
    // Torque balance: the skew part of Σ f⊗l is the net contact torque.
    let s = a.stress().expect("forces");
    assert!(
        s.skew_ratio < criterion,
        "{name}: skew ratio {:e}",
        s.skew_ratio
    );
    // Fabric: ‖dev F‖ against the sampling scale of N_c independent uniform
    // directions, E‖dev F‖² = (1 − 1/D)/N_c. Isotropic: within 3 of those
    // scales; strongly anisotropic: beyond 5 (not a fluctuation of an
    // isotropic network). Printed too: ‖a‖ of the second-order expansion of
    // the contact density E(n) ∝ 1 + a:(n⊗n), a = D(D+2)/2 · dev F (Kanatani).
    let dev = fabric_deviator(a);
    let noise = ((1.0 - 1.0 / D as f64) / a.contacts().len() as f64).sqrt();
    let claimed = num(&lammps["fabric_deviator_norm"]);
    // Printing moves each normal by ≤ 2p + ε, each n⊗n by twice that (Frobenius),
    // so F, and ‖dev F‖ (1-Lipschitz in F), by ≤ 4p + 4ε < 1e-8.
    assert!(
        (dev - claimed).abs() <= 1e-8,
        "{name}: ‖dev F‖ {dev} vs {claimed}"
    );
    if name.ends_with("-iso") {
        assert!(
            dev <= 3.0 * noise,
            "{name}: ‖dev F‖ = {dev:.4} > 3·{noise:.4}"
        );
    } else {
        assert!(
            dev >= 5.0 * noise,
            "{name}: ‖dev F‖ = {dev:.4} < 5·{noise:.4}"
        );
    }
    eprintln!(
        "{name}: D = {D}, N_c = {}, Z = {z:.3}, r_max/r_min = {:.3}, balance {b:.2e}, skew {:.2e}, ‖dev F‖ = {dev:.4} = {:.1}·{noise:.4}, ‖a‖ = {:.3}",
        a.contacts().len(),
        r_max / r_min,
        s.skew_ratio,
        dev / noise,
        (D * (D + 2)) as f64 / 2.0 * dev
    );
}

#[test]
fn every_fixture_is_in_the_state_its_provenance_claims() {
    for name in FIXTURES {
        let (data, lammps, prov) = load(name);
        assert_eq!(num(&prov["parameters"]["dimension"]) as usize, data.dim());
        assert!(
            prov["lammps_version"].as_i64().is_some(),
            "{name}: LAMMPS version"
        );
        match &data.assembly {
            DemAssembly::Two(a) => state(name, a, &data, &lammps, &prov),
            DemAssembly::Three(a) => state(name, a, &data, &lammps, &prov),
        }
    }
}
