//! `mohr moduli`: convert among the elastic constants of the paper — (E, ν),
//! (λ, μ), (K, G), the microplane moduli (C_N, C_T) of eqs. 41–44, the V–D–T
//! moduli (C_V, C_D, C_T), and the contact stiffnesses (k_N, k_T) of N
//! contacts of radius r in V (eqs. 22–25, Table 1).

use super::Failure;
use mohr_core::elasticity::moduli::VolumetricDeviatoricTangential;
use mohr_core::granular::{ContactStiffness, Packing};
use mohr_core::{Isotropic, NormalTangential, SplitError};
use serde_json::{Map, Value, json};

/// Arguments of `mohr moduli`: one input group, the target, the dimension.
#[derive(Debug, clap::Args)]
#[command(
    after_help = "Give exactly one input pair: --E --nu | --lambda --mu | --K --G | \
--CN --CT | --CV --CD --CT | --kN --kT (with --N --r --V).\n\
Examples:\n  mohr moduli --E 30000 --nu 0.2 --to microplane\n  \
mohr moduli --CN 50000 --CT 20833.3 --to engineering\n  \
mohr moduli --E 30000 --nu 0.3 --to vdt --eta 1\n  \
mohr moduli --E 30000 --nu 0.2 --to contact --N 5000 --r 0.5 --V 1000"
)]
pub struct Args {
    /// Young's modulus E (with --nu).
    #[arg(long = "E", allow_negative_numbers = true)]
    e: Option<f64>,
    /// Poisson's ratio ν (with --E).
    #[arg(long, allow_negative_numbers = true)]
    nu: Option<f64>,
    /// Lamé's first constant λ (with --mu).
    #[arg(long, allow_negative_numbers = true)]
    lambda: Option<f64>,
    /// Shear modulus μ (with --lambda).
    #[arg(long, allow_negative_numbers = true)]
    mu: Option<f64>,
    /// Bulk modulus K of dimension D, C:1 = D·K·1 (with --G).
    #[arg(long = "K", allow_negative_numbers = true)]
    k: Option<f64>,
    /// Shear modulus G (with --K).
    #[arg(long = "G", allow_negative_numbers = true)]
    g: Option<f64>,
    /// Microplane normal modulus C_N (with --CT).
    #[arg(long = "CN", allow_negative_numbers = true)]
    cn: Option<f64>,
    /// Microplane tangential modulus C_T (with --CN, or with --CV --CD).
    #[arg(long = "CT", allow_negative_numbers = true)]
    ct: Option<f64>,
    /// V–D–T volumetric modulus C_V (with --CD --CT).
    #[arg(long = "CV", allow_negative_numbers = true)]
    cv: Option<f64>,
    /// V–D–T deviatoric modulus C_D (with --CV --CT).
    #[arg(long = "CD", allow_negative_numbers = true)]
    cd: Option<f64>,
    /// Normal contact stiffness k_N (with --kT --N --r --V).
    #[arg(long = "kN", allow_negative_numbers = true)]
    kn: Option<f64>,
    /// Tangential contact stiffness k_T (with --kN --N --r --V).
    #[arg(long = "kT", allow_negative_numbers = true)]
    kt: Option<f64>,
    /// Number of contacts N of the packing (for k_N, k_T).
    #[arg(long = "N")]
    contacts: Option<usize>,
    /// Particle radius r, |l| = 2r (for k_N, k_T).
    #[arg(long, allow_negative_numbers = true)]
    r: Option<f64>,
    /// Volume V of the packing, the area in 2-D (for k_N, k_T).
    #[arg(long = "V", allow_negative_numbers = true)]
    volume: Option<f64>,
    /// Free ratio η = C_T/C_D of the V–D–T split (η = 1: C_D = C_T = 2μ).
    #[arg(long, default_value_t = 1.0, allow_negative_numbers = true)]
    eta: f64,
    /// Dimension: 3 (spheres) or 2 (discs; E, ν are then the plane-strain 3-D constants).
    #[arg(long, default_value = "3", value_parser = ["2", "3"])]
    dim: String,
    /// What to convert to.
    #[arg(long, default_value = "all",
          value_parser = ["all", "engineering", "lame", "bulk-shear", "microplane", "vdt", "contact"])]
    to: String,
    /// Output format.
    #[arg(long, default_value = "text", value_parser = ["text", "json"])]
    format: String,
}

/// `x` rounded to 12 significant digits, printed in its shortest form.
pub(crate) fn num(x: f64) -> String {
    let y: f64 = format!("{x:.11e}").parse().unwrap_or(x);
    if y != 0.0 && !(1e-4..1e9).contains(&y.abs()) {
        format!("{y:e}")
    } else {
        format!("{y}")
    }
}

/// One group of output: a title and named values, or why it is not available.
struct Group {
    key: &'static str,
    title: String,
    values: Result<Vec<(&'static str, f64)>, String>,
}

fn usage(e: impl ToString) -> Failure {
    Failure::usage(e.to_string())
}

/// The one input group given, as isotropic constants in dimension `D`.
fn input<const D: usize>(a: &Args) -> Result<(Isotropic, String), Failure> {
    let given = |name: &str, x: Option<f64>| x.map(|v| format!("{name} = {}", num(v)));
    let groups: [(&str, bool); 6] = [
        ("--E/--nu", a.e.is_some() || a.nu.is_some()),
        ("--lambda/--mu", a.lambda.is_some() || a.mu.is_some()),
        ("--K/--G", a.k.is_some() || a.g.is_some()),
        ("--CN/--CT", a.cn.is_some()),
        ("--CV/--CD/--CT", a.cv.is_some() || a.cd.is_some()),
        ("--kN/--kT", a.kn.is_some() || a.kt.is_some()),
    ];
    let chosen: Vec<&str> = groups.iter().filter(|g| g.1).map(|g| g.0).collect();
    match chosen.len() {
        0 if a.ct.is_some() => {
            return Err(usage(
                "--CT needs --CN (the N–T split) or --CV and --CD (the V–D–T split)",
            ));
        }
        0 => {
            return Err(usage(
                "give one input pair: --E --nu, --lambda --mu, --K --G, --CN --CT, --CV --CD --CT, or --kN --kT with --N --r --V",
            ));
        }
        1 => {}
        _ => {
            return Err(usage(format!(
                "give one input pair, not {}; e.g. --E 30000 --nu 0.2",
                chosen.join(" and ")
            )));
        }
    }
    let need =
        |x: Option<f64>, flag: &str| x.ok_or_else(|| usage(format!("{} needs {flag}", chosen[0])));
    let finite = |x: f64, flag: &str| {
        if !x.is_finite() {
            Err(usage(format!("{flag} = {x} must be a finite number")))
        } else if x != 0.0 && !x.is_normal() {
            Err(usage(format!(
                "{flag} = {x:e} is subnormal (0 < |x| < {:e}), where doubles lose their digits; give 0 or a magnitude of at least that (other units)",
                f64::MIN_POSITIVE
            )))
        } else {
            Ok(x)
        }
    };
    for (x, flag) in [
        (a.e, "--E"),
        (a.nu, "--nu"),
        (a.k, "--K"),
        (a.g, "--G"),
        (a.r, "--r"),
        (a.volume, "--V"),
    ] {
        if let Some(x) = x {
            finite(x, flag)?;
        }
    }
    let text = [
        given("E", a.e),
        given("ν", a.nu),
        given("λ", a.lambda),
        given("μ", a.mu),
        given("K", a.k),
        given("G", a.g),
        given("C_N", a.cn),
        given("C_V", a.cv),
        given("C_D", a.cd),
        given("C_T", a.ct),
        given("k_N", a.kn),
        given("k_T", a.kt),
    ]
    .into_iter()
    .flatten()
    .collect::<Vec<_>>()
    .join(", ");
    let iso =
        match chosen[0] {
            "--E/--nu" => Isotropic::from_young_poisson(need(a.e, "--E")?, need(a.nu, "--nu")?)
                .map_err(usage)?,
            "--lambda/--mu" => Isotropic::from_lame(
                finite(need(a.lambda, "--lambda")?, "--lambda")?,
                finite(need(a.mu, "--mu")?, "--mu")?,
            )
            .map_err(usage)?,
            "--K/--G" => Isotropic::from_bulk_shear::<D>(need(a.k, "--K")?, need(a.g, "--G")?)
                .map_err(usage)?,
            "--CN/--CT" => NormalTangential {
                c_n: finite(need(a.cn, "--CN")?, "--CN")?,
                c_t: finite(need(a.ct, "--CT")?, "--CT")?,
            }
            .to_isotropic_in::<D>(),
            "--CV/--CD/--CT" => VolumetricDeviatoricTangential {
                c_v: finite(need(a.cv, "--CV")?, "--CV")?,
                c_d: finite(need(a.cd, "--CD")?, "--CD")?,
                c_t: finite(need(a.ct, "--CT")?, "--CT")?,
            }
            .to_isotropic_in::<D>(),
            _ => {
                let k = ContactStiffness {
                    k_n: finite(need(a.kn, "--kN")?, "--kN")?,
                    k_t: finite(need(a.kt, "--kT")?, "--kT")?,
                };
                packing(a)?
                    .ok_or_else(|| usage("--kN/--kT need the packing --N, --r and --V"))?
                    .isotropic::<D>(&k)
            }
        };
    // Every input must give finite constants (no overflow, no digits lost
    // below the normal range) of a positive definite tensor (μ > 0, K > 0).
    representable(&[("λ", iso.lambda), ("μ", iso.mu)], &text)?;
    VolumetricDeviatoricTangential::from_isotropic_in::<D>(&iso, 1.0).map_err(usage)?;
    Ok((iso, text))
}

/// `Ok` if every value is finite and zero or normal; else the error naming
/// the first that is not and the input it came from.
fn representable(values: &[(&str, f64)], given: &str) -> Result<(), Failure> {
    match values
        .iter()
        .find(|(_, x)| !x.is_finite() || (*x != 0.0 && !x.is_normal()))
    {
        None => Ok(()),
        Some((name, x)) => Err(usage(format!(
            "{name} = {x:e} is not a representable result: the input {given} overflows or underflows in the conversion; give constants well inside the range of doubles (other units)"
        ))),
    }
}

fn packing(a: &Args) -> Result<Option<Packing>, Failure> {
    match (a.contacts, a.r, a.volume) {
        (None, None, None) => Ok(None),
        (Some(n), Some(r), Some(v)) => Packing::new(n, r, v).map(Some).map_err(usage),
        _ => Err(usage("the packing needs all of --N, --r and --V")),
    }
}

fn groups<const D: usize>(a: &Args, iso: &Isotropic) -> Result<Vec<Group>, Failure> {
    let g = |key, title: &str, values| Group {
        key,
        title: title.to_string(),
        values,
    };
    let nt = NormalTangential::from_isotropic_in::<D>(iso).map_err(|e| match (e, a.nu) {
        // Name the ν the user typed, not its round trip through (λ, μ).
        (SplitError::PoissonOutsideNt { .. }, Some(nu)) => SplitError::PoissonOutsideNt { nu },
        (e, _) => e,
    });
    let vdt = VolumetricDeviatoricTangential::from_isotropic_in::<D>(iso, a.eta).map_err(usage)?;
    let contact = match packing(a)? {
        Some(p) => p
            .stiffness_for::<D>(iso)
            .map(|k| vec![("k_N", k.k_n), ("k_T", k.k_t)])
            .map_err(|e| e.to_string()),
        None => Err("give --N, --r and --V for the contact stiffnesses".to_string()),
    };
    Ok(vec![
        g(
            "engineering",
            "Young's modulus, Poisson's ratio",
            // The E and ν typed, not their round trip through (λ, μ) (ν = 0.3
            // would come back as 0.30000000000000004).
            Ok(vec![
                ("E", a.e.unwrap_or_else(|| iso.young())),
                ("nu", a.nu.unwrap_or_else(|| iso.poisson())),
            ]),
        ),
        g(
            "lame",
            "Lamé constants",
            Ok(vec![("lambda", iso.lambda), ("mu", iso.mu)]),
        ),
        g(
            "bulk-shear",
            &format!("bulk and shear modulus (K of dimension {D})"),
            Ok(vec![("K", iso.bulk::<D>()), ("G", iso.shear())]),
        ),
        g(
            "microplane",
            "microplane moduli, N–T split (eqs. 43–44)",
            nt.map(|c| vec![("C_N", c.c_n), ("C_T", c.c_t)])
                .map_err(|e| e.to_string()),
        ),
        g(
            "vdt",
            &format!(
                "microplane moduli, V–D–T split (η = C_T/C_D = {})",
                num(a.eta)
            ),
            Ok(vec![("C_V", vdt.c_v), ("C_D", vdt.c_d), ("C_T", vdt.c_t)]),
        ),
        g(
            "contact",
            "contact stiffnesses, k = D·V/(4·N·r²)·C (eqs. 24–25)",
            contact,
        ),
    ])
}

fn convert<const D: usize>(a: &Args) -> Result<(), Failure> {
    let (iso, given) = input::<D>(a)?;
    let all = groups::<D>(a, &iso)?;
    for g in &all {
        if let Ok(values) = &g.values {
            representable(values, &given)?;
        }
    }
    let chosen: Vec<&Group> = all
        .iter()
        .filter(|g| a.to == "all" || g.key == a.to)
        .collect();
    if let (false, Some(Err(e))) = (a.to == "all", chosen.first().map(|g| &g.values)) {
        return Err(Failure::usage(e.clone()));
    }
    let text = if a.format == "json" {
        let mut out = Map::new();
        out.insert("dim".into(), json!(D));
        out.insert("input".into(), json!(given));
        for g in &chosen {
            let v = match &g.values {
                Ok(vals) => {
                    Value::Object(vals.iter().map(|(k, x)| ((*k).into(), json!(x))).collect())
                }
                Err(e) => json!({ "error": e }),
            };
            out.insert(g.key.into(), v);
        }
        serde_json::to_string_pretty(&Value::Object(out))
            .map_err(|e| Failure::runtime(e.to_string()))?
            + "\n"
    } else {
        let mut s = format!("input (D = {D}): {given}\n");
        for g in &chosen {
            match &g.values {
                Ok(vals) => {
                    let vals: Vec<String> = vals
                        .iter()
                        .map(|(k, x)| {
                            format!(
                                "{} = {}",
                                k.replace("nu", "ν")
                                    .replace("lambda", "λ")
                                    .replace("mu", "μ"),
                                num(*x)
                            )
                        })
                        .collect();
                    s += &format!("{}: {}\n", g.title, vals.join(", "));
                }
                Err(e) => s += &format!("{}: not available: {e}\n", g.title),
            }
        }
        s
    };
    super::print_out(&text)
}

/// Converts and prints; bad or out-of-range input exits 2 with the typed error's message.
pub fn run(args: &Args) -> Result<(), Failure> {
    match args.dim.as_str() {
        "2" => convert::<2>(args),
        _ => convert::<3>(args),
    }
}
