//! The integration tests of mohr-verify, one binary with a module per subject.

mod evidence;
mod rules_fabric;
