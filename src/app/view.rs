//! The pitch view: the camera fitted to the space the panel leaves, the pitch to scale,
//! robots and ball as sprites and meshes that follow the simulation, and the overlays
//! (levels, the selected robot's potential field, view ranges, the ball's trail, kicks,
//! collisions) as gizmos. Nothing here writes to the simulation.

use bevy::prelude::*;

use super::{Overlays, PanelWidth, ViewCache};
use crate::front::{Front, MARK_FRAMES, MARK_STEPS, REPLAY_MARK_FRAMES, TRAIL_STEPS};
use crate::logic::aspl::Level;
use crate::logic::pitch::{BALL_RADIUS_M, Pitch, ROBOT_HALF_M, ROBOT_SIZE_M, RobotId, Team};

/// The pitch's surface colour (also what the end-to-end test looks for).
pub const PITCH_GREEN: Color = Color::srgb(0.13, 0.45, 0.20);
/// Blue team.
pub const BLUE: Color = Color::srgb(0.15, 0.35, 0.95);
/// Yellow team.
pub const YELLOW: Color = Color::srgb(0.98, 0.85, 0.10);
/// The ball.
pub const BALL_ORANGE: Color = Color::srgb(1.0, 0.45, 0.0);
const LINE_WHITE: Color = Color::srgba(1.0, 1.0, 1.0, 0.85);
const GOAL_GREY: Color = Color::srgb(0.30, 0.32, 0.30);

/// A colour per ASPL level, 1 to 8.
pub fn level_color(level: Level) -> Color {
    match level.number() {
        1 => Color::srgb(1.0, 0.15, 0.15),
        2 => Color::srgb(1.0, 0.55, 0.0),
        3 => Color::srgb(0.95, 0.95, 0.95),
        4 => Color::srgb(0.2, 0.9, 0.9),
        5 => Color::srgb(0.7, 0.3, 1.0),
        6 => Color::srgb(0.3, 1.0, 0.3),
        7 => Color::srgb(1.0, 0.4, 0.8),
        _ => Color::srgb(0.6, 0.6, 1.0),
    }
}

/// The team colour.
pub fn team_color(team: Team) -> Color {
    match team {
        Team::Blue => BLUE,
        Team::Yellow => YELLOW,
    }
}

pub(super) fn plugin(app: &mut App) {
    app.add_systems(Startup, spawn_camera);
    // After the frame's simulation steps: move the sprites, then draw the overlays.
    app.add_systems(
        Update,
        (
            fit_camera,
            sync_pitch,
            sync_robots,
            sync_ball,
            draw_lines,
            draw_overlays,
        )
            .chain()
            .in_set(super::AppSystems::View),
    );
}

/// A robot's sprite.
#[derive(Component)]
struct RobotSprite(RobotId);

/// The ball's mesh.
#[derive(Component)]
struct BallSprite;

/// The pitch surface and goal pockets, rebuilt when the pitch changes.
#[derive(Component)]
struct PitchSprite;

fn spawn_camera(mut commands: Commands) {
    // No multisampling: under software rendering 4x MSAA costs more than the whole scene.
    commands.spawn((Name::new("Camera"), Camera2d, Msaa::Off));
}

/// Scales and shifts the camera so the whole pitch (with its goals) fits the window left of
/// the panel, centred.
fn fit_camera(
    cache: Res<ViewCache>,
    panel: Res<PanelWidth>,
    window: Single<&Window>,
    mut camera: Single<(&mut Transform, &mut Projection), With<Camera2d>>,
) {
    let p = cache.pitch;
    let free = Vec2::new(
        (window.width() - panel.0).max(100.0),
        window.height().max(100.0),
    );
    let world = Vec2::new(p.length_m + 2.0 * p.goal_depth_m + 0.2, p.width_m + 0.2);
    let scale = (world.x / free.x).max(world.y / free.y);
    if let Projection::Orthographic(o) = camera.1.as_mut()
        && o.scale != scale
    {
        o.scale = scale;
    }
    let x = panel.0 / 2.0 * scale;
    if camera.0.translation.x != x {
        camera.0.translation.x = x;
    }
}

fn sync_pitch(
    mut commands: Commands,
    cache: Res<ViewCache>,
    existing: Query<Entity, With<PitchSprite>>,
    mut drawn: Local<Option<Pitch>>,
) {
    if *drawn == Some(cache.pitch) {
        return;
    }
    *drawn = Some(cache.pitch);
    for e in &existing {
        commands.entity(e).despawn();
    }
    let p = cache.pitch;
    commands.spawn((
        PitchSprite,
        Sprite::from_color(PITCH_GREEN, Vec2::new(p.length_m, p.width_m)),
        Transform::from_xyz(0.0, 0.0, 0.0),
    ));
    for sign in [-1.0f32, 1.0] {
        commands.spawn((
            PitchSprite,
            Sprite::from_color(GOAL_GREY, Vec2::new(p.goal_depth_m, p.goal_width_m)),
            Transform::from_xyz(sign * (p.half_length() + p.goal_depth_m / 2.0), 0.0, 0.0),
        ));
    }
}

fn sync_robots(
    mut commands: Commands,
    cache: Res<ViewCache>,
    mut sprites: Query<(Entity, &RobotSprite, &mut Transform)>,
) {
    let mut seen = Vec::with_capacity(cache.robots.len());
    for (e, sprite, mut t) in &mut sprites {
        match cache.robots.iter().find(|r| r.id == sprite.0) {
            Some(r) => {
                seen.push(r.id);
                let next = Transform::from_xyz(r.pos.x, r.pos.y, 2.0)
                    .with_rotation(Quat::from_rotation_z(r.heading));
                if *t != next {
                    *t = next;
                }
            }
            None => commands.entity(e).despawn(),
        }
    }
    for r in cache.robots.iter().filter(|r| !seen.contains(&r.id)) {
        commands
            .spawn((
                Name::new(format!("{} {} (view)", r.id.team.name(), r.id.number)),
                RobotSprite(r.id),
                Sprite::from_color(team_color(r.id.team), Vec2::splat(ROBOT_SIZE_M)),
                Transform::from_xyz(r.pos.x, r.pos.y, 2.0)
                    .with_rotation(Quat::from_rotation_z(r.heading)),
            ))
            .with_child((
                // The heading mark: a dark bar along the front edge.
                Sprite::from_color(
                    Color::srgb(0.1, 0.1, 0.1),
                    Vec2::new(ROBOT_SIZE_M * 0.22, ROBOT_SIZE_M * 0.8),
                ),
                Transform::from_xyz(ROBOT_HALF_M * 0.7, 0.0, 0.1),
            ));
    }
}

fn sync_ball(
    mut commands: Commands,
    cache: Res<ViewCache>,
    mut ball: Query<&mut Transform, With<BallSprite>>,
    mut meshes: ResMut<Assets<Mesh>>,
    mut materials: ResMut<Assets<ColorMaterial>>,
) {
    let next = Transform::from_xyz(cache.ball.x, cache.ball.y, 3.0);
    match ball.single_mut() {
        Ok(mut t) => {
            if *t != next {
                *t = next;
            }
        }
        Err(_) => {
            commands.spawn((
                Name::new("Ball (view)"),
                BallSprite,
                Mesh2d(meshes.add(Circle::new(BALL_RADIUS_M))),
                MeshMaterial2d(materials.add(ColorMaterial::from_color(BALL_ORANGE))),
                next,
            ));
        }
    }
}

/// The pitch's markings: outline with chamfered corners, halfway line, centre circle, goal
/// areas, goal mouths.
fn draw_lines(cache: Res<ViewCache>, mut gizmos: Gizmos) {
    let p = cache.pitch;
    let (hl, hw, c) = (p.half_length(), p.half_width(), p.corner_m);
    let gw = p.goal_width_m / 2.0;
    let outline = [
        Vec2::new(-hl + c, hw),
        Vec2::new(hl - c, hw),
        Vec2::new(hl, hw - c),
        Vec2::new(hl, gw),
        Vec2::new(hl + p.goal_depth_m, gw),
        Vec2::new(hl + p.goal_depth_m, -gw),
        Vec2::new(hl, -gw),
        Vec2::new(hl, -hw + c),
        Vec2::new(hl - c, -hw),
        Vec2::new(-hl + c, -hw),
        Vec2::new(-hl, -hw + c),
        Vec2::new(-hl, -gw),
        Vec2::new(-hl - p.goal_depth_m, -gw),
        Vec2::new(-hl - p.goal_depth_m, gw),
        Vec2::new(-hl, gw),
        Vec2::new(-hl, hw - c),
        Vec2::new(-hl + c, hw),
    ];
    gizmos.linestrip_2d(outline, LINE_WHITE);
    gizmos.line_2d(Vec2::new(0.0, -hw), Vec2::new(0.0, hw), LINE_WHITE);
    gizmos.circle_2d(Vec2::ZERO, p.width_m * 0.125, LINE_WHITE);
    // Goal areas: as deep as a fourteenth of the length, 1.5 goal widths wide.
    let (depth, half) = (p.length_m / 14.0, p.goal_width_m * 0.75);
    for s in [-1.0f32, 1.0] {
        gizmos.linestrip_2d(
            [
                Vec2::new(s * hl, half),
                Vec2::new(s * (hl - depth), half),
                Vec2::new(s * (hl - depth), -half),
                Vec2::new(s * hl, -half),
            ],
            LINE_WHITE,
        );
        gizmos.line_2d(
            Vec2::new(s * hl, gw),
            Vec2::new(s * hl, -gw),
            team_color(if s > 0.0 { Team::Yellow } else { Team::Blue }),
        );
    }
}

fn draw_overlays(
    cache: Res<ViewCache>,
    overlays: Res<Overlays>,
    front: NonSend<Front>,
    mut gizmos: Gizmos,
) {
    let (frame, step) = (front.frame(), front.steps_total());
    // A mark's age: the larger of its share of its frame and of its step lifetime.
    let age = |f: u64, s: u64, scale: f32| {
        let by_frames = frame.saturating_sub(f) as f32 / (MARK_FRAMES as f32 * scale);
        let by_steps = step.saturating_sub(s) as f32 / (MARK_STEPS as f32 * scale);
        by_frames.max(by_steps).min(1.0)
    };
    if overlays.levels {
        for r in &cache.robots {
            gizmos.circle_2d(r.pos, ROBOT_SIZE_M * 0.85, level_color(r.level));
        }
    }
    if overlays.view_range
        && let Some(range) = front.config().view_range_m
    {
        for r in &cache.robots {
            gizmos.circle_2d(r.pos, range, team_color(r.id.team).with_alpha(0.35));
        }
    }
    // A replay's trail and marks come from its frames, aged in frames.
    if let Some(p) = &front.replay {
        let trail = p.trail();
        if overlays.trail && trail.len() > 1 {
            let n = trail.len();
            let points = trail.iter().copied().enumerate().map(|(i, at)| {
                let a = 0.1 + 0.8 * i as f32 / n.max(20) as f32;
                (at, BALL_ORANGE.with_alpha(a))
            });
            gizmos.linestrip_gradient_2d(points);
        }
        let fade = |frames: usize| (frames as f32 / REPLAY_MARK_FRAMES as f32).min(1.0);
        if overlays.kicks {
            for k in p.kicks() {
                let color = if k.pass {
                    Color::srgb(0.3, 1.0, 0.3)
                } else {
                    team_color(k.team)
                };
                let a = 1.0 - fade(k.age);
                gizmos.arrow_2d(k.at, k.at + k.velocity * 0.12, color.with_alpha(a));
            }
        }
        if overlays.collisions {
            for (at, age) in p.collisions() {
                let age = fade(age * 3 / 2);
                gizmos.circle_2d(
                    at,
                    0.02 + 0.05 * age,
                    Color::srgba(1.0, 0.2, 0.2, 1.0 - age),
                );
            }
        }
    }
    if overlays.trail && front.replay.is_none() && front.trail.len() > 1 {
        let n = front.trail.len();
        let points = front.trail.iter().copied().enumerate().map(|(i, p)| {
            let a = 0.1 + 0.8 * i as f32 / n.max(TRAIL_STEPS) as f32;
            (p, BALL_ORANGE.with_alpha(a))
        });
        gizmos.linestrip_gradient_2d(points);
    }
    if overlays.kicks && front.replay.is_none() {
        for k in &front.kicks {
            let age = age(k.frame, k.step, 1.0);
            let color = if k.pass {
                Color::srgb(0.3, 1.0, 0.3)
            } else {
                team_color(k.team)
            };
            gizmos.arrow_2d(k.at, k.at + k.velocity * 0.12, color.with_alpha(1.0 - age));
        }
    }
    if overlays.collisions && front.replay.is_none() {
        for c in &front.collisions {
            let age = age(c.frame, c.step, 2.0 / 3.0);
            gizmos.circle_2d(
                c.at,
                0.02 + 0.05 * age,
                Color::srgba(1.0, 0.2, 0.2, 1.0 - age),
            );
        }
    }
    if overlays.field
        && let Some(r) = cache.robots.iter().find(|r| Some(r.id) == front.selected)
    {
        let p = &r.potentials;
        // Each term's vector, scaled by its magnitude (log-compressed: they span decades).
        let terms = [
            (p.v_rp_q, p.rp_q, Color::srgb(1.0, 0.3, 0.3)),
            (p.v_rp_t, p.rp_t, Color::srgb(0.3, 0.8, 1.0)),
            (p.v_ar_b, p.ar_b, BALL_ORANGE),
            (p.v_ar_g, p.ar_g, Color::srgb(1.0, 1.0, 1.0)),
        ];
        for (v, mag, color) in terms {
            let dir = v.normalize_or_zero();
            if dir != Vec2::ZERO {
                let len = 0.05 + 0.08 * bevy::math::ops::ln(1.0 + mag.abs());
                gizmos.arrow_2d(r.pos, r.pos + dir * len, color);
            }
        }
        let drive = r.drive.normalize_or_zero();
        if drive != Vec2::ZERO {
            gizmos.arrow_2d(r.pos, r.pos + drive * 0.3, Color::srgb(1.0, 0.0, 1.0));
        }
        gizmos.rect_2d(
            Isometry2d::from_translation(r.pos),
            Vec2::splat(ROBOT_SIZE_M * 1.5),
            Color::WHITE,
        );
    }
}
