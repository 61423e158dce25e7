//! The rules that fire at one point, in the form a control law reads them.

use super::block::Block2;
use super::regressor::Regressor;

/// What an approximator found firing at a point ([`crate::fuzzy::FuzzySystem::fire`], the
/// network's regressor): the control laws read either form.
#[derive(Clone, Copy, Debug)]
pub enum Firing<'a> {
    /// The 2 x 2 block of two shoulder-triangle inputs.
    Block(Block2),
    /// Any other system: the firing rules written into the regressor.
    Sparse(&'a Regressor),
}
