//! The paper's Table 2 (its 5 v 5 competition), measured the way SPEC section 7 asks: on
//! frozen, greedy teams against a common opponent, counted the same way for both
//! algorithms.
//!
//! With checkpoint evaluation the figures come from the frozen teams of the last quarter of
//! training (every checkpoint at or after three quarters of the games, the end included)
//! against the untrained ASPL team, from each run's `eval.csv`. That is the common opponent
//! against which both algorithms make attempts: against `scripted`, whose five robots chase
//! every ball, the frozen teams shoot and pass a handful of times in a checkpoint's games,
//! too few for a rate. (Without an `aspl` reference opponent, the first one is used.) Per
//! run, its counts pooled over those checkpoints give one value, and the table holds the
//! mean and 95 % interval of those values over seeds:
//!
//! - shooting success: `100 · shots_scored / shots`;
//! - passing success: `100 · passes_completed / passes`;
//! - collisions: own-team collision episodes per 100 attempts, `100 · collisions_own /
//!   (shots + passes)`, and per minute of play (`cycles × cycle length / 60 s`; 600
//!   cycles a minute at the default 0.1 s cycle).
//!
//! An experiment without checkpoint evaluation (`eval.every` 0, or a version-1 manifest)
//! falls back to the training games: the same counts over the last quarter of each run's
//! blocks, in the head-to-head match-up while the teams still learn.

use super::{
    ExperimentError, Manifest, MeanCi, Report, RunData, algorithm_name, cell, color_index,
    csv_bytes, eval_algorithms, opponent_name, plot, reference_opponent, runs_of,
};
use crate::experiment::plot::{BarGroup, COLORS};
use crate::logic::config::TeamKind;
use plotters::style::Color as _;

/// The team size of the paper's Table 2 (its 5 v 5 competition).
pub const TABLE2_TEAM_SIZE: usize = 5;

/// The names of Table 2's rows, in order: the paper's three figures per 100 attempts, then
/// the collisions per minute of play.
pub const TABLE2_METRICS: [&str; 4] = [
    "shooting_success",
    "passing_success",
    "collisions",
    "collisions_per_minute",
];

/// The paper's Table 2 (per 100 attempts): (Q, Q + ASPL) per metric.
pub const TABLE2_PAPER: [(f64, f64); 3] = [(63.0, 82.0), (26.0, 53.0), (33.0, 16.0)];

/// The Table 2 plot file (without extension), relative to the experiment folder.
pub const TABLE2_PLOT_STEM: &str = "plots/table2";

/// What Table 2 was measured on.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Table2Source {
    /// The frozen teams of the last quarter's checkpoints against a common opponent.
    Eval {
        /// The reference opponent.
        opponent: TeamKind,
        /// The first checkpoint pooled (games trained).
        from_games: u32,
        /// The last checkpoint pooled: the end of training.
        games_trained: u32,
    },
    /// No checkpoint evaluation: the last blocks of the training games.
    Training {
        /// Blocks measured (the last ones).
        blocks: usize,
        /// Blocks in a run.
        of: usize,
    },
}

impl Table2Source {
    /// The `source` cell of `table2.csv`: `eval` or `training`.
    pub fn code(self) -> &'static str {
        match self {
            Table2Source::Eval { .. } => "eval",
            Table2Source::Training { .. } => "training",
        }
    }
}

/// Where the experiment's Table 2 comes from: the last quarter's checkpoints against the
/// untrained ASPL team when there is checkpoint evaluation, else the training games.
pub fn table2_source(m: &Manifest) -> Table2Source {
    let opponent = if m.eval.opponents.contains(&TeamKind::Aspl) {
        Some(TeamKind::Aspl)
    } else {
        reference_opponent(m)
    };
    match opponent {
        Some(opponent) if !eval_algorithms(m).is_empty() => Table2Source::Eval {
            opponent,
            from_games: m
                .eval
                .checkpoints(m.games)
                .into_iter()
                .find(|&g| 4 * u64::from(g) >= 3 * u64::from(m.games))
                .unwrap_or(m.games),
            games_trained: m.games,
        },
        _ => {
            let of = m.games.div_ceil(m.block) as usize;
            Table2Source::Training {
                blocks: table2_blocks(of),
                of,
            }
        }
    }
}

/// The number of last blocks the training-game fallback is measured on: the last quarter
/// of the run, when the teams have learned.
pub fn table2_blocks(blocks: usize) -> usize {
    blocks.div_ceil(4).max(1)
}

/// One line of `table2.csv`: a Table 2 figure for one algorithm.
#[derive(Clone, Debug, PartialEq)]
pub struct Table2Row {
    /// One of [`TABLE2_METRICS`].
    pub metric: &'static str,
    /// Match-up index of the algorithm.
    pub alg: usize,
    /// The paper's figure (none for kinds the paper did not play, nor per minute).
    pub paper: Option<f64>,
    /// Over seeds; `None` when no run had the attempts the figure divides by.
    pub measured: Option<MeanCi>,
}

/// The length of a decision cycle of run `r` (s).
fn cycle_seconds(r: &RunData) -> f64 {
    let c = &r.summary.config;
    f64::from(c.steps_per_cycle) / f64::from(c.physics_hz)
}

/// The four figures from pooled counts: per 100 shots, per 100 passes, per 100 attempts,
/// per minute.
fn figures(
    shots: f64,
    scored: f64,
    passes: f64,
    completed: f64,
    collisions: f64,
    minutes: f64,
) -> [Option<f64>; 4] {
    let per100 = |num: f64, den: f64| (den > 0.0).then(|| 100.0 * num / den);
    [
        per100(scored, shots),
        per100(completed, passes),
        per100(collisions, shots + passes),
        (minutes > 0.0).then(|| collisions / minutes),
    ]
}

/// The Table 2 figures of algorithm `alg` in run `r`'s frozen evaluation against
/// `opponent`, its counts pooled over the checkpoints from `from_games` to `games_trained`
/// games trained (`None` where the run has no such row or no attempts to divide by).
pub fn table2_eval_figures(
    r: &RunData,
    alg: usize,
    opponent: TeamKind,
    from_games: u32,
    games_trained: u32,
) -> [Option<f64>; 4] {
    let rows: Vec<_> = r
        .eval_rows(alg, opponent)
        .filter(|e| (from_games..=games_trained).contains(&e.games_trained))
        .collect();
    if rows.is_empty() {
        return [None; 4];
    }
    let sum = |f: fn(&crate::run::EvalRow) -> u32| rows.iter().map(|e| f64::from(f(e))).sum();
    figures(
        sum(|e| e.shots),
        sum(|e| e.shots_scored),
        sum(|e| e.passes),
        sum(|e| e.passes_completed),
        sum(|e| e.collisions_own),
        rows.iter().map(|e| e.cycles as f64).sum::<f64>() * cycle_seconds(r) / 60.0,
    )
}

/// The Table 2 figures of algorithm `alg` in run `r`'s training games, over the last
/// [`table2_blocks`] blocks (the fallback without checkpoint evaluation). A training game
/// lasts the run's mean cycles per game.
pub fn table2_figures(r: &RunData, alg: usize) -> [Option<f64>; 4] {
    let from = r.curve.len() - table2_blocks(r.curve.len()).min(r.curve.len());
    let (mut shots, mut scored, mut passes, mut completed, mut collisions) =
        (0.0, 0.0, 0.0, 0.0, 0.0);
    let team = r.spec.team_of(alg);
    for row in &r.curve[from..] {
        let t = row.team(team);
        shots += f64::from(t.shots);
        passes += f64::from(t.passes);
        scored += f64::from(t.shots_scored);
        completed += f64::from(t.passes_completed);
        collisions += f64::from(t.collisions);
    }
    let before = from
        .checked_sub(1)
        .and_then(|i| r.curve.get(i))
        .map_or(0, |row| row.games);
    let games = r
        .curve
        .last()
        .map_or(0, |row| row.games)
        .saturating_sub(before);
    let cycles_per_game = r.summary.cycles as f64 / f64::from(r.summary.games.max(1));
    let minutes = f64::from(games) * cycles_per_game * cycle_seconds(r) / 60.0;
    figures(shots, scored, passes, completed, collisions, minutes)
}

/// The Table 2 figures of algorithm `alg` in run `r`, measured on `source`.
pub fn run_figures(r: &RunData, alg: usize, source: Table2Source) -> [Option<f64>; 4] {
    match source {
        Table2Source::Eval {
            opponent,
            from_games,
            games_trained,
        } => table2_eval_figures(r, alg, opponent, from_games, games_trained),
        Table2Source::Training { .. } => table2_figures(r, alg),
    }
}

fn paper_figure(kind: TeamKind, metric: usize) -> Option<f64> {
    let &(q, aspl) = TABLE2_PAPER.get(metric)?;
    match kind {
        TeamKind::Q => Some(q),
        TeamKind::Aspl => Some(aspl),
        _ => None,
    }
}

/// Table 2 at 5 v 5 in the base arm, and what it was measured on (the rows are empty when 5
/// is not among the team sizes).
pub fn table2(m: &Manifest, runs: &[RunData]) -> (Table2Source, Vec<Table2Row>) {
    let source = table2_source(m);
    let rs = runs_of(runs, 0, TABLE2_TEAM_SIZE);
    if rs.is_empty() {
        return (source, Vec::new());
    }
    let mut out = Vec::new();
    for (k, metric) in TABLE2_METRICS.iter().enumerate() {
        for alg in 0..2 {
            let xs: Vec<f64> = rs
                .iter()
                .filter_map(|r| run_figures(r, alg, source)[k])
                .collect();
            out.push(Table2Row {
                metric,
                alg,
                paper: paper_figure(m.matchup[alg], k),
                measured: MeanCi::of(&xs),
            });
        }
    }
    (source, out)
}

/// `table2.csv`: per metric and algorithm, the paper's figure and the measured mean and
/// interval, and the source (`eval` or `training`, see [`Table2Source::code`]).
pub fn table2_csv(r: &Report) -> Vec<u8> {
    let header = [
        "metric",
        "algorithm",
        "paper",
        "seeds",
        "mean",
        "ci_low",
        "ci_high",
        "source",
    ]
    .map(String::from)
    .to_vec();
    let rows = r
        .table2
        .iter()
        .map(|t| {
            let m = t.measured.as_ref();
            vec![
                t.metric.to_string(),
                r.manifest.matchup[t.alg].to_string(),
                t.paper.map(|p| format!("{p:.0}")).unwrap_or_default(),
                m.map_or(0, |m| m.n).to_string(),
                cell(m.map(|m| m.mean)),
                cell(m.and_then(MeanCi::low)),
                cell(m.and_then(MeanCi::high)),
                r.table2_source.code().to_string(),
            ]
        })
        .collect();
    csv_bytes(header, rows)
}

/// What Table 2 was measured on, in words (the plot's title, `report.md`).
pub(super) fn source_words(source: Table2Source) -> String {
    match source {
        Table2Source::Eval {
            opponent,
            from_games,
            games_trained,
        } if from_games == games_trained => format!(
            "frozen teams after {games_trained} games vs {}",
            opponent_name(opponent)
        ),
        Table2Source::Eval {
            opponent,
            from_games,
            games_trained,
        } => format!(
            "frozen teams after {from_games} to {games_trained} games vs {}",
            opponent_name(opponent)
        ),
        Table2Source::Training { blocks, of } => {
            format!("training games, last {blocks} of {of} blocks")
        }
    }
}

/// The Table 2 plot: paper and measured figures side by side, and the collisions per
/// minute.
pub fn table2_plot(r: &Report) -> Result<plot::Rendered, ExperimentError> {
    let m = &r.manifest;
    let labels = [
        "shooting success",
        "passing success",
        "collisions",
        "collisions per minute",
    ];
    let groups: Vec<BarGroup> = labels
        .iter()
        .enumerate()
        .map(|(k, label)| {
            let mut bars = Vec::new();
            for alg in 0..2 {
                let row = r
                    .table2
                    .iter()
                    .find(|t| t.alg == alg && t.metric == TABLE2_METRICS[k]);
                let kind = m.matchup[alg];
                let c = COLORS[color_index(kind, alg)];
                if let Some(p) = row.and_then(|t| t.paper) {
                    bars.push((
                        format!("{} (paper)", algorithm_name(kind)),
                        c.mix(0.45),
                        Some(p),
                        None,
                    ));
                }
                let meas = row.and_then(|t| t.measured);
                bars.push((
                    format!("{} (measured)", algorithm_name(kind)),
                    c.to_rgba(),
                    meas.map(|mm| mm.mean),
                    meas.and_then(|mm| mm.low().zip(mm.high())),
                ));
            }
            BarGroup {
                label: (*label).into(),
                bars,
            }
        })
        .collect();
    plot::bars(
        &format!(
            "{TABLE2_TEAM_SIZE} v {TABLE2_TEAM_SIZE}: Table 2 ({})",
            source_words(r.table2_source)
        ),
        "per 100 attempts (last panel: per minute)",
        &groups,
    )
}
