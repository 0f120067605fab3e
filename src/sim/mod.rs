//! The simulation as Bevy ECS: [`SimPlugin`] runs one physics step per `FixedUpdate` in the
//! named [`SimSystems`] sets, and [`Session`] is the one handle on a running match that every
//! front-end uses (the trainer, the bench, the app, the tests).
//!
//! The sim never knows it is being watched: it has no sprites, no UI and no pixels.
//!
//! ## One decision cycle, in order
//!
//! A cycle is `steps_per_cycle` physics steps (6 at 60 Hz: 100 ms). Its first step runs every
//! set below; the other steps skip the four decision sets and keep the chosen action.
//!
//! | set | system | file | what |
//! | --- | --- | --- | --- |
//! | `Control` | `apply_control` | `referee.rs` | a new game when the last one ended (who learns this game, [`learns_in_game`]), kick-off, the session's requests (new game, place the ball) |
//! | `Sense` | `update_perception` | `sensing.rs` | each robot's local view: ball, goals, robots within its range |
//! | `Potentials` | `update_potentials` | `decision.rs` | the four potentials of equation 1 and the inputs of ε |
//! | `Level` | `select_levels` | `decision.rs` | the rule ε: an ASPL robot's level |
//! | `Choose` | `choose_actions` | `decision.rs` | the state i(p, t), then Boltzmann (learning) or greedy choice in the level's 5 × 5 subspace (pure Q: all 200), recorded in the robot's history H(p) (equation 3) |
//! | `Actuate` | `apply_actions` | `actuation.rs` | every step: drive force, turning, kicks (with the world's noise) as `KickEvent`s |
//! | `Physics` | rapier's systems | `physics.rs` | sync, step, write back |
//! | `Referee` | `read_contacts`, `call_the_game` | `referee.rs` | touches, collision episodes, Table 2's shots and passes ([`crate::logic::attempts`]), goals, trial and game ends |
//! | `Learn` | `learn_at_trial_end`, `log_finished_game` | `learning.rs` | at a trial end the backups of equations 4 and 5 over each history; at a game end the game's report |
//!
//! Counters and reports are in [`metrics`]; components and resources in `world.rs`; the
//! spawning of pitch, ball and robots in `spawn.rs`.

use bevy::app::{FixedMain, FixedMainScheduleOrder};
use bevy::ecs::schedule::{ScheduleLabel, SingleThreadedExecutor};
use bevy::prelude::*;
use bevy::time::TimeUpdateStrategy;
use std::time::Duration;

use crate::logic::config::{ConfigError, SimConfig};

mod actuation;
mod decision;
mod fingerprint;
mod learning;
pub mod metrics;
mod physics;
mod recording;
mod referee;
mod sensing;
mod session;
mod spawn;
mod world;

pub use fingerprint::{
    Checkpoint, DEFAULT_FINGERPRINT_CYCLES, DEFAULT_FINGERPRINT_GAMES, Fingerprint, FingerprintPlan,
};
pub use referee::learns_in_game;
pub use sensing::{lane_spot, pose, potentials_at};
pub use session::*;
pub use world::*;

/// One simulation step, in order. Rapier steps inside [`SimSystems::Physics`]. The four
/// decision sets run only on the first physics step of each decision cycle.
/// When adding a variant, order it in [`SimPlugin::build`].
#[derive(SystemSet, Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum SimSystems {
    /// Apply [`SimControl`] requests, start a new game after the last one ended, mark
    /// whether this step begins a decision cycle.
    Control,
    /// Build each robot's [`Perception`] from the ball, the goals and the robots in view.
    Sense,
    /// Compute each robot's four potentials and the inputs of the rule ε.
    Potentials,
    /// Map the potentials to an ASPL level with the rule ε.
    Level,
    /// Choose (direction, force) inside the level's subspace (or over all 200 actions for
    /// pure Q) and record it in the learner's history.
    Choose,
    /// Turn the chosen actions into drive forces, turning and kicks (every physics step).
    Actuate,
    /// Rapier: sync the bodies, step the world, write the results back.
    Physics,
    /// Touches and collisions from rapier's contact events; goals, kick-off, stuck and
    /// escaped balls, trial and game ends.
    Referee,
    /// At a trial end, the backup of equations 4 and 5 for the robots that learn.
    Learn,
}

/// The whole simulation: physics, robots, referee and learning, configured by a
/// [`SimConfig`].
pub struct SimPlugin {
    /// The match to simulate.
    pub config: SimConfig,
}

impl Plugin for SimPlugin {
    fn build(&self, app: &mut App) {
        app.insert_resource(MatchConfig(self.config.clone()));
        app.add_plugins((
            physics::plugin,
            spawn::plugin,
            referee::plugin,
            sensing::plugin,
            decision::plugin,
            actuation::plugin,
            learning::plugin,
        ));
        app.configure_sets(
            FixedUpdate,
            (
                SimSystems::Control,
                SimSystems::Sense,
                SimSystems::Potentials,
                SimSystems::Level,
                SimSystems::Choose,
                SimSystems::Actuate,
                SimSystems::Physics,
                SimSystems::Referee,
                SimSystems::Learn,
            )
                .chain(),
        );
        // The decision sets only run on the first physics step of a cycle.
        app.configure_sets(
            FixedUpdate,
            (
                SimSystems::Sense,
                SimSystems::Potentials,
                SimSystems::Level,
                SimSystems::Choose,
            )
                .run_if(is_decision_step),
        );
    }
}

/// Run condition: this physics step begins a decision cycle.
pub fn is_decision_step(state: Res<MatchState>) -> bool {
    state.decision_step
}

/// A windowless app that simulates `config`: what a [`Session`] holds. Outside `sim/` only
/// the tests of the schedule itself use it directly, with [`step`]; every schedule it runs
/// uses the single-threaded executor, since a small
/// world's step costs less than waking worker threads. Independent games run in parallel
/// in separate apps instead.
pub fn headless_app(config: SimConfig) -> Result<App, ConfigError> {
    config.validate()?;
    let mut app = App::new();
    app.add_plugins((MinimalPlugins, TransformPlugin, SimPlugin { config }));
    // The fixed loop is never driven by wall-clock time here: `step` runs it directly.
    app.insert_resource(TimeUpdateStrategy::ManualDuration(Duration::ZERO));
    let fixed: Vec<_> = app
        .world()
        .resource::<FixedMainScheduleOrder>()
        .labels
        .clone();
    let main = [
        Main.intern(),
        First.intern(),
        PreUpdate.intern(),
        RunFixedMainLoop.intern(),
        Update.intern(),
        PostUpdate.intern(),
        Last.intern(),
        FixedMain.intern(),
    ];
    for label in fixed.into_iter().chain(main) {
        app.edit_schedule(label, |s| {
            s.set_executor(SingleThreadedExecutor::new());
        });
    }
    app.finish();
    app.cleanup();
    // Runs the startup schedules (spawning the pitch) and no fixed step.
    app.update();
    Ok(app)
}

/// Runs exactly one physics step of the simulation, through the whole fixed main loop (the
/// schedule tests compare it with [`Session`]'s loop, which runs `FixedUpdate` alone).
pub fn step(app: &mut App) {
    app.world_mut().run_schedule(FixedMain);
}
