//! The plastic stress against an independent reference written straight
//! from the paper's compression-positive formulas (eqs. 59–66), so that a
//! sign or factor error in the kernel cannot hide behind tests that compare
//! the kernel with itself (finite differences, Table 2, objectivity).
//!
//! Reference, per plane from the virgin state, in the paper's variables
//! ($p = -\sigma_N$ compression positive): trial $p = -C_N\varepsilon_N$,
//! $\boldsymbol\sigma_T = C_T\boldsymbol\varepsilon_T$;
//! $\Phi = \lVert\boldsymbol\sigma_T\rVert - \tan\varphi\,p - Y$ (eq. 61);
//! $\nu_N = \partial\Phi/\partial p = -\tan\varphi$, $\mu_N = \nu_N$ (associated) or 0;
//! $h = \nu_N C_N\mu_N + C_T$ (eq. 66); $\Delta\gamma = \Phi/h$; the plane slides
//! while $C_T\Delta\gamma \le \lVert\boldsymbol\sigma_T\rVert$, else it opens
//! (zero shear, $p = -Y/\tan\varphi$, the documented apex policy).
//!
//! Tolerance: each side is ≤ 20 flops on data of scale $C_N|\varepsilon|$, so
//! they agree to a few ulp of that scale; 1e-14 relative leaves a factor ~45.

use mohr_core::driver::{Options, drive, standard};
use mohr_core::plasticity::{ContactGroup, Flow, Law, Model3};
use mohr_core::tensor::mandel::{self, MandelVector};
use mohr_core::tensor::tensor2::{dyad, sym};
use mohr_core::{Material, Tensor2, Vector};

const TOL: f64 = 1e-14;

/// `(σ_N, σ_T)` of one plane from the virgin state (tension positive out).
fn reference(law: &Law, assoc: bool, en: f64, et: Vector<3>) -> (f64, Vector<3>) {
    let (kn, kt, tan, y) = (law.k_n(), law.k_t(), law.tan_phi(), law.yield_stress());
    let p_tr = -kn * en;
    let st = et * kt;
    let r = st.norm();
    let phi = r - tan * p_tr - y;
    if phi <= 0.0 {
        return (-p_tr, st);
    }
    let (nu_n, mu_n) = (-tan, if assoc { -tan } else { 0.0 });
    let dg = phi / (nu_n * kn * mu_n + kt);
    if kt * dg <= r {
        (-(p_tr - kn * mu_n * dg), st * ((r - kt * dg) / r))
    } else {
        (y / tan, Vector::<3>::zeros())
    }
}

fn law(nu: f64, y: f64, flow: Flow) -> Law {
    Material::new(30_000.0, nu, 30.0)
        .with_yield(y)
        .with_flow(flow)
        .law()
        .expect("valid law")
}

/// A deterministic stream in [-1, 1) (no RNG crate needed for a reference test).
fn stream(mut seed: u64) -> impl FnMut() -> f64 {
    move || {
        seed = seed
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        ((seed >> 11) as f64 / (1u64 << 53) as f64) * 2.0 - 1.0
    }
}

#[test]
fn one_plane_matches_the_paper_formulas_on_every_branch() {
    let n = Vector::<3>::new(0.48, 0.6, 0.64);
    // an orthonormal tangent pair of n
    let t1 = Vector::<3>::new(0.6, -0.48, 0.0).normalize();
    let t2 = n.cross(&t1);
    let mut rnd = stream(12345);
    for assoc in [false, true] {
        for y in [0.0, 3.0] {
            let law = law(
                0.2,
                y,
                if assoc {
                    Flow::Associated
                } else {
                    Flow::NonAssociated
                },
            );
            // one direction with a = b = 1 (eq. 67 with D·w = 1; one plane's
            // weight does not sum to one, so it is built as an assembly)
            let plane = ContactGroup {
                normal: n.into(),
                length: 1.0,
                multiplicity: 1.0,
            };
            let model = Model3::assembly(&[plane], 1.0, law).expect("one plane");
            let mut branches = [0usize; 3];
            for _ in 0..4000 {
                let en = rnd() * 1e-3;
                let et = (t1 * rnd() + t2 * rnd()) * 1e-3;
                // ε with ε·n = ε_N n + ε_T: ε = ε_N N + 2 [ε_T ⊗ n]^sym
                let eps: Tensor2<3> = dyad(&n, &n) * en + sym(&dyad(&et, &n)) * 2.0;
                let from = model.initial_state();
                let mut to = model.initial_state();
                let s = mandel::to_tensor2::<3, 6>(&model.stress(
                    &from,
                    &mandel::from_tensor2(&eps),
                    &mut to,
                ));
                // b = D·w = 1: σ = [t⊗n]^sym, so n·σ·n = σ_N and σ·n − σ_N n = σ_T / 2
                let s_n = n.dot(&(s * n));
                let s_t = (s * n - n * s_n) * 2.0;
                let (r_n, r_t) = reference(&law, assoc, en, et);
                let scale = law.k_n() * 1e-3;
                let err = ((s_n - r_n).abs() + (s_t - r_t).norm()) / scale;
                assert!(
                    err <= TOL,
                    "assoc={assoc} Y={y} e_N={en:e} e_T={et:?}: σ_N {s_n} vs {r_n}, σ_T {s_t:?} vs {r_t:?}"
                );
                // never a reversed tangential traction
                assert!(
                    s_t.dot(&et) >= -TOL * scale * et.norm(),
                    "tangential traction reversed"
                );
                let k = if r_t.norm() == 0.0 && et.norm() > 0.0 {
                    2
                } else if (r_t - et * law.k_t()).norm() > 0.0 {
                    1
                } else {
                    0
                };
                branches[k] += 1;
            }
            // the random cases exercise elastic, sliding and open planes alike
            assert!(
                branches.iter().all(|&c| c > 100),
                "assoc={assoc} Y={y}: branches {branches:?}"
            );
        }
    }
}

#[test]
fn plane_strain_compression_stress_matches_the_independent_reference() {
    // With Y = 0 and a proportional path from the virgin state each plane's
    // response depends on the final strain only, so the driver's last stress
    // must equal the reference applied once to the last strain.
    for rule in ["bazant-oh:21", "icosahedral:61", "lebedev:41"] {
        let r = mohr_quadrature::registry::sphere(rule).expect("rule");
        let dirs = r.directions().expect("antipodal");
        let pts: Vec<(Vector<3>, f64)> = dirs
            .iter()
            .map(|(p, w)| (Vector::<3>::from(*p), w))
            .collect();
        for nu in [0.0, 0.1, 0.2] {
            let law = law(nu, 0.0, Flow::NonAssociated);
            let model = Model3::microplane(pts.clone(), law).expect("model");
            let path = standard::plane_strain_uniaxial_compression(-2e-3, 20, 0);
            let h = drive(&model, &path, &Options::default(), None).expect("converges");
            let last = h.records.last().expect("steps");
            let e = mandel::to_tensor2::<3, 6>(&last.strain);
            let mut s = Tensor2::<3>::zeros();
            for (n, w) in &pts {
                let v = e * n;
                let en = n.dot(&v);
                let (sn, st) = reference(&law, false, en, v - n * en);
                s += sym(&dyad(&(n * sn + st), n)) * (3.0 * w);
            }
            let s_ref: MandelVector<6> = mandel::from_tensor2(&s);
            let err = (s_ref - last.stress).amax() / last.stress.amax();
            assert!(
                err <= 1e-13,
                "{rule} ν={nu}: driver stress differs from the reference by {err:e}"
            );
            // the lateral stress the path prescribes as zero is zero in the reference too
            assert!(
                s_ref[1].abs() <= 1e-8 * s_ref[0].abs(),
                "{rule} ν={nu}: σ22 = {}",
                s_ref[1]
            );
        }
    }
}
