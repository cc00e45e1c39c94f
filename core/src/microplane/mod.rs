//! The microplane model (paper §3): the elastic model of eqs. 26–47 in
//! [`elastic`].
//!
#![doc = include_str!("doc.md")]

pub mod directional;
pub mod elastic;

pub use directional::DirectionalModuli;
