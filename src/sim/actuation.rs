//! Turns each robot's [`ChosenAction`] into motor commands: the drive force and the turn
//! towards the drive direction are set on the first step of each decision cycle and held
//! for the cycle, like a RoboCup server command; kicks are checked at every physics step, so
//! a robot that reaches the ball mid-cycle kicks then (at most once per cycle).

use bevy::prelude::*;
use bevy_rapier2d::prelude::*;
use rand::RngExt;
use rand_distr::StandardNormal;

use super::sensing::pose;
use super::{
    Ball, ChosenAction, ExternalAction, ExternalCommand, HumanCommand, KickEvent, MatchConfig,
    MatchPitch, MatchState, Perception, PotentialField, Robot, RobotRng, SimSystems, StepEvents,
};
use crate::logic::action::{ActionInput, Command, Noise, heading_vec, kickable, plan};
use crate::logic::aspl::Level;
use crate::logic::attempts::KickClass;
use crate::logic::config::TeamKind;
use crate::logic::pitch::RobotId;

pub(super) fn plugin(app: &mut App) {
    // Commands are written just before rapier syncs the bodies.
    app.add_systems(FixedUpdate, apply_actions.in_set(SimSystems::Actuate));
}

fn apply_actions(
    config: Res<MatchConfig>,
    pitch: Res<MatchPitch>,
    state: Res<MatchState>,
    mut events: ResMut<StepEvents>,
    mut ball: Single<(&Transform, &mut Velocity), With<Ball>>,
    mut robots: Query<
        (
            &Robot,
            &Transform,
            &PotentialField,
            &HumanCommand,
            &ExternalCommand,
            &Perception,
            &mut ChosenAction,
            &mut ExternalForce,
            &mut Velocity,
            &mut RobotRng,
        ),
        Without<Ball>,
    >,
    mut positions: Local<Vec<(RobotId, Vec2)>>,
) {
    // Receivers' positions are only read by a pass, so the snapshot is only taken when one
    // may be played this step (this system runs at every physics step).
    positions.clear();
    let pass_possible = robots.iter().any(|(.., chosen, _, _, _)| {
        chosen.level == Level::Pass && (state.decision_step || !chosen.kicked)
    });
    if pass_possible {
        positions.extend(
            robots
                .iter()
                .map(|(r, t, ..)| (r.id, t.translation.truncate())),
        );
    }
    let ball_pos = ball.0.translation.truncate();
    let p = &config.robot;
    let noise = &config.noise;
    let cycle_s = config.steps_per_cycle as f32 * config.dt();
    for (robot, t, field, human, external, seen, mut chosen, mut force, mut vel, mut rng) in
        &mut robots
    {
        // An external robot's raw command, if it has one (it replaces the level's plan).
        let raw = match external.0 {
            Some(ExternalAction::Raw { drive, kick }) if config.is_external(robot.id) => {
                Some((drive.clamp_length_max(1.0), kick.clamp(0.0, 1.0)))
            }
            _ => None,
        };
        // Between cycle starts only a possible kick is left to decide.
        let may_kick_now = !chosen.kicked
            && (chosen.level.is_kick() || human.kick || raw.is_some_and(|(_, k)| k > 0.0));
        if !state.decision_step && !may_kick_now {
            continue;
        }
        let id = robot.id;
        let (me, heading) = pose(t);
        let receiver = chosen.receiver.and_then(|n| {
            positions
                .iter()
                .find(|(o, _)| o.team == id.team && o.number == n)
                .map(|(_, pos)| *pos)
        });
        let inp = ActionInput {
            me,
            heading,
            ball: ball_pos,
            goal: pitch.opponent_goal(id.team),
            own_goal: pitch.own_goal(id.team),
            // The home the robot perceives (sensing places it as `rule.home_follows_ball`
            // and `rule.keeper_in_goal` say), not its kick-off spot.
            home: seen.0.home,
            escape: field.potentials.v_rp_q,
            receiver,
        };
        let human_driven = config.team(id.team).kind == TeamKind::Human
            && (human.drive != Vec2::ZERO || human.kick);
        let mut cmd = if let Some((drive, kick)) = raw {
            let kick = (kick > 0.0 && !chosen.kicked && kickable(&inp, p))
                .then(|| heading_vec(heading) * (kick * p.kick_speed_max_mps));
            Command {
                drive: drive * p.force_max_n,
                kick,
            }
        } else if human_driven {
            let kick = (human.kick && !chosen.kicked && kickable(&inp, p))
                .then(|| heading_vec(heading) * p.kick_speed_max_mps);
            Command {
                drive: human.drive * p.force_max_n,
                kick,
            }
        } else {
            plan(chosen.level, chosen.action, &inp, p, !chosen.kicked)
        };
        if let Some(v) = cmd.kick {
            let v = if noise.kick_direction_sd_deg > 0.0 || noise.kick_speed_sd > 0.0 {
                let (z1, z2): (f32, f32) = (rng.sample(StandardNormal), rng.sample(StandardNormal));
                Noise::perturb(v, noise.kick_direction_sd_deg, noise.kick_speed_sd, z1, z2)
            } else {
                v
            };
            ball.1.linear = v;
            chosen.kicked = true;
            // Shot, pass or neither is the referee's call, once it sees the step's contacts.
            events.kicks.push(KickEvent {
                by: id,
                level: chosen.level,
                from: ball_pos,
                velocity: v,
                class: KickClass::Other,
            });
        }
        // Writing rapier's inputs costs a sync per body, so motor commands change only when
        // a cycle begins.
        if !state.decision_step {
            continue;
        }
        // Motor spread, once per cycle: a human's own commands are executed as given.
        if !human_driven
            && cmd.drive != Vec2::ZERO
            && (noise.motor_direction_sd_deg > 0.0 || noise.motor_force_sd > 0.0)
        {
            let (z1, z2): (f32, f32) = (rng.sample(StandardNormal), rng.sample(StandardNormal));
            cmd.drive = Noise::perturb(
                cmd.drive,
                noise.motor_direction_sd_deg,
                noise.motor_force_sd,
                z1,
                z2,
            );
        }
        if force.force != cmd.drive {
            force.force = cmd.drive;
        }
        // Turn to face the drive direction within the cycle; hold the heading when still.
        let want = if cmd.drive.length_squared() > 1e-6 {
            cmd.drive.to_angle()
        } else {
            heading
        };
        let err = (want - heading + std::f32::consts::PI).rem_euclid(std::f32::consts::TAU)
            - std::f32::consts::PI;
        let spin = (err / cycle_s).clamp(-p.turn_rate_max, p.turn_rate_max);
        if vel.angular != spin {
            vel.angular = spin;
        }
    }
}
