//! # aspl-soccer
//!
//! A robot-soccer simulator for the multi-robot learning method of "Multi Robots Cooperative
//! Based on Action Selection Level": every robot computes a local potential field, maps it to
//! one of eight Action Selection Priority Levels (ASPL) by the rule ε, and Q-learns the
//! direction and force of its action inside that level's 5 × 5 subspace.
//!
//! - [`logic`]: the pure maths (potentials, ε, state encoding, Q tables, Boltzmann, config).
//! - [`sim`]: the Bevy ECS simulation ([`sim::SimPlugin`]) on rapier, and the headless app.
//! - [`sim::Session`]: the one handle on a running match, which every front-end below uses;
//!   [`sim::metrics`]: what a match counts and a run reports.
//! - [`env`]: the environments of the Python API (external robots stepped a decision cycle
//!   at a time, batched on threads); [`raster`]: a CPU picture of a match (no GPU).
//! - [`replay`]: the replay file (a recorded game, a frame per decision cycle); `video` (not
//!   in the browser build): a replay drawn into a GIF or an MP4 on the CPU.
//! - [`files`]: atomic writes, gzipped or plain text, the one policy loader.
//! - `run` (not in the browser build): the trainer and evaluator that the command line
//!   drives.
//! - `experiment` and `bench` (not in the browser build): the paper's study, many runs in
//!   parallel or in shards, with its report; the benchmark against bare rapier.
//! - [`front`]: the app's model of a running match (no window), and `app` (feature `gui`):
//!   the desktop and browser app around it (`app::web`: the page's side, wasm32 only).

#[cfg(feature = "gui")]
pub mod app;
#[cfg(not(target_arch = "wasm32"))]
pub mod bench;
pub mod env;
#[cfg(not(target_arch = "wasm32"))]
pub mod experiment;
pub mod files;
pub mod front;
pub mod logic;
pub mod raster;
pub mod replay;
pub mod rerun;
#[cfg(not(target_arch = "wasm32"))]
pub mod run;
pub mod sim;
#[cfg(not(target_arch = "wasm32"))]
pub mod video;

pub use logic::config::{SimConfig, TeamKind};
pub use sim::{Session, SimPlugin, SimSystems};
