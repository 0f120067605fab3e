//! Keyboard and mouse: arrow keys or WASD drive the selected robot of a human team, space
//! kicks, Tab switches robot; a click selects a robot, dragging moves the ball; single keys
//! toggle pause, stepping and the overlays (F1 lists them).

use bevy::prelude::*;
use bevy_egui::input::EguiWantsInput;

use super::{AppSystems, Overlays, ViewCache, cursor_on_pitch, robot_at};
use crate::front::{Front, UiAction};

/// Whether the help overlay is open (F1).
#[derive(Resource, Clone, Copy, Debug, Default)]
pub struct HelpOpen(pub bool);

/// The key bindings, as the help overlay and the README list them.
pub const KEYS: &[(&str, &str)] = &[
    (
        "Arrows / WASD",
        "drive the selected robot (team kind `human`)",
    ),
    ("Space", "kick (human team)"),
    ("Tab", "select the next robot of the selected robot's team"),
    ("Click", "select a robot (inspector, field overlay)"),
    ("Drag the ball", "move it (any team kind)"),
    ("P", "pause / run"),
    (".", "one decision cycle (while paused)"),
    ("N", "new game"),
    ("1 2 3 4", "speed 1x, 4x, 16x, max"),
    ("L", "level rings"),
    ("F", "potential field of the selected robot"),
    ("V", "view ranges"),
    ("T", "ball trail"),
    ("K", "kick and pass arrows"),
    ("C", "collision flashes"),
    ("F1", "this help"),
];

pub(super) fn plugin(app: &mut App) {
    app.init_resource::<HelpOpen>();
    app.add_systems(Update, (keys, mouse).in_set(AppSystems::Input));
}

fn keys(
    input: Res<ButtonInput<KeyCode>>,
    wants: Res<EguiWantsInput>,
    mut front: NonSendMut<Front>,
    mut overlays: ResMut<Overlays>,
    mut help: ResMut<HelpOpen>,
) {
    if input.just_pressed(KeyCode::F1) {
        help.0 = !help.0;
    }
    // Typing into a text field must not drive robots.
    if wants.wants_any_keyboard_input() {
        return;
    }
    let axis = |neg: [KeyCode; 2], pos: [KeyCode; 2]| {
        f32::from(u8::from(input.any_pressed(pos))) - f32::from(u8::from(input.any_pressed(neg)))
    };
    let drive = Vec2::new(
        axis(
            [KeyCode::ArrowLeft, KeyCode::KeyA],
            [KeyCode::ArrowRight, KeyCode::KeyD],
        ),
        axis(
            [KeyCode::ArrowDown, KeyCode::KeyS],
            [KeyCode::ArrowUp, KeyCode::KeyW],
        ),
    );
    front.apply(UiAction::Drive {
        drive: drive.normalize_or_zero(),
        kick: input.pressed(KeyCode::Space),
    });
    if input.just_pressed(KeyCode::Tab) {
        front.apply(UiAction::SelectNext);
    }
    if input.just_pressed(KeyCode::KeyP) {
        let paused = !front.paused;
        front.apply(UiAction::SetPaused(paused));
    }
    if input.just_pressed(KeyCode::Period) {
        front.apply(UiAction::StepCycle);
    }
    if input.just_pressed(KeyCode::KeyN) {
        front.apply(UiAction::NewGame);
    }
    for (key, speed) in [
        KeyCode::Digit1,
        KeyCode::Digit2,
        KeyCode::Digit3,
        KeyCode::Digit4,
    ]
    .into_iter()
    .zip(crate::front::Speed::ALL)
    {
        if input.just_pressed(key) {
            front.apply(UiAction::SetSpeed(speed));
        }
    }
    let o = &mut *overlays;
    let toggles: [(KeyCode, &mut bool); 6] = [
        (KeyCode::KeyL, &mut o.levels),
        (KeyCode::KeyF, &mut o.field),
        (KeyCode::KeyV, &mut o.view_range),
        (KeyCode::KeyT, &mut o.trail),
        (KeyCode::KeyK, &mut o.kicks),
        (KeyCode::KeyC, &mut o.collisions),
    ];
    for (key, flag) in toggles {
        if input.just_pressed(key) {
            *flag = !*flag;
        }
    }
}

/// A press on the ball starts a drag that moves it until release; a press elsewhere selects
/// the robot under the cursor.
fn mouse(
    buttons: Res<ButtonInput<MouseButton>>,
    wants: Res<EguiWantsInput>,
    window: Single<&Window>,
    camera: Single<(&Camera, &GlobalTransform)>,
    cache: Res<ViewCache>,
    mut front: NonSendMut<Front>,
    mut dragging: Local<bool>,
) {
    if !buttons.pressed(MouseButton::Left) {
        *dragging = false;
        return;
    }
    if wants.wants_any_pointer_input() && !*dragging {
        return;
    }
    let Some(at) = cursor_on_pitch(&window, (camera.0, camera.1)) else {
        return;
    };
    if buttons.just_pressed(MouseButton::Left) {
        if at.distance(cache.ball) < 0.06 {
            *dragging = true;
        } else if let Some(id) = robot_at(&cache.robots, at) {
            front.apply(UiAction::Select(Some(id)));
        }
    }
    if *dragging {
        front.apply(UiAction::PlaceBall(at));
    }
}
