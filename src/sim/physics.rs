//! The one place rapier is configured: a fixed step equal to the decision clock's physics
//! step, no gravity (a top-down pitch), and rapier's sets placed inside
//! [`SimSystems::Physics`].

use bevy::prelude::*;
use bevy_rapier2d::prelude::*;
use bevy_rapier2d::rapier::dynamics::IntegrationParameters;

use super::{MatchConfig, SimSystems};

pub(super) fn plugin(app: &mut App) {
    let config = &app.world().resource::<MatchConfig>().0;
    let (dt, iterations) = (config.dt(), config.solver_iterations);
    // Must exist before the rapier plugin is added, or it installs a variable step whose
    // results depend on the wall clock.
    app.insert_resource(TimestepMode::Fixed { dt, substeps: 1 });
    let init = RapierContextInitialization::InitializeDefaultRapierContext {
        integration_parameters: IntegrationParameters {
            dt,
            num_solver_iterations: iterations,
            ..IntegrationParameters::default()
        },
        rapier_configuration: RapierConfiguration {
            gravity: Vec2::ZERO,
            ..RapierConfiguration::new(1.0)
        },
    };
    app.add_plugins(
        RapierPhysicsPlugin::<NoUserData>::default()
            .with_custom_initialization(init)
            .in_fixed_schedule(),
    );
    app.configure_sets(
        FixedUpdate,
        (
            PhysicsSet::SyncBackend,
            PhysicsSet::StepSimulation,
            PhysicsSet::Writeback,
        )
            .in_set(SimSystems::Physics),
    );
}
