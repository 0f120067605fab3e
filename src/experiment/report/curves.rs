//! The training curves: each algorithm's goals per block of the head-to-head match-up
//! (the paper's figures 4 to 6), their peaks, totals, and the first and last games of
//! training compared by "the curve does not fall".
//!
//! `curves.csv`, `games_to_max.csv` and `plots/goals-size-NN` are the base arm's; a variant
//! arm's curves are plotted into `plots/goals-ARM-size-NN`.

use super::{
    ExperimentError, Manifest, MeanCi, Report, RunData, algorithm_name, cell, color_index,
    csv_bytes, mean_ci, plot, runs_of,
};
use crate::experiment::plot::Band;

/// Blocks on each side of a block in the moving average that locates a curve's maximum.
pub const PEAK_HALF_WINDOW: usize = 2;

/// The games at each end of training that "the curve does not fall" compares (at most half
/// the run).
pub const TRAINING_WINDOW_GAMES: u32 = 100;

/// One block of one team size: the mean and interval of each algorithm's goals.
#[derive(Clone, Debug, PartialEq)]
pub struct CurvePoint {
    /// Robots per team.
    pub team_size: usize,
    /// Block number, from 1.
    pub block: u32,
    /// Games played by the end of the block.
    pub games: u32,
    /// Per match-up algorithm, the goals in the block over seeds.
    pub goals: [MeanCi; 2],
}

/// The game at which one algorithm's curve peaks, at one team size.
#[derive(Clone, Debug, PartialEq)]
pub struct Peak {
    /// Robots per team.
    pub team_size: usize,
    /// Match-up index of the algorithm.
    pub alg: usize,
    /// Over seeds, the game at the end of the block where the run's smoothed curve peaks.
    pub game: MeanCi,
    /// The game where the smoothed mean curve peaks.
    pub mean_curve_game: u32,
    /// The smoothed mean curve's maximum (goals per block).
    pub mean_curve_goals: f64,
}

/// Per team size and block, the mean and interval over seeds of each algorithm's goals, in
/// the base arm.
pub fn curve_points(m: &Manifest, runs: &[RunData]) -> Vec<CurvePoint> {
    curve_points_of(m, runs, 0)
}

/// [`curve_points`] of arm `arm`.
pub fn curve_points_of(m: &Manifest, runs: &[RunData], arm: usize) -> Vec<CurvePoint> {
    let mut out = Vec::new();
    for &n in &m.team_sizes {
        let rs = runs_of(runs, arm, n);
        let Some(first) = rs.first() else { continue };
        let goals: Vec<[Vec<f64>; 2]> = rs.iter().map(|r| [r.goals(0), r.goals(1)]).collect();
        for (b, row) in first.curve.iter().enumerate() {
            let per = |alg: usize| mean_ci(&goals.iter().map(|g| g[alg][b]).collect::<Vec<_>>());
            out.push(CurvePoint {
                team_size: n,
                block: row.block,
                games: row.games,
                goals: [per(0), per(1)],
            });
        }
    }
    out
}

/// `xs` averaged over a window of `2 · half + 1` blocks (shorter at the ends).
pub fn moving_average(xs: &[f64], half: usize) -> Vec<f64> {
    (0..xs.len())
        .map(|i| {
            let w = &xs[i.saturating_sub(half)..(i + half + 1).min(xs.len())];
            w.iter().sum::<f64>() / w.len() as f64
        })
        .collect()
}

/// The index of the first maximum of `xs` (0 when empty).
pub(super) fn argmax(xs: &[f64]) -> usize {
    let mut best = 0;
    for (i, x) in xs.iter().enumerate() {
        if *x > xs[best] {
            best = i;
        }
    }
    best
}

/// The game (end of its block) where run `r`'s smoothed curve of algorithm `alg` peaks.
pub(super) fn run_peak(r: &RunData, alg: usize) -> f64 {
    let i = argmax(&moving_average(&r.goals(alg), PEAK_HALF_WINDOW));
    r.curve.get(i).map_or(0.0, |row| f64::from(row.games))
}

/// Where each algorithm's smoothed curve peaks, per team size, in the base arm.
pub fn peaks(m: &Manifest, runs: &[RunData], curves: &[CurvePoint]) -> Vec<Peak> {
    let mut out = Vec::new();
    for &n in &m.team_sizes {
        let rs = runs_of(runs, 0, n);
        let Some(first) = rs.first() else { continue };
        let games: Vec<u32> = first.curve.iter().map(|r| r.games).collect();
        for alg in 0..2 {
            let per_seed: Vec<f64> = rs.iter().map(|r| run_peak(r, alg)).collect();
            let mean: Vec<f64> = curves
                .iter()
                .filter(|c| c.team_size == n)
                .map(|c| c.goals[alg].mean)
                .collect();
            let smooth = moving_average(&mean, PEAK_HALF_WINDOW);
            let i = argmax(&smooth);
            out.push(Peak {
                team_size: n,
                alg,
                game: mean_ci(&per_seed),
                mean_curve_game: games.get(i).copied().unwrap_or_default(),
                mean_curve_goals: smooth.get(i).copied().unwrap_or_default(),
            });
        }
    }
    out
}

/// The total goals of algorithm `alg` in run `r`.
pub(super) fn total(r: &RunData, alg: usize) -> f64 {
    r.goals(alg).iter().sum()
}

/// Per team size and algorithm, the total goals of a base-arm run over seeds.
pub(super) fn totals(m: &Manifest, runs: &[RunData]) -> Vec<(usize, [MeanCi; 2])> {
    m.team_sizes
        .iter()
        .filter_map(|&n| {
            let rs = runs_of(runs, 0, n);
            let per =
                |alg: usize| MeanCi::of(&rs.iter().map(|r| total(r, alg)).collect::<Vec<_>>());
            Some((n, [per(0)?, per(1)?]))
        })
        .collect()
}

/// The first and the last blocks of training that "the curve does not fall" compares.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct TrainingWindow {
    /// Blocks at each end.
    pub blocks: usize,
    /// Games in the first window (the last window's goals are scaled to as many games).
    pub games: u32,
}

/// The windows of an experiment: [`TRAINING_WINDOW_GAMES`] games at each end, at most half
/// the run, in whole blocks (at least one; with a single block both windows are that block).
pub fn training_window(m: &Manifest) -> TrainingWindow {
    let blocks_total = m.games.div_ceil(m.block) as usize;
    let target = TRAINING_WINDOW_GAMES.min(m.games / 2).max(1);
    let blocks = ((target / m.block) as usize).clamp(1, (blocks_total / 2).max(1));
    let games = (blocks as u32 * m.block).min(m.games);
    TrainingWindow { blocks, games }
}

/// Algorithm `alg`'s goals in run `r` over the first and the last window of `w`. The last
/// window may end in a shorter block; its goals are scaled to `w.games` games.
pub fn window_goals(r: &RunData, alg: usize, w: TrainingWindow) -> (f64, f64) {
    let goals = r.goals(alg);
    let k = w.blocks.min(goals.len());
    let first: f64 = goals[..k].iter().sum();
    let from = goals.len() - k;
    let last: f64 = goals[from..].iter().sum();
    let end = r.curve.last().map_or(0, |row| row.games);
    let start = from
        .checked_sub(1)
        .and_then(|i| r.curve.get(i))
        .map_or(0, |row| row.games);
    let played = f64::from(end.saturating_sub(start).max(1));
    (first, last * f64::from(w.games) / played)
}

/// `curves.csv`.
pub fn curves_csv(r: &Report) -> Vec<u8> {
    let mut header: Vec<String> = ["team_size", "block", "games", "seeds"]
        .map(String::from)
        .to_vec();
    for k in r.manifest.matchup {
        for col in ["goals_mean", "goals_ci_low", "goals_ci_high"] {
            header.push(format!("{k}_{col}"));
        }
    }
    let rows = r
        .curves
        .iter()
        .map(|c| {
            let mut row = vec![
                c.team_size.to_string(),
                c.block.to_string(),
                c.games.to_string(),
                c.goals[0].n.to_string(),
            ];
            for g in &c.goals {
                row.extend([cell(Some(g.mean)), cell(g.low()), cell(g.high())]);
            }
            row
        })
        .collect();
    csv_bytes(header, rows)
}

/// `games_to_max.csv`.
pub fn peaks_csv(r: &Report) -> Vec<u8> {
    let header = [
        "team_size",
        "algorithm",
        "seeds",
        "game_mean",
        "game_ci_low",
        "game_ci_high",
        "mean_curve_game",
        "mean_curve_goals",
    ]
    .map(String::from)
    .to_vec();
    let rows = r
        .peaks
        .iter()
        .map(|p| {
            vec![
                p.team_size.to_string(),
                r.manifest.matchup[p.alg].to_string(),
                p.game.n.to_string(),
                cell(Some(p.game.mean)),
                cell(p.game.low()),
                cell(p.game.high()),
                p.mean_curve_game.to_string(),
                cell(Some(p.mean_curve_goals)),
            ]
        })
        .collect();
    csv_bytes(header, rows)
}

/// The plot of team size `n`'s curves in the base arm.
pub fn curves_plot(r: &Report, n: usize) -> Result<plot::Rendered, ExperimentError> {
    curves_plot_of(&r.manifest, &r.curves, 0, n)
}

/// The plot of team size `n`'s curves among `points` (those of arm `arm`).
pub fn curves_plot_of(
    m: &Manifest,
    points: &[CurvePoint],
    arm: usize,
    n: usize,
) -> Result<plot::Rendered, ExperimentError> {
    let series: Vec<Band> = (0..2)
        .map(|alg| Band {
            name: algorithm_name(m.matchup[alg]).into(),
            color: color_index(m.matchup[alg], alg),
            dashed: false,
            points: points
                .iter()
                .filter(|c| c.team_size == n)
                .map(|c| {
                    let g = &c.goals[alg];
                    (f64::from(c.games), g.mean, g.low().zip(g.high()))
                })
                .collect(),
        })
        .collect();
    let seeds = m.seeds;
    let arm = match arm {
        0 => String::new(),
        a => format!("arm {}, ", super::arm_name(m, a)),
    };
    plot::bands(
        &format!(
            "{arm}{n} v {n}: goals per {}-game block (mean of {seeds} seed{}{})",
            m.block,
            if seeds == 1 { "" } else { "s" },
            if seeds > 1 { ", 95 % interval" } else { "" }
        ),
        "games",
        &format!("goals per {} games", m.block),
        f64::from(m.games),
        &series,
    )
}

/// The plot files of team size `n`'s base-arm curves (without extension), relative to the
/// experiment folder.
pub fn curves_plot_stem(n: usize) -> String {
    format!("plots/goals-size-{n:02}")
}

/// The plot files of arm `arm`'s curves at team size `n` (the base arm's are
/// [`curves_plot_stem`]).
pub fn arm_curves_plot_stem(m: &Manifest, arm: usize, n: usize) -> String {
    match arm {
        0 => curves_plot_stem(n),
        a => format!("plots/goals-{}-size-{n:02}", super::arm_name(m, a)),
    }
}
