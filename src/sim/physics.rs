//! The one place rapier is configured: a fixed step equal to the decision clock's physics
//! step, no gravity (a top-down pitch), and only the bevy_rapier systems this world needs,
//! placed inside [`SimSystems::Physics`].
//!
//! bevy_rapier's default setup runs some twenty systems every step (joints, character
//! controllers, hierarchies, collider scale and material changes, despawn bookkeeping, mass
//! write-back). Nothing here uses those: bodies are never parented, despawned, rescaled or
//! re-shaped after spawning. The four syncing systems kept below cover what does change:
//! new bodies and colliders (the first step), teleports (kick-off, re-placed balls) and the
//! forces and velocities the actuation writes.

use bevy::prelude::*;
use bevy::transform::systems::sync_simple_transforms;
use bevy_rapier2d::plugin::systems::{
    apply_rigid_body_user_changes, init_colliders, init_rigid_bodies, step_simulation,
    writeback_rigid_bodies,
};
use bevy_rapier2d::prelude::*;
use bevy_rapier2d::rapier::dynamics::IntegrationParameters;

use super::{MatchConfig, MatchState, SimSystems};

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
            .in_fixed_schedule()
            .with_default_system_setup(false),
    );
    app.configure_sets(
        FixedUpdate,
        (
            PhysicsSet::SyncBackend,
            PhysicsSet::StepSimulation,
            PhysicsSet::Writeback,
        )
            .chain()
            .in_set(SimSystems::Physics),
    );
    // Same order as bevy_rapier's own SyncBackend chain, minus the systems with no work here.
    app.add_systems(
        FixedUpdate,
        (
            (
                sync_simple_transforms,
                init_rigid_bodies,
                init_colliders,
                apply_rigid_body_user_changes,
            )
                .chain()
                .in_set(PhysicsSet::SyncBackend),
            step_simulation::<NoUserData>.in_set(PhysicsSet::StepSimulation),
            writeback_rigid_bodies.in_set(PhysicsSet::Writeback),
        ),
    );
}

/// At the first step of every game, a fresh rapier world: new sets, pipeline, broad and
/// narrow phase, and every body and collider created again (in spawn order) by this step's
/// sync. Rapier keeps history between steps (contact caches for warm starting, the
/// broad-phase tree, the order of its pairs), so without this a game would play slightly
/// differently after other games than as a match's first: a match continued from a
/// checkpoint in a new session would drift from the uninterrupted one within a second.
/// It costs one rebuild of a few dozen bodies per game.
pub(super) fn fresh_world_at_game_start(world: &mut World) {
    if world.resource::<MatchState>().step != 0
        || !world.resource::<MatchConfig>().fresh_physics_each_game
    {
        return;
    }
    let mut contexts = world.query::<&mut RapierContextSimulation>();
    for mut sim in contexts.iter_mut(world) {
        let mut fresh = RapierContextSimulation::default();
        fresh.integration_parameters = sim.integration_parameters;
        *sim = fresh;
    }
    let mut sets = world.query::<(
        &mut RapierRigidBodySet,
        &mut RapierContextColliders,
        &mut RapierContextJoints,
    )>();
    for (mut bodies, mut colliders, mut joints) in sets.iter_mut(world) {
        *bodies = RapierRigidBodySet::default();
        *colliders = RapierContextColliders::default();
        *joints = RapierContextJoints::default();
    }
    // Back to the components they were spawned with. Moving an entity between archetype
    // tables reverses the order here, so they are moved in reverse spawn order and the sync
    // meets them in spawn order, creating the same handles as at a match's first step
    // (`a_match_continued_between_games_plays_the_same_bits` fails otherwise).
    let mut linked = world.query_filtered::<Entity, With<RapierContextEntityLink>>();
    let mut entities: Vec<Entity> = linked.iter(world).collect();
    entities.sort();
    for &e in entities.iter().rev() {
        world.entity_mut(e).remove::<(
            RapierRigidBodyHandle,
            RapierColliderHandle,
            RapierContextEntityLink,
        )>();
    }
}
