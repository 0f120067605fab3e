//! The report of a finished experiment: `curves.csv`, `table2.csv`, `games_to_max.csv`,
//! the plots in `plots/` and `report.md`, which sets the paper's claims beside what the
//! runs measured.
//!
//! Every number comes from the run folders (`curve.csv`, `summary.json`), so two experiments
//! with the same manifest give the same CSV files whatever the jobs or shards; only
//! `report.md`'s timing section differs. Means and intervals are over seeds (one value per
//! run); a comparison of the two algorithms uses the per-seed difference, since both play
//! in the same run.

use std::fmt::Write as _;
use std::fs;
use std::path::Path;

use super::plot::{self, Band, BarGroup, COLORS};
use super::stats::MeanCi;
use super::{
    ExperimentError, Manifest, RunSpec, RunState, RunSummary, Timing, file_err, io_err, run_dir,
    run_state,
};
use crate::logic::config::TeamKind;
use crate::run::{CurveRow, EvalRow, write_atomic};
use plotters::style::Color as _;

/// Blocks on each side of a block in the moving average that locates a curve's maximum.
pub const PEAK_HALF_WINDOW: usize = 2;

/// The team size of the paper's Table 2 (its 5 v 5 competition).
pub const TABLE2_TEAM_SIZE: usize = 5;

/// A finished run, read back.
#[derive(Clone, Debug)]
pub struct RunData {
    /// Which run.
    pub spec: RunSpec,
    /// Its `summary.json`.
    pub summary: RunSummary,
    /// Its `curve.csv`.
    pub curve: Vec<CurveRow>,
    /// Its `eval.csv` (empty when the run had no checkpoint evaluation).
    pub eval: Vec<EvalRow>,
}

impl RunData {
    /// The goals of match-up algorithm `alg` per block.
    pub fn goals(&self, alg: usize) -> Vec<f64> {
        let side = self.spec.side_of(alg);
        self.curve
            .iter()
            .map(|r| {
                f64::from(if side == 0 {
                    r.blue_goals
                } else {
                    r.yellow_goals
                })
            })
            .collect()
    }
}

/// Reads every run of the experiment in `dir`; any run not finished is an error naming it.
pub fn load_runs(dir: &Path, m: &Manifest) -> Result<Vec<RunData>, ExperimentError> {
    let blocks = m.games.div_ceil(m.block) as usize;
    let mut runs = Vec::new();
    let mut unfinished = Vec::new();
    let mut specs = m.runs();
    specs.sort();
    for spec in specs {
        let summary = match run_state(dir, m, spec)? {
            RunState::Finished(s) => *s,
            RunState::Missing => {
                unfinished.push(format!("{} (not run)", spec.name_in(m)));
                continue;
            }
            RunState::Unfinished(why) => {
                unfinished.push(format!("{} ({why})", spec.name_in(m)));
                continue;
            }
        };
        let path = run_dir(dir, m, spec).join("curve.csv");
        let mut reader = csv::Reader::from_path(&path).map_err(|e| file_err(&path, e))?;
        let curve: Vec<CurveRow> = reader
            .deserialize()
            .collect::<Result<_, _>>()
            .map_err(|e| file_err(&path, format!("not a valid curve: {e}")))?;
        if curve.len() != blocks || curve.last().map(|r| r.games) != Some(m.games) {
            return Err(file_err(
                &path,
                format!(
                    "has {} rows, expected {blocks} blocks ending at game {}",
                    curve.len(),
                    m.games
                ),
            ));
        }
        let eval_path = run_dir(dir, m, spec).join("eval.csv");
        let eval: Vec<EvalRow> = if m.eval.checkpoints(m.games).is_empty() {
            Vec::new()
        } else {
            let mut reader =
                csv::Reader::from_path(&eval_path).map_err(|e| file_err(&eval_path, e))?;
            reader
                .deserialize()
                .collect::<Result<_, _>>()
                .map_err(|e| file_err(&eval_path, format!("not a valid eval.csv: {e}")))?
        };
        runs.push(RunData {
            spec,
            summary,
            curve,
            eval,
        });
    }
    if !unfinished.is_empty() {
        return Err(file_err(
            dir,
            format!(
                "{} of {} runs are not finished: {}; run `aspl-soccer experiment` again with the same arguments (or merge the missing shards) first",
                unfinished.len(),
                m.runs().len(),
                unfinished.join(", ")
            ),
        ));
    }
    Ok(runs)
}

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

/// One line of `table2.csv`: a Table 2 figure for one algorithm.
#[derive(Clone, Debug, PartialEq)]
pub struct Table2Row {
    /// `shooting_success`, `passing_success` or `collisions`.
    pub metric: &'static str,
    /// Match-up index of the algorithm.
    pub alg: usize,
    /// The paper's figure, for ASPL and Q.
    pub paper: Option<f64>,
    /// Over seeds, per 100 attempts.
    pub measured: Option<MeanCi>,
}

/// Whether a claim of the paper holds in the runs.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Verdict {
    /// In the claimed direction, and the 95 % interval of the per-seed difference excludes 0.
    Reproduced,
    /// In the claimed direction on average, but not significant (or a single seed).
    DirectionOnly,
    /// Not in the claimed direction (or outside the claimed range).
    NotReproduced,
}

impl Verdict {
    /// The word in `report.md`.
    pub fn label(self) -> &'static str {
        match self {
            Verdict::Reproduced => "reproduced",
            Verdict::DirectionOnly => "direction only (not significant)",
            Verdict::NotReproduced => "not reproduced",
        }
    }
}

/// One of the paper's claims and what the runs say.
#[derive(Clone, Debug, PartialEq)]
pub struct Claim {
    /// What the paper claims.
    pub claim: String,
    /// The paper's figure.
    pub paper: String,
    /// What was measured.
    pub measured: String,
    /// The verdict.
    pub verdict: Verdict,
}

/// Everything the report computed.
#[derive(Clone, Debug)]
pub struct Report {
    /// The experiment.
    pub manifest: Manifest,
    /// `curves.csv`.
    pub curves: Vec<CurvePoint>,
    /// `games_to_max.csv`.
    pub peaks: Vec<Peak>,
    /// `table2.csv` (empty without team size 5).
    pub table2: Vec<Table2Row>,
    /// The paper's claims, when the match-up is ASPL against pure Q.
    pub claims: Vec<Claim>,
    /// Per team size and algorithm, the total goals of a run over seeds.
    pub totals: Vec<(usize, [MeanCi; 2])>,
}

fn mean_ci(xs: &[f64]) -> MeanCi {
    MeanCi::of(xs).expect("an experiment has at least one seed")
}

/// The runs of team size `n`, by seed index.
fn runs_of(runs: &[RunData], n: usize) -> Vec<&RunData> {
    runs.iter()
        .filter(|r| r.spec.arm == 0 && r.spec.team_size == n)
        .collect()
}

/// Per team size and block, the mean and interval over seeds of each algorithm's goals.
pub fn curve_points(m: &Manifest, runs: &[RunData]) -> Vec<CurvePoint> {
    let mut out = Vec::new();
    for &n in &m.team_sizes {
        let rs = runs_of(runs, n);
        let goals: Vec<[Vec<f64>; 2]> = rs.iter().map(|r| [r.goals(0), r.goals(1)]).collect();
        for (b, row) in rs[0].curve.iter().enumerate() {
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

/// The index of the first maximum of `xs`.
fn argmax(xs: &[f64]) -> usize {
    let mut best = 0;
    for (i, x) in xs.iter().enumerate() {
        if *x > xs[best] {
            best = i;
        }
    }
    best
}

/// Where each algorithm's smoothed curve peaks, per team size.
pub fn peaks(m: &Manifest, runs: &[RunData], curves: &[CurvePoint]) -> Vec<Peak> {
    let mut out = Vec::new();
    for &n in &m.team_sizes {
        let rs = runs_of(runs, n);
        let games: Vec<u32> = rs[0].curve.iter().map(|r| r.games).collect();
        for alg in 0..2 {
            let per_seed: Vec<f64> = rs
                .iter()
                .map(|r| f64::from(games[argmax(&moving_average(&r.goals(alg), PEAK_HALF_WINDOW))]))
                .collect();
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
                mean_curve_game: games[i],
                mean_curve_goals: smooth[i],
            });
        }
    }
    out
}

/// The number of last blocks Table 2 is measured on: the last quarter of the run, when the
/// teams have learned (the paper's competition was between trained teams).
pub fn table2_blocks(blocks: usize) -> usize {
    blocks.div_ceil(4).max(1)
}

/// The three Table 2 figures of algorithm `alg` in one run, per 100 attempts, over the last
/// [`table2_blocks`] blocks: shots that scored per 100 shots, passes completed per 100
/// passes, own-team collisions per 100 kicks (shots + passes).
pub fn table2_figures(r: &RunData, alg: usize) -> [Option<f64>; 3] {
    let side = r.spec.side_of(alg);
    let from = r.curve.len() - table2_blocks(r.curve.len());
    let (mut shots, mut scored, mut passes, mut completed, mut collisions) =
        (0.0, 0.0, 0.0, 0.0, 0.0);
    for row in &r.curve[from..] {
        let (s, ss, p, ps, c) = if side == 0 {
            (
                row.blue_shots,
                row.blue_shot_success,
                row.blue_passes,
                row.blue_pass_success,
                row.blue_collisions,
            )
        } else {
            (
                row.yellow_shots,
                row.yellow_shot_success,
                row.yellow_passes,
                row.yellow_pass_success,
                row.yellow_collisions,
            )
        };
        let (s, p) = (f64::from(s), f64::from(p));
        shots += s;
        passes += p;
        // curve.csv holds the success fraction; the count is that fraction of the attempts.
        scored += (ss.unwrap_or(0.0) * s).round();
        completed += (ps.unwrap_or(0.0) * p).round();
        collisions += f64::from(c);
    }
    let per100 = |num: f64, den: f64| (den > 0.0).then(|| 100.0 * num / den);
    [
        per100(scored, shots),
        per100(completed, passes),
        per100(collisions, shots + passes),
    ]
}

/// The names of Table 2's rows, in order.
pub const TABLE2_METRICS: [&str; 3] = ["shooting_success", "passing_success", "collisions"];

/// The paper's Table 2 (per 100 attempts): (Q, Q + ASPL) per metric.
pub const TABLE2_PAPER: [(f64, f64); 3] = [(63.0, 82.0), (26.0, 53.0), (33.0, 16.0)];

fn paper_figure(kind: TeamKind, metric: usize) -> Option<f64> {
    match kind {
        TeamKind::Q => Some(TABLE2_PAPER[metric].0),
        TeamKind::Aspl => Some(TABLE2_PAPER[metric].1),
        _ => None,
    }
}

/// Table 2 at 5 v 5 (empty when 5 is not among the team sizes).
pub fn table2(m: &Manifest, runs: &[RunData]) -> Vec<Table2Row> {
    let rs = runs_of(runs, TABLE2_TEAM_SIZE);
    if rs.is_empty() {
        return Vec::new();
    }
    let mut out = Vec::new();
    for (k, metric) in TABLE2_METRICS.iter().enumerate() {
        for alg in 0..2 {
            let xs: Vec<f64> = rs
                .iter()
                .filter_map(|r| table2_figures(r, alg)[k])
                .collect();
            out.push(Table2Row {
                metric,
                alg,
                paper: paper_figure(m.matchup[alg], k),
                measured: MeanCi::of(&xs),
            });
        }
    }
    out
}

fn totals(m: &Manifest, runs: &[RunData]) -> Vec<(usize, [MeanCi; 2])> {
    m.team_sizes
        .iter()
        .map(|&n| {
            let rs = runs_of(runs, n);
            let per = |alg: usize| {
                mean_ci(
                    &rs.iter()
                        .map(|r| r.goals(alg).iter().sum())
                        .collect::<Vec<f64>>(),
                )
            };
            (n, [per(0), per(1)])
        })
        .collect()
}

/// The verdict on a per-seed difference that the claim says is positive.
fn verdict_positive(diff: &MeanCi) -> Verdict {
    if diff.mean <= 0.0 {
        Verdict::NotReproduced
    } else if diff.low().is_some_and(|lo| lo > 0.0) {
        Verdict::Reproduced
    } else {
        Verdict::DirectionOnly
    }
}

/// `mean ± half-width` (or just the mean for one seed), with `digits` decimals.
pub fn pm(m: &MeanCi, digits: usize) -> String {
    match m.half_width {
        Some(h) => format!("{:.digits$} ± {:.digits$}", m.mean, h),
        None => format!("{:.digits$}", m.mean),
    }
}

/// The paper's claims against the runs (ASPL against pure Q only).
fn claims(m: &Manifest, runs: &[RunData]) -> Vec<Claim> {
    let (Some(ia), Some(iq)) = (
        m.matchup.iter().position(|&k| k == TeamKind::Aspl),
        m.matchup.iter().position(|&k| k == TeamKind::Q),
    ) else {
        return Vec::new();
    };
    let mut out = Vec::new();
    let total = |r: &RunData, alg: usize| r.goals(alg).iter().sum::<f64>();
    let rs1 = runs_of(runs, 1);
    if !rs1.is_empty() {
        // "Nearly equal": within 10 % of the larger total, in every seed's mean.
        let rel: Vec<f64> = rs1
            .iter()
            .map(|r| (total(r, ia) - total(r, iq)).abs() / total(r, ia).max(total(r, iq)).max(1.0))
            .collect();
        let rel = mean_ci(&rel);
        let a = mean_ci(&rs1.iter().map(|r| total(r, ia)).collect::<Vec<_>>());
        let q = mean_ci(&rs1.iter().map(|r| total(r, iq)).collect::<Vec<_>>());
        out.push(Claim {
            claim: "1 v 1: both algorithms score nearly equally".into(),
            paper: "figure 4: the curves nearly coincide".into(),
            measured: format!(
                "total goals ASPL {}, Q {}; gap {:.0} % of the larger (nearly equal: ≤ 10 %)",
                pm(&a, 0),
                pm(&q, 0),
                100.0 * rel.mean
            ),
            verdict: if rel.mean <= 0.10 {
                Verdict::Reproduced
            } else {
                Verdict::NotReproduced
            },
        });
        let games: Vec<u32> = rs1[0].curve.iter().map(|r| r.games).collect();
        let peak = |r: &RunData, alg: usize| {
            f64::from(games[argmax(&moving_average(&r.goals(alg), PEAK_HALF_WINDOW))])
        };
        let pa = mean_ci(&rs1.iter().map(|r| peak(r, ia)).collect::<Vec<_>>());
        let pq = mean_ci(&rs1.iter().map(|r| peak(r, iq)).collect::<Vec<_>>());
        let diff = mean_ci(
            &rs1.iter()
                .map(|r| peak(r, iq) - peak(r, ia))
                .collect::<Vec<_>>(),
        );
        out.push(Claim {
            claim: "1 v 1: ASPL reaches its maximum sooner".into(),
            paper: "about game 550 (ASPL) against 600 (Q)".into(),
            measured: format!(
                "game {} (ASPL) against {} (Q); Q − ASPL {}",
                pm(&pa, 0),
                pm(&pq, 0),
                pm(&diff, 0)
            ),
            verdict: verdict_positive(&diff),
        });
    }
    let rs11 = runs_of(runs, 11);
    if !rs11.is_empty() {
        let a = mean_ci(&rs11.iter().map(|r| total(r, ia)).collect::<Vec<_>>());
        let q = mean_ci(&rs11.iter().map(|r| total(r, iq)).collect::<Vec<_>>());
        let diff = mean_ci(
            &rs11
                .iter()
                .map(|r| total(r, ia) - total(r, iq))
                .collect::<Vec<_>>(),
        );
        out.push(Claim {
            claim: "11 v 11: ASPL scores clearly more".into(),
            paper: "figure 6: the ASPL curve lies well above".into(),
            measured: format!(
                "total goals ASPL {}, Q {}; ASPL − Q {}",
                pm(&a, 0),
                pm(&q, 0),
                pm(&diff, 0)
            ),
            verdict: verdict_positive(&diff),
        });
    }
    let rs5 = runs_of(runs, TABLE2_TEAM_SIZE);
    if !rs5.is_empty() {
        let names = ["shooting success", "passing success", "collisions"];
        for (k, name) in names.iter().enumerate() {
            // Shooting and passing: ASPL higher; collisions: ASPL lower.
            let sign = if k == 2 { -1.0 } else { 1.0 };
            let a: Vec<f64> = rs5
                .iter()
                .filter_map(|r| table2_figures(r, ia)[k])
                .collect();
            let q: Vec<f64> = rs5
                .iter()
                .filter_map(|r| table2_figures(r, iq)[k])
                .collect();
            let d: Vec<f64> = rs5
                .iter()
                .filter_map(|r| {
                    let f = (table2_figures(r, ia)[k], table2_figures(r, iq)[k]);
                    f.0.zip(f.1).map(|(x, y)| sign * (x - y))
                })
                .collect();
            let (pq, pa) = TABLE2_PAPER[k];
            let (Some(ma), Some(mq), Some(md)) = (MeanCi::of(&a), MeanCi::of(&q), MeanCi::of(&d))
            else {
                out.push(Claim {
                    claim: format!(
                        "5 v 5: {name}, ASPL {}",
                        if k == 2 { "lower" } else { "higher" }
                    ),
                    paper: format!("Q {pq:.0}, ASPL {pa:.0} per 100"),
                    measured: "no attempts in some runs".into(),
                    verdict: Verdict::NotReproduced,
                });
                continue;
            };
            out.push(Claim {
                claim: format!(
                    "5 v 5: {name}, ASPL {}",
                    if k == 2 { "lower" } else { "higher" }
                ),
                paper: format!("Q {pq:.0}, ASPL {pa:.0} per 100"),
                measured: format!("Q {}, ASPL {} per 100", pm(&mq, 1), pm(&ma, 1)),
                verdict: verdict_positive(&md),
            });
        }
    }
    out
}

/// Computes the report of the finished experiment in `dir`, without writing anything.
pub fn compute(dir: &Path) -> Result<Report, ExperimentError> {
    let m = Manifest::load(dir)?;
    let runs = load_runs(dir, &m)?;
    let curves = curve_points(&m, &runs);
    let peaks = peaks(&m, &runs, &curves);
    Ok(Report {
        table2: table2(&m, &runs),
        claims: claims(&m, &runs),
        totals: totals(&m, &runs),
        curves,
        peaks,
        manifest: m,
    })
}

fn cell(x: Option<f64>) -> String {
    x.map(|v| format!("{v:.3}")).unwrap_or_default()
}

fn csv_bytes(header: Vec<String>, rows: Vec<Vec<String>>) -> Vec<u8> {
    let mut w = csv::Writer::from_writer(Vec::new());
    // Writing to memory cannot fail.
    w.write_record(&header).expect("in-memory csv");
    for r in rows {
        w.write_record(&r).expect("in-memory csv");
    }
    w.into_inner().expect("in-memory csv")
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

/// `table2.csv`.
pub fn table2_csv(r: &Report) -> Vec<u8> {
    let header = [
        "metric",
        "algorithm",
        "paper",
        "seeds",
        "mean",
        "ci_low",
        "ci_high",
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
            ]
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

/// The plot of team size `n`'s curves.
pub fn curves_plot(r: &Report, n: usize) -> Result<plot::Rendered, ExperimentError> {
    let m = &r.manifest;
    let series: Vec<Band> = (0..2)
        .map(|alg| Band {
            name: algorithm_name(m.matchup[alg]).into(),
            color: color_index(m.matchup[alg], alg),
            points: r
                .curves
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
    plot::bands(
        &format!(
            "{n} v {n}: goals per {}-game block (mean of {seeds} seed{}{})",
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

/// The Table 2 plot: paper and measured figures side by side.
pub fn table2_plot(r: &Report) -> Result<plot::Rendered, ExperimentError> {
    let m = &r.manifest;
    let labels = ["shooting success", "passing success", "collisions"];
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
        &format!("{TABLE2_TEAM_SIZE} v {TABLE2_TEAM_SIZE}: Table 2, per 100 attempts"),
        "per 100 attempts",
        &groups,
    )
}

/// The name of a kind in plots and tables.
pub fn algorithm_name(k: TeamKind) -> &'static str {
    match k {
        TeamKind::Aspl => "Q + ASPL",
        TeamKind::Q => "pure Q",
        TeamKind::Scripted => "scripted",
        TeamKind::Random => "random",
        TeamKind::Human => "human",
    }
}

/// ASPL blue and Q red whatever the match-up's order; other kinds by position.
fn color_index(k: TeamKind, alg: usize) -> usize {
    match k {
        TeamKind::Aspl => 0,
        TeamKind::Q => 1,
        _ => 2 + alg,
    }
}

/// The plot files of team size `n` (without extension), relative to the experiment folder.
pub fn curves_plot_stem(n: usize) -> String {
    format!("plots/goals-size-{n:02}")
}

/// The Table 2 plot file (without extension), relative to the experiment folder.
pub const TABLE2_PLOT_STEM: &str = "plots/table2";

/// Computes the report of the finished experiment in `dir` and writes its files there.
pub fn write_report(dir: &Path) -> Result<Report, ExperimentError> {
    let r = compute(dir)?;
    let timing = Timing::load(dir)?;
    let plots = dir.join("plots");
    fs::create_dir_all(&plots).map_err(io_err("cannot create", &plots))?;
    write_atomic(&dir.join("curves.csv"), &curves_csv(&r))?;
    write_atomic(&dir.join("games_to_max.csv"), &peaks_csv(&r))?;
    let mut rendered = Vec::new();
    for &n in &r.manifest.team_sizes {
        rendered.push((curves_plot_stem(n), curves_plot(&r, n)?));
    }
    if !r.table2.is_empty() {
        write_atomic(&dir.join("table2.csv"), &table2_csv(&r))?;
        rendered.push((TABLE2_PLOT_STEM.to_string(), table2_plot(&r)?));
    }
    for (stem, p) in rendered {
        write_atomic(&dir.join(format!("{stem}.png")), &p.png)?;
        write_atomic(&dir.join(format!("{stem}.svg")), p.svg.as_bytes())?;
    }
    let runs = load_runs(dir, &r.manifest)?;
    write_atomic(
        &dir.join("report.md"),
        markdown(&r, &runs, &timing).as_bytes(),
    )?;
    Ok(r)
}

/// Per team size: the runs' summed seconds (each run is single-threaded) and, when one
/// session played all of them, the span from the first start to the last end.
pub fn size_timings(
    m: &Manifest,
    runs: &[RunData],
    timing: &Timing,
) -> Vec<(usize, f64, Option<f64>)> {
    m.team_sizes
        .iter()
        .map(|&n| {
            let rs = runs_of(runs, n);
            let cpu: f64 = rs.iter().map(|r| r.summary.wall_seconds).sum();
            let span = timing.sessions.iter().find_map(|s| {
                let t: Vec<_> = s.runs.iter().filter(|t| t.team_size == n).collect();
                (t.len() == rs.len()).then(|| {
                    let a = t.iter().map(|t| t.start_s).fold(f64::INFINITY, f64::min);
                    let b = t.iter().map(|t| t.end_s).fold(0.0, f64::max);
                    b - a
                })
            });
            (n, cpu, span)
        })
        .collect()
}

fn markdown(r: &Report, runs: &[RunData], timing: &Timing) -> String {
    let m = &r.manifest;
    let name = |alg: usize| algorithm_name(m.matchup[alg]);
    let mut s = String::new();
    let _ = writeln!(s, "# Experiment report\n");
    let _ = writeln!(
        s,
        "{} against {}, team sizes {}, {} seed{} each (base seed {}; sides swapped on odd seeds), \
         {} games of {} decision cycles per run, goals summed every {} games. \
         Means over seeds; ± is the 95 % confidence interval (Student's t, n − 1 degrees of \
         freedom), undefined with one seed.\n",
        name(0),
        name(1),
        m.team_sizes
            .iter()
            .map(|n| n.to_string())
            .collect::<Vec<_>>()
            .join(", "),
        m.seeds,
        if m.seeds == 1 { "" } else { "s" },
        m.base_seed,
        m.games,
        m.cycles,
        m.block
    );
    if !r.claims.is_empty() {
        let _ = writeln!(s, "## The paper's claims\n");
        let _ = writeln!(
            s,
            "| claim | paper | measured | verdict |\n| --- | --- | --- | --- |"
        );
        for c in &r.claims {
            let _ = writeln!(
                s,
                "| {} | {} | {} | **{}** |",
                c.claim,
                c.paper,
                c.measured,
                c.verdict.label()
            );
        }
        let _ = writeln!(
            s,
            "\n*Reproduced*: in the claimed direction with the 95 % interval of the per-seed \
             difference excluding zero; *direction only*: right on average but not \
             significant (always so with one seed).{}\n",
            if m.team_sizes.contains(&3) {
                " Team size 3 (the paper's figure 5) comes with no numeric claim; its curves \
                 are below."
            } else {
                ""
            }
        );
    }
    let _ = writeln!(s, "## Goals per block\n");
    let _ = writeln!(
        s,
        "| team size | total goals {} | total goals {} | peak game {} | peak game {} |\n| --- | --- | --- | --- | --- |",
        name(0),
        name(1),
        name(0),
        name(1)
    );
    for (n, t) in &r.totals {
        let p = |alg: usize| {
            r.peaks
                .iter()
                .find(|p| p.team_size == *n && p.alg == alg)
                .map(|p| pm(&p.game, 0))
                .unwrap_or_default()
        };
        let _ = writeln!(
            s,
            "| {n} v {n} | {} | {} | {} | {} |",
            pm(&t[0], 0),
            pm(&t[1], 0),
            p(0),
            p(1)
        );
    }
    let _ = writeln!(
        s,
        "\nThe peak game is where a run's curve, averaged over {} neighbouring blocks, is \
         highest (the end of that block), averaged over seeds (`games_to_max.csv`, which \
         also gives the peak of the mean curve). `curves.csv` holds every block.\n",
        2 * PEAK_HALF_WINDOW + 1
    );
    for &n in &m.team_sizes {
        let stem = curves_plot_stem(n);
        let _ = writeln!(s, "![{n} v {n}]({stem}.png)\n");
    }
    if !r.table2.is_empty() {
        let blocks = runs.first().map_or(0, |r| r.curve.len());
        let _ = writeln!(s, "## Table 2 ({TABLE2_TEAM_SIZE} v {TABLE2_TEAM_SIZE})\n");
        let _ = writeln!(
            s,
            "Over the last {} of {} blocks (the trained teams), per 100 attempts: shots that \
             scored per 100 shots (level-1 kicks), passes whose next toucher was a teammate \
             per 100 passes, own-team robot-robot collisions per 100 kicks (shots + passes; \
             the paper does not say what it counted collisions against).\n",
            table2_blocks(blocks),
            blocks
        );
        let _ = writeln!(
            s,
            "| metric | algorithm | paper | measured |\n| --- | --- | --- | --- |"
        );
        for t in &r.table2 {
            let _ = writeln!(
                s,
                "| {} | {} | {} | {} |",
                t.metric.replace('_', " "),
                name(t.alg),
                t.paper
                    .map(|p| format!("{p:.0}"))
                    .unwrap_or_else(|| "–".into()),
                t.measured
                    .as_ref()
                    .map(|x| pm(x, 1))
                    .unwrap_or_else(|| "no attempts".into())
            );
        }
        let _ = writeln!(s, "\n![Table 2]({TABLE2_PLOT_STEM}.png)\n");
    }
    let _ = writeln!(s, "## Time\n");
    let _ = writeln!(
        s,
        "| team size | runs | run seconds (sum) | wall span | cycles per second |\n| --- | --- | --- | --- | --- |"
    );
    for (n, cpu, span) in size_timings(m, runs, timing) {
        let rs = runs_of(runs, n);
        let cycles: u64 = rs.iter().map(|r| r.summary.cycles).sum();
        let _ = writeln!(
            s,
            "| {n} v {n} | {} | {cpu:.0} | {} | {:.0} |",
            rs.len(),
            span.map(|x| format!("{x:.0} s"))
                .unwrap_or_else(|| "–".into()),
            cycles as f64 / cpu.max(1e-9)
        );
    }
    for (i, sess) in timing.sessions.iter().enumerate() {
        let _ = writeln!(
            s,
            "\nSession {}: {} runs on {} worker thread{}{}, {:.0} s wall clock.",
            i + 1,
            sess.runs.len(),
            sess.jobs,
            if sess.jobs == 1 { "" } else { "s" },
            sess.shard
                .as_ref()
                .map(|k| format!(" (shard {k})"))
                .unwrap_or_default(),
            sess.wall_seconds
        );
    }
    let _ = writeln!(
        s,
        "\nA run's seconds are its own wall-clock time on one thread; runs in parallel share \
         the machine, so the wall span of a team size overlaps the others'."
    );
    s
}
