//! Shared helpers of the integration tests.
#![allow(dead_code, reason = "each test file uses a different subset")]

use aspl_soccer::logic::config::{SimConfig, TeamKind};
use aspl_soccer::logic::team::PerTeam;
use aspl_soccer::run::{EvalOptions, Resume, RunOptions};
use std::path::PathBuf;

/// A config of `size` a side with the given kinds and short games.
pub fn config(size: usize, blue: TeamKind, yellow: TeamKind, cycles: u32, seed: u64) -> SimConfig {
    SimConfig::matchup(size, blue, yellow, cycles, seed)
}

/// Run options that learn for `games` games into `out`, quietly.
pub fn options(config: SimConfig, games: u32, out: PathBuf) -> RunOptions {
    RunOptions {
        config,
        games,
        block: 20,
        out,
        force: false,
        load: PerTeam::new(None, None),
        learn: true,
        progress: false,
        eval: EvalOptions::off(),
        checkpoint_every: 0,
        resume: Resume::No,
        record: Default::default(),
    }
}
