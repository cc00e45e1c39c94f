//! The integration tests of mohr-verify, one binary with a module per subject.

mod battery;
mod evidence;
mod plastic;
mod rules_fabric;
