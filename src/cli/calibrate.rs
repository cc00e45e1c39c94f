//! `mohr calibrate`: an anisotropic microplane model from a DEM contact
//! network (issue 11; the paper's closing "discrete values of a contact
//! distribution function"), in $D = 2$ or $3$ (from the file).
//!
//! It prints the network (contacts, volume, whether the directions are the
//! branch vectors or given contact normals), the weighted fabric tensors
//! $\mathbf F^{(2)}$, $\mathbf F^{(4)}$ of the three weightings (count,
//! $\|\mathbf l\|^2k_N/V$, $\|\mathbf l\|^2k_T/V$; [`mohr_core::network::fabric`]) with their
//! deviatoric (Kanatani) coefficients $\mathbf D_{(2)}$, $\mathbf D_{(4)}$
//! ([`mohr_core::network::expansion`]) and the anisotropy measures
//! $\|\operatorname{dev}\mathbf F^{(k)}\|/\|\mathbf F^{(k)}\|$, $k = 2, 4$ (Frobenius norms);
//! then both Voigt tensors in Mandel form: the network's (eq. 16, JSON key
//! `network_voigt`) and the calibrated model's (eq. 47 with
//! direction-dependent moduli, `model_voigt`,
//! [`mohr_core::network::model_voigt`]), with their relative difference
//! $\|\mathcal C_{mp} - \mathcal C\|_F/\|\mathcal C\|_F$.
//!
//! **Calibrations.** `--order K` (2, 4, 6): the order-$K$ expansion at the
//! rule's points ([`mohr_core::network::from_expansion`]); `--bins`: the
//! Voronoi binning ([`mohr_core::network::from_bins`]). For $K \ge 4$ on a
//! rule of certified degree $\ge K + 4$ ([`mohr_core::network::required_degree`])
//! the two tensors are equal up to rounding; on a rule of lower degree (or none
//! certified) the difference is a quadrature error, and a warning on stderr
//! says so and names rules that suffice. For $K = 2$ the difference is the
//! truncation of the order-4 moments (zero only if $\operatorname{dev}\mathbf F^{(4)}$ of
//! both stiffness weightings vanish); for the binning it is the
//! discretisation of moving each contact to its cell's direction. Both are
//! stated as warnings too.
//!
//! **Errors (exit 2).** A rule of the other dimension; a truncated expansion
//! that is negative at a rule direction ([`mohr_core::network::NetworkError::NegativeExpansion`]:
//! use a higher order or `--bins`); a contact without `kn,kt`; any printed
//! number that is not finite (the exit-0 contract: every number printed is
//! finite). `--out CARD.toml` writes the material card
//! ([`super::card`]) that `mohr drive` reads.

use super::Failure;
use super::card::{self, Provenance};
use super::contacts::{VolumeArgs, volume};
use super::homogenize::{f, finite, matrix, rows};
use mohr_core::dem::{self, DemAssembly, DemData};
use mohr_core::granular::Assembly;
use mohr_core::microplane::DirectionalModuli;
use mohr_core::network::fabric::mandel4;
use mohr_core::network::{
    Calibration, DirectionSource, Expansion, Moments, Network, Order, SymmetricTensor, model_voigt,
    relative_difference, required_degree,
};
use mohr_core::tensor::mandel::{self, Dim, MandelDim};
use mohr_quadrature::{Rule, registry};
use serde_json::{Value, json};
use std::path::PathBuf;

/// Arguments of `mohr calibrate`.
#[derive(Debug, clap::Args)]
#[command(group(clap::ArgGroup::new("calibration").required(true).args(["order", "bins"])))]
#[command(
    after_help = "The CSV is that of `mohr homogenize` with kn,kt for every contact; \
optional nx,ny[,nz] contact normals replace the branch directions. No z columns: 2-D, \
and the rule must be on the circle (circle:N); else on the sphere.\n\
Examples:\n  mohr calibrate contacts.csv --volume 1000 --rule lebedev:9 --order 4\n  \
mohr calibrate contacts.csv --cell cell.json --rule lebedev:17 --bins --out card.toml\n  \
mohr calibrate discs.csv --volume 400 --rule circle:32 --order 6 --format json"
)]
pub struct Args {
    /// The contact CSV (with kn,kt).
    file: PathBuf,
    /// The volume: --volume, --cell or --cell-vector.
    #[command(flatten)]
    volume: VolumeArgs,
    /// Particle positions id,x,y[,z], to rebuild branch vectors from id1,id2 (with a periodic cell).
    #[arg(long)]
    positions: Option<PathBuf>,
    /// The rule whose points carry the moduli (`mohr rules list`): on the sphere for a 3-D network, on the circle for a 2-D one.
    #[arg(long)]
    rule: String,
    /// Calibration (a): the deviatoric expansion of this order at the rule's points.
    #[arg(long, value_parser = ["2", "4", "6"])]
    order: Option<String>,
    /// Calibration (b): the Voronoi binning of the contacts on the rule's points.
    #[arg(long)]
    bins: bool,
    /// Output format.
    #[arg(long, default_value = "text", value_parser = ["text", "json"])]
    format: String,
    /// Write the material card (TOML) for `mohr drive` here; replaces only a card mohr wrote.
    #[arg(long)]
    out: Option<PathBuf>,
}

/// The rule `name` in $D$ dimensions, or the error naming the fix.
trait Registry<const D: usize> {
    fn rule(name: &str) -> Result<std::borrow::Cow<'static, Rule<D>>, Failure>;
    fn rules() -> &'static [Rule<D>];
}

struct On;

impl Registry<3> for On {
    fn rule(name: &str) -> Result<std::borrow::Cow<'static, Rule<3>>, Failure> {
        registry::sphere(name).map_err(|e| match registry::circle(name) {
            Ok(_) => Failure::usage(format!(
                "--rule {name} is a rule on the circle (2-D), but the network is 3-D (it has z columns); give a rule on the sphere, e.g. lebedev:9 (`mohr rules list`)"
            )),
            Err(_) => Failure::usage(format!("--rule {name}: {e}")),
        })
    }
    fn rules() -> &'static [Rule<3>] {
        registry::sphere_rules()
    }
}

impl Registry<2> for On {
    fn rule(name: &str) -> Result<std::borrow::Cow<'static, Rule<2>>, Failure> {
        registry::circle(name).map_err(|e| match registry::sphere(name) {
            Ok(_) => Failure::usage(format!(
                "--rule {name} is a rule on the sphere (3-D), but the network is 2-D (no z columns); give a rule on the circle, e.g. circle:32 (`mohr rules list`)"
            )),
            Err(_) => Failure::usage(format!("--rule {name}: {e}")),
        })
    }
    fn rules() -> &'static [Rule<2>] {
        registry::circle_rules()
    }
}

/// The three smallest built-in rules (fewest points) of certified degree at
/// least `degree` with positive weights, by name.
fn sufficient<const D: usize>(rules: &[Rule<D>], degree: u32) -> Vec<String> {
    let mut ok: Vec<&Rule<D>> = rules
        .iter()
        .filter(|r| r.meta().degree.is_some_and(|p| p >= degree) && r.is_positive())
        .collect();
    ok.sort_by_key(|r| r.len());
    ok.iter().take(3).map(|r| r.meta().name.clone()).collect()
}

/// A symmetric tensor of order 2 as a $D\times D$ array.
fn square<const D: usize>(t: Option<&SymmetricTensor<D>>) -> Value {
    json!(
        (0..D)
            .map(|i| (0..D)
                .map(|j| t.and_then(|t| t.get(&[i, j])).unwrap_or(0.0))
                .collect::<Vec<_>>())
            .collect::<Vec<_>>()
    )
}

/// The fabric of one weighting: $\mathbf F^{(2)}$, $\mathbf F^{(4)}$ (Mandel),
/// $D_0$, $\mathbf D_{(2)}$, $\mathbf D_{(4)}$ and the anisotropy measures.
fn weighting<const D: usize, const M: usize>(m: &Moments<D>) -> Result<Value, Failure>
where
    Dim<D>: MandelDim<M>,
{
    let e = Expansion::new(m, Order::Four);
    let zero = |k| SymmetricTensor::<D>::zeros(k);
    let (f2, f4) = (
        m.moment(2).cloned().unwrap_or_else(|| zero(2)),
        m.moment(4).cloned().unwrap_or_else(|| zero(4)),
    );
    let (r2, r4) = (f2.relative_deviator(), f4.relative_deviator());
    let d2 = e.tensor(2).cloned().unwrap_or_else(|| zero(2));
    let d4 = e.tensor(4).cloned().unwrap_or_else(|| zero(4));
    let all = [&f2, &f4, &d2, &d4];
    let columns = "the weights |l|²kn/V, |l|²kt/V of the contacts";
    for t in all {
        finite("a fabric tensor", columns, t.components())?;
    }
    finite("an anisotropy measure", columns, &[r2, r4, m.total()])?;
    Ok(json!({
        "total": m.total(),
        "F2": square(Some(&f2)),
        "F4_mandel": matrix(&mandel4::<D, M>(&f4)),
        "D0": m.total(),
        "D2": square(Some(&d2)),
        "D4_mandel": matrix(&mandel4::<D, M>(&d4)),
        "dev_F2_relative": r2,
        "dev_F4_relative": r4,
    }))
}

/// The calibration of `a` on `rule`: the report as JSON, the warnings and
/// the card text if `--out` is given.
fn calibrate<const D: usize, const M: usize>(
    args: &Args,
    data: &DemData,
    a: &Assembly<D>,
) -> Result<(Value, Vec<String>, Option<String>), Failure>
where
    Dim<D>: MandelDim<M>,
    On: Registry<D>,
{
    let rule = <On as Registry<D>>::rule(&args.rule)?;
    let usage = |e: mohr_core::network::NetworkError| Failure::usage(format!("{}: {e}", data.file));
    if let Some((i, (k_n, k_t))) = a
        .contacts()
        .iter()
        .enumerate()
        .filter_map(|(i, c)| c.stiffness().map(|k| (i, k)))
        .find(|(_, (k_n, k_t))| !(*k_n > 0.0 && *k_t > 0.0))
    {
        return Err(Failure::usage(format!(
            "{}: contact {} (data row {}) has k_N = {k_n}, k_T = {k_t}; a calibrated microplane needs C_N, C_T > 0, so every contact needs kn > 0 and kt > 0",
            data.file,
            i + 1,
            i + 1
        )));
    }
    let mut network = Network::new(a).map_err(usage)?;
    if let Some(normals) = data.normal_vectors::<D>() {
        network = network.with_normals(&normals).map_err(usage)?;
    }
    let fabric = network.fabric();
    let order = args.order.as_deref().map(|k| match k {
        "2" => Order::Two,
        "6" => Order::Six,
        _ => Order::Four,
    });
    let moduli: Vec<DirectionalModuli<D>> = order
        .map_or(Calibration::Bins, Calibration::Expansion)
        .moduli(&network, &fabric, &rule)
        .map_err(|e| {
            let fix = match order {
                Some(Order::Six) | None => "--bins",
                Some(_) => "--order 6 or --bins",
            };
            Failure::usage(format!("{}: {e}; here: {fix}", data.file))
        })?;
    let moduli_columns = "the weights |l|²kn/V, |l|²kt/V of the contacts";
    for m in &moduli {
        finite("a calibrated modulus", moduli_columns, &[m.c_n, m.c_t])?;
    }
    let empty = moduli
        .iter()
        .filter(|m| !(m.c_n > 0.0 && m.c_t > 0.0))
        .count();
    if empty > 0 {
        let why = match order {
            None => "receive no contact in the binning (C_N = C_T = 0 there)",
            Some(_) => "get a modulus of zero",
        };
        return Err(Failure::usage(format!(
            "{}: {empty} of the {} directions of rule {} {why}, and a microplane needs positive moduli; use a rule with fewer points{}",
            data.file,
            moduli.len(),
            rule.meta().name,
            if order.is_none() {
                ", or --order 4"
            } else {
                ""
            }
        )));
    }
    let network_voigt = fabric.voigt::<M>();
    let model = model_voigt::<D, M>(&moduli);
    finite(
        "the network's Voigt tensor (eq. 16)",
        moduli_columns,
        network_voigt.iter(),
    )?;
    finite(
        "the model's Voigt tensor (eq. 47)",
        moduli_columns,
        model.iter(),
    )?;
    let difference = relative_difference(&model, &network_voigt);
    finite(
        "the relative difference of the Voigt tensors",
        moduli_columns,
        &[difference],
    )?;

    let name = rule.meta().name.clone();
    let degree = rule.meta().degree;
    let mut warnings = Vec::new();
    let calibration = match order {
        Some(k) => {
            let need = required_degree(k);
            let low = degree.is_none_or(|p| p < need);
            if low {
                let have = degree.map_or_else(
                    || "has no certified degree".to_string(),
                    |p| format!("integrates degree {p} exactly"),
                );
                warnings.push(format!(
                    "rule {name} {have}, but the order-{} identity with eq. 16 needs degree {need} (K + 4): the difference of the Voigt tensors, {difference:.3e}, is a quadrature error, not the calibration's; rules that suffice: {}",
                    k.degree(),
                    sufficient(<On as Registry<D>>::rules(), need).join(", ")
                ));
            }
            if k == Order::Two {
                warnings.push(format!(
                    "order 2 reproduces eq. 16 only if dev F4 of the |l|²kn and |l|²kt weightings vanish (here {:.3e} and {:.3e} relative): the difference includes the truncation of the order-4 moments; --order 4 is exact",
                    fabric.normal.moment(4).map_or(0.0, SymmetricTensor::relative_deviator),
                    fabric.tangential.moment(4).map_or(0.0, SymmetricTensor::relative_deviator),
                ));
            }
            json!({ "kind": "expansion", "order": k.degree() })
        }
        None => {
            warnings.push(format!(
                "the binning moves each contact to the direction of its Voronoi cell on {name}: the difference of the Voigt tensors, {difference:.3e}, is that discretisation (it falls with the rule's size); --order 4 on a rule of degree ≥ 8 is exact"
            ));
            json!({ "kind": "bins" })
        }
    };
    let directions = match fabric.directions {
        DirectionSource::Branch => "branch vectors lx,ly[,lz]",
        DirectionSource::ContactNormals => "contact normals nx,ny[,nz]",
    };
    let out = json!({
        "file": data.file,
        "dim": D,
        "contacts": fabric.contacts,
        "volume": fabric.volume,
        "directions": directions,
        "rule": { "name": name, "points": rule.len(), "degree": degree },
        "calibration": calibration,
        "required_degree": order.map(required_degree),
        "fabric": {
            "count": weighting::<D, M>(&fabric.count)?,
            "normal": weighting::<D, M>(&fabric.normal)?,
            "tangential": weighting::<D, M>(&fabric.tangential)?,
        },
        "mandel_order": mandel::component_names::<D, M>().to_vec(),
        "network_voigt": { "mandel": matrix(&network_voigt) },
        "model_voigt": { "mandel": matrix(&model) },
        "relative_difference": difference,
        "warnings": warnings,
    });
    let card = args.out.as_ref().map(|_| {
        let p = Provenance {
            network: data.file.clone(),
            contacts: fabric.contacts,
            volume: fabric.volume,
            directions: directions.to_string(),
            rule: name.clone(),
            degree,
            points: rule.len(),
            calibration: match order {
                Some(k) => format!("order-{} expansion", k.degree()),
                None => "Voronoi binning".to_string(),
            },
        };
        card::to_toml(&moduli, &p)
    });
    Ok((out, warnings, card))
}

fn text(s: &Value) -> String {
    let mut t = format!(
        "{}: D = {}, {} contacts, V = {}; directions: {}\n",
        s["file"].as_str().unwrap_or_default(),
        s["dim"],
        s["contacts"],
        f(&s["volume"]),
        s["directions"].as_str().unwrap_or_default(),
    );
    let r = &s["rule"];
    t += &format!(
        "rule {} ({} points, certified degree {}); calibration: {}\n",
        r["name"].as_str().unwrap_or_default(),
        r["points"],
        r["degree"]
            .as_u64()
            .map_or("none".to_string(), |d| d.to_string()),
        match s["calibration"]["order"].as_u64() {
            Some(k) => format!(
                "order-{k} expansion (the identity with eq. 16 holds for K ≥ 4 on a rule of degree ≥ K + 4{})",
                if k >= 4 {
                    format!(", here {}", s["required_degree"])
                } else {
                    "; order 2 only if dev F4 vanishes".to_string()
                }
            ),
            None => "Voronoi binning".to_string(),
        }
    );
    let order: Vec<&str> = s["mandel_order"]
        .as_array()
        .map(|a| a.iter().filter_map(Value::as_str).collect())
        .unwrap_or_default();
    let order = order.join(", ");
    for (key, what) in [
        ("count", "contact count (1/Nc)"),
        ("normal", "|l|²kn/V"),
        ("tangential", "|l|²kt/V"),
    ] {
        let w = &s["fabric"][key];
        t += &format!(
            "fabric, weights {what}: total {}; |dev F2|/|F2| = {}, |dev F4|/|F4| = {}\n  F2:\n{}  F4 (Mandel, {order}):\n{}  Kanatani D0 = {}, D2:\n{}  D4 (Mandel):\n{}",
            f(&w["total"]),
            f(&w["dev_F2_relative"]),
            f(&w["dev_F4_relative"]),
            rows(&w["F2"]),
            rows(&w["F4_mandel"]),
            f(&w["D0"]),
            rows(&w["D2"]),
            rows(&w["D4_mandel"]),
        );
    }
    t += &format!(
        "network Voigt tensor (eq. 16), Mandel form ({order}):\n{}model Voigt tensor (eq. 47, calibrated moduli), Mandel form:\n{}relative difference |C_model - C_network|/|C_network| (Frobenius) = {}\n",
        rows(&s["network_voigt"]["mandel"]),
        rows(&s["model_voigt"]["mandel"]),
        f(&s["relative_difference"]),
    );
    t
}

/// Reads the network, calibrates, prints; `--out` writes the card.
pub fn run(args: &Args) -> Result<(), Failure> {
    if let Some(out) = &args.out {
        card::owned(out).map_err(|e| Failure::usage(e.to_string()))?;
    }
    let vol = volume(&args.volume)?;
    let data = dem::read(&args.file, args.positions.as_deref(), &vol)
        .map_err(|e| Failure::usage(e.to_string()))?;
    let (s, warnings, card_text) = match &data.assembly {
        DemAssembly::Two(a) => calibrate::<2, 3>(args, &data, a),
        DemAssembly::Three(a) => calibrate::<3, 6>(args, &data, a),
    }?;
    if let (Some(out), Some(text)) = (&args.out, &card_text) {
        // The card must read back as `mohr drive` reads it.
        card::parse(out, text).map_err(|e| {
            Failure::usage(format!(
                "the card calibrated on rule {} does not validate: {e}; choose a rule whose weights are positive and sum to one to n·ε (`mohr rules list`)",
                args.rule
            ))
        })?;
        card::save(out, text).map_err(|e| Failure::runtime(e.to_string()))?;
    }
    for w in &warnings {
        eprintln!("mohr: warning: {w}");
    }
    let mut out = if args.format == "json" {
        serde_json::to_string_pretty(&s).map_err(|e| Failure::runtime(e.to_string()))? + "\n"
    } else {
        text(&s)
    };
    if let (Some(path), "text") = (&args.out, args.format.as_str()) {
        out += &format!("wrote the material card {}\n", path.display());
    }
    super::print_out(&out)
}
