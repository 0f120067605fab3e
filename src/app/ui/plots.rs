//! The Live plots: the learning curves per block of games, the checkpoint evaluation, the current game.

use super::*;

/// Per team, the points `(games, y)` of the blocks where `y` is defined.
pub(super) fn series(
    rows: &[CurveRow],
    y: impl Fn(&CurveRow) -> [Option<f64>; 2],
) -> [Vec<[f64; 2]>; 2] {
    [0, 1].map(|t| {
        rows.iter()
            .filter_map(|r| y(r)[t].map(|v| [f64::from(r.games), v]))
            .collect()
    })
}

pub(super) fn two_lines(ui: &mut egui::Ui, id: &str, y_label: &str, series: [Vec<[f64; 2]>; 2]) {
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
pub(super) fn eval_plot(ui: &mut egui::Ui, front: &Front) {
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
pub(super) fn empty_curve_note(points: [usize; 2], games: usize) -> Option<String> {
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

pub(super) fn plots_section(ui: &mut egui::Ui, front: &Front) {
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
                let mut counts = current.teams[team].levels;
                for g in log {
                    for (c, n) in counts.iter_mut().zip(g.stats.teams[team].levels) {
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
