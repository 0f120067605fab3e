//! The desktop (and browser) app: a window with the pitch, the overlays and the egui panel,
//! around the [`Front`] that owns the running simulation.
//!
//! Each frame runs, in order ([`AppSystems`]): the keyboard and mouse become requests to the
//! match; the match advances by the steps the speed asks for (at "max", as many as fit in the
//! frame's budget); the view follows it; the panel draws in egui's pass. The simulation
//! never waits for a frame and never reads the wall clock: the clock only decides how many
//! of its steps a frame runs.

use std::path::PathBuf;
use std::time::Duration;

use bevy::prelude::*;
use bevy::render::view::screenshot::{Screenshot, ScreenshotCaptured};
use bevy::window::WindowResolution;
use bevy_egui::EguiPlugin;

use crate::front::{Front, RobotView, Speed, UiAction};
use crate::logic::config::MAX_TEAM_SIZE;
use crate::logic::pitch::{Pitch, RobotId, Team};
use crate::logic::team::PerTeam;

mod input;
mod ui;
mod view;
#[cfg(target_arch = "wasm32")]
pub mod web;

pub use view::{BALL_ORANGE, BLUE, PITCH_GREEN, YELLOW};

/// How the app starts (the command line's flags without a subcommand).
#[derive(Clone, Debug, Default)]
pub struct AppOptions {
    /// Robots per team, instead of the default 5 (1 to 11).
    pub team_size: Option<usize>,
    /// Start at this speed.
    pub speed: Option<Speed>,
    /// Turn every overlay on.
    pub all_overlays: bool,
    /// Quit after this many frames, printing the frame-time and cycles-per-second figures.
    pub frames: Option<u32>,
    /// Save a PNG screenshot of the window at the last frame (with `frames`, default 120).
    pub screenshot: Option<PathBuf>,
    /// Window size in logical pixels.
    pub size: Option<(u32, u32)>,
    /// What was wrong with the options (the browser's URL); the panel shows it at the start.
    pub problems: Vec<String>,
    /// A replay to watch from the start (`aspl-soccer replay FILE`), with its name.
    pub replay: Option<(String, crate::replay::Replay)>,
    /// A replay to fetch and watch (the browser's `?replay=URL`, relative to the page).
    pub replay_url: Option<String>,
    /// A match to fetch and set up (the browser's `?config=URL&blue=URL&yellow=URL&seed=N`),
    /// or with `game=N` to re-simulate and watch.
    pub setup: Option<UrlSetup>,
}

/// The files and overrides of a link to a match (see [`crate::front::Setup`]): URLs relative
/// to the page; a policy URL `embedded` names the app's own trained policy of that side.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct UrlSetup {
    /// `config=URL`.
    pub config: Option<String>,
    /// `blue=URL`, `yellow=URL`.
    pub policies: PerTeam<Option<String>>,
    /// `team-size=N` (which also sizes the live match without a link).
    pub team_size: Option<usize>,
    /// `seed=N`.
    pub seed: Option<u64>,
    /// `game=N` (0-based): re-simulate that game and watch it.
    pub game: Option<u32>,
}

impl AppOptions {
    /// The browser app's options from its URL's query string, such as
    /// `?team-size=3&speed=max&overlays=all`, and what was wrong with it (those parameters
    /// keep their defaults) in [`AppOptions::problems`].
    pub fn from_query(search: &str) -> AppOptions {
        let mut options = AppOptions::default();
        let mut setup = UrlSetup::default();
        let mut problems = Vec::new();
        for pair in search.trim_start_matches('?').split('&') {
            if pair.is_empty() {
                continue;
            }
            let (key, value) = pair.split_once('=').unwrap_or((pair, ""));
            match key {
                "team-size" => match value.parse::<usize>() {
                    Ok(n) if (1..=MAX_TEAM_SIZE).contains(&n) => options.team_size = Some(n),
                    _ => problems.push(format!(
                        "team-size={value}: not a team size from 1 to {MAX_TEAM_SIZE}"
                    )),
                },
                "speed" => match value.parse::<Speed>() {
                    Ok(s) => options.speed = Some(s),
                    Err(e) => problems.push(format!("speed={value}: {e}")),
                },
                "overlays" if value == "all" => options.all_overlays = true,
                "replay" if !value.is_empty() => options.replay_url = Some(value.to_string()),
                "config" if !value.is_empty() => setup.config = Some(value.to_string()),
                "blue" if !value.is_empty() => setup.policies[Team::Blue] = Some(value.into()),
                "yellow" if !value.is_empty() => {
                    setup.policies[Team::Yellow] = Some(value.into());
                }
                "seed" => match value.parse::<u64>() {
                    Ok(s) => setup.seed = Some(s),
                    Err(_) => problems.push(format!("seed={value}: not a whole number")),
                },
                "game" => match value.parse::<u32>() {
                    Ok(g) if g <= crate::rerun::MAX_GAME => setup.game = Some(g),
                    _ => problems.push(format!(
                        "game={value}: not a game from 0 to {}",
                        crate::rerun::MAX_GAME
                    )),
                },
                _ => problems.push(format!(
                    "`{pair}` in the URL is not understood (team-size, speed, overlays=all, \
                     replay=URL, config=URL, blue=URL, yellow=URL, seed=N, game=N)"
                )),
            }
        }
        if setup != UrlSetup::default() {
            if options.replay_url.is_some() {
                problems.push(
                    "replay=URL opens a recorded game, config, blue, yellow, seed and game set \
                     one up: the link's replay is opened and the rest left out"
                        .into(),
                );
            } else {
                setup.team_size = options.team_size;
                options.setup = Some(setup);
            }
        }
        AppOptions {
            problems,
            ..options
        }
    }
}

/// The app's frame, in order.
#[derive(SystemSet, Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum AppSystems {
    /// Keyboard and mouse become requests to the match.
    Input,
    /// The match advances.
    Simulate,
    /// The sprites follow; the overlays are drawn.
    View,
    /// Frame counting, screenshots, quitting.
    Record,
}

/// Which overlays are drawn.
#[derive(Resource, Clone, Debug)]
pub struct Overlays {
    /// Each robot's level as a coloured ring.
    pub levels: bool,
    /// Shirt numbers and level numbers.
    pub labels: bool,
    /// The selected robot's four potentials and its drive direction.
    pub field: bool,
    /// View-range circles.
    pub view_range: bool,
    /// The ball's recent trail.
    pub trail: bool,
    /// Kicks and passes as short-lived arrows.
    pub kicks: bool,
    /// Collisions, flashed where they happen.
    pub collisions: bool,
}

impl Overlays {
    fn all() -> Overlays {
        Overlays {
            levels: true,
            labels: true,
            field: true,
            view_range: true,
            trail: true,
            kicks: true,
            collisions: true,
        }
    }
}

impl Default for Overlays {
    /// Everything but the view ranges, which cover most of the pitch at 5 v 5.
    fn default() -> Self {
        Overlays {
            levels: true,
            labels: true,
            field: true,
            view_range: false,
            trail: true,
            kicks: true,
            collisions: true,
        }
    }
}

/// The panel's width in logical pixels (the view fits the pitch into the rest).
#[derive(Resource, Clone, Copy, Debug)]
pub struct PanelWidth(pub f32);

/// What the view and the panel draw this frame, read once from the match.
#[derive(Resource, Clone, Debug)]
pub struct ViewCache {
    /// Every robot.
    pub robots: Vec<RobotView>,
    /// The ball.
    pub ball: Vec2,
    /// The pitch.
    pub pitch: Pitch,
    /// Frames drawn.
    pub frame: u64,
}

/// Frame-time and speed figures, printed at the end of a `--frames` run.
#[derive(Resource, Clone, Debug, Default)]
pub struct FrameStats {
    /// Frames drawn.
    pub frames: u32,
    /// Frame times (s), after the first 10 frames.
    pub frame_times: Vec<f32>,
    /// Physics steps run after the first 10 frames.
    pub steps: u64,
    /// Wall time covered by `frame_times`.
    pub seconds: f64,
    /// Steps run in the last frame.
    pub last_steps: u32,
    /// Time the last frame spent outside the simulation (drawing, the panel), smoothed (s).
    pub overhead: f32,
    /// Time the simulation took last frame (s).
    pub last_sim: f32,
    /// Time the simulation took in all frames so far (s).
    pub sim_total: f64,
    /// Decision cycles per second over the last second, for the panel.
    pub cycles_per_second: f32,
    window: (f64, u64),
}

#[derive(Resource, Clone, Debug, Default)]
struct Capture {
    frames: Option<u32>,
    screenshot: Option<PathBuf>,
    requested: bool,
    saved: Option<Result<(), String>>,
}

/// Why the desktop app cannot open its window, if the environment already tells: on Linux
/// the window needs an X server named by `DISPLAY`, because the `gui` feature builds winit
/// with X11 only (a Wayland session serves it through XWayland, which sets `DISPLAY`).
/// `display` and `wayland` are the values of `DISPLAY` and `WAYLAND_DISPLAY`; empty counts
/// as unset. Checked before the window is built, where winit would panic instead. A
/// `DISPLAY` that names no running server, or a machine without a Vulkan or GL driver,
/// still ends in winit's or Bevy's panic: neither offers a way to ask first.
#[cfg(target_os = "linux")]
pub fn display_problem(
    display: Option<&std::ffi::OsStr>,
    wayland: Option<&std::ffi::OsStr>,
) -> Option<String> {
    let set = |v: Option<&std::ffi::OsStr>| v.is_some_and(|v| !v.is_empty());
    const ELSE: &str = "run it under `xvfb-run` (`xvfb-run -a aspl-soccer`), \
                        or use `aspl-soccer train` for headless work (see --help)";
    match (set(display), set(wayland)) {
        (true, _) => None,
        (false, false) => Some(format!(
            "no display: DISPLAY and WAYLAND_DISPLAY are unset. Run the app in a desktop \
             session, or {ELSE}."
        )),
        (false, true) => Some(format!(
            "no X11 display: DISPLAY is unset, and this build opens its window through X11 \
             only (WAYLAND_DISPLAY is set, but Wayland support is not built in). Run the app \
             with XWayland's DISPLAY (most Wayland desktops set it), or {ELSE}."
        )),
    }
}

/// Runs the app until its window closes (or `--frames` are done), starting from `front`
/// ([`Front::with_embedded_policies`] on the desktop, the site's files in the browser).
pub fn run(options: AppOptions, mut front: Front) -> AppExit {
    // The trained policies' failure (if any) outlives the options' rebuild.
    let startup = front.message.clone().filter(|m| m.error);
    if let Some(n) = options.team_size {
        front.apply(UiAction::SetTeamSize(n));
    }
    if let Some(s) = options.speed {
        front.apply(UiAction::SetSpeed(s));
    }
    let problems: Vec<String> = startup
        .map(|m| m.text)
        .into_iter()
        .chain(options.problems.iter().cloned())
        .collect();
    if !problems.is_empty() {
        front.fail(problems.join("; "));
    }
    if let Some((name, replay)) = options.replay {
        front.watch(name, replay);
    }
    let (w, h) = options.size.unwrap_or((1280, 800));
    let mut app = App::new();
    app.add_plugins(
        DefaultPlugins
            .set(WindowPlugin {
                primary_window: Some(Window {
                    title: "aspl-soccer".into(),
                    resolution: WindowResolution::new(w, h),
                    fit_canvas_to_parent: true,
                    canvas: Some("#bevy".into()),
                    ..default()
                }),
                ..default()
            })
            .set(AssetPlugin {
                meta_check: bevy::asset::AssetMetaCheck::Never,
                ..default()
            }),
    );
    app.add_plugins(EguiPlugin::default());
    app.insert_resource(ClearColor(Color::srgb(0.08, 0.09, 0.10)));
    let cache = ViewCache {
        robots: front.robots(),
        ball: front.ball(),
        pitch: front.pitch(),
        frame: 0,
    };
    app.insert_non_send(front)
        .insert_resource(cache)
        .insert_resource(if options.all_overlays {
            Overlays::all()
        } else {
            Overlays::default()
        })
        .insert_resource(PanelWidth(0.0))
        .init_resource::<FrameStats>()
        .insert_resource(Capture {
            frames: options.frames.or(options.screenshot.as_ref().map(|_| 120)),
            screenshot: options.screenshot,
            ..default()
        });
    app.configure_sets(
        Update,
        (
            AppSystems::Input,
            AppSystems::Simulate,
            AppSystems::View,
            AppSystems::Record,
        )
            .chain(),
    );
    app.add_plugins((input::plugin, view::plugin, ui::plugin));
    #[cfg(target_arch = "wasm32")]
    app.add_plugins(web::plugin);
    #[cfg(target_arch = "wasm32")]
    if let Some(url) = options.replay_url {
        web::fetch_replay(url);
    }
    #[cfg(target_arch = "wasm32")]
    if let Some(setup) = options.setup {
        web::fetch_setup(setup);
    }
    app.add_systems(
        Update,
        (
            simulate.in_set(AppSystems::Simulate),
            record_frame.in_set(AppSystems::Record),
        ),
    );
    app.add_observer(save_screenshot);
    app.run()
}

/// How much of a frame the simulation may take (s): at "max", what is left of a 60 Hz frame
/// after drawing, but at least `draw_factor` times the drawing's time, within `max_range`;
/// at a fixed speed at most `fixed`, which stops a slow frame from snowballing (the match
/// then runs slower than the speed asks for, and the frame rate holds).
struct FrameBudget {
    draw_factor: f32,
    max_range: (f32, f32),
    fixed: f32,
}

/// On the desktop the simulation gets twice the drawing's time even when drawing is slow
/// (software rendering), so "max" stays above half the headless speed.
#[cfg(not(target_arch = "wasm32"))]
const BUDGET: FrameBudget = FrameBudget {
    draw_factor: 2.0,
    max_range: (0.004, 0.2),
    fixed: 0.05,
};

/// In the browser the page must stay responsive: where drawing is slow (software WebGL) the
/// simulation takes at most half the drawing's time, so the frame rate stays at two thirds
/// of what drawing alone allows, and never more than 100 ms (40 ms at a fixed speed).
#[cfg(target_arch = "wasm32")]
const BUDGET: FrameBudget = FrameBudget {
    draw_factor: 0.5,
    max_range: (0.004, 0.1),
    fixed: 0.04,
};

/// Advances the match by this frame's share (within [`BUDGET`]) and refreshes the view
/// cache.
fn simulate(
    time: Res<Time<Real>>,
    mut front: NonSendMut<Front>,
    mut cache: ResMut<ViewCache>,
    mut stats: ResMut<FrameStats>,
) {
    front.sync_live();
    let frame = time.delta_secs();
    // One long frame (the first, or one after a hidden tab) must not hold the budget at its
    // cap for the next second or so.
    let overhead = (frame - stats.last_sim).clamp(0.0, 0.25);
    stats.overhead = if stats.overhead == 0.0 {
        overhead
    } else {
        0.9 * stats.overhead + 0.1 * overhead
    };
    let budget = if front.speed == Speed::Max {
        (1.0 / 60.0 - stats.overhead)
            .max(BUDGET.draw_factor * stats.overhead)
            .clamp(BUDGET.max_range.0, BUDGET.max_range.1)
    } else {
        BUDGET.fixed
    };
    let started = bevy::platform::time::Instant::now();
    let steps = front.advance(time.delta(), Duration::from_secs_f32(budget));
    stats.last_sim = started.elapsed().as_secs_f32();
    stats.sim_total += f64::from(stats.last_sim);
    stats.last_steps = steps;
    let per_cycle = u64::from(front.config().steps_per_cycle);
    stats.window.0 += f64::from(frame);
    stats.window.1 += u64::from(steps);
    if stats.window.0 >= 1.0 {
        stats.cycles_per_second = (stats.window.1 / per_cycle) as f32 / stats.window.0 as f32;
        stats.window = (0.0, 0);
    }
    cache.robots = front.robots();
    cache.ball = front.ball();
    cache.pitch = front.pitch();
    cache.frame += 1;
}

fn record_frame(
    mut commands: Commands,
    time: Res<Time<Real>>,
    front: NonSend<Front>,
    mut stats: ResMut<FrameStats>,
    mut capture: ResMut<Capture>,
    mut exit: MessageWriter<AppExit>,
) {
    stats.frames += 1;
    if stats.frames > 10 {
        let dt = time.delta_secs();
        stats.frame_times.push(dt);
        stats.seconds += f64::from(dt);
        stats.steps += u64::from(stats.last_steps);
    }
    let Some(limit) = capture.frames else { return };
    if stats.frames < limit {
        return;
    }
    if let Some(path) = capture.screenshot.clone() {
        if !capture.requested {
            capture.requested = true;
            commands.spawn(Screenshot::primary_window());
            info!("screenshot requested for {}", path.display());
        }
        match capture.saved.take() {
            None => {
                // The capture arrives a few frames later; give up after 10 s of frames.
                if stats.frames > limit + 600 {
                    error!("no screenshot arrived");
                    exit.write(AppExit::error());
                }
                return;
            }
            Some(Err(e)) => {
                error!("{e}");
                exit.write(AppExit::error());
                return;
            }
            Some(Ok(())) => {}
        }
    }
    print_stats(&stats, &front);
    exit.write(AppExit::Success);
}

fn print_stats(stats: &FrameStats, front: &Front) {
    let mut t = stats.frame_times.clone();
    t.sort_by(f32::total_cmp);
    let mean = if t.is_empty() {
        0.0
    } else {
        t.iter().sum::<f32>() / t.len() as f32
    };
    let p95 = t.get(t.len() * 95 / 100).copied().unwrap_or(0.0);
    let cycles = stats.steps as f64 / f64::from(front.config().steps_per_cycle);
    println!(
        "frames {} | team size {} | speed {} | mean frame {:.1} ms | p95 {:.1} ms | {:.0} cycles/s",
        stats.frames,
        front.config().blue.size,
        front.speed.label(),
        mean * 1000.0,
        p95 * 1000.0,
        if stats.seconds > 0.0 {
            cycles / stats.seconds
        } else {
            0.0
        }
    );
}

/// Saves the `--screenshot` (written to a temporary file and renamed).
fn save_screenshot(captured: On<ScreenshotCaptured>, mut capture: ResMut<Capture>) {
    let Some(path) = capture.screenshot.clone() else {
        return;
    };
    let result = captured
        .image
        .clone()
        .try_into_dynamic()
        .map_err(|e| format!("screenshot: {e}"))
        .and_then(|img| {
            let rgb = img.to_rgb8();
            let mut bytes = Vec::new();
            let mut encoder = png::Encoder::new(&mut bytes, rgb.width(), rgb.height());
            encoder.set_color(png::ColorType::Rgb);
            encoder.set_depth(png::BitDepth::Eight);
            encoder
                .write_header()
                .and_then(|mut w| w.write_image_data(rgb.as_raw()))
                .map_err(|e| format!("screenshot: {e}"))?;
            crate::files::write_atomic(&path, &bytes).map_err(|e| e.to_string())
        });
    if result.is_ok() {
        info!("saved {}", path.display());
    }
    capture.saved = Some(result);
}

/// The primary window's cursor on the pitch (m), if it is over the view.
pub(crate) fn cursor_on_pitch(
    window: &Window,
    camera: (&Camera, &GlobalTransform),
) -> Option<Vec2> {
    let cursor = window.cursor_position()?;
    camera.0.viewport_to_world_2d(camera.1, cursor).ok()
}

/// The robot under `at`, if any.
pub(crate) fn robot_at(robots: &[RobotView], at: Vec2) -> Option<RobotId> {
    robots
        .iter()
        .map(|r| (r.id, r.pos.distance(at)))
        .filter(|&(_, d)| d < 0.07)
        .min_by(|a, b| a.1.total_cmp(&b.1))
        .map(|(id, _)| id)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_url_query_gives_the_options_and_names_what_is_wrong() {
        let o = AppOptions::from_query("?team-size=11&speed=max&overlays=all");
        assert!(o.problems.is_empty(), "{:?}", o.problems);
        assert_eq!(o.team_size, Some(11));
        assert_eq!(o.speed, Some(Speed::Max));
        assert!(o.all_overlays);
        let o = AppOptions::from_query("");
        assert!(o.problems.is_empty() && o.team_size.is_none() && o.speed.is_none());
        let o = AppOptions::from_query("?team-size=40&speed=fast&colour=red");
        assert_eq!((o.team_size, o.speed), (None, None));
        let problems = o.problems;
        assert_eq!(problems.len(), 3, "{problems:?}");
        assert!(problems[0].contains("team-size=40"), "{problems:?}");
        assert!(problems[1].contains("speed=fast"), "{problems:?}");
        assert!(problems[2].contains("colour=red"), "{problems:?}");
        // A link to a match: its files, overrides and a game to re-simulate.
        let o = AppOptions::from_query(
            "?config=run/aspl-soccer.ron&blue=embedded&yellow=run/yellow.policy.json\
             &seed=9&game=2&team-size=3",
        );
        assert!(o.problems.is_empty(), "{:?}", o.problems);
        let s = o.setup.unwrap();
        assert_eq!(s.config.as_deref(), Some("run/aspl-soccer.ron"));
        assert_eq!(s.policies[Team::Blue].as_deref(), Some("embedded"));
        assert_eq!(
            s.policies[Team::Yellow].as_deref(),
            Some("run/yellow.policy.json")
        );
        assert_eq!((s.seed, s.game, s.team_size), (Some(9), Some(2), Some(3)));
        assert!(AppOptions::from_query("?team-size=3").setup.is_none());
        let o = AppOptions::from_query("?game=1000&seed=x");
        assert_eq!(o.problems.len(), 2, "{:?}", o.problems);
        assert!(o.problems[0].contains("game=1000: not a game from 0 to 999"));
        assert!(o.problems[1].contains("seed=x"));
        let o = AppOptions::from_query("?replay=r.replay.gz&game=1");
        assert!(o.setup.is_none() && o.replay_url.is_some());
        assert!(
            o.problems[0].contains("the rest left out"),
            "{:?}",
            o.problems
        );
    }

    #[cfg(target_os = "linux")]
    #[test]
    fn the_window_needs_an_x11_display() {
        use std::ffi::OsStr;
        let x11 = Some(OsStr::new(":0"));
        let wayland = Some(OsStr::new("wayland-0"));
        let empty = Some(OsStr::new(""));
        assert_eq!(display_problem(x11, None), None);
        assert_eq!(display_problem(x11, wayland), None, "XWayland");
        for (display, way) in [(None, None), (empty, None), (None, empty), (empty, empty)] {
            let e = display_problem(display, way).unwrap();
            assert!(
                e.starts_with("no display: DISPLAY and WAYLAND_DISPLAY are unset"),
                "{e}"
            );
            assert!(
                e.contains("xvfb-run") && e.contains("aspl-soccer train"),
                "{e}"
            );
        }
        for display in [None, empty] {
            let e = display_problem(display, wayland).unwrap();
            assert!(
                e.starts_with("no X11 display") && e.contains("XWayland"),
                "{e}"
            );
            assert!(
                e.contains("xvfb-run") && e.contains("aspl-soccer train"),
                "{e}"
            );
        }
    }
}
