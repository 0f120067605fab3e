//! The pure maths of the method: no ECS types in any signature, so every piece is unit-tested
//! directly and shared by the simulation, the trainer and the app.

pub mod action;
pub mod aspl;
pub mod attempts;
pub mod config;
pub mod discretize;
pub mod field;
pub mod pitch;
pub mod policy;
pub mod qlearning;
pub mod team;
