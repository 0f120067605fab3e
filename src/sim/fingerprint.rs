//! A seeded run's fingerprint: a hash of every body's exact state (the bits of each robot's
//! and the ball's position, rotation and velocities, the score and the clock) after every
//! decision cycle, and of both teams' tables at the end. Two builds that play the same bits
//! (the native binary and the browser's wasm module, README "Determinism") give the same
//! fingerprint; the checkpoints say where two that do not first part.
//!
//! The hash is std's `DefaultHasher` with its fixed keys: the same within one toolchain on
//! every target, not promised across Rust releases (compare fingerprints of one source tree).

use std::hash::{DefaultHasher, Hasher};

use bevy::prelude::*;
use bevy_rapier2d::prelude::Velocity;
use serde::{Deserialize, Serialize};

use super::{Ball, Learning, Robot, Session};
use crate::logic::config::{ConfigError, SimConfig, TeamKind};
use crate::logic::team::PerTeam;

/// Defaults of [`FingerprintPlan`]: a short seeded match of two learning teams, long enough to
/// cross trials, games and the learner's hand-over between games.
pub const DEFAULT_FINGERPRINT_GAMES: u32 = 3;
/// Decision cycles per game of the default plan.
pub const DEFAULT_FINGERPRINT_CYCLES: u32 = 400;

/// What a fingerprint plays: `games` games of `config` (both teams learning over a run of
/// that many games, from empty tables), a checkpoint every `every` cycles.
#[derive(Clone, Debug)]
pub struct FingerprintPlan {
    /// The match (its seed, team kinds and sizes, cycles per game, noise, ...).
    pub config: SimConfig,
    /// Games to play.
    pub games: u32,
    /// Cycles between checkpoints (0: none but the last).
    pub every: u32,
}

impl FingerprintPlan {
    /// ASPL (Blue) against pure Q (Yellow), `size` a side, `games` games of `cycles` cycles,
    /// seed `seed`, the default world (noise on), a checkpoint every `every` cycles: what
    /// `aspl-soccer fingerprint` and the page's `aspl.fingerprint` play.
    pub fn new(size: usize, games: u32, cycles: u32, seed: u64, every: u32) -> FingerprintPlan {
        FingerprintPlan {
            config: SimConfig::matchup(size, TeamKind::Aspl, TeamKind::Q, cycles, seed),
            games,
            every,
        }
    }
}

/// The hash so far after one decision cycle.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct Checkpoint {
    /// Decision cycles played since the start (over games).
    pub cycle: u64,
    /// The running hash, as 16 hex digits.
    pub hash: String,
}

/// The result: the final hash (the whole run, then the tables), the checkpoints, and what
/// was played.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct Fingerprint {
    /// The run's seed.
    pub seed: u64,
    /// Robots per team (Blue, Yellow).
    pub team_size: [usize; 2],
    /// Games played.
    pub games: u32,
    /// Decision cycles played.
    pub cycles: u64,
    /// Goals, Blue : Yellow, over all games.
    pub goals: [u32; 2],
    /// The hash of every cycle's state and of both teams' tables at the end (16 hex digits).
    pub hash: String,
    /// The running hash at every `every`-th cycle and at the last.
    pub checkpoints: Vec<Checkpoint>,
}

impl Fingerprint {
    /// Plays the plan. A config that does not validate is its error (nothing is played).
    pub fn of(plan: &FingerprintPlan) -> Result<Fingerprint, ConfigError> {
        let games = plan.games.max(1);
        let mut session = Session::new(
            plan.config.clone(),
            PerTeam::new(None, None),
            Learning::run(games),
        )?;
        let mut h = DefaultHasher::new();
        let mut checkpoints = Vec::new();
        let mut cycles = 0u64;
        let mut goals = [0u32; 2];
        let mut bodies = session
            .world_mut()
            .query::<(&Robot, &Transform, &Velocity)>();
        let mut ball = session
            .world_mut()
            .query_filtered::<(&Transform, &Velocity), With<Ball>>();
        for _ in 0..games {
            loop {
                session.run_cycle();
                cycles += 1;
                let world = session.world();
                let mut robots: Vec<_> = bodies.iter(world).collect();
                robots.sort_by_key(|(r, _, _)| r.id);
                for (r, t, v) in robots {
                    h.write_u8(r.id.team as u8);
                    h.write_u8(r.id.number);
                    state(&mut h, t, v);
                }
                if let Some((t, v)) = ball.iter(world).next() {
                    state(&mut h, t, v);
                }
                let clock = session.clock();
                h.write_u32(clock.cycle);
                h.write_u32(clock.score.0[0]);
                h.write_u32(clock.score.0[1]);
                h.write_u32(clock.trials);
                let over = session.world().resource::<super::MatchState>().game_over;
                if over {
                    goals[0] += clock.score.0[0];
                    goals[1] += clock.score.0[1];
                }
                if plan.every > 0 && cycles.is_multiple_of(u64::from(plan.every)) {
                    checkpoints.push(Checkpoint {
                        cycle: cycles,
                        hash: hex(h.finish()),
                    });
                }
                if over {
                    break;
                }
            }
        }
        if checkpoints.last().is_none_or(|c| c.cycle != cycles) {
            checkpoints.push(Checkpoint {
                cycle: cycles,
                hash: hex(h.finish()),
            });
        }
        for policy in session.policies().iter().flatten() {
            // The tables' exact values (the policy file's JSON: the shortest round-trip
            // decimal of each f32, the same on every target).
            h.write(policy.to_json(&plan.config.state).as_bytes());
        }
        Ok(Fingerprint {
            seed: plan.config.seed,
            team_size: [plan.config.blue.size, plan.config.yellow.size],
            games,
            cycles,
            goals,
            hash: hex(h.finish()),
            checkpoints,
        })
    }

    /// The first checkpoint where `self` and `other` differ (`None`: the checkpoints they both
    /// have agree; the runs may still differ after the last of them or in the tables, which
    /// only [`Fingerprint::hash`] covers).
    pub fn first_difference<'a>(&'a self, other: &'a Fingerprint) -> Option<&'a Checkpoint> {
        self.checkpoints
            .iter()
            .zip(&other.checkpoints)
            .find(|(a, b)| a != b)
            .map(|(a, _)| a)
    }
}

fn state(h: &mut DefaultHasher, t: &Transform, v: &Velocity) {
    for x in [
        t.translation.x,
        t.translation.y,
        t.rotation.z,
        t.rotation.w,
        v.linear.x,
        v.linear.y,
        v.angular,
    ] {
        h.write_u32(x.to_bits());
    }
}

fn hex(x: u64) -> String {
    format!("{x:016x}")
}
