//! The integration tests of mohr-verify, one binary with a module per subject.

mod battery;
mod evidence;
mod network;
mod network_float;
mod plastic;
mod rules_fabric;
