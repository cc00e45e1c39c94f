//! The command-line interface: parse, call the library, print. Every
//! subcommand lives in its own module; errors become one line on stderr and
//! exit code 2 (bad arguments or input), 1 (a failure while running) or 130
//! (a run stopped by SIGINT or SIGTERM).

use clap::{Parser, Subcommand};
use std::process::ExitCode;

mod calibrate;
mod card;
mod contacts;
mod drive;
mod fabric;
mod homogenize;
mod moduli;
mod report;
mod rules;

/// Directional constitutive models of granular materials: DEM contacts and microplanes side by side.
#[derive(Debug, Parser)]
#[command(name = "mohr", version, about, after_help = EXAMPLES)]
pub struct Cli {
    /// What to do.
    #[command(subcommand)]
    pub command: Command,
}

const EXAMPLES: &str = "Examples:
  mohr fabric --dim 3                                  exact coefficients of eqs. 6-7 in 3-D
  mohr report --out docs/report                        regenerate the report (Markdown + SVG)
  mohr rules check bazant-oh:37                        spherical-harmonic errors and certified degree
  mohr moduli --E 30000 --nu 0.2 --to microplane       C_N, C_T of eqs. 43-44
  mohr homogenize contacts.csv --volume 1000           stress, fabric, Voigt tensor of a DEM network
  mohr drive docs/paths/simple-shear.toml --out runs   microplane material point along a load path
  mohr calibrate contacts.csv --volume 1000 --rule lebedev:9 --order 4 --out card.toml
                                                       anisotropic microplane model of a DEM network";

/// The subcommands.
#[derive(Debug, Subcommand)]
pub enum Command {
    /// Exact fabric coefficients of eqs. 6–7 and their derivation status.
    ///
    /// Example: mohr fabric --dim 2 --format json
    Fabric(fabric::Args),
    /// Write the report: DIR/index.md plus one SVG per figure, byte-identical on rerun.
    ///
    /// Example: mohr report --out docs/report
    Report(report::Args),
    /// The certified quadrature rules: list the registry, show a rule's points and weights, check its degree.
    ///
    /// Example: mohr rules check bazant-oh:37
    Rules(rules::Args),
    /// Convert among (E, ν), (λ, μ), (K, G), (C_N, C_T), (C_V, C_D, C_T) and (k_N, k_T with N, r, V).
    ///
    /// Example: mohr moduli --E 30000 --nu 0.2 --to microplane
    Moduli(moduli::Args),
    /// Homogenize a DEM contact CSV: stress, fabric, Z, Voigt tensor, isotropic and microplane moduli.
    ///
    /// Example: mohr homogenize contacts.csv --volume 1000 --format json
    Homogenize(homogenize::Args),
    /// Drive a microplane material point along a load path (TOML: path + `[material]` table); write the CSV history and the final per-direction γ and opening.
    ///
    /// Example: mohr drive docs/paths/uniaxial-compression.toml --rule lebedev:59 --out results
    Drive(drive::Args),
    /// Calibrate an anisotropic microplane model from a DEM contact network: fabric tensors, both Voigt tensors, and a material card for `mohr drive`.
    ///
    /// Example: mohr calibrate contacts.csv --volume 1000 --rule lebedev:9 --order 4 --out card.toml
    Calibrate(calibrate::Args),
}

/// A failure to report: exit code and one-line message.
#[derive(Debug)]
pub struct Failure {
    /// 2 for bad arguments or input, 1 for a failure while running, 130 for
    /// a run stopped by SIGINT or SIGTERM.
    pub code: u8,
    /// The message, one line.
    pub message: String,
}

impl Failure {
    /// A bad argument or bad input (exit code 2).
    pub fn usage(message: impl Into<String>) -> Self {
        Self {
            code: 2,
            message: message.into(),
        }
    }

    /// A failure while running (exit code 1).
    pub fn runtime(message: impl Into<String>) -> Self {
        Self {
            code: 1,
            message: message.into(),
        }
    }

    /// A run stopped by SIGINT or SIGTERM (exit code 130, as a shell reports
    /// a process ended by SIGINT).
    pub fn interrupted(message: impl Into<String>) -> Self {
        Self {
            code: 130,
            message: message.into(),
        }
    }
}

/// Runs the command on already parsed arguments, printing to stdout.
///
/// # Errors
/// A [`Failure`] with its exit code and message.
pub fn run(cli: Cli) -> Result<(), Failure> {
    match cli.command {
        Command::Fabric(args) => fabric::run(&args),
        Command::Report(args) => report::run(&args),
        Command::Rules(args) => rules::run(&args),
        Command::Moduli(args) => moduli::run(&args),
        Command::Homogenize(args) => homogenize::run(&args),
        Command::Drive(args) => drive::run(&args),
        Command::Calibrate(args) => calibrate::run(&args),
    }
}

/// Prints `text` to stdout. A closed pipe (`mohr … | head`) is not an error:
/// the reader has what it wanted.
///
/// # Errors
/// Any other write error, as a runtime [`Failure`].
pub fn print_out(text: &str) -> Result<(), Failure> {
    use std::io::Write;
    let mut out = std::io::stdout().lock();
    match out.write_all(text.as_bytes()).and_then(|()| out.flush()) {
        Err(e) if e.kind() != std::io::ErrorKind::BrokenPipe => {
            Err(Failure::runtime(format!("cannot write to stdout: {e}")))
        }
        _ => Ok(()),
    }
}

/// Folds clap's multi-line error into one line: `error: …` lines and the
/// possible values, without the usage block.
fn one_line(err: &clap::Error) -> String {
    let text = err.render().to_string();
    let mut parts = Vec::new();
    for line in text.lines() {
        let line = line.trim();
        if line.is_empty() || line.starts_with("Usage:") || line.starts_with("For more information")
        {
            continue;
        }
        parts.push(line.trim_start_matches("error: ").to_string());
    }
    format!("mohr: {} (see `mohr --help`)", parts.join(" "))
}

/// The binary's entry point.
pub fn main() -> ExitCode {
    let cli = match Cli::try_parse() {
        Ok(cli) => cli,
        Err(err) if !err.use_stderr() => {
            // --help and --version: print as clap does, exit 0.
            let _ = err.print();
            return ExitCode::SUCCESS;
        }
        Err(err) => {
            eprintln!("{}", one_line(&err));
            return ExitCode::from(2);
        }
    };
    match run(cli) {
        Ok(()) => ExitCode::SUCCESS,
        Err(f) => {
            eprintln!("mohr: {}", f.message);
            ExitCode::from(f.code)
        }
    }
}
