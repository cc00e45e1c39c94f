//! Helpers shared by the end-to-end tests.

use std::process::{Command, Output};

/// Runs the `mohr` binary built for these tests with `args`.
pub fn mohr(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_mohr"))
        .args(args)
        .output()
        .expect("mohr runs")
}
