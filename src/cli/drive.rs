//! `mohr drive`: run a load path on a microplane material point and write its
//! history.
//!
//! The input is the driver's load path ([`mohr_core::driver::LoadPath`]:
//! `name` and `[[segment]]` tables) plus a `[material]` table and an
//! optional `rule`:
//!
//! ```toml
//! name = "plane-strain uniaxial compression"
//! rule = "lebedev:59"          # optional; --rule overrides; default bazant-oh:21
//!
//! [material]
//! young = 30000.0              # E [N/mm²], > 0
//! poisson = 0.2                # ν, -1 < ν < 1/4 (normal–tangential split, eq. 44)
//! friction = 30.0              # φ [degrees], 0 < φ < 90
//! yield = 0.0                  # Y ≥ 0 (optional, default 0: Coulomb friction)
//! flow = "non-associated"      # or "associated" (optional, default non-associated)
//! hardening = 0.0              # H > -C_T (optional, default 0: ideal plasticity)
//!
//! [[segment]]
//! steps = 20
//! strain = { "11" = -2e-3, "33" = 0.0, "23" = 0.0, "13" = 0.0 }
//! stress = { "22" = 0.0, "12" = 0.0 }
//! ```
//!
//! Microplanes in 3-D (eqs. 59–68) with moduli $C_N$, $C_T$ from $(E, \nu)$ by
//! eq. 44: the `[material]` table is a [`mohr_core::Material`], which builds the law. Writes `STEM.history.csv` ([`mohr_core::driver::History::to_csv`])
//! and `STEM.directions.csv` (final γ and opening per direction) into the
//! output directory, each through a temporary file renamed over the target.

use super::Failure;
use mohr_core::Material;
use mohr_core::driver::{DriveError, History, LoadPath, Options, Segment, drive};
use mohr_core::plasticity::{Law, Model};
use mohr_core::tensor::mandel::{component_names, from_mandel};
use mohr_quadrature::registry;
use serde::Deserialize;
use std::io::IsTerminal;
use std::path::{Path, PathBuf};

/// Arguments of `mohr drive`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// The load path and material, TOML (see docs/paths/ for examples).
    path: PathBuf,
    /// Quadrature rule on the sphere (overrides the file's `rule`), e.g. lebedev:59, bazant-oh:21.
    #[arg(long)]
    rule: Option<String>,
    /// Output directory (created if missing) for STEM.history.csv and STEM.directions.csv.
    #[arg(long, default_value = ".")]
    out: PathBuf,
}

/// Rule used when neither `--rule` nor the file names one: the paper's 42
/// points (21 directions) of Bažant & Oh (Fig. 8).
const DEFAULT_RULE: &str = "bazant-oh:21";

/// Paths with at least this many steps show a progress bar on a terminal.
const LONG_PATH: usize = 500;

/// The whole input file: the load path, the rule and the `[material]` table
/// ([`Material`]).
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct Input {
    name: String,
    #[serde(default)]
    rule: Option<String>,
    material: Material,
    #[serde(rename = "segment", default)]
    segments: Vec<Segment>,
}

/// Parses the file text; errors name the file, the line and the field.
fn parse(file: &Path, text: &str) -> Result<Input, Failure> {
    toml::from_str(text).map_err(|e: toml::de::Error| {
        let line = e
            .span()
            .map(|s| text[..s.start.min(text.len())].matches('\n').count() + 1);
        let at = line.map_or(String::new(), |l| format!(":{l}"));
        Failure::usage(format!(
            "{}{at}: {}",
            file.display(),
            e.message().trim().replace('\n', " ")
        ))
    })
}

/// The law of `[material]`; errors name the field.
fn law(file: &Path, m: &Material) -> Result<Law, Failure> {
    m.law()
        .map_err(|e| Failure::usage(format!("{}: material.{}: {e}", file.display(), e.field())))
}

/// Writes `contents` to `dir/name` through a temporary file renamed over it.
fn write_atomically(dir: &Path, name: &str, contents: &str) -> Result<PathBuf, Failure> {
    let target = dir.join(name);
    crate::write_atomically(&target, contents)
        .map_err(|e| Failure::runtime(format!("cannot write {}: {e}", target.display())))?;
    Ok(target)
}

/// Writes both CSV files; returns their paths.
fn write_outputs(dir: &Path, stem: &str, h: &History<3, 6>) -> Result<[PathBuf; 2], Failure> {
    std::fs::create_dir_all(dir)
        .map_err(|e| Failure::runtime(format!("cannot create {}: {e}", dir.display())))?;
    Ok([
        write_atomically(dir, &format!("{stem}.history.csv"), &h.to_csv())?,
        write_atomically(dir, &format!("{stem}.directions.csv"), &h.directions_csv())?,
    ])
}

/// One line: steps, iterations, final stress, fractions, largest γ.
fn summary(h: &History<3, 6>, rule: &str, files: &[PathBuf; 2]) -> String {
    let steps = h.records.len();
    let iterations: usize = h.records.iter().map(|r| r.iterations).sum();
    let mut line = format!(
        "{}: {steps} steps, {iterations} Newton iterations, rule {rule} ({} directions)",
        h.name,
        h.directions.len()
    );
    if let Some(last) = h.records.last() {
        let names = component_names::<3, 6>();
        let sigma: Vec<String> = (0..6)
            .map(|a| {
                format!(
                    "{}={:.4e}",
                    names[a],
                    from_mandel::<3, 6>(a, last.stress[a])
                )
            })
            .collect();
        line.push_str(&format!(
            "; final stress {}; sliding {:.1}%, open {:.1}%",
            sigma.join(" "),
            100.0 * last.sliding,
            100.0 * last.open
        ));
    }
    let peak = h
        .gamma
        .iter()
        .enumerate()
        .fold(None::<(usize, f64)>, |best, (i, &g)| match best {
            Some((_, b)) if b >= g => best,
            _ => Some((i, g)),
        });
    if let Some((i, g)) = peak {
        let n = h.directions[i];
        line.push_str(&format!(
            "; max γ {g:.3e} at n = ({:.3}, {:.3}, {:.3})",
            n[0], n[1], n[2]
        ));
    }
    line.push_str(&format!(
        "; wrote {} and {}\n",
        files[0].display(),
        files[1].display()
    ));
    line
}

/// Runs the path and writes the history.
pub fn run(args: &Args) -> Result<(), Failure> {
    let file = &args.path;
    let text = std::fs::read_to_string(file)
        .map_err(|e| Failure::usage(format!("cannot read {}: {e}", file.display())))?;
    let input = parse(file, &text)?;
    let law = law(file, &input.material)?;
    let (rule_name, origin) = match (&args.rule, &input.rule) {
        (Some(r), _) => (r.clone(), "--rule".to_string()),
        (None, Some(r)) => (r.clone(), format!("{}: rule", file.display())),
        (None, None) => (DEFAULT_RULE.to_string(), "default rule".to_string()),
    };
    let rule = registry::sphere(&rule_name)
        .map_err(|e| Failure::usage(format!("{origin} {rule_name}: {e}")))?;
    let points = rule.directions().unwrap_or(&rule);
    let model = Model::microplane_on_rule(points, law)
        .map_err(|e| Failure::usage(format!("{origin} {rule_name}: {e}")))?;
    let path = LoadPath {
        name: input.name,
        segments: input.segments,
    };
    path.resolve::<3, 6>()
        .map_err(|e| Failure::usage(format!("{}: {e}", file.display())))?;
    let stem = file
        .file_stem()
        .map_or_else(|| "drive".to_string(), |s| s.to_string_lossy().into_owned());

    let bar = (path.steps() >= LONG_PATH && std::io::stderr().is_terminal()).then(|| {
        let bar = indicatif::ProgressBar::new(path.steps() as u64);
        bar.set_message(path.name.clone());
        bar
    });
    // The steps done, kept through the observer so that a failure still writes them.
    let mut history = History::empty(&model, &path.name);
    let outcome = drive(
        &model,
        &path,
        &Options::default(),
        Some(&mut |record, state| {
            history.push(record.clone(), state);
            if let Some(bar) = &bar {
                bar.inc(1);
            }
        }),
    );
    if let Some(bar) = bar {
        bar.finish_and_clear();
    }
    let files = write_outputs(&args.out, &stem, &history)?;
    match outcome {
        Ok(_) => super::print_out(&summary(&history, &rule_name, &files)),
        Err(e @ DriveError::Diverged { .. }) => Err(Failure::runtime(format!(
            "{}: {e}; the {} steps done are in {} and {}",
            file.display(),
            history.records.len(),
            files[0].display(),
            files[1].display()
        ))),
        Err(e @ DriveError::Path(_)) => Err(Failure::usage(format!("{}: {e}", file.display()))),
    }
}
