//! A replay defined by what made it instead of by its frames: a config (with its seed and
//! team sizes), each team's policy, and a game's index. Re-simulating them plays the frozen,
//! greedy match `aspl-soccer eval` plays and gives game `game` of it, frame for frame the
//! replay `eval --record all` writes as `replays/game-NNNNNN.replay.gz` (natively and in the
//! browser: the same seed gives the same bits on both). The browser's
//! `?config=URL&blue=URL&yellow=URL&game=N` is one (see the README).

use bevy::platform::time::Instant;
use thiserror::Error;

use crate::files::{parse_policy, text_of};
use crate::logic::config::{ConfigError, SimConfig, TeamKind};
use crate::logic::policy::TeamPolicy;
use crate::logic::team::{PerTeam, Team};
use crate::replay::{Replay, TeamInfo};
use crate::sim::{Learning, Session};

/// The highest game index a re-simulation plays to (it plays every game before it).
pub const MAX_GAME: u32 = 999;

/// Why a re-simulation cannot start.
#[derive(Debug, Error)]
pub enum RerunError {
    /// The config is invalid.
    #[error(transparent)]
    Config(#[from] ConfigError),
    /// A file could not be read, or a team cannot play headless.
    #[error("{0}")]
    Invalid(String),
}

/// What a team of `config` cannot be in a headless match (the trainer's, an evaluation's, a
/// re-simulation's), if anything: `human` needs the app, external robots the Python API.
pub fn headless_problem(config: &SimConfig, team: Team) -> Option<String> {
    let t = config.team(team);
    if t.kind == TeamKind::Human {
        return Some(format!(
            "{} is `human`, which needs the desktop app; headless runs take aspl, q, scripted or random",
            team.name()
        ));
    }
    if t.kind == TeamKind::External || t.external > 0 {
        return Some(format!(
            "{} has external robots, whose actions come from the Python API; headless runs take aspl, q, scripted or random",
            team.name()
        ));
    }
    None
}

/// A policy file's bytes (JSON, gzipped or not) for `team` of `config`, named `source` in
/// the messages.
pub fn read_policy(
    config: &SimConfig,
    team: Team,
    source: &str,
    bytes: &[u8],
) -> Result<TeamPolicy, RerunError> {
    let kind = config.team(team).kind;
    if !kind.learns() {
        return Err(RerunError::Invalid(format!(
            "{source}: {} plays `{kind}`, which has no policy",
            team.name()
        )));
    }
    let text = text_of(bytes).map_err(|e| RerunError::Invalid(format!("{source}: {e}")))?;
    parse_policy(&text, config, team).map_err(|e| RerunError::Invalid(format!("{source}: {e}")))
}

/// A re-simulation under way: the games before the wanted one are played, then that one is
/// recorded. [`Rerun::step`] plays up to a deadline, so a page can stay responsive; where
/// it stops only decides how much runs now, never what is computed.
pub struct Rerun {
    session: Session,
    config: SimConfig,
    sources: PerTeam<String>,
    game: u32,
    /// Each team's games trained when the shown game began, once it has.
    started: Option<PerTeam<Option<u64>>>,
}

impl Rerun {
    /// Game `game` (0-based) of `config`'s frozen match with `policies` (each with the source
    /// it came from: a path or a URL; a learning team without one starts from fresh tables,
    /// as `eval` does). The policies must fit `config` ([`read_policy`] checks a file's).
    pub fn new(
        config: SimConfig,
        policies: PerTeam<Option<(String, TeamPolicy)>>,
        game: u32,
    ) -> Result<Rerun, RerunError> {
        config.validate()?;
        if game > MAX_GAME {
            return Err(RerunError::Invalid(format!(
                "game {game}: a re-simulation plays every game before the one it shows, so it \
                 takes games 0 to {MAX_GAME}"
            )));
        }
        for team in Team::BOTH {
            if let Some(p) = headless_problem(&config, team) {
                return Err(RerunError::Invalid(p));
            }
            if policies[team].is_some() && !config.team(team).kind.learns() {
                return Err(RerunError::Invalid(format!(
                    "a policy was given for {}, which plays `{}` and has none",
                    team.name(),
                    config.team(team).kind
                )));
            }
        }
        let sources = policies.each_ref().map(|p| {
            p.as_ref()
                .map_or_else(|| "fresh".to_string(), |(s, _)| s.clone())
        });
        let session = Session::new(
            config.clone(),
            policies.map(|p| p.map(|(_, p)| p)),
            Learning::frozen(),
        )?;
        Ok(Rerun {
            session,
            config,
            sources,
            game,
            started: None,
        })
    }

    /// The game this re-simulation shows.
    pub fn game(&self) -> u32 {
        self.game
    }

    /// Games played so far.
    pub fn played(&self) -> u32 {
        self.session.log().len() as u32
    }

    /// Plays on until `deadline` (the first decision-cycle boundary past it; `None`: to the
    /// end); the replay once game [`Rerun::game`] is over.
    pub fn step(&mut self, deadline: Option<Instant>) -> Option<Replay> {
        // Every game lasts its cycles exactly (the referee ends it there), so game g is
        // steps g·P to (g + 1)·P of the session.
        let per_game =
            u64::from(self.config.cycles_per_game) * u64::from(self.config.steps_per_cycle);
        let start = u64::from(self.game) * per_game;
        let end = start + per_game;
        let per_cycle = self.config.steps_per_cycle;
        let run_to = |session: &mut Session, to: u64| {
            let n = u32::try_from(to.saturating_sub(session.steps())).unwrap_or(u32::MAX);
            // A deadline already past still lets one cycle run: every call makes progress.
            if n > 0 && session.step_until(Some(n), deadline, |_| {}) == 0 {
                session.step_until(Some(n.min(per_cycle)), None, |_| {});
            }
            session.steps() >= to
        };
        if !run_to(&mut self.session, start) {
            return None;
        }
        if self.started.is_none() {
            debug_assert_eq!(self.played(), self.game, "game {} starts here", self.game);
            self.started = Some(
                self.session
                    .policies()
                    .each_ref()
                    .map(|p| p.as_ref().map(|p| p.games_trained)),
            );
            self.session.start_recording();
        }
        if !run_to(&mut self.session, end) {
            return None;
        }
        let frames = self.session.stop_recording();
        let started = self.started.take().expect("set when the game began");
        let teams = PerTeam::from_fn(|t| {
            let tables = started[t].map(|games| (self.sources[t].clone(), games));
            TeamInfo::of(&self.config, t, self.session.learning(t), tables)
        });
        Some(Replay::of_game(&self.config, self.game, teams, frames))
    }

    /// Plays to the end and gives the replay.
    pub fn finish(mut self) -> Replay {
        self.step(None)
            .expect("without a deadline it plays to the end")
    }
}
