//! The egui side panel (match, robot inspector, overlays, weights, learning, live plots,
//! files), the labels drawn over the pitch, and the help overlay. The panel only sends
//! [`UiAction`]s to the [`Front`] and edits its draft config.

use bevy::prelude::*;
use bevy_egui::{EguiContexts, EguiPrimaryContextPass, egui};
use egui_plot::{Bar, BarChart, Legend, Line, Plot, PlotPoints};

use super::input::{HelpOpen, KEYS};
use super::view::{level_color, team_color};
use super::{FrameStats, Overlays, PanelWidth, ViewCache};
use crate::files::POLICY_FILES;
use crate::front::{Front, Speed, UiAction};
use crate::logic::aspl::{DP, FP, LEVELS, Level};
use crate::logic::config::TeamKind;
use crate::logic::pitch::{RobotId, Team};
use crate::sim::metrics::{CurveRow, curve_row};

mod files;
mod inspector;
mod learning;
mod match_section;
mod plots;
mod replay;
mod weights;
use files::*;
use inspector::*;
use learning::*;
use match_section::*;
use plots::*;
use replay::*;
use weights::*;

/// Team sizes the panel offers.
const TEAM_SIZES: [usize; 4] = [1, 3, 5, 11];
/// Games per point of the learning curves (the paper's block).
const BLOCK: usize = 20;

/// The panel's own state: file paths being typed, the seed field, the selection the
/// inspector last showed.
#[derive(Resource, Clone, Debug)]
pub struct PanelState {
    #[cfg_attr(
        target_arch = "wasm32",
        allow(dead_code, reason = "no paths in the browser")
    )]
    config_path: String,
    #[cfg_attr(
        target_arch = "wasm32",
        allow(dead_code, reason = "no paths in the browser")
    )]
    policy_paths: [String; 2],
    #[cfg_attr(
        target_arch = "wasm32",
        allow(dead_code, reason = "no paths in the browser")
    )]
    replay_path: String,
    seed_text: String,
    /// The selection of the last frame; `None` before the first.
    inspected: Option<Option<RobotId>>,
    /// The inspector is opening after a new selection and scrolls into view until fully open.
    revealing: bool,
}

impl Default for PanelState {
    fn default() -> Self {
        PanelState {
            config_path: "aspl-soccer.ron".into(),
            policy_paths: POLICY_FILES.0.map(Into::into),
            replay_path: crate::front::DEFAULT_REPLAY_PATH.into(),
            seed_text: String::new(),
            inspected: None,
            revealing: false,
        }
    }
}

pub(super) fn plugin(app: &mut App) {
    app.init_resource::<PanelState>();
    // The panel first: the labels and help draw over the space it leaves.
    app.add_systems(EguiPrimaryContextPass, (panel, labels, help).chain());
    // A new context gets the panel's fonts before its first pass lays out any text.
    app.add_systems(
        PreUpdate,
        install_fonts
            .after(bevy_egui::EguiPreUpdateSet::InitContexts)
            .before(bevy_egui::EguiPreUpdateSet::BeginPass),
    );
}

fn install_fonts(mut added: Query<&mut bevy_egui::EguiContext, Added<bevy_egui::EguiContext>>) {
    for mut context in &mut added {
        context.get_mut().set_fonts(panel_fonts());
    }
}

/// The panel's fonts: egui's own text faces, Ubuntu Light (proportional) and Hack
/// (monospace), each the other's fallback (Hack has the maths signs), without the emoji
/// fonts egui's `default_fonts` adds, which the panel never shows.
fn panel_fonts() -> egui::FontDefinitions {
    use egui::{FontData, FontFamily};
    let mut fonts = egui::FontDefinitions::empty();
    for (name, bytes) in [
        ("Ubuntu-Light", epaint_default_fonts::UBUNTU_LIGHT),
        ("Hack", epaint_default_fonts::HACK_REGULAR),
    ] {
        fonts.font_data.insert(
            name.into(),
            std::sync::Arc::new(FontData::from_static(bytes)),
        );
    }
    fonts.families.insert(
        FontFamily::Proportional,
        vec!["Ubuntu-Light".into(), "Hack".into()],
    );
    fonts.families.insert(
        FontFamily::Monospace,
        vec!["Hack".into(), "Ubuntu-Light".into()],
    );
    fonts
}

fn to_egui(c: Color) -> egui::Color32 {
    let s = c.to_srgba();
    egui::Color32::from_rgba_unmultiplied(
        (s.red * 255.0) as u8,
        (s.green * 255.0) as u8,
        (s.blue * 255.0) as u8,
        (s.alpha * 255.0) as u8,
    )
}

fn panel(
    mut contexts: EguiContexts,
    mut front: NonSendMut<Front>,
    mut state: ResMut<PanelState>,
    mut overlays: ResMut<Overlays>,
    mut width: ResMut<PanelWidth>,
    mut help: ResMut<HelpOpen>,
    stats: Res<FrameStats>,
    cache: Res<ViewCache>,
) -> Result {
    let ctx = contexts.ctx_mut()?;
    let mut root = egui::Ui::new(
        ctx.clone(),
        "root".into(),
        egui::UiBuilder::new()
            .layer_id(egui::LayerId::background())
            .max_rect(ctx.viewport_rect()),
    );
    let w = draw_panel(
        &mut root,
        &mut front,
        &mut state,
        &mut overlays,
        &mut help,
        &stats,
        &cache,
    );
    // A finished recording goes to the panel's replay path (the browser downloads it).
    #[cfg(not(target_arch = "wasm32"))]
    if let Some(r) = front.recorded.take() {
        let path = std::path::PathBuf::from(&state.replay_path);
        let n = r.frames.len();
        let saved = r.save(&path);
        front.report(saved.map(|()| format!("saved {n} recorded cycles to {}", path.display())));
    }
    if (width.0 - w).abs() > 0.5 {
        width.0 = w;
    }
    Ok(())
}

/// Whether a new selection should open the inspector and bring it into view: the selection
/// changed to a robot (a click, Tab) since the last frame. Not on the first frame, where
/// the panel starts at its top with the first robot selected.
fn reveal_inspector(selected: Option<RobotId>, inspected: &mut Option<Option<RobotId>>) -> bool {
    let changed = selected.is_some() && inspected.is_some_and(|last| last != selected);
    *inspected = Some(selected);
    changed
}

/// The side panel in `root`; returns its width (logical pixels).
fn draw_panel(
    root: &mut egui::Ui,
    front: &mut Front,
    state: &mut PanelState,
    overlays: &mut Overlays,
    help: &mut HelpOpen,
    stats: &FrameStats,
    cache: &ViewCache,
) -> f32 {
    if reveal_inspector(front.selected, &mut state.inspected) {
        state.revealing = true;
    }
    let response = egui::Panel::right("panel")
        .resizable(true)
        .default_size(380.0)
        .show(root, |ui| {
            egui::ScrollArea::vertical().show(ui, |ui| {
                header(ui, front, stats, help);
                // A replay shows its own controls, the overlays and the files; the live
                // match's sections wait for it to close.
                let live = front.replay.is_none();
                if !live {
                    egui::CollapsingHeader::new("Replay")
                        .default_open(true)
                        .show(ui, |ui| replay_section(ui, front));
                } else {
                    egui::CollapsingHeader::new("Match")
                        .default_open(true)
                        .show(ui, |ui| match_section(ui, front, state));
                    // Right below the match, so that what a click selects is in sight.
                    let inspector = egui::CollapsingHeader::new("Robot inspector")
                        .default_open(true)
                        .open(state.revealing.then_some(true))
                        .show(ui, |ui| inspector_section(ui, front));
                    if state.revealing {
                        // While the body unfolds its rect grows: scroll each frame until it
                        // is fully open, just enough to show all of it (or its top, if
                        // taller).
                        let mut rect = inspector.header_response.rect;
                        if let Some(body) = &inspector.body_response {
                            rect = rect.union(body.rect);
                        }
                        ui.scroll_to_rect(rect, None);
                        state.revealing = !inspector.fully_open();
                    }
                }
                egui::CollapsingHeader::new("Overlays")
                    .default_open(false)
                    .show(ui, |ui| overlay_section(ui, overlays));
                if live {
                    egui::CollapsingHeader::new("Weights and rule ε")
                        .default_open(false)
                        .show(ui, |ui| weights_section(ui, front));
                    egui::CollapsingHeader::new("Learning")
                        .default_open(false)
                        .show(ui, |ui| learning_section(ui, front, cache));
                    egui::CollapsingHeader::new("Live plots")
                        .default_open(true)
                        .show(ui, |ui| plots_section(ui, front));
                }
                egui::CollapsingHeader::new("Files")
                    .default_open(false)
                    .show(ui, |ui| files_section(ui, front, state));
            });
        });
    response.response.rect.width()
}

fn header(ui: &mut egui::Ui, front: &mut Front, stats: &FrameStats, help: &mut HelpOpen) {
    let s = front.clock();
    // The three fields the header shows, not a copy of the whole config every frame.
    let c = front.config();
    let (blue, yellow, cycles) = (c.blue.kind, c.yellow.kind, c.cycles_per_game);
    ui.horizontal(|ui| {
        ui.heading("aspl-soccer");
        if ui.small_button("F1 help").clicked() {
            help.0 = !help.0;
        }
    });
    ui.horizontal(|ui| {
        ui.colored_label(
            to_egui(team_color(Team::Blue)),
            format!("Blue ({blue}) {}", s.score[Team::Blue]),
        );
        ui.label(":");
        ui.colored_label(
            to_egui(team_color(Team::Yellow)),
            format!("{} ({yellow}) Yellow", s.score[Team::Yellow]),
        );
    });
    match &front.replay {
        Some(p) => ui.label(format!(
            "game {} · cycle {}/{} · replay frame {}/{} at {}x{}",
            s.game + 1,
            s.cycle,
            cycles,
            p.cursor() + 1,
            p.len(),
            p.speed,
            if p.playing { "" } else { " (paused)" }
        )),
        None => ui.label(format!(
            "game {} · cycle {}/{} · {:.0} cycles/s · {} steps last frame",
            s.game + 1,
            s.cycle,
            cycles,
            stats.cycles_per_second,
            stats.last_steps
        )),
    };
    if let Some(m) = &front.message {
        let color = if m.error {
            egui::Color32::from_rgb(255, 110, 110)
        } else {
            egui::Color32::from_rgb(140, 220, 140)
        };
        ui.colored_label(color, &m.text);
    }
}

/// Shirt numbers and level numbers over the robots, and the score over the pitch.
fn labels(
    mut contexts: EguiContexts,
    cache: Res<ViewCache>,
    overlays: Res<Overlays>,
    camera: Single<(&Camera, &GlobalTransform)>,
) -> Result {
    if !overlays.labels {
        return Ok(());
    }
    let ctx = contexts.ctx_mut()?;
    let painter = ctx.layer_painter(egui::LayerId::new(
        egui::Order::Background,
        egui::Id::new("labels"),
    ));
    for r in &cache.robots {
        let Ok(at) = camera.0.world_to_viewport(camera.1, r.pos.extend(0.0)) else {
            continue;
        };
        let pos = egui::pos2(at.x, at.y);
        painter.text(
            pos,
            egui::Align2::CENTER_CENTER,
            r.id.number.to_string(),
            egui::FontId::proportional(12.0),
            egui::Color32::BLACK,
        );
        painter.text(
            pos + egui::vec2(0.0, -18.0),
            egui::Align2::CENTER_CENTER,
            r.level.number().to_string(),
            egui::FontId::monospace(10.0),
            to_egui(level_color(r.level)),
        );
    }
    Ok(())
}

fn help(mut contexts: EguiContexts, mut open: ResMut<HelpOpen>) -> Result {
    if !open.0 {
        return Ok(());
    }
    let ctx = contexts.ctx_mut()?;
    let mut still_open = true;
    egui::Window::new("Keys")
        .open(&mut still_open)
        .collapsible(false)
        .resizable(false)
        .anchor(egui::Align2::LEFT_TOP, egui::vec2(12.0, 12.0))
        .show(ctx, |ui| {
            egui::Grid::new("keys").striped(true).show(ui, |ui| {
                for b in KEYS {
                    ui.strong(b.label);
                    ui.label(b.help);
                    ui.end_row();
                }
            });
        });
    open.0 = still_open;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::logic::config::SimConfig;

    /// The panel drawn headless into an egui context of `size` (logical pixels), frame by
    /// frame at 60 Hz, with a fresh default match.
    struct Panel {
        ctx: egui::Context,
        size: egui::Vec2,
        time: f64,
        front: Front,
        state: PanelState,
        overlays: Overlays,
        help: HelpOpen,
        shapes: Vec<egui::epaint::ClippedShape>,
        /// Pointer events for the next frame.
        events: Vec<egui::Event>,
    }

    impl Panel {
        fn new(w: f32, h: f32) -> Panel {
            let ctx = egui::Context::default();
            // The app's fonts, as `install_fonts` gives every context before its first pass.
            ctx.set_fonts(panel_fonts());
            Panel {
                ctx,
                size: egui::vec2(w, h),
                time: 0.0,
                front: Front::new(SimConfig::default(), Default::default()).unwrap(),
                state: PanelState::default(),
                overlays: Overlays::default(),
                help: HelpOpen::default(),
                shapes: Vec::new(),
                events: Vec::new(),
            }
        }

        fn frames(&mut self, n: usize) {
            let cache = ViewCache {
                robots: self.front.robots(),
                ball: self.front.ball(),
                pitch: self.front.pitch(),
                frame: 0,
            };
            for _ in 0..n {
                self.time += 1.0 / 60.0;
                let input = egui::RawInput {
                    screen_rect: Some(egui::Rect::from_min_size(egui::Pos2::ZERO, self.size)),
                    time: Some(self.time),
                    predicted_dt: 1.0 / 60.0,
                    events: std::mem::take(&mut self.events),
                    ..Default::default()
                };
                let mut out = self.ctx.run_ui(input, |ui| {
                    draw_panel(
                        ui,
                        &mut self.front,
                        &mut self.state,
                        &mut self.overlays,
                        &mut self.help,
                        &FrameStats::default(),
                        &cache,
                    );
                });
                self.shapes = std::mem::take(&mut out.shapes);
                // No renderer takes the font atlas.
                out.textures_delta.clear();
            }
        }

        /// A left click at `at`: the press and the release one frame apart.
        fn click(&mut self, at: egui::Pos2) {
            let button = |pressed| egui::Event::PointerButton {
                pos: at,
                button: egui::PointerButton::Primary,
                pressed,
                modifiers: Default::default(),
            };
            self.events = vec![egui::Event::PointerMoved(at), button(true)];
            self.frames(1);
            self.events = vec![button(false)];
            self.frames(1);
        }

        /// The on-screen rect of the text that starts with `start`, if it is drawn inside its
        /// clip rect (not scrolled out of sight) and on the screen.
        fn visible(&self, start: &str) -> Option<egui::Rect> {
            fn texts(shape: &egui::Shape, clip: egui::Rect, out: &mut Vec<(String, egui::Rect)>) {
                match shape {
                    egui::Shape::Text(t) => {
                        let rect = t.galley.rect.translate(t.pos.to_vec2());
                        out.push((t.galley.text().to_owned(), rect.intersect(clip)));
                    }
                    egui::Shape::Vec(v) => v.iter().for_each(|s| texts(s, clip, out)),
                    _ => {}
                }
            }
            let screen = egui::Rect::from_min_size(egui::Pos2::ZERO, self.size);
            let mut found = Vec::new();
            for c in &self.shapes {
                texts(&c.shape, c.clip_rect.intersect(screen), &mut found);
            }
            found
                .into_iter()
                .find(|(text, rect)| text.starts_with(start) && rect.height() > 4.0)
                .map(|(_, rect)| rect)
        }
    }

    #[test]
    fn the_selected_robot_is_inspected_in_sight_and_empty_plots_say_why() {
        let mut p = Panel::new(1280.0, 800.0);
        p.frames(5);
        assert!(
            p.visible("aspl-soccer").is_some(),
            "the panel starts at its top"
        );
        let selected = p.front.selected.unwrap();
        let who = format!("{} {}", selected.team.name(), selected.number);
        for text in [
            who.as_str(),
            "state ",
            "RP_Q ",
            "level ",
            "Q-values of this level",
        ] {
            assert!(p.visible(text).is_some(), "`{text}` is out of sight");
        }
        assert!(
            p.visible("The curves per block (goals, shot and pass success, own-team collisions, Q-table states) fill in after the first block of 20 games (0 of 20 played).").is_some(),
            "no game played: the curve says when it fills in"
        );
    }

    #[test]
    fn a_new_selection_opens_the_inspector_and_scrolls_it_into_view() {
        // Short enough that the inspector's Q-table is below the fold at the panel's top.
        let mut p = Panel::new(1280.0, 420.0);
        p.frames(5);
        assert!(
            p.visible("aspl-soccer").is_some(),
            "the panel starts at its top"
        );
        assert!(
            p.visible("+90°").is_none(),
            "the table's last row starts out of sight"
        );
        p.front.apply(UiAction::Select(Some(RobotId {
            team: Team::Yellow,
            number: 2,
        })));
        p.frames(30);
        assert!(
            p.visible("yellow 2 (").is_some(),
            "the new selection's name is in sight"
        );
        assert!(
            p.visible("+90°").is_some(),
            "the table's last row is in sight"
        );
        // Once shown, the panel scrolls no more by itself.
        p.frames(10);
        assert!(p.visible("+90°").is_some());
        // Closed by hand, the inspector stays closed until the next selection opens it.
        let header = p.visible("Robot inspector").unwrap();
        p.click(header.center());
        p.frames(30);
        assert!(
            p.visible("state ").is_none(),
            "the click closes the inspector"
        );
        p.front.apply(UiAction::SelectNext);
        p.frames(30);
        assert!(
            p.visible("yellow 3 (").is_some(),
            "the next selection opens it"
        );
        assert!(p.visible("+90°").is_some());
    }

    #[test]
    fn reveal_only_on_a_new_selection_after_the_first_frame() {
        let id = |number| {
            Some(RobotId {
                team: Team::Blue,
                number,
            })
        };
        let mut seen = None;
        assert!(!reveal_inspector(id(1), &mut seen), "first frame");
        assert!(!reveal_inspector(id(1), &mut seen), "unchanged");
        assert!(reveal_inspector(id(2), &mut seen), "a click");
        assert!(!reveal_inspector(None, &mut seen), "deselected");
        assert!(reveal_inspector(id(2), &mut seen), "selected again");
    }

    #[test]
    fn empty_curves_say_when_they_fill_in() {
        let note = |points, games| empty_curve_note(points, games);
        assert_eq!(
            note([0, 0], 0).as_deref(),
            Some("fills in after the first block of 20 games (0 of 20 played)")
        );
        assert!(note([1, 1], 20).unwrap().contains("20 of 20 played"));
        // Game 21 opens the second block: a line.
        assert_eq!(note([2, 2], 21), None);
        assert_eq!(note([0, 2], 21), None);
        assert_eq!(
            note([1, 0], 45).as_deref(),
            Some("no line yet: fewer than two blocks with data")
        );
    }
}
