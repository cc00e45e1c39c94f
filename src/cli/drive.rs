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
//! eq. 44: the `[material]` table is a [`mohr_core::Material`], which builds the law.
//!
//! Outputs, in the output directory (checked before anything is computed):
//! - exit 0: `STEM.history.csv` ([`mohr_core::driver::History::to_csv`]) and
//!   `STEM.directions.csv` (final γ and opening per direction), both
//!   replaced together — each is written in full to a temporary file first,
//!   and only then are both renamed over their targets; then the
//!   `STEM.incomplete.*.csv` of an earlier failed run, now superseded, are
//!   removed, and the summary line says so. The history is
//!   streamed to its temporary file as the steps converge, so memory does
//!   not grow with the number of steps ([`mohr_core::driver::stream`]).
//! - a step that does not converge (exit 1), or SIGINT / SIGTERM (exit 130):
//!   the steps done go to `STEM.incomplete.history.csv` and
//!   `STEM.incomplete.directions.csv`; a `STEM.history.csv` of an earlier run
//!   is left as it was, and no temporary file is left behind.
//! - paths of more than [`MAX_STEPS`] steps are refused (exit 2) unless
//!   `--allow-large` is given.

use super::Failure;
use mohr_core::Material;
use mohr_core::driver::{
    Distribution, DriveError, History, LoadPath, Measure, Options, Record, Segment, stream,
};
use mohr_core::plasticity::{Law, Model};
use mohr_core::tensor::mandel::{component_names, from_mandel};
use mohr_quadrature::registry;
use serde::Deserialize;
use std::fs::File;
use std::io::{BufWriter, IsTerminal, Write};
use std::ops::ControlFlow;
use std::path::{Path, PathBuf};
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};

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
    /// Run paths of more than 1000000 steps (a history of more than about 220 MB).
    #[arg(long)]
    allow_large: bool,
}

/// Rule used when neither `--rule` nor the file names one: the paper's 42
/// points (21 directions) of Bažant & Oh (Fig. 8).
const DEFAULT_RULE: &str = "bazant-oh:21";

/// Paths with at least this many steps show a progress bar on a terminal.
const LONG_PATH: usize = 500;

/// Paths of more steps are refused without `--allow-large`: a typo in
/// `steps` would otherwise fill the disk (and run for hours).
pub const MAX_STEPS: usize = 1_000_000;

/// Bytes of a typical line of the history CSV, for the size in the message
/// of [`MAX_STEPS`].
const ROW_BYTES: usize = 220;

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

/// The rule on the sphere named `name`; a rule on the circle is named as such.
fn sphere_rule(
    name: &str,
    origin: &str,
) -> Result<std::borrow::Cow<'static, mohr_quadrature::Rule<3>>, Failure> {
    registry::sphere(name).map_err(|e| {
        if registry::circle(name).is_ok() {
            Failure::usage(format!(
                "{origin} {name}: a rule on the circle (2-D), but `mohr drive` runs a 3-D material point; give a rule on the sphere, e.g. {DEFAULT_RULE} or lebedev:59 (`mohr rules list`)"
            ))
        } else {
            Failure::usage(format!("{origin} {name}: {e}"))
        }
    })
}

/// The output directory, created if missing; refused if it is not a
/// directory, or if one of the files of `stem` there is a directory (it
/// could not be replaced, and the other file would be alone).
fn output_dir(dir: &Path, stem: &str) -> Result<(), Failure> {
    if dir.exists() && !dir.is_dir() {
        return Err(Failure::usage(format!(
            "--out {}: not a directory; give a directory (created if missing)",
            dir.display()
        )));
    }
    for infix in ["", ".incomplete"] {
        for kind in ["history", "directions"] {
            let target = dir.join(format!("{stem}{infix}.{kind}.csv"));
            if target.is_dir() {
                return Err(Failure::usage(format!(
                    "{}: a directory, where the run would write a file; move it away or give another --out",
                    target.display()
                )));
            }
        }
    }
    std::fs::create_dir_all(dir)
        .map_err(|e| Failure::runtime(format!("cannot create {}: {e}", dir.display())))
}

/// A file being written under a temporary name beside its target; removed
/// on drop unless renamed.
struct Temporary {
    path: PathBuf,
    kept: bool,
}

impl Temporary {
    /// The temporary of `dir/name`: `dir/.name.tmp`.
    fn new(dir: &Path, name: &str) -> Self {
        Self {
            path: dir.join(format!(".{name}.tmp")),
            kept: false,
        }
    }

    fn create(&self) -> Result<BufWriter<File>, Failure> {
        File::create(&self.path)
            .map(BufWriter::new)
            .map_err(|e| self.failure(&e))
    }

    fn failure(&self, e: &std::io::Error) -> Failure {
        Failure::runtime(format!("cannot write {}: {e}", self.path.display()))
    }

    /// Renames the temporary to `target`.
    fn rename(mut self, target: &Path) -> Result<(), Failure> {
        std::fs::rename(&self.path, target)
            .map_err(|e| Failure::runtime(format!("cannot write {}: {e}", target.display())))?;
        self.kept = true;
        Ok(())
    }
}

impl Drop for Temporary {
    fn drop(&mut self) {
        if !self.kept {
            let _ = std::fs::remove_file(&self.path);
        }
    }
}

/// Flushes `file` to disk.
fn finish(file: BufWriter<File>, tmp: &Temporary) -> Result<(), Failure> {
    file.into_inner()
        .map_err(|e| tmp.failure(e.error()))?
        .sync_all()
        .map_err(|e| tmp.failure(&e))
}

/// Writes the two files of a run, `STEM{infix}.history.csv` from the
/// temporary history `tmp` and `STEM{infix}.directions.csv` from `last`:
/// both complete under temporary names before either is renamed over its
/// target. Returns the two paths.
fn publish(
    dir: &Path,
    stem: &str,
    infix: &str,
    history: (BufWriter<File>, Temporary),
    last: &History<3, 6>,
) -> Result<[PathBuf; 2], Failure> {
    let (file, tmp) = history;
    finish(file, &tmp)?;
    let names = [
        format!("{stem}{infix}.history.csv"),
        format!("{stem}{infix}.directions.csv"),
    ];
    let dirs = Temporary::new(dir, &names[1]);
    let mut file = dirs.create()?;
    file.write_all(last.directions_csv().as_bytes())
        .map_err(|e| dirs.failure(&e))?;
    finish(file, &dirs)?;
    let targets = names.map(|n| dir.join(n));
    tmp.rename(&targets[0])?;
    dirs.rename(&targets[1])?;
    Ok(targets)
}

/// Removes the `STEM.incomplete.*.csv` of an earlier failed run, superseded
/// by the complete result just published; returns what to add to the
/// summary line (empty when there was none).
fn remove_stale(dir: &Path, stem: &str) -> String {
    let mut said = String::new();
    for kind in ["history", "directions"] {
        let stale = dir.join(format!("{stem}.incomplete.{kind}.csv"));
        if stale.is_file() {
            said += &match std::fs::remove_file(&stale) {
                Ok(()) => format!("; removed {} of an earlier failed run", stale.display()),
                Err(e) => format!(
                    "; kept {} of an earlier failed run (cannot remove it: {e})",
                    stale.display()
                ),
            };
        }
    }
    said
}

/// What the sink saw: steps, their Newton iterations, the last record and
/// the state it ends in.
struct Seen {
    steps: usize,
    iterations: usize,
    last: Option<Record<6>>,
    state: History<3, 6>,
}

/// One line: steps, iterations, final stress, fractions, largest γ.
fn summary(
    seen: &Seen,
    rule: &mohr_quadrature::Rule<3>,
    rule_name: &str,
    files: &[PathBuf; 2],
) -> String {
    let h = &seen.state;
    let mut line = format!(
        "{}: {} steps, {} Newton iterations, rule {rule_name} ({} directions)",
        h.name,
        seen.steps,
        seen.iterations,
        h.directions.len()
    );
    if let Some(last) = &seen.last {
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
    if let Ok(d) = Distribution::new(h, rule) {
        let peak = d.peak(Measure::Sliding);
        let n = peak.direction;
        line.push_str(&format!(
            "; max γ {:.3e} at n = ({:.3}, {:.3}, {:.3})",
            peak.value, n[0], n[1], n[2]
        ));
    }
    line.push_str(&format!(
        "; wrote {} and {}\n",
        files[0].display(),
        files[1].display()
    ));
    line
}

/// Runs the path, streaming the history to its file, and writes the outputs.
pub fn run(args: &Args) -> Result<(), Failure> {
    let file = &args.path;
    let text = mohr_core::input::read_to_string(file).map_err(|e| Failure::usage(e.to_string()))?;
    let input = parse(file, &text)?;
    let law = law(file, &input.material)?;
    let (rule_name, origin) = match (&args.rule, &input.rule) {
        (Some(r), _) => (r.clone(), "--rule".to_string()),
        (None, Some(r)) => (r.clone(), format!("{}: rule", file.display())),
        (None, None) => (DEFAULT_RULE.to_string(), "default rule".to_string()),
    };
    let rule = sphere_rule(&rule_name, &origin)?;
    let points = rule.directions().unwrap_or(&rule);
    let model = Model::microplane_on_rule(points, law)
        .map_err(|e| Failure::usage(format!("{origin} {rule_name}: {e}")))?;
    let path = LoadPath {
        name: input.name,
        segments: input.segments,
    };
    path.resolve::<3, 6>()
        .map_err(|e| Failure::usage(format!("{}: {e}", file.display())))?;
    let steps = path.steps();
    if steps > MAX_STEPS && !args.allow_large {
        return Err(Failure::usage(format!(
            "{}: the path has {steps} steps, whose history would take about {} MB (the limit is {MAX_STEPS} steps, about {} MB); check `steps` for a typo, or pass --allow-large",
            file.display(),
            steps.saturating_mul(ROW_BYTES) / 1_000_000,
            MAX_STEPS * ROW_BYTES / 1_000_000
        )));
    }
    let stem = file
        .file_stem()
        .map_or_else(|| "drive".to_string(), |s| s.to_string_lossy().into_owned());
    let dir = args.out.as_path();
    output_dir(dir, &stem)?;

    let tmp = Temporary::new(dir, &format!("{stem}.history.csv"));
    let mut csv = tmp.create()?;
    let interrupted = on_signal(&tmp.path);
    let bar = (steps >= LONG_PATH && std::io::stderr().is_terminal()).then(|| {
        let bar = indicatif::ProgressBar::new(steps as u64);
        bar.set_message(path.name.clone());
        bar
    });
    let mut seen = Seen {
        steps: 0,
        iterations: 0,
        last: None,
        state: History::empty(&model, &path.name),
    };
    let mut written = csv.write_all(History::<3, 6>::csv_header().as_bytes());
    let outcome = if written.is_err() {
        Ok(History::empty(&model, &path.name))
    } else {
        stream(&model, &path, &Options::default(), &mut |record, state| {
            written = csv.write_all(History::<3, 6>::csv_row(record).as_bytes());
            seen.steps += 1;
            seen.iterations += record.iterations;
            seen.state.set_final_state(state);
            seen.last = Some(record.clone());
            if let Some(bar) = &bar {
                bar.inc(1);
            }
            if written.is_err() || interrupted.load(Ordering::SeqCst) {
                ControlFlow::Break(())
            } else {
                ControlFlow::Continue(())
            }
        })
    };
    if let Some(bar) = bar {
        bar.finish_and_clear();
    }
    if let Err(e) = written {
        return Err(tmp.failure(&e));
    }
    match outcome {
        Ok(_) => {
            let files = publish(dir, &stem, "", (csv, tmp), &seen.state)?;
            let mut line = summary(&seen, points, &rule_name, &files);
            line.insert_str(line.len() - 1, &remove_stale(dir, &stem));
            super::print_out(&line)
        }
        Err(e @ DriveError::Diverged { .. }) => {
            let files = publish(dir, &stem, ".incomplete", (csv, tmp), &seen.state)?;
            Err(Failure::runtime(format!(
                "{}: {e}; the {} steps done are in {} and {} (an earlier {stem}.history.csv is left as it was)",
                file.display(),
                seen.steps,
                files[0].display(),
                files[1].display()
            )))
        }
        Err(DriveError::Stopped { step }) => {
            let files = publish(dir, &stem, ".incomplete", (csv, tmp), &seen.state)?;
            Err(Failure::interrupted(format!(
                "{}: interrupted after step {step} of {steps}; the steps done are in {} and {} (an earlier {stem}.history.csv is left as it was)",
                file.display(),
                files[0].display(),
                files[1].display()
            )))
        }
        Err(e @ (DriveError::Path(_) | DriveError::Options(_))) => {
            Err(Failure::usage(format!("{}: {e}", file.display())))
        }
    }
}

/// Catches SIGINT and SIGTERM (and SIGHUP): the first sets the returned flag,
/// on which the run stops after the step in progress and keeps the steps
/// done; a second one removes the temporary `tmp` and exits at once (130).
/// Without a handler (one was set already) the flag stays false.
fn on_signal(tmp: &Path) -> Arc<AtomicBool> {
    let flag = Arc::new(AtomicBool::new(false));
    let (seen, tmp) = (Arc::clone(&flag), tmp.to_path_buf());
    let _ = ctrlc::set_handler(move || {
        if seen.swap(true, Ordering::SeqCst) {
            let _ = std::fs::remove_file(&tmp);
            std::process::exit(130);
        }
    });
    flag
}
