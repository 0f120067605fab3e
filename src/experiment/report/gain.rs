//! Learning shown by frozen checkpoint evaluation (SPEC section 7): at game 0, every
//! `eval.every` games and the end of training, each learning team's frozen tables play
//! greedy games against fixed reference opponents (`eval.csv` of every run).
//!
//! A run's frozen goal difference per game at checkpoint g is `d(g)`; its *learning gain* is
//! `d(last) − d(0)`, what training changed in the same team against the same opponent on
//! the same evaluation seeds. Over seeds:
//!
//! - `learning_gain.csv`: per arm, team size, algorithm, opponent and checkpoint, the mean
//!   and 95 % interval of `d(g)`;
//! - `gain.csv`: per arm, team size, algorithm and opponent, `d(0)`, `d(last)` and the gain
//!   (the mean and interval of the per-seed differences), with a verdict on "the gain is
//!   positive"; then the *late gain*, the mean of `d` over the last [`LATE_CHECKPOINTS`]
//!   checkpoints minus `d(0)`, a steadier reading of the end of training than one
//!   checkpoint's 20 games (not the verdict's: SPEC section 7 defines the gain at the end);
//! - `plots/gain-size-NN` (base arm) and `plots/gain-ARM-size-NN`: `d(g)` against games
//!   trained, one line and band per algorithm and opponent.

use super::{
    ExperimentError, Manifest, MeanCi, Report, RunData, Verdict, algorithm_name, arm_name,
    ci_cells, color_index, csv_bytes, eval_algorithms, opponent_name, plot, runs_of,
    verdict_positive,
};
use crate::experiment::plot::Band;
use crate::logic::config::TeamKind;

/// Checkpoints the late gain averages over, the last one included.
pub const LATE_CHECKPOINTS: usize = 3;

/// One checkpoint of one learning curve: the frozen goal difference per game over seeds.
#[derive(Clone, Debug, PartialEq)]
pub struct GainPoint {
    /// The arm (0 the base).
    pub arm: usize,
    /// Robots per team.
    pub team_size: usize,
    /// Match-up index of the evaluated algorithm.
    pub alg: usize,
    /// The reference opponent.
    pub opponent: TeamKind,
    /// Training games before the checkpoint.
    pub games_trained: u32,
    /// Goal difference per game over seeds.
    pub diff: MeanCi,
}

/// The learning gain of one algorithm against one opponent, in one arm and team size.
#[derive(Clone, Debug, PartialEq)]
pub struct Gain {
    /// The arm (0 the base).
    pub arm: usize,
    /// Robots per team.
    pub team_size: usize,
    /// Match-up index of the evaluated algorithm.
    pub alg: usize,
    /// The reference opponent.
    pub opponent: TeamKind,
    /// Goal difference per game of the untrained tables (checkpoint 0), over seeds.
    pub initial: MeanCi,
    /// Goal difference per game at the last checkpoint (the end of training), over seeds.
    pub last: MeanCi,
    /// `last − initial`, per seed, over seeds.
    pub gain: MeanCi,
    /// Whether the gain is positive with its 95 % interval above 0.
    pub verdict: Verdict,
    /// The late gain (see the module), per seed, over seeds; `None` with fewer than
    /// [`LATE_CHECKPOINTS`] checkpoints after game 0.
    pub late: Option<MeanCi>,
}

/// Run `r`'s learning gain for algorithm `alg` against `opponent`: its frozen goal
/// difference per game at the end of training (game `m.games`, the last checkpoint) minus
/// that at game 0.
pub fn run_gain(m: &Manifest, r: &RunData, alg: usize, opponent: TeamKind) -> Option<f64> {
    Some(r.frozen_diff(alg, opponent, m.games)? - r.frozen_diff(alg, opponent, 0)?)
}

/// Run `r`'s late gain for algorithm `alg` against `opponent`: the mean of its frozen goal
/// difference per game over the last [`LATE_CHECKPOINTS`] checkpoints minus that at game 0.
pub fn run_late_gain(m: &Manifest, r: &RunData, alg: usize, opponent: TeamKind) -> Option<f64> {
    let checkpoints = m.eval.checkpoints(m.games);
    let after: Vec<u32> = checkpoints.into_iter().filter(|&g| g > 0).collect();
    let tail = after.get(after.len().checked_sub(LATE_CHECKPOINTS)?..)?;
    let mut sum = 0.0;
    for &g in tail {
        sum += r.frozen_diff(alg, opponent, g)?;
    }
    Some(sum / tail.len() as f64 - r.frozen_diff(alg, opponent, 0)?)
}

/// Every arm's frozen goal difference per checkpoint, by arm, team size, algorithm,
/// opponent (the manifest's order) and checkpoint; empty without checkpoint evaluation.
pub fn learning_gain(m: &Manifest, runs: &[RunData]) -> Vec<GainPoint> {
    let mut out = Vec::new();
    for arm in 0..=m.variants.len() {
        for &n in &m.team_sizes {
            let rs = runs_of(runs, arm, n);
            for alg in eval_algorithms(m) {
                for &opponent in &m.eval.opponents {
                    for at in m.eval.checkpoints(m.games) {
                        let xs: Vec<f64> = rs
                            .iter()
                            .filter_map(|r| r.frozen_diff(alg, opponent, at))
                            .collect();
                        if let Some(diff) = MeanCi::of(&xs) {
                            out.push(GainPoint {
                                arm,
                                team_size: n,
                                alg,
                                opponent,
                                games_trained: at,
                                diff,
                            });
                        }
                    }
                }
            }
        }
    }
    out
}

/// Every arm's learning gains, in the order of [`learning_gain`]; empty without checkpoint
/// evaluation.
pub fn gains(m: &Manifest, runs: &[RunData]) -> Vec<Gain> {
    let mut out = Vec::new();
    for arm in 0..=m.variants.len() {
        for &n in &m.team_sizes {
            let rs = runs_of(runs, arm, n);
            for alg in eval_algorithms(m) {
                for &opponent in &m.eval.opponents {
                    let at = |g: u32| -> Vec<f64> {
                        rs.iter()
                            .filter_map(|r| r.frozen_diff(alg, opponent, g))
                            .collect()
                    };
                    let per_seed: Vec<f64> = rs
                        .iter()
                        .filter_map(|r| run_gain(m, r, alg, opponent))
                        .collect();
                    let late: Vec<f64> = rs
                        .iter()
                        .filter_map(|r| run_late_gain(m, r, alg, opponent))
                        .collect();
                    let (Some(initial), Some(last), Some(gain)) = (
                        MeanCi::of(&at(0)),
                        MeanCi::of(&at(m.games)),
                        MeanCi::of(&per_seed),
                    ) else {
                        continue;
                    };
                    out.push(Gain {
                        arm,
                        team_size: n,
                        alg,
                        opponent,
                        initial,
                        last,
                        verdict: verdict_positive(&gain),
                        gain,
                        late: MeanCi::of(&late),
                    });
                }
            }
        }
    }
    out
}

/// `learning_gain.csv`.
pub fn learning_gain_csv(r: &Report) -> Vec<u8> {
    let m = &r.manifest;
    let header = [
        "arm",
        "team_size",
        "algorithm",
        "opponent",
        "games_trained",
        "seeds",
        "goal_diff_mean",
        "ci_low",
        "ci_high",
    ]
    .map(String::from)
    .to_vec();
    let rows = r
        .learning_gain
        .iter()
        .map(|p| {
            let mut row = vec![
                arm_name(m, p.arm).to_string(),
                p.team_size.to_string(),
                m.matchup[p.alg].to_string(),
                p.opponent.to_string(),
                p.games_trained.to_string(),
                p.diff.n.to_string(),
            ];
            row.extend(ci_cells(Some(&p.diff)));
            row
        })
        .collect();
    csv_bytes(header, rows)
}

/// `gain.csv`.
pub fn gain_csv(r: &Report) -> Vec<u8> {
    let m = &r.manifest;
    let mut header: Vec<String> = ["arm", "team_size", "algorithm", "opponent", "seeds"]
        .map(String::from)
        .to_vec();
    for what in ["initial", "final", "gain"] {
        for col in ["mean", "ci_low", "ci_high"] {
            header.push(format!("{what}_{col}"));
        }
    }
    header.push("verdict".into());
    for col in ["mean", "ci_low", "ci_high"] {
        header.push(format!("late_gain_{col}"));
    }
    let rows = r
        .gains
        .iter()
        .map(|g| {
            let mut row = vec![
                arm_name(m, g.arm).to_string(),
                g.team_size.to_string(),
                m.matchup[g.alg].to_string(),
                g.opponent.to_string(),
                g.gain.n.to_string(),
            ];
            for x in [&g.initial, &g.last, &g.gain] {
                row.extend(ci_cells(Some(x)));
            }
            row.push(g.verdict.code().into());
            row.extend(ci_cells(g.late.as_ref()));
            row
        })
        .collect();
    csv_bytes(header, rows)
}

/// The plot of arm `arm`'s frozen goal difference against games trained at team size `n`:
/// one line (and band) per algorithm and opponent, the colour the algorithm's, dashed
/// against every opponent but the first.
pub fn gain_plot(r: &Report, arm: usize, n: usize) -> Result<plot::Rendered, ExperimentError> {
    let m = &r.manifest;
    let mut series = Vec::new();
    for alg in eval_algorithms(m) {
        for (i, &opponent) in m.eval.opponents.iter().enumerate() {
            let points: Vec<(f64, f64, Option<(f64, f64)>)> = r
                .learning_gain
                .iter()
                .filter(|p| {
                    p.arm == arm && p.team_size == n && p.alg == alg && p.opponent == opponent
                })
                .map(|p| {
                    (
                        f64::from(p.games_trained),
                        p.diff.mean,
                        p.diff.low().zip(p.diff.high()),
                    )
                })
                .collect();
            if points.is_empty() {
                continue;
            }
            series.push(Band {
                name: format!(
                    "{} vs {}",
                    algorithm_name(m.matchup[alg]),
                    opponent_name(opponent)
                ),
                color: color_index(m.matchup[alg], alg),
                dashed: i > 0,
                points,
            });
        }
    }
    let seeds = m.seeds;
    let arm = match arm {
        0 => String::new(),
        a => format!("arm {}, ", arm_name(m, a)),
    };
    plot::signed_bands(
        &format!(
            "{arm}{n} v {n}: frozen goal difference per game ({}{seeds} seed{}{})",
            // The title fits the plot's width: with the ends' own count the cycles are left
            // to the report's text.
            if m.eval.ends_games > 0 {
                format!(
                    "{} games a checkpoint, {} at the ends; ",
                    m.eval.games, m.eval.ends_games
                )
            } else {
                format!(
                    "{} games of {} cycles per checkpoint; mean of ",
                    m.eval.games, m.eval.cycles
                )
            },
            if seeds == 1 { "" } else { "s" },
            if seeds > 1 { ", 95 % interval" } else { "" }
        ),
        "games trained",
        "goals for − against per game",
        f64::from(m.games),
        &series,
    )
}

/// The gain plot files of arm `arm` at team size `n` (without extension), relative to the
/// experiment folder: `plots/gain-size-NN` for the base arm, `plots/gain-ARM-size-NN` for a
/// variant.
pub fn gain_plot_stem(m: &Manifest, arm: usize, n: usize) -> String {
    match arm {
        0 => format!("plots/gain-size-{n:02}"),
        a => format!("plots/gain-{}-size-{n:02}", arm_name(m, a)),
    }
}
