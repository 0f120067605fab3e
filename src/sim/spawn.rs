//! Spawns the pitch (walls, goal pockets, corner chamfers), the ball and both teams, and
//! owns the kick-off placement that the referee reuses.

use bevy::prelude::*;
use bevy_rapier2d::prelude::*;
use rand::SeedableRng;
use rand::rngs::ChaCha8Rng;

use super::{
    AsplLevel, Ball, BallTracker, ChosenAction, ExternalCommand, GameLog, GameStats, HumanCommand,
    LearnControl, Learner, MatchConfig, MatchPitch, MatchState, Perception, Policies,
    PotentialField, Robot, RobotRng, SimControl, StepEvents, Wall,
};
use crate::logic::config::SimConfig;
use crate::logic::pitch::*;
use crate::logic::policy::TeamPolicy;
use crate::logic::qlearning::History;
use crate::logic::team::PerTeam;

pub(super) fn plugin(app: &mut App) {
    let config = app.world().resource::<MatchConfig>().0.clone();
    let pitch = config.pitch();
    let policies = PerTeam::from_fn(|t| {
        let team = config.team(t);
        TeamPolicy::new(
            team.kind,
            team.size,
            config.state.states(),
            config.learning_for(team.kind),
        )
    });
    app.insert_resource(MatchPitch(pitch))
        .insert_resource(Policies(policies))
        .init_resource::<MatchState>()
        .init_resource::<LearnControl>()
        .init_resource::<SimControl>()
        .init_resource::<StepEvents>()
        .init_resource::<BallTracker>()
        .init_resource::<GameStats>()
        .init_resource::<GameLog>();
    // The world exists before the first step, so the first decision sees a full pitch.
    app.add_systems(Startup, (spawn_pitch, spawn_ball, spawn_robots));
}

fn spawn_pitch(mut commands: Commands, pitch: Res<MatchPitch>) {
    for shape in pitch.walls() {
        let (collider, at) = match shape {
            WallShape::Cuboid { center, half } => (Collider::cuboid(half.x, half.y), center),
            WallShape::Triangle([a, b, c]) => (Collider::triangle(a, b, c), Vec2::ZERO),
        };
        // A collider without a rigid body is static: no body to integrate or write back.
        commands.spawn((
            Name::new("Wall"),
            Wall,
            collider,
            Restitution::new(WALL_RESTITUTION),
            Friction::new(WALL_FRICTION),
            Transform::from_xyz(at.x, at.y, 0.0),
        ));
    }
}

fn spawn_ball(mut commands: Commands, config: Res<MatchConfig>) {
    // No CCD: the fastest kick moves the ball 5 cm per step, less than a wall is thick, and
    // the ball cannot pass a 7.5 cm robot in one step either.
    commands.spawn((
        Name::new("Ball"),
        Ball,
        RigidBody::Dynamic,
        Collider::ball(BALL_RADIUS_M),
        ColliderMassProperties::Mass(BALL_MASS_KG),
        Restitution::new(BALL_RESTITUTION),
        Friction::new(BALL_FRICTION),
        Damping {
            linear_damping: config.robot.ball_damping,
            angular_damping: BALL_ANGULAR_DAMPING,
        },
        Velocity::zero(),
        ActiveEvents::COLLISION_EVENTS,
        Transform::default(),
    ));
}

/// The random stream of one robot: the match seed mixed with its identity.
pub(super) fn robot_rng(seed: u64, id: RobotId) -> ChaCha8Rng {
    let salt = (id.team.index() as u64) << 8 | u64::from(id.number);
    ChaCha8Rng::seed_from_u64(seed ^ salt.wrapping_mul(0x9E37_79B9_7F4A_7C15))
}

/// Robot ids of both teams in canonical order, with their home positions.
pub(super) fn lineup(config: &SimConfig, pitch: &Pitch) -> Vec<(RobotId, Vec2)> {
    Team::BOTH
        .into_iter()
        .flat_map(|team| {
            let size = config.team(team).size;
            formation(pitch, team, size, config.rule.has_keeper(size))
                .into_iter()
                .enumerate()
                .map(move |(i, home)| {
                    (
                        RobotId {
                            team,
                            number: i as u8 + 1,
                        },
                        home,
                    )
                })
        })
        .collect()
}

/// The heading of a robot at kick-off: facing the opponent goal.
pub(super) fn kickoff_heading(team: Team) -> f32 {
    if team == Team::Blue {
        0.0
    } else {
        std::f32::consts::PI
    }
}

fn spawn_robots(mut commands: Commands, config: Res<MatchConfig>, pitch: Res<MatchPitch>) {
    for (id, home) in lineup(&config, &pitch) {
        let h_max = config.learning_for(config.team(id.team).kind).h_max;
        commands.spawn((
            Name::new(format!(
                "{} {}",
                if id.team == Team::Blue {
                    "Blue"
                } else {
                    "Yellow"
                },
                id.number
            )),
            Robot { id, home },
            (
                Perception::default(),
                PotentialField::default(),
                AsplLevel::default(),
                ChosenAction::default(),
                Learner {
                    history: History::new(h_max),
                    learning: false,
                },
                RobotRng(robot_rng(config.seed, id)),
                HumanCommand::default(),
                ExternalCommand::default(),
            ),
            (
                RigidBody::Dynamic,
                Collider::cuboid(ROBOT_HALF_M, ROBOT_HALF_M),
                ColliderMassProperties::Mass(ROBOT_MASS_KG),
                Restitution::new(ROBOT_RESTITUTION),
                Friction::new(ROBOT_FRICTION),
                Damping {
                    linear_damping: config.robot.linear_damping,
                    angular_damping: ROBOT_ANGULAR_DAMPING,
                },
                Velocity::zero(),
                ExternalForce::default(),
                ActiveEvents::COLLISION_EVENTS,
                Sleeping::disabled(),
            ),
            Transform::from_xyz(home.x, home.y, 0.0)
                .with_rotation(Quat::from_rotation_z(kickoff_heading(id.team))),
        ));
    }
}
