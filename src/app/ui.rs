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
                egui::CollapsingHeader::new("Match")
                    .default_open(true)
                    .show(ui, |ui| match_section(ui, front, state));
                // Right below the match, so that what a click selects is in sight.
                let inspector = egui::CollapsingHeader::new("Robot inspector")
                    .default_open(true)
                    .open(state.revealing.then_some(true))
                    .show(ui, |ui| inspector_section(ui, front));
                if state.revealing {
                    // While the body unfolds its rect grows: scroll each frame until it is
                    // fully open, just enough to show all of it (or its top, if taller).
                    let mut rect = inspector.header_response.rect;
                    if let Some(body) = &inspector.body_response {
                        rect = rect.union(body.rect);
                    }
                    ui.scroll_to_rect(rect, None);
                    state.revealing = !inspector.fully_open();
                }
                egui::CollapsingHeader::new("Overlays")
                    .default_open(false)
                    .show(ui, |ui| overlay_section(ui, overlays));
                egui::CollapsingHeader::new("Weights and rule ε")
                    .default_open(false)
                    .show(ui, |ui| weights_section(ui, front));
                egui::CollapsingHeader::new("Learning")
                    .default_open(false)
                    .show(ui, |ui| learning_section(ui, front, cache));
                egui::CollapsingHeader::new("Live plots")
                    .default_open(true)
                    .show(ui, |ui| plots_section(ui, front));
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
    ui.label(format!(
        "game {} · cycle {}/{} · {:.0} cycles/s · {} steps last frame",
        s.game + 1,
        s.cycle,
        cycles,
        stats.cycles_per_second,
        stats.last_steps
    ));
    if let Some(m) = &front.message {
        let color = if m.error {
            egui::Color32::from_rgb(255, 110, 110)
        } else {
            egui::Color32::from_rgb(140, 220, 140)
        };
        ui.colored_label(color, &m.text);
    }
}

fn kind_combo(ui: &mut egui::Ui, front: &mut Front, team: Team) {
    let mut kind = front.config().team(team).kind;
    egui::ComboBox::from_id_salt(("kind", team.index()))
        .selected_text(kind.name())
        .show_ui(ui, |ui| {
            for k in TeamKind::ALL {
                ui.selectable_value(&mut kind, k, k.name());
            }
        });
    if kind != front.config().team(team).kind {
        front.apply(UiAction::SetKind(team, kind));
    }
}

fn match_section(ui: &mut egui::Ui, front: &mut Front, state: &mut PanelState) {
    ui.horizontal(|ui| {
        ui.label("Team size");
        let size = front.config().blue.size;
        for n in TEAM_SIZES {
            if ui.selectable_label(size == n, n.to_string()).clicked() && size != n {
                front.apply(UiAction::SetTeamSize(n));
            }
        }
    });
    egui::Grid::new("kinds").show(ui, |ui| {
        for team in Team::BOTH {
            ui.colored_label(to_egui(team_color(team)), team.name());
            kind_combo(ui, front, team);
            let mut on = front.learning(team);
            let learns = front.config().team(team).kind.learns();
            if ui
                .add_enabled(learns, egui::Checkbox::new(&mut on, "train live"))
                .changed()
            {
                front.apply(UiAction::SetLearning(team, on));
            }
            ui.end_row();
        }
    });
    ui.horizontal(|ui| {
        if ui.button("New game").clicked() {
            front.apply(UiAction::NewGame);
        }
        let label = if front.paused { "Run" } else { "Pause" };
        if ui.button(label).clicked() {
            let p = !front.paused;
            front.apply(UiAction::SetPaused(p));
        }
        if ui.button("Step cycle").clicked() {
            front.apply(UiAction::StepCycle);
        }
    });
    ui.horizontal(|ui| {
        ui.label("Speed");
        for s in Speed::ALL {
            if ui.selectable_label(front.speed == s, s.label()).clicked() {
                front.apply(UiAction::SetSpeed(s));
            }
        }
    });
    ui.horizontal(|ui| {
        ui.label("Seed");
        if state.seed_text.is_empty() {
            state.seed_text = front.config().seed.to_string();
        }
        let r = ui.add(egui::TextEdit::singleline(&mut state.seed_text).desired_width(120.0));
        if ui.button("Apply").clicked()
            || (r.lost_focus() && ui.input(|i| i.key_pressed(egui::Key::Enter)))
        {
            match state.seed_text.trim().parse::<u64>() {
                Ok(seed) => front.apply(UiAction::SetSeed(seed)),
                Err(_) => {
                    front.message = Some(crate::front::Message {
                        text: format!("seed `{}` is not a whole number", state.seed_text),
                        error: true,
                    });
                }
            }
        }
    });
    if front.draft != *front.config() && ui.button("Apply the draft config (new match)").clicked() {
        front.apply(UiAction::Rebuild);
    }
}

fn overlay_section(ui: &mut egui::Ui, o: &mut Overlays) {
    ui.checkbox(&mut o.levels, "Level rings (L)");
    ui.checkbox(&mut o.labels, "Numbers and levels");
    ui.checkbox(&mut o.field, "Potential field of the selected robot (F)");
    ui.checkbox(&mut o.view_range, "View ranges (V)");
    ui.checkbox(&mut o.trail, "Ball trail (T)");
    ui.checkbox(&mut o.kicks, "Kicks and passes (K)");
    ui.checkbox(&mut o.collisions, "Collisions (C)");
    ui.label("Levels:");
    for level in Level::ALL {
        ui.colored_label(
            to_egui(level_color(level)),
            format!("{} {}", level.number(), level.name()),
        );
    }
}

/// A slider with its default value marked beside it.
fn slider(
    ui: &mut egui::Ui,
    value: &mut f32,
    range: std::ops::RangeInclusive<f32>,
    label: &str,
    default: f32,
) {
    ui.horizontal(|ui| {
        ui.add(egui::Slider::new(value, range).text(label));
        let mark = if (*value - default).abs() < 1e-6 {
            "= default"
        } else {
            "default"
        };
        if ui
            .small_button(format!("{mark} {default}"))
            .on_hover_text("reset to the default")
            .clicked()
        {
            *value = default;
        }
    });
}

fn weights_section(ui: &mut egui::Ui, front: &mut Front) {
    let d = crate::logic::field::PotentialWeights::default();
    let w = &mut front.draft.potentials;
    ui.label("Potential coefficients (paper: all 1)");
    slider(ui, &mut w.opponent, 0.0..=5.0, "w_Q opponents", d.opponent);
    slider(ui, &mut w.teammate, 0.0..=5.0, "w_T teammates", d.teammate);
    slider(ui, &mut w.ball, 0.0..=5.0, "w_B ball", d.ball);
    slider(ui, &mut w.goal, 0.0..=5.0, "w_G goal", d.goal);
    let t0 = crate::logic::aspl::Thresholds::default();
    let t = &mut front.draft.rule.thresholds;
    ui.separator();
    ui.label("Rule ε thresholds");
    slider(
        ui,
        &mut t.possession_ar_b,
        1.0..=100.0,
        "possession AR_B ≥",
        t0.possession_ar_b,
    );
    slider(
        ui,
        &mut t.shoot_ar_g,
        0.1..=10.0,
        "shoot AR_G ≥",
        t0.shoot_ar_g,
    );
    slider(
        ui,
        &mut t.press_rp_q,
        0.1..=20.0,
        "pressed RP_Q ≥",
        t0.press_rp_q,
    );
    slider(
        ui,
        &mut t.avoid_rp_q,
        0.1..=30.0,
        "avoid RP_Q ≥",
        t0.avoid_rp_q,
    );
    slider(
        ui,
        &mut t.defensive_zone,
        0.0..=1.0,
        "defensive zone",
        t0.defensive_zone,
    );
    slider(
        ui,
        &mut t.pass_margin,
        0.0..=10.0,
        "pass margin",
        t0.pass_margin,
    );
    ui.horizontal(|ui| {
        if ui.button("Reset weights").clicked() {
            front.apply(UiAction::ResetWeights);
        }
        if ui.button("Reset rule ε").clicked() {
            front.apply(UiAction::ResetRule);
        }
    });
    ui.label("Changes take effect on the next decision cycle.");
}

fn learning_section(ui: &mut egui::Ui, front: &mut Front, cache: &ViewCache) {
    let d = crate::logic::qlearning::LearnConfig::default();
    let l = &mut front.draft.learning;
    slider(ui, &mut l.alpha, 0.01..=1.0, "α", d.alpha);
    slider(ui, &mut l.gamma, 0.0..=1.0, "γ", d.gamma);
    slider(ui, &mut l.lambda, 0.01..=0.99, "λ", d.lambda);
    slider(ui, &mut l.beta_start, 0.0..=100.0, "β start", d.beta_start);
    slider(ui, &mut l.beta_end, 0.0..=200.0, "β end", d.beta_end);
    ui.horizontal(|ui| {
        ui.add(egui::Slider::new(&mut l.phase_games, 1..=100).text("phase (games)"));
        ui.label(format!("default {}", d.phase_games));
    });
    ui.horizontal(|ui| {
        ui.add(egui::Slider::new(&mut l.h_max, 1..=1000).text("H_max"));
        ui.label(format!("default {} (new match)", d.h_max));
    });
    if ui.button("Reset learning").clicked() {
        front.apply(UiAction::ResetLearning);
    }
    let robots = &cache.robots;
    for team in Team::BOTH {
        let learners: Vec<String> = robots
            .iter()
            .filter(|r| r.id.team == team && r.learning)
            .map(|r| r.id.number.to_string())
            .collect();
        ui.colored_label(
            to_egui(team_color(team)),
            format!(
                "{}: {}",
                team.name(),
                if !front.learning(team) {
                    "not learning (greedy)".to_string()
                } else if learners.is_empty() {
                    "learning from the next game".to_string()
                } else {
                    format!("learning now: robot {}", learners.join(", "))
                }
            ),
        );
    }
}

/// Per team, the points `(games, y)` of the blocks where `y` is defined.
fn series(rows: &[CurveRow], y: impl Fn(&CurveRow) -> [Option<f64>; 2]) -> [Vec<[f64; 2]>; 2] {
    [0, 1].map(|t| {
        rows.iter()
            .filter_map(|r| y(r)[t].map(|v| [f64::from(r.games), v]))
            .collect()
    })
}

fn two_lines(ui: &mut egui::Ui, id: &str, y_label: &str, series: [Vec<[f64; 2]>; 2]) {
    Plot::new(id)
        .height(110.0)
        .legend(Legend::default())
        .x_axis_label("games")
        .y_axis_label(y_label)
        .allow_scroll(false)
        .show(ui, |plot| {
            for team in Team::BOTH {
                let pts = series[team.index()].clone();
                plot.line(
                    Line::new(team.name(), PlotPoints::from(pts)).color(to_egui(team_color(team))),
                );
            }
        });
}

/// The frozen checkpoint evaluation of the training runs of the policies on the pitch:
/// goal difference per game against each reference opponent, by games trained.
fn eval_plot(ui: &mut egui::Ui, front: &Front) {
    let rows = &front.eval_curve;
    if rows.is_empty() {
        ui.label("Frozen checkpoint evaluation: none for the policies on the pitch");
        return;
    }
    ui.label("Frozen checkpoint evaluation of the policies' training: goal difference per game");
    Plot::new("eval")
        .height(130.0)
        .legend(Legend::default())
        .x_axis_label("games trained")
        .y_axis_label("goals for − against")
        .allow_scroll(false)
        .show(ui, |plot| {
            for team in Team::BOTH {
                let mut opponents: Vec<TeamKind> = rows
                    .iter()
                    .filter(|r| r.team == team)
                    .map(|r| r.opponent)
                    .collect();
                opponents.dedup();
                opponents.sort_by_key(|k| k.name());
                opponents.dedup();
                for (i, opp) in opponents.into_iter().enumerate() {
                    let pts: Vec<[f64; 2]> = rows
                        .iter()
                        .filter(|r| r.team == team && r.opponent == opp)
                        .map(|r| [f64::from(r.games_trained), r.goal_diff_per_game])
                        .collect();
                    let kind = rows
                        .iter()
                        .find(|r| r.team == team)
                        .map_or("", |r| r.kind.name());
                    let name = format!("{} {kind} vs {opp}", team.name());
                    let mut line =
                        Line::new(name, PlotPoints::from(pts)).color(to_egui(team_color(team)));
                    if i > 0 {
                        line = line.style(egui_plot::LineStyle::dashed_loose());
                    }
                    plot.line(line);
                }
            }
        });
}

/// What stands in for a learning curve with no line to draw, given each team's number of
/// points and the games played; `None`: draw the plot. A line needs two points, one per
/// block of [`BLOCK`] games (the last one partial), so the curves fill in after the first
/// block (a lone first point would be a dot). A block without shots or passes has no
/// success rate, so those curves can wait longer.
fn empty_curve_note(points: [usize; 2], games: usize) -> Option<String> {
    if points.iter().any(|&n| n >= 2) {
        None
    } else if games <= BLOCK {
        Some(format!(
            "fills in after the first block of {BLOCK} games ({games} of {BLOCK} played)"
        ))
    } else {
        Some("no line yet: fewer than two blocks with data".into())
    }
}

fn plots_section(ui: &mut egui::Ui, front: &Front) {
    let log = front.log();
    let games = log.len();
    // The rows `train` writes to curve.csv, one per block (the last one partial).
    let rows: Vec<CurveRow> = log
        .chunks(BLOCK)
        .enumerate()
        .map(|(i, c)| curve_row(i as u32 + 1, (i * BLOCK + c.len()) as u32, c))
        .collect();
    let pct = |v: Option<f64>| v.map(|x| 100.0 * x);
    let count = |v: u32| Some(f64::from(v));
    // (title, plot id, y axis, points per team)
    let curves = [
        (
            "Goals per block (the paper's figures 4 to 6)",
            "goals",
            "goals",
            series(&rows, |r| [count(r.blue_goals), count(r.yellow_goals)]),
        ),
        (
            "Shot success, % of shots",
            "shots",
            "%",
            series(&rows, |r| {
                [pct(r.blue_shot_success), pct(r.yellow_shot_success)]
            }),
        ),
        (
            "Pass success, % of passes",
            "passes",
            "%",
            series(&rows, |r| {
                [pct(r.blue_pass_success), pct(r.yellow_pass_success)]
            }),
        ),
        (
            "Own-team collisions per block",
            "collisions",
            "collisions",
            series(&rows, |r| {
                [count(r.blue_collisions), count(r.yellow_collisions)]
            }),
        ),
        (
            "Q-table states visited (at each block's end)",
            "states",
            "states",
            series(&rows, |r| {
                [
                    Some(r.blue_states_visited as f64),
                    Some(r.yellow_states_visited as f64),
                ]
            }),
        ),
    ];
    ui.label(format!(
        "{games} games played; points are blocks of {BLOCK} games (the last one partial)."
    ));
    if games <= BLOCK {
        // Every curve still waits for its second point (see `empty_curve_note`): one line
        // for all of them.
        ui.label(format!(
            "The curves per block (goals, shot and pass success, own-team collisions, \
             Q-table states) fill in after the first block of {BLOCK} games \
             ({games} of {BLOCK} played)."
        ));
        eval_plot(ui, front);
    } else {
        for (i, (title, id, y_label, points)) in curves.into_iter().enumerate() {
            // The evaluation sits where it always did, before the states visited.
            if i == 4 {
                eval_plot(ui, front);
            }
            match empty_curve_note(points.each_ref().map(Vec::len), games) {
                Some(note) => {
                    ui.label(format!("{title}: {note}"));
                }
                None => {
                    ui.label(title);
                    two_lines(ui, id, y_label, points);
                }
            }
        }
    }
    ui.label("Levels chosen, % of decisions (all games and this one)");
    let current = front.game_stats().clone();
    Plot::new("levels")
        .height(110.0)
        .legend(Legend::default())
        .allow_scroll(false)
        .show(ui, |plot| {
            for team in Team::BOTH {
                let mut counts = current.teams[team.index()].levels;
                for g in log {
                    for (c, n) in counts.iter_mut().zip(g.stats.teams[team.index()].levels) {
                        *c += n;
                    }
                }
                let total = counts.iter().sum::<u64>().max(1) as f64;
                let offset = if team == Team::Blue { -0.2 } else { 0.2 };
                let bars = (0..LEVELS)
                    .map(|i| {
                        Bar::new((i + 1) as f64 + offset, 100.0 * counts[i] as f64 / total)
                            .width(0.4)
                    })
                    .collect();
                plot.bar_chart(BarChart::new(team.name(), bars).color(to_egui(team_color(team))));
            }
        });
}

fn heat(v: f32, lo: f32, hi: f32) -> egui::Color32 {
    let t = if hi > lo { (v - lo) / (hi - lo) } else { 0.5 };
    let t = t.clamp(0.0, 1.0);
    egui::Color32::from_rgb(
        (40.0 + 200.0 * t) as u8,
        (40.0 + 60.0 * (1.0 - t)) as u8,
        (200.0 * (1.0 - t) + 30.0) as u8,
    )
}

fn inspector_section(ui: &mut egui::Ui, front: &mut Front) {
    let Some(id) = front.selected else {
        ui.label("Click a robot to inspect it.");
        return;
    };
    let Some(ins) = front.inspect(id) else {
        ui.label("The selected robot is not on the pitch.");
        return;
    };
    ui.colored_label(
        to_egui(team_color(id.team)),
        format!(
            "{} {} ({}){}",
            id.team.name(),
            id.number,
            ins.kind,
            if ins.learning { ", learning" } else { "" }
        ),
    );
    ui.label(format!(
        "state {} = ball dist {}, ball bearing {}, opp. dist {}, opp. bearing {}, band {}, mate nearer {}",
        ins.state, ins.parts[0], ins.parts[1], ins.parts[2], ins.parts[3], ins.parts[4], ins.parts[5]
    ));
    let p = ins.potentials;
    ui.label(format!(
        "RP_Q {:.2} · RP_T {:.2} · AR_B {:.2} · AR_G {:.2}",
        p.rp_q, p.rp_t, p.ar_b, p.ar_g
    ));
    ui.colored_label(
        to_egui(level_color(ins.level)),
        format!("level {} {}", ins.level.number(), ins.level.name()),
    );
    let (Some(q), Some(probs), Some(counts)) = (ins.q, ins.probs, ins.counts) else {
        ui.label("This kind keeps no Q-table.");
        return;
    };
    ui.label(format!("Q-values of this level (rows: direction, columns: force), β = {:.1}; the chosen action is framed", ins.beta));
    let (lo, hi) = q
        .iter()
        .fold((f32::INFINITY, f32::NEG_INFINITY), |(a, b), &v| {
            (a.min(v), b.max(v))
        });
    egui::Grid::new("q").spacing([2.0, 2.0]).show(ui, |ui| {
        ui.label("");
        for f in FP {
            ui.label(format!("F {f:.2}"));
        }
        ui.end_row();
        for (d, offset) in DP.iter().enumerate() {
            ui.label(format!("{:+.0}°", offset.to_degrees()));
            for f in 0..FP.len() {
                let a = d * FP.len() + f;
                let text = egui::RichText::new(format!(
                    "{:+.2}\n{:.0}% n{}",
                    q[a],
                    100.0 * probs[a],
                    counts[a]
                ))
                .size(10.0)
                .color(egui::Color32::WHITE);
                let mut frame = egui::Frame::new()
                    .fill(heat(q[a], lo, hi))
                    .inner_margin(2.0);
                if a == ins.action {
                    frame = frame.stroke(egui::Stroke::new(2.0, egui::Color32::WHITE));
                }
                frame.show(ui, |ui| ui.label(text));
            }
            ui.end_row();
        }
    });
}

/// In the browser: downloads and the file picker instead of paths.
#[cfg(target_arch = "wasm32")]
fn files_section(ui: &mut egui::Ui, front: &mut Front, _state: &mut PanelState) {
    use super::web::{FileKind, Request, request};
    ui.label("Config (RON)");
    ui.horizontal(|ui| {
        if ui.button("Open…").clicked() {
            request(Request::Open(FileKind::Config));
        }
        if ui.button("Download").clicked() {
            request(Request::Save(FileKind::Config));
        }
    });
    for team in Team::BOTH {
        ui.colored_label(
            to_egui(team_color(team)),
            format!("{} policy (JSON, as `train` writes; .gz too)", team.name()),
        );
        ui.horizontal(|ui| {
            if ui.button("Open…").clicked() {
                request(Request::Open(FileKind::Policy(team)));
            }
            if ui.button("Download").clicked() {
                request(Request::Save(FileKind::Policy(team)));
            }
            if ui.button("Forget (untrained)").clicked() {
                front.apply(UiAction::ForgetPolicy(team));
            }
        });
    }
}

#[cfg(not(target_arch = "wasm32"))]
fn files_section(ui: &mut egui::Ui, front: &mut Front, state: &mut PanelState) {
    ui.label("Config (RON)");
    ui.text_edit_singleline(&mut state.config_path);
    ui.horizontal(|ui| {
        if ui.button("Load config").clicked() {
            front.apply(UiAction::LoadConfig(state.config_path.clone().into()));
        }
        if ui.button("Save config").clicked() {
            front.apply(UiAction::SaveConfig(state.config_path.clone().into()));
        }
    });
    for team in Team::BOTH {
        ui.colored_label(
            to_egui(team_color(team)),
            format!("{} policy (JSON, as `train` writes)", team.name()),
        );
        ui.text_edit_singleline(&mut state.policy_paths[team.index()]);
        ui.horizontal(|ui| {
            let path = state.policy_paths[team.index()].clone();
            if ui.button("Load").clicked() {
                front.apply(UiAction::LoadPolicy(team, path.clone().into()));
            }
            if ui.button("Save").clicked() {
                front.apply(UiAction::SavePolicy(team, path.into()));
            }
            if ui.button("Forget (untrained)").clicked() {
                front.apply(UiAction::ForgetPolicy(team));
            }
        });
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
                for (key, what) in KEYS {
                    ui.strong(*key);
                    ui.label(*what);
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
            Panel {
                ctx: egui::Context::default(),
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
