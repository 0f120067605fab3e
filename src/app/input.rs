//! Keyboard and mouse: arrow keys or WASD drive the selected robot of a human team, space
//! kicks, Tab switches robot; a click selects a robot, dragging moves the ball; single keys
//! toggle pause, stepping and the overlays (F1 lists them).

use bevy::prelude::*;
use bevy_egui::input::EguiWantsInput;

use super::{AppSystems, Overlays, ViewCache, cursor_on_pitch, robot_at};
use crate::front::{Front, RobotView, UiAction};
use crate::logic::pitch::RobotId;

/// Whether the help overlay is open (F1).
#[derive(Resource, Clone, Copy, Debug, Default)]
pub struct HelpOpen(pub bool);

/// What a key press (not a held key) does.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Tap {
    /// Held keys and the mouse: handled where they are read ([`keys`], [`mouse`]).
    Held,
    /// Open or close this help.
    Help,
    /// Select the next robot.
    SelectNext,
    /// Pause or run.
    Pause,
    /// One decision cycle.
    Step,
    /// A new game.
    NewGame,
    /// The speed of the key's position in its list (1x, 4x, 16x, max).
    Speed,
    /// Toggle an overlay.
    Overlay(Overlay),
    /// A replay: one frame back.
    StepBack,
    /// A replay: the next goal.
    NextGoal,
    /// A replay: the next goal or shot.
    NextShot,
    /// Close the replay (back to the live match).
    CloseReplay,
    /// Start or stop recording the game on screen.
    Record,
}

/// The overlays a key toggles.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Overlay {
    /// Level rings.
    Levels,
    /// The selected robot's potential field.
    Field,
    /// View ranges.
    ViewRange,
    /// The ball's trail.
    Trail,
    /// Kick and pass arrows.
    Kicks,
    /// Collision flashes.
    Collisions,
}

/// One row of the bindings: the keys, their label and help text, and what a press does.
pub struct Binding {
    /// The keys (none for the mouse rows).
    pub keys: &'static [KeyCode],
    /// How the help overlay and the README name them.
    pub label: &'static str,
    /// What they do.
    pub help: &'static str,
    /// What a press does.
    pub tap: Tap,
}

const fn bind(
    keys: &'static [KeyCode],
    label: &'static str,
    help: &'static str,
    tap: Tap,
) -> Binding {
    Binding {
        keys,
        label,
        help,
        tap,
    }
}

/// The key bindings: what [`keys`] acts on and what the help overlay (and the README) lists,
/// from one table.
pub const KEYS: &[Binding] = &[
    bind(
        &[
            KeyCode::ArrowUp,
            KeyCode::ArrowDown,
            KeyCode::ArrowLeft,
            KeyCode::ArrowRight,
            KeyCode::KeyW,
            KeyCode::KeyA,
            KeyCode::KeyS,
            KeyCode::KeyD,
        ],
        "Arrows / WASD",
        "drive the selected robot (team kind `human`)",
        Tap::Held,
    ),
    bind(&[KeyCode::Space], "Space", "kick (human team)", Tap::Held),
    bind(
        &[KeyCode::Tab],
        "Tab",
        "select the next robot of the selected robot's team",
        Tap::SelectNext,
    ),
    bind(
        &[],
        "Click",
        "select a robot (inspector, field overlay)",
        Tap::Held,
    ),
    bind(&[], "Drag the ball", "move it (any team kind)", Tap::Held),
    bind(
        &[KeyCode::KeyP],
        "P",
        "pause / run (a replay: play / pause)",
        Tap::Pause,
    ),
    bind(
        &[KeyCode::Period],
        ".",
        "one decision cycle (while paused; a replay: one frame on)",
        Tap::Step,
    ),
    bind(
        &[KeyCode::Comma],
        ",",
        "a replay: one frame back",
        Tap::StepBack,
    ),
    bind(
        &[KeyCode::KeyG],
        "G",
        "a replay: the next goal",
        Tap::NextGoal,
    ),
    bind(
        &[KeyCode::KeyH],
        "H",
        "a replay: the next goal or shot",
        Tap::NextShot,
    ),
    bind(
        &[KeyCode::Escape],
        "Esc",
        "close the replay (back to the live match)",
        Tap::CloseReplay,
    ),
    bind(
        &[KeyCode::KeyR],
        "R",
        "record the game on screen / stop and save it",
        Tap::Record,
    ),
    bind(&[KeyCode::KeyN], "N", "new game", Tap::NewGame),
    bind(
        &[
            KeyCode::Digit1,
            KeyCode::Digit2,
            KeyCode::Digit3,
            KeyCode::Digit4,
        ],
        "1 2 3 4",
        "speed 1x, 4x, 16x, max",
        Tap::Speed,
    ),
    bind(
        &[KeyCode::KeyL],
        "L",
        "level rings",
        Tap::Overlay(Overlay::Levels),
    ),
    bind(
        &[KeyCode::KeyF],
        "F",
        "potential field of the selected robot",
        Tap::Overlay(Overlay::Field),
    ),
    bind(
        &[KeyCode::KeyV],
        "V",
        "view ranges",
        Tap::Overlay(Overlay::ViewRange),
    ),
    bind(
        &[KeyCode::KeyT],
        "T",
        "ball trail",
        Tap::Overlay(Overlay::Trail),
    ),
    bind(
        &[KeyCode::KeyK],
        "K",
        "kick and pass arrows",
        Tap::Overlay(Overlay::Kicks),
    ),
    bind(
        &[KeyCode::KeyC],
        "C",
        "collision flashes",
        Tap::Overlay(Overlay::Collisions),
    ),
    bind(&[KeyCode::F1], "F1", "this help", Tap::Help),
];

pub(super) fn plugin(app: &mut App) {
    app.init_resource::<HelpOpen>();
    app.add_systems(Update, (keys, mouse, drop_files).in_set(AppSystems::Input));
}

/// A file dropped on the window: a replay opens, a config loads (desktop only: the browser
/// has its file picker).
fn drop_files(
    mut dropped: MessageReader<bevy::window::FileDragAndDrop>,
    mut front: NonSendMut<Front>,
) {
    for d in dropped.read() {
        let bevy::window::FileDragAndDrop::DroppedFile { path_buf, .. } = d else {
            continue;
        };
        let name = path_buf.to_string_lossy();
        if name.ends_with(".ron") || name.ends_with(".ron.gz") {
            front.apply(UiAction::LoadConfig(path_buf.clone()));
        } else {
            front.apply(UiAction::OpenReplay(path_buf.clone()));
        }
    }
}

fn keys(
    input: Res<ButtonInput<KeyCode>>,
    wants: Res<EguiWantsInput>,
    mut front: NonSendMut<Front>,
    mut overlays: ResMut<Overlays>,
    mut help: ResMut<HelpOpen>,
) {
    let help_keys = KEYS.iter().filter(|b| b.tap == Tap::Help);
    if help_keys
        .flat_map(|b| b.keys)
        .any(|&k| input.just_pressed(k))
    {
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
    for binding in KEYS {
        for (i, &key) in binding.keys.iter().enumerate() {
            if !input.just_pressed(key) {
                continue;
            }
            let o = &mut *overlays;
            match binding.tap {
                // F1 is read above, before a text field may take the keys.
                Tap::Held | Tap::Help => {}
                Tap::SelectNext => front.apply(UiAction::SelectNext),
                Tap::Pause => {
                    let paused = match &front.replay {
                        Some(r) => r.playing,
                        None => !front.paused,
                    };
                    front.apply(UiAction::SetPaused(paused));
                }
                Tap::StepBack => front.apply(UiAction::StepBack),
                Tap::NextGoal => front.apply(UiAction::NextGoal),
                Tap::NextShot => front.apply(UiAction::NextShot),
                Tap::CloseReplay => front.apply(UiAction::CloseReplay),
                Tap::Record => {
                    if front.recording.is_some() {
                        front.apply(UiAction::StopRecording(None));
                    } else {
                        front.apply(UiAction::StartRecording);
                    }
                }
                Tap::Step => front.apply(UiAction::StepCycle),
                Tap::NewGame => front.apply(UiAction::NewGame),
                Tap::Speed => {
                    if let Some(&speed) = crate::front::Speed::ALL.get(i) {
                        front.apply(UiAction::SetSpeed(speed));
                    }
                }
                Tap::Overlay(which) => {
                    let flag = match which {
                        Overlay::Levels => &mut o.levels,
                        Overlay::Field => &mut o.field,
                        Overlay::ViewRange => &mut o.view_range,
                        Overlay::Trail => &mut o.trail,
                        Overlay::Kicks => &mut o.kicks,
                        Overlay::Collisions => &mut o.collisions,
                    };
                    *flag = !*flag;
                }
            }
        }
    }
}

/// Within this distance of the ball's centre a press grabs the ball (m).
const BALL_GRAB_M: f32 = 0.06;

/// What the left button does in one frame.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
struct Click {
    /// Select this robot.
    select: Option<RobotId>,
    /// Move the ball here.
    place_ball: Option<Vec2>,
    /// A ball drag goes on into the next frame.
    dragging: bool,
}

/// The left button's frame, as [`ButtonInput`] reports it: `just_pressed`, `pressed`, and
/// whether egui wants the pointer, the cursor on the pitch (m), the ball, the robots, and
/// whether a ball drag was going on. A press on the ball starts a drag that moves it until
/// release; a press elsewhere selects the robot under the cursor. A press released within
/// the same frame (a click shorter than a frame) is `just_pressed` but no longer `pressed`:
/// it still selects, or moves the ball once.
fn click(
    just_pressed: bool,
    pressed: bool,
    over_panel: bool,
    at: Option<Vec2>,
    ball: Vec2,
    robots: &[RobotView],
    dragging: bool,
) -> Click {
    if !(pressed || just_pressed) || (over_panel && !dragging) {
        return Click::default();
    }
    // Off the pitch a drag waits for the cursor to come back.
    let Some(at) = at else {
        return Click {
            dragging: dragging && pressed,
            ..default()
        };
    };
    let mut dragging = dragging;
    let mut select = None;
    if just_pressed {
        if at.distance(ball) < BALL_GRAB_M {
            dragging = true;
        } else {
            select = robot_at(robots, at);
        }
    }
    Click {
        select,
        place_ball: dragging.then_some(at),
        dragging: dragging && pressed,
    }
}

/// A click selects the robot under the cursor; a press on the ball drags it (see [`click`]).
fn mouse(
    buttons: Res<ButtonInput<MouseButton>>,
    wants: Res<EguiWantsInput>,
    window: Single<&Window>,
    camera: Single<(&Camera, &GlobalTransform)>,
    cache: Res<ViewCache>,
    mut front: NonSendMut<Front>,
    mut dragging: Local<bool>,
) {
    let c = click(
        buttons.just_pressed(MouseButton::Left),
        buttons.pressed(MouseButton::Left),
        wants.wants_any_pointer_input(),
        cursor_on_pitch(&window, (camera.0, camera.1)),
        cache.ball,
        &cache.robots,
        *dragging,
    );
    *dragging = c.dragging;
    if let Some(id) = c.select {
        front.apply(UiAction::Select(Some(id)));
    }
    if let Some(at) = c.place_ball {
        front.apply(UiAction::PlaceBall(at));
    }
}

#[cfg(test)]
mod tests {
    #[test]
    fn no_key_is_bound_twice_and_every_press_has_a_key() {
        let mut seen = Vec::new();
        for b in super::KEYS {
            for k in b.keys {
                assert!(!seen.contains(k), "{k:?} is bound twice");
                seen.push(*k);
            }
            assert!(
                b.tap == super::Tap::Held || !b.keys.is_empty(),
                "{}",
                b.label
            );
        }
        let speed = super::KEYS
            .iter()
            .find(|b| b.tap == super::Tap::Speed)
            .unwrap();
        assert_eq!(speed.keys.len(), crate::front::Speed::ALL.len());
    }

    use bevy::camera::{CameraProjection, OrthographicProjection, RenderTargetInfo};
    use bevy::input::ButtonState;
    use bevy::input::mouse::MouseButtonInput;

    use super::*;
    use crate::logic::config::SimConfig;
    use crate::logic::pitch::Team;

    const SIZE: UVec2 = UVec2::new(800, 600);

    /// The `mouse` system in an app with input but no window backend: a `Window` entity
    /// with the cursor at its centre, and a camera looking at `at`, so the cursor is on `at`.
    fn app_looking_at(at: Vec2) -> App {
        let front = Front::new(SimConfig::default(), Default::default()).unwrap();
        let mut app = App::new();
        app.add_plugins((MinimalPlugins, bevy::input::InputPlugin));
        app.init_resource::<EguiWantsInput>();
        let mut front = front;
        app.insert_resource(ViewCache {
            robots: front.robots(),
            ball: front.ball(),
            pitch: front.pitch(),
            frame: 0,
        });
        app.insert_non_send(front);
        app.add_systems(Update, mouse);
        let mut window = Window::default();
        window.resolution.set_physical_resolution(SIZE.x, SIZE.y);
        window.resolution.set_scale_factor(1.0);
        window.set_cursor_position(Some(SIZE.as_vec2() / 2.0));
        let window = app.world_mut().spawn(window).id();
        let mut camera = Camera::default();
        camera.computed.target_info = Some(RenderTargetInfo {
            physical_size: SIZE,
            scale_factor: 1.0,
        });
        let mut projection = OrthographicProjection::default_2d();
        projection.update(SIZE.x as f32, SIZE.y as f32);
        camera.computed.clip_from_view = projection.get_clip_from_view();
        app.world_mut()
            .spawn((camera, GlobalTransform::from_translation(at.extend(0.0))));
        app.insert_resource(TestWindow(window));
        app
    }

    #[derive(Resource)]
    struct TestWindow(Entity);

    /// Presses `key` for one frame of an app running the `keys` system.
    fn press(app: &mut App, key: KeyCode) {
        use bevy::input::keyboard::{Key, KeyboardInput};
        let window = app.world().resource::<TestWindow>().0;
        for state in [ButtonState::Pressed, ButtonState::Released] {
            app.world_mut().write_message(KeyboardInput {
                key_code: key,
                logical_key: Key::Unidentified(bevy::input::keyboard::NativeKey::Unidentified),
                state,
                text: None,
                repeat: false,
                window,
            });
            app.update();
        }
    }

    #[test]
    fn the_bound_keys_do_what_the_help_says() {
        let mut app = app_looking_at(Vec2::ZERO);
        app.init_resource::<Overlays>();
        app.init_resource::<HelpOpen>();
        app.add_systems(Update, keys);
        let front = |app: &App| {
            let f = app.world().non_send::<Front>();
            (f.paused, f.speed)
        };
        press(&mut app, KeyCode::KeyP);
        assert!(front(&app).0, "P pauses");
        press(&mut app, KeyCode::Digit3);
        assert_eq!(front(&app).1, crate::front::Speed::X16, "3 is 16x");
        let levels = app.world().resource::<Overlays>().levels;
        press(&mut app, KeyCode::KeyL);
        assert_ne!(
            app.world().resource::<Overlays>().levels,
            levels,
            "L toggles the rings"
        );
        press(&mut app, KeyCode::F1);
        assert!(app.world().resource::<HelpOpen>().0, "F1 opens the help");
    }

    fn button(app: &mut App, state: ButtonState) {
        let window = app.world().resource::<TestWindow>().0;
        app.world_mut().write_message(MouseButtonInput {
            button: MouseButton::Left,
            state,
            window,
        });
    }

    fn look_at(app: &mut App, at: Vec2) {
        let mut q = app.world_mut().query::<&mut GlobalTransform>();
        *q.single_mut(app.world_mut()).unwrap() = GlobalTransform::from_translation(at.extend(0.0));
    }

    fn yellow_robot(app: &App) -> RobotView {
        let robots = &app.world().resource::<ViewCache>().robots;
        robots
            .iter()
            .find(|r| r.id.team == Team::Yellow)
            .unwrap()
            .clone()
    }

    #[test]
    fn a_press_and_release_in_one_frame_selects_the_robot_under_the_cursor() {
        let mut app = app_looking_at(Vec2::ZERO);
        let target = yellow_robot(&app);
        look_at(&mut app, target.pos);
        assert_ne!(app.world().non_send::<Front>().selected, Some(target.id));
        button(&mut app, ButtonState::Pressed);
        button(&mut app, ButtonState::Released);
        app.update();
        let buttons = app.world().resource::<ButtonInput<MouseButton>>();
        assert!(
            buttons.just_pressed(MouseButton::Left) && !buttons.pressed(MouseButton::Left),
            "the frame a click shorter than a frame gives"
        );
        assert_eq!(app.world().non_send::<Front>().selected, Some(target.id));
    }

    #[test]
    fn a_press_on_the_ball_drags_it_until_release() {
        let ball = Vec2::ZERO;
        let mut app = app_looking_at(ball);
        app.world_mut().resource_mut::<ViewCache>().ball = ball;
        // Where the ball is after the match's next step (the app under test does not step;
        // in that step the placed ball may roll a millimetre or so).
        let place = |app: &mut App| {
            let mut front = app.world_mut().non_send_mut::<Front>();
            front.run_steps(1);
            Some(front.ball())
        };
        button(&mut app, ButtonState::Pressed);
        app.update();
        assert!(place(&mut app).unwrap().distance(ball) < 0.02);
        let to = Vec2::new(0.3, -0.2);
        look_at(&mut app, to);
        app.update();
        let got = place(&mut app).unwrap();
        assert!(got.distance(to) < 0.02, "held: the ball follows, {got}");
        button(&mut app, ButtonState::Released);
        app.update();
        look_at(&mut app, Vec2::new(-0.3, 0.2));
        app.update();
        let got = place(&mut app).unwrap();
        assert!(got.distance(to) < 0.02, "released: the ball stays, {got}");
    }

    #[test]
    fn click_decides_select_drag_and_nothing() {
        let robot = RobotView {
            pos: Vec2::new(0.5, 0.0),
            ..yellow_robot(&app_looking_at(Vec2::ZERO))
        };
        let (id, on_robot) = (robot.id, Some(robot.pos));
        let robots = [robot];
        let ball = Vec2::ZERO;
        // A click inside one frame, and a press that is still held, both select.
        for pressed in [false, true] {
            let c = click(true, pressed, false, on_robot, ball, &robots, false);
            assert_eq!(c.select, Some(id), "pressed {pressed}");
            assert!(!c.dragging && c.place_ball.is_none());
        }
        // Holding the button after the press selects nothing more.
        assert_eq!(
            click(false, true, false, on_robot, ball, &robots, false),
            Click::default()
        );
        // Over the panel, nothing.
        assert_eq!(
            click(true, false, true, on_robot, ball, &robots, false),
            Click::default()
        );
        // On the ball: a drag while held, one move for a click inside one frame.
        let c = click(true, true, false, Some(ball), ball, &robots, false);
        assert_eq!((c.place_ball, c.dragging), (Some(ball), true));
        let c = click(true, false, false, Some(ball), ball, &robots, false);
        assert_eq!((c.place_ball, c.dragging), (Some(ball), false));
        // A drag goes on over the panel and off the pitch, and ends on release.
        let c = click(
            false,
            true,
            true,
            Some(on_robot.unwrap()),
            ball,
            &robots,
            true,
        );
        assert_eq!((c.place_ball, c.dragging, c.select), (on_robot, true, None));
        let c = click(false, true, false, None, ball, &robots, true);
        assert_eq!((c.place_ball, c.dragging), (None, true));
        assert_eq!(
            click(false, false, false, on_robot, ball, &robots, true),
            Click::default()
        );
    }
}
