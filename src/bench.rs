//! `aspl-soccer bench`: decision cycles per second of the full simulation (ECS, ASPL,
//! learning) against the same scene stepped by bare rapier (no ECS, no learning), the
//! physics floor. Each measurement runs on the calling thread only.

use std::time::Instant;

use bevy::math::Vec2;
use bevy_rapier2d::rapier::prelude::*;

use crate::logic::config::{SimConfig, TeamKind};
use crate::logic::pitch::*;
use crate::logic::team::PerTeam;
use crate::sim::{Learning, Session};

/// One line of the benchmark.
#[derive(Clone, Debug)]
pub struct BenchRow {
    /// Robots per team.
    pub team_size: usize,
    /// Decision cycles per second of the full simulation with learning on.
    pub sim_cycles_per_second: f64,
    /// Decision cycles per second of bare rapier on the same scene.
    pub floor_cycles_per_second: f64,
}

impl BenchRow {
    /// How many times slower than the physics floor the full simulation is.
    pub fn ratio(&self) -> f64 {
        self.floor_cycles_per_second / self.sim_cycles_per_second
    }
}

/// Full simulation: `games` games of `cycles` cycles, ASPL against pure Q, both learning.
pub fn sim_cycles_per_second(team_size: usize, games: u32, cycles: u32, seed: u64) -> f64 {
    let c = SimConfig::matchup(team_size, TeamKind::Aspl, TeamKind::Q, cycles, seed);
    let mut session = Session::new(c, PerTeam::new(None, None), Learning::run(games))
        .expect("the bench config is valid");
    let start = Instant::now();
    let mut done = 0u64;
    for _ in 0..games {
        done += u64::from(session.play_game().cycles);
    }
    done as f64 / start.elapsed().as_secs_f64()
}

/// Bare rapier on the same pitch, bodies and materials: every cycle each robot gets a drive
/// force towards the ball (the cheapest sensible controller), then the world takes
/// `steps_per_cycle` steps.
pub fn floor_cycles_per_second(team_size: usize, cycles: u32) -> f64 {
    let c = SimConfig::default();
    let pitch = Pitch::from_size(PitchSize::Auto, team_size);
    let mut world = PhysicsWorld {
        gravity: Vec2::ZERO,
        ..PhysicsWorld::default()
    };
    world.integration_parameters.dt = c.dt();
    world.integration_parameters.num_solver_iterations = c.solver_iterations;
    for w in pitch.walls() {
        let (body, collider) = match w {
            WallShape::Cuboid { center, half } => (
                RigidBodyBuilder::fixed().translation(center),
                ColliderBuilder::cuboid(half.x, half.y),
            ),
            WallShape::Triangle([a, b, t]) => (
                RigidBodyBuilder::fixed(),
                ColliderBuilder::triangle(a, b, t),
            ),
        };
        world.insert(
            body,
            collider
                .restitution(WALL_RESTITUTION)
                .friction(WALL_FRICTION),
        );
    }
    let (ball, _) = world.insert(
        RigidBodyBuilder::dynamic()
            .linear_damping(c.robot.ball_damping)
            .angular_damping(BALL_ANGULAR_DAMPING),
        ColliderBuilder::ball(BALL_RADIUS_M)
            .mass(BALL_MASS_KG)
            .restitution(BALL_RESTITUTION)
            .friction(BALL_FRICTION)
            .active_events(ActiveEvents::COLLISION_EVENTS),
    );
    let mut robots = Vec::new();
    for team in Team::BOTH {
        for home in formation(&pitch, team, team_size, c.rule.has_keeper(team_size)) {
            let (h, _) = world.insert(
                RigidBodyBuilder::dynamic()
                    .translation(home)
                    .linear_damping(c.robot.linear_damping)
                    .angular_damping(ROBOT_ANGULAR_DAMPING)
                    .can_sleep(false),
                ColliderBuilder::cuboid(ROBOT_HALF_M, ROBOT_HALF_M)
                    .mass(ROBOT_MASS_KG)
                    .restitution(ROBOT_RESTITUTION)
                    .friction(ROBOT_FRICTION)
                    .active_events(ActiveEvents::COLLISION_EVENTS),
            );
            robots.push(h);
        }
    }
    let start = Instant::now();
    for _ in 0..cycles {
        let b = world.bodies[ball].translation();
        if b.x.abs() > pitch.half_length() || b.length() > 3.0 * pitch.half_length() {
            world.bodies[ball].set_translation(Vec2::ZERO, true);
            world.bodies[ball].set_linvel(Vec2::ZERO, true);
        }
        for &h in &robots {
            let rb = &mut world.bodies[h];
            let dir = (b - rb.translation()).normalize_or_zero();
            rb.reset_forces(true);
            rb.add_force(dir * c.robot.force_max_n * 0.75, true);
        }
        for _ in 0..c.steps_per_cycle {
            world.step();
        }
    }
    f64::from(cycles) / start.elapsed().as_secs_f64()
}

/// Both measurements for one team size, each the best of `repeats` runs: on a shared
/// machine the fastest run is the one least disturbed by other work.
pub fn bench(team_size: usize, games: u32, cycles: u32, repeats: u32) -> BenchRow {
    let best = |f: &dyn Fn() -> f64| (0..repeats.max(1)).map(|_| f()).fold(0.0, f64::max);
    BenchRow {
        team_size,
        sim_cycles_per_second: best(&|| sim_cycles_per_second(team_size, games, cycles, 7)),
        floor_cycles_per_second: best(&|| floor_cycles_per_second(team_size, games * cycles)),
    }
}
