//! The report of a finished experiment: what its runs measured, set beside the paper's
//! claims and the project's learning targets.
//!
//! It writes, into the experiment folder:
//!
//! - `curves.csv`, `games_to_max.csv` and `plots/goals-size-NN`: the base arm's training
//!   curves, the goals per block of the head-to-head match-up ([`curves`]); variant arms get
//!   `plots/goals-ARM-size-NN`;
//! - `learning_gain.csv`, `gain.csv` and `plots/gain-size-NN` (`plots/gain-ARM-size-NN` for
//!   variant arms), when the runs have frozen checkpoint evaluation: each learning team's
//!   goal difference per game against the reference opponents at every checkpoint, and its
//!   gain from game 0 to the end ([`gain`]);
//! - `table2.csv` and `plots/table2` at 5 v 5: the paper's Table 2 measured on the frozen
//!   teams against the common opponent, or from the training games when the experiment has
//!   no checkpoint evaluation ([`mod@table2`]);
//! - `arms.csv`, when the experiment has variant arms: each arm against the base
//!   ([`mod@arms`]);
//! - `seeds.csv`: every run's own figures, of which the rest are means, and in `report.md`
//!   per arm the seeds' values and the paired differences from the base ([`per_seed`]);
//! - `report.md`: all of it in prose, tables and plots, with a verdict on each claim
//!   ([`mod@claims`], [`mod@markdown`]).
//!
//! Every number comes from the run folders (`curve.csv`, `eval.csv`, `summary.json`), so two
//! experiments with the same manifest give the same CSV files whatever the jobs or shards;
//! only `report.md`'s timing section differs. Means and intervals are over seeds (one value
//! per run); a comparison of the two algorithms uses the per-seed difference, since both
//! play in the same run, and a comparison of two arms the difference between the runs of
//! one seed index (same seed, same sides).
//!
//! The functions that compute one part of the report take the runs as [`compute_from`]
//! checks them: every run of the manifest once, with its curve and its evaluation rows.

pub mod arms;
pub mod claims;
pub mod curves;
pub mod gain;
pub mod markdown;
pub mod per_seed;
pub mod table2;

use std::fs;
use std::path::Path;

use super::plot;
use super::stats::MeanCi;
use super::{
    ExperimentError, Manifest, RUNS_DIR, RunSpec, RunState, Summary, Timing, file_err, io_err,
    run_dir, run_state,
};
use crate::files::write_atomic;
use crate::logic::config::TeamKind;
use crate::run::{CurveRow, EvalRow};

pub use arms::{ArmRow, ArmVerdict, arms, arms_csv};
pub use claims::claims;
pub use curves::{
    CurvePoint, PEAK_HALF_WINDOW, Peak, TRAINING_WINDOW_GAMES, TrainingWindow, curve_points,
    curve_points_of, curves_csv, curves_plot, curves_plot_stem, moving_average, peaks, peaks_csv,
    training_window,
};
pub use gain::{
    Gain, GainPoint, LATE_CHECKPOINTS, gain_csv, gain_plot, gain_plot_stem, gains, learning_gain,
    learning_gain_csv, run_late_gain,
};
pub use markdown::{markdown, size_timings};
pub use per_seed::{SeedFigure, SeedRow, seed_figures, seed_rows, seeds_csv, table_figures};
pub use table2::{
    TABLE2_METRICS, TABLE2_PAPER, TABLE2_PLOT_STEM, TABLE2_TEAM_SIZE, Table2Row, Table2Source,
    table2, table2_blocks, table2_csv, table2_eval_figures, table2_figures, table2_plot,
    table2_source,
};

/// A finished run, read back.
#[derive(Clone, Debug)]
pub struct RunData {
    /// Which run.
    pub spec: RunSpec,
    /// Its `summary.json`.
    pub summary: Summary,
    /// Its `curve.csv`.
    pub curve: Vec<CurveRow>,
    /// Its `eval.csv` (empty when the run had no checkpoint evaluation).
    pub eval: Vec<EvalRow>,
}

impl RunData {
    /// The goals of match-up algorithm `alg` per block.
    pub fn goals(&self, alg: usize) -> Vec<f64> {
        let team = self.spec.team_of(alg);
        self.curve
            .iter()
            .map(|r| f64::from(r.team(team).goals))
            .collect()
    }

    /// The `eval.csv` row of match-up algorithm `alg` against `opponent` at the checkpoint
    /// after `games_trained` training games.
    pub fn eval_row(&self, alg: usize, opponent: TeamKind, games_trained: u32) -> Option<&EvalRow> {
        let team = self.spec.team_of(alg);
        self.eval
            .iter()
            .find(|e| e.team == team && e.opponent == opponent && e.games_trained == games_trained)
    }

    /// Every checkpoint row of algorithm `alg` against `opponent`.
    pub fn eval_rows(&self, alg: usize, opponent: TeamKind) -> impl Iterator<Item = &EvalRow> {
        let team = self.spec.team_of(alg);
        self.eval
            .iter()
            .filter(move |e| e.team == team && e.opponent == opponent)
    }

    /// The frozen goal difference per game of algorithm `alg` against `opponent` after
    /// `games_trained` games.
    pub fn frozen_diff(&self, alg: usize, opponent: TeamKind, games_trained: u32) -> Option<f64> {
        self.eval_row(alg, opponent, games_trained)
            .map(|e| e.goal_diff_per_game)
    }
}

/// The match-up algorithms that have frozen checkpoint evaluation rows: the learning ones,
/// when the experiment evaluates checkpoints.
pub fn eval_algorithms(m: &Manifest) -> Vec<usize> {
    if m.eval.checkpoints(m.games).is_empty() {
        return Vec::new();
    }
    (0..2).filter(|&alg| m.matchup[alg].learns()).collect()
}

/// The common reference opponent of the comparisons at one opponent (Table 2, the arms):
/// `scripted` when it is among the evaluation's opponents, else the first of them; `None`
/// without checkpoint evaluation.
pub fn reference_opponent(m: &Manifest) -> Option<TeamKind> {
    if m.eval.checkpoints(m.games).is_empty() {
        return None;
    }
    m.eval
        .opponents
        .iter()
        .copied()
        .find(|&k| k == TeamKind::Scripted)
        .or_else(|| m.eval.opponents.first().copied())
}

/// Checks that `rows` (from `path`) hold exactly one row per learning algorithm,
/// checkpoint and opponent, of the algorithm's side and kind.
fn check_eval(
    m: &Manifest,
    spec: RunSpec,
    rows: &[EvalRow],
    path: &Path,
) -> Result<(), ExperimentError> {
    for alg in eval_algorithms(m) {
        let team = spec.team_of(alg);
        let kind = m.matchup[alg];
        for at in m.eval.checkpoints(m.games) {
            for &opp in &m.eval.opponents {
                let found: Vec<&EvalRow> = rows
                    .iter()
                    .filter(|e| e.team == team && e.opponent == opp && e.games_trained == at)
                    .collect();
                if found.len() != 1 {
                    return Err(file_err(
                        path,
                        format!(
                            "has {} rows for {} against {opp} after {at} games, expected 1",
                            found.len(),
                            team.name()
                        ),
                    ));
                }
                if found[0].kind != kind {
                    return Err(file_err(
                        path,
                        format!(
                            "{} plays `{}` in its row against {opp} after {at} games, expected `{kind}`",
                            team.name(),
                            found[0].kind
                        ),
                    ));
                }
            }
        }
    }
    Ok(())
}

/// Reads every run of the experiment in `dir`, sorted by arm, team size and seed index;
/// any run not finished is an error naming it, and a `curve.csv` or `eval.csv` that does
/// not fit the manifest an error naming the file.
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
        let eval: Vec<EvalRow> = if eval_algorithms(m).is_empty() {
            Vec::new()
        } else {
            let mut reader =
                csv::Reader::from_path(&eval_path).map_err(|e| file_err(&eval_path, e))?;
            reader
                .deserialize()
                .collect::<Result<_, _>>()
                .map_err(|e| file_err(&eval_path, format!("not a valid eval.csv: {e}")))?
        };
        check_eval(m, spec, &eval, &eval_path)?;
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

/// Whether a claim holds in the runs.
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
    /// The words in `report.md`.
    pub fn label(self) -> &'static str {
        match self {
            Verdict::Reproduced => "reproduced",
            Verdict::DirectionOnly => "direction only (not significant)",
            Verdict::NotReproduced => "not reproduced",
        }
    }

    /// The word in the CSV files: `reproduced`, `direction_only` or `not_reproduced`.
    pub fn code(self) -> &'static str {
        match self {
            Verdict::Reproduced => "reproduced",
            Verdict::DirectionOnly => "direction_only",
            Verdict::NotReproduced => "not_reproduced",
        }
    }
}

/// The verdict on a per-seed quantity that a claim says is positive: reproduced when its
/// 95 % interval lies above 0, direction only when just its mean does.
pub fn verdict_positive(x: &MeanCi) -> Verdict {
    if x.mean <= 0.0 {
        Verdict::NotReproduced
    } else if x.low().is_some_and(|lo| lo > 0.0) {
        Verdict::Reproduced
    } else {
        Verdict::DirectionOnly
    }
}

/// Where a claim comes from.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ClaimKind {
    /// A claim of the paper (its figures 4 to 6 and Table 2).
    Paper,
    /// One of the project's learning targets (SPEC section 7: learning shown by frozen
    /// checkpoint evaluation).
    Target,
    /// A measurement reported beside the targets, with no expectation either way (pure Q's
    /// own learning gain).
    Measurement,
}

/// A claim and what the runs say.
#[derive(Clone, Debug, PartialEq)]
pub struct Claim {
    /// Whose claim it is.
    pub kind: ClaimKind,
    /// What is claimed.
    pub claim: String,
    /// The paper's figure (or what the target asks for).
    pub paper: String,
    /// What was measured.
    pub measured: String,
    /// The verdict.
    pub verdict: Verdict,
}

impl Claim {
    /// The verdict in words: the paper's claims are reproduced or not, the project's
    /// targets met or not, a measurement positive or not.
    pub fn verdict_label(&self) -> &'static str {
        match (self.kind, self.verdict) {
            (ClaimKind::Paper, v) => v.label(),
            (ClaimKind::Target, Verdict::Reproduced) => "met",
            (ClaimKind::Target, Verdict::DirectionOnly) => "direction only (not significant)",
            (ClaimKind::Target, Verdict::NotReproduced) => "not met",
            (ClaimKind::Measurement, Verdict::Reproduced) => "positive",
            (ClaimKind::Measurement, Verdict::DirectionOnly) => {
                "positive on average (not significant)"
            }
            (ClaimKind::Measurement, Verdict::NotReproduced) => "not positive",
        }
    }
}

/// Everything the report computed.
#[derive(Clone, Debug)]
pub struct Report {
    /// The experiment.
    pub manifest: Manifest,
    /// `curves.csv` (the base arm).
    pub curves: Vec<CurvePoint>,
    /// `games_to_max.csv` (the base arm).
    pub peaks: Vec<Peak>,
    /// Per team size and algorithm, the total goals of a base-arm run over seeds.
    pub totals: Vec<(usize, [MeanCi; 2])>,
    /// What Table 2 was measured on.
    pub table2_source: Table2Source,
    /// `table2.csv` (empty without team size 5).
    pub table2: Vec<Table2Row>,
    /// `learning_gain.csv`: every arm's frozen goal difference per checkpoint (empty without
    /// checkpoint evaluation).
    pub learning_gain: Vec<GainPoint>,
    /// `gain.csv`: every arm's learning gain (empty without checkpoint evaluation).
    pub gains: Vec<Gain>,
    /// `arms.csv`: each arm beside the base (empty without variant arms).
    pub arms: Vec<ArmRow>,
    /// `seeds.csv`: every run's figures, by arm, team size and seed index.
    pub seeds: Vec<SeedRow>,
    /// The paper's claims (when the match-up is ASPL against pure Q) and the project's
    /// learning targets, on the base arm.
    pub claims: Vec<Claim>,
}

/// Mean and interval of a sample the report knows is not empty (every (arm, team size)
/// has its seeds: [`compute_from`] checks it).
fn mean_ci(xs: &[f64]) -> MeanCi {
    MeanCi::of(xs).expect("an experiment has at least one seed")
}

/// The runs of `arm` at team size `n`, by seed index.
fn runs_of(runs: &[RunData], arm: usize, n: usize) -> Vec<&RunData> {
    runs.iter()
        .filter(|r| r.spec.arm == arm && r.spec.team_size == n)
        .collect()
}

/// `mean ± half-width` (or just the mean for one seed), with `digits` decimals.
pub fn pm(m: &MeanCi, digits: usize) -> String {
    match m.half_width {
        Some(h) => format!("{:.digits$} ± {:.digits$}", m.mean, h),
        None => format!("{:.digits$}", m.mean),
    }
}

/// [`pm`] of an optional figure, `–` without one.
fn pm_or_dash(m: Option<&MeanCi>, digits: usize) -> String {
    m.map_or_else(|| "–".into(), |m| pm(m, digits))
}

/// A CSV cell: three decimals, empty for `None`; a value that rounds to zero is `0.000`,
/// never `-0.000`.
fn cell(x: Option<f64>) -> String {
    x.map(|v| {
        let s = format!("{v:.3}");
        if s == "-0.000" { "0.000".into() } else { s }
    })
    .unwrap_or_default()
}

/// The three cells `mean, ci_low, ci_high` of a figure (empty without one).
fn ci_cells(m: Option<&MeanCi>) -> [String; 3] {
    [
        cell(m.map(|m| m.mean)),
        cell(m.and_then(MeanCi::low)),
        cell(m.and_then(MeanCi::high)),
    ]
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

/// The name of a kind in plots and tables.
pub fn algorithm_name(k: TeamKind) -> &'static str {
    match k {
        TeamKind::Aspl => "Q + ASPL",
        TeamKind::Q => "pure Q",
        TeamKind::Scripted => "scripted",
        TeamKind::Random => "random",
        TeamKind::Human => "human",
        TeamKind::External => "external",
    }
}

/// The name of a reference opponent in plots and tables (an `aspl` opponent is untrained).
pub fn opponent_name(k: TeamKind) -> &'static str {
    match k {
        TeamKind::Aspl => "untrained Q + ASPL",
        TeamKind::Q => "untrained pure Q",
        k => algorithm_name(k),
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

/// The name of arm `arm` (`base` or the variant's).
fn arm_name(m: &Manifest, arm: usize) -> &str {
    m.arm_names().get(arm).copied().unwrap_or("?")
}

/// Computes the report of the finished experiment in `dir`, without writing anything.
pub fn compute(dir: &Path) -> Result<Report, ExperimentError> {
    let m = Manifest::load(dir)?;
    let runs = load_runs(dir, &m)?;
    compute_from(m, &runs)
}

/// Computes the report of experiment `m` from its runs (as [`load_runs`] reads them). Every
/// run of the manifest must be there exactly once, else the error names the first that is
/// not.
pub fn compute_from(m: Manifest, runs: &[RunData]) -> Result<Report, ExperimentError> {
    let blocks = m.games.div_ceil(m.block) as usize;
    for spec in m.runs() {
        let name = spec.name_in(&m);
        let found: Vec<&RunData> = runs.iter().filter(|r| r.spec == spec).collect();
        let [r] = found.as_slice() else {
            return Err(ExperimentError::Invalid(format!(
                "the report needs run {name} once, and has it {} times",
                found.len()
            )));
        };
        if r.curve.len() != blocks {
            return Err(ExperimentError::Invalid(format!(
                "run {name} has {} blocks in its curve, expected {blocks}",
                r.curve.len()
            )));
        }
        let eval = Path::new(RUNS_DIR).join(&name).join("eval.csv");
        check_eval(&m, spec, &r.eval, &eval)?;
    }
    let curves = curve_points(&m, runs);
    let peaks = peaks(&m, runs, &curves);
    let (table2_source, table2) = table2(&m, runs);
    let learning_gain = learning_gain(&m, runs);
    let gains = gains(&m, runs);
    let arms = if m.variants.is_empty() {
        Vec::new()
    } else {
        arms(&m, runs)
    };
    Ok(Report {
        seeds: seed_rows(&m, runs),
        claims: claims(&m, runs, &table2_source),
        totals: curves::totals(&m, runs),
        table2_source,
        table2,
        learning_gain,
        gains,
        arms,
        curves,
        peaks,
        manifest: m,
    })
}

/// Computes the report of the finished experiment in `dir` and writes its files there.
pub fn write_report(dir: &Path) -> Result<Report, ExperimentError> {
    let m = Manifest::load(dir)?;
    let runs = load_runs(dir, &m)?;
    let r = compute_from(m, &runs)?;
    let m = &r.manifest;
    let timing = Timing::load(dir)?;
    let plots = dir.join("plots");
    fs::create_dir_all(&plots).map_err(io_err("cannot create", &plots))?;
    write_atomic(&dir.join("curves.csv"), &curves_csv(&r))?;
    write_atomic(&dir.join("games_to_max.csv"), &peaks_csv(&r))?;
    let mut rendered = Vec::new();
    for &n in &m.team_sizes {
        rendered.push((curves_plot_stem(n), curves_plot(&r, n)?));
    }
    for arm in 1..=m.variants.len() {
        let points = curve_points_of(m, &runs, arm);
        for &n in &m.team_sizes {
            rendered.push((
                curves::arm_curves_plot_stem(m, arm, n),
                curves::curves_plot_of(m, &points, arm, n)?,
            ));
        }
    }
    if !r.learning_gain.is_empty() {
        write_atomic(&dir.join("learning_gain.csv"), &learning_gain_csv(&r))?;
        write_atomic(&dir.join("gain.csv"), &gain_csv(&r))?;
        for arm in 0..=m.variants.len() {
            for &n in &m.team_sizes {
                rendered.push((gain_plot_stem(m, arm, n), gain_plot(&r, arm, n)?));
            }
        }
    }
    if !r.table2.is_empty() {
        write_atomic(&dir.join("table2.csv"), &table2_csv(&r))?;
        rendered.push((TABLE2_PLOT_STEM.to_string(), table2_plot(&r)?));
    }
    if !r.arms.is_empty() {
        write_atomic(&dir.join("arms.csv"), &arms_csv(&r))?;
    }
    write_atomic(&dir.join("seeds.csv"), &seeds_csv(&r))?;
    for (stem, p) in rendered {
        write_atomic(&dir.join(format!("{stem}.png")), &p.png)?;
        write_atomic(&dir.join(format!("{stem}.svg")), p.svg.as_bytes())?;
    }
    write_atomic(
        &dir.join("report.md"),
        markdown::markdown(&r, &runs, &timing).as_bytes(),
    )?;
    Ok(r)
}

#[cfg(test)]
mod tests;
