//! Every run's own figures: `seeds.csv` and `report.md`'s "Per seed" section.
//!
//! The rest of the report gives means and intervals over seeds; this is what they are the
//! means of, one row per run: each evaluated algorithm's frozen goal difference per game at
//! game 0 and after training and its gain against every reference opponent, the focus
//! algorithm's lead over the other at the end, and both algorithms' training goals over the
//! first and the last window of games. A seed that collapses, or an arm that wins in two
//! seeds and loses in the third, shows here and not in a mean. For a variant arm the section
//! also gives the paired difference arm − base of every figure over the seed indices both
//! have (the runs of one seed index play the same seed on the same sides in every arm).

use std::fmt::Write as _;

use super::arms::{ArmVerdict, focus_algorithm};
use super::curves::window_goals;
use super::gain::run_gain;
use super::{
    Manifest, MeanCi, Report, RunData, RunSpec, TrainingWindow, algorithm_name, arm_name, cell,
    csv_bytes, eval_algorithms, opponent_name, reference_opponent, runs_of, training_window,
};
use crate::experiment::run_seed;
use crate::logic::config::TeamKind;

/// One figure a run gives.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum SeedFigure {
    /// Match-up algorithm `alg`'s frozen goal difference per game against `opponent` at
    /// game 0 (its untrained tables).
    Start { alg: usize, opponent: TeamKind },
    /// The same after all the run's games.
    Final { alg: usize, opponent: TeamKind },
    /// `Final − Start`: the run's learning gain.
    Gain { alg: usize, opponent: TeamKind },
    /// The focus algorithm's `Final` minus the other algorithm's, against `opponent`.
    Lead { opponent: TeamKind },
    /// Algorithm `alg`'s training goals over the first window of games.
    TrainFirst { alg: usize },
    /// Its training goals over the last window (scaled to as many games).
    TrainLast { alg: usize },
    /// `TrainLast − TrainFirst`.
    TrainChange { alg: usize },
}

impl SeedFigure {
    /// The figure in run `r`; `None` when the run has no row it needs.
    pub fn value(self, m: &Manifest, r: &RunData, window: TrainingWindow) -> Option<f64> {
        let frozen = |alg: usize, opponent: TeamKind, at: u32| r.frozen_diff(alg, opponent, at);
        match self {
            SeedFigure::Start { alg, opponent } => frozen(alg, opponent, 0),
            SeedFigure::Final { alg, opponent } => frozen(alg, opponent, m.games),
            SeedFigure::Gain { alg, opponent } => run_gain(m, r, alg, opponent),
            SeedFigure::Lead { opponent } => {
                let f = focus_algorithm(m);
                Some(frozen(f, opponent, m.games)? - frozen(1 - f, opponent, m.games)?)
            }
            SeedFigure::TrainFirst { alg } => Some(window_goals(r, alg, window).0),
            SeedFigure::TrainLast { alg } => Some(window_goals(r, alg, window).1),
            SeedFigure::TrainChange { alg } => {
                let (first, last) = window_goals(r, alg, window);
                Some(last - first)
            }
        }
    }

    /// Its column in `seeds.csv`: `aspl_start_vs_scripted`, `aspl_final_vs_aspl`,
    /// `q_gain_vs_scripted`, `aspl_minus_q_final_vs_scripted`, `aspl_train_first_goals`,
    /// `aspl_train_last_goals`, `aspl_train_last_minus_first_goals`.
    pub fn column(self, m: &Manifest) -> String {
        let k = |alg: usize| m.matchup[alg];
        match self {
            SeedFigure::Start { alg, opponent } => format!("{}_start_vs_{opponent}", k(alg)),
            SeedFigure::Final { alg, opponent } => format!("{}_final_vs_{opponent}", k(alg)),
            SeedFigure::Gain { alg, opponent } => format!("{}_gain_vs_{opponent}", k(alg)),
            SeedFigure::Lead { opponent } => {
                let f = focus_algorithm(m);
                format!("{}_minus_{}_final_vs_{opponent}", k(f), k(1 - f))
            }
            SeedFigure::TrainFirst { alg } => format!("{}_train_first_goals", k(alg)),
            SeedFigure::TrainLast { alg } => format!("{}_train_last_goals", k(alg)),
            SeedFigure::TrainChange { alg } => {
                format!("{}_train_last_minus_first_goals", k(alg))
            }
        }
    }

    /// Its column head in `report.md`.
    pub fn label(self, m: &Manifest, window: TrainingWindow) -> String {
        let name = |alg: usize| algorithm_name(m.matchup[alg]);
        match self {
            SeedFigure::Start { alg, opponent } => {
                format!("{} at game 0 vs {}", name(alg), opponent_name(opponent))
            }
            SeedFigure::Final { alg, opponent } => {
                format!("{} final vs {}", name(alg), opponent_name(opponent))
            }
            SeedFigure::Gain { alg, opponent } => {
                format!("{} gain vs {}", name(alg), opponent_name(opponent))
            }
            SeedFigure::Lead { opponent } => {
                let f = focus_algorithm(m);
                format!(
                    "{} − {}, final vs {}",
                    name(f),
                    name(1 - f),
                    opponent_name(opponent)
                )
            }
            SeedFigure::TrainFirst { alg } => {
                format!("{} training goals, first {} games", name(alg), window.games)
            }
            SeedFigure::TrainLast { alg } => {
                format!("{} training goals, last {} games", name(alg), window.games)
            }
            SeedFigure::TrainChange { alg } => format!(
                "{} training goals, last − first {} games",
                name(alg),
                window.games
            ),
        }
    }

    /// Decimals in `report.md`: two for goal differences per game, one for training goals.
    fn digits(self) -> usize {
        match self {
            SeedFigure::TrainFirst { .. }
            | SeedFigure::TrainLast { .. }
            | SeedFigure::TrainChange { .. } => 1,
            _ => 2,
        }
    }
}

/// Every figure of `seeds.csv`, in its column order: for each evaluated algorithm and
/// reference opponent, start, final and gain; the focus algorithm's lead at the end against
/// each opponent (when both algorithms are evaluated); then for each algorithm its training
/// goals, first, last and last − first.
pub fn seed_figures(m: &Manifest) -> Vec<SeedFigure> {
    let evaluated = eval_algorithms(m);
    let mut out = Vec::new();
    for &alg in &evaluated {
        for &opponent in &m.eval.opponents {
            out.push(SeedFigure::Start { alg, opponent });
            out.push(SeedFigure::Final { alg, opponent });
            out.push(SeedFigure::Gain { alg, opponent });
        }
    }
    if evaluated.len() == 2 {
        for &opponent in &m.eval.opponents {
            out.push(SeedFigure::Lead { opponent });
        }
    }
    for alg in 0..2 {
        out.push(SeedFigure::TrainFirst { alg });
        out.push(SeedFigure::TrainLast { alg });
        out.push(SeedFigure::TrainChange { alg });
    }
    out
}

/// The figures of `report.md`'s "Per seed" tables, the ones an ablation is read by: the
/// focus algorithm's start, gain and final against the reference opponent and its gain
/// against every other opponent; the other algorithm's gain and final against the reference
/// opponent; the lead at the end; the focus algorithm's training goals, last − first.
pub fn table_figures(m: &Manifest) -> Vec<SeedFigure> {
    let f = focus_algorithm(m);
    let evaluated = eval_algorithms(m);
    let mut out = Vec::new();
    if let Some(reference) = reference_opponent(m) {
        if evaluated.contains(&f) {
            out.push(SeedFigure::Start {
                alg: f,
                opponent: reference,
            });
            out.push(SeedFigure::Gain {
                alg: f,
                opponent: reference,
            });
            out.push(SeedFigure::Final {
                alg: f,
                opponent: reference,
            });
            for &opponent in m.eval.opponents.iter().filter(|&&o| o != reference) {
                out.push(SeedFigure::Gain { alg: f, opponent });
            }
        }
        if evaluated.contains(&(1 - f)) {
            out.push(SeedFigure::Gain {
                alg: 1 - f,
                opponent: reference,
            });
            out.push(SeedFigure::Final {
                alg: 1 - f,
                opponent: reference,
            });
        }
        if evaluated.len() == 2 {
            out.push(SeedFigure::Lead {
                opponent: reference,
            });
        }
    }
    out.push(SeedFigure::TrainChange { alg: f });
    out
}

/// One run's figures.
#[derive(Clone, Debug, PartialEq)]
pub struct SeedRow {
    /// Which run (its seed is `run_seed(base_seed, spec.seed_index)`).
    pub spec: RunSpec,
    /// [`seed_figures`]' figures, in their order.
    pub values: Vec<Option<f64>>,
}

impl SeedRow {
    /// The value of `figure` (one of [`seed_figures`]).
    pub fn get(&self, m: &Manifest, figure: SeedFigure) -> Option<f64> {
        let i = seed_figures(m).iter().position(|&x| x == figure)?;
        self.values.get(i).copied().flatten()
    }
}

/// Every run's row, by arm, team size and seed index.
pub fn seed_rows(m: &Manifest, runs: &[RunData]) -> Vec<SeedRow> {
    let figures = seed_figures(m);
    let window = training_window(m);
    let mut out = Vec::new();
    for arm in 0..=m.variants.len() {
        for &n in &m.team_sizes {
            let mut rs = runs_of(runs, arm, n);
            rs.sort_by_key(|r| r.spec.seed_index);
            for r in rs {
                out.push(SeedRow {
                    spec: r.spec,
                    values: figures.iter().map(|f| f.value(m, r, window)).collect(),
                });
            }
        }
    }
    out
}

/// `seeds.csv`: one row per run (`arm`, `team_size`, `seed_index`, `seed`, then the side
/// each algorithm played, `aspl_side` and `q_side`, `blue` or `yellow`), then every figure
/// of [`seed_figures`] with three decimals (goal differences per game, training goals).
pub fn seeds_csv(r: &Report) -> Vec<u8> {
    let m = &r.manifest;
    let figures = seed_figures(m);
    let mut header: Vec<String> = ["arm", "team_size", "seed_index", "seed"]
        .map(String::from)
        .to_vec();
    for k in m.matchup {
        header.push(format!("{k}_side"));
    }
    header.extend(figures.iter().map(|f| f.column(m)));
    let rows = r
        .seeds
        .iter()
        .map(|s| {
            let spec = s.spec;
            let mut row = vec![
                arm_name(m, spec.arm).to_string(),
                spec.team_size.to_string(),
                spec.seed_index.to_string(),
                run_seed(m.base_seed, spec.seed_index).to_string(),
            ];
            for alg in 0..2 {
                row.push(spec.team_of(alg).name().to_string());
            }
            row.extend(s.values.iter().map(|&v| cell(v)));
            row
        })
        .collect();
    csv_bytes(header, rows)
}

/// `mean ± half-width` in bold when the interval excludes zero.
fn pm_bold(x: &MeanCi, digits: usize) -> String {
    let s = super::pm(x, digits);
    if ArmVerdict::of(x) == ArmVerdict::NoClearDifference {
        s
    } else {
        format!("**{s}**")
    }
}

/// A cell of one arm: the mean and interval over seeds, then the seeds' own values in
/// seed order (a single seed: just its value).
fn seeds_cell(xs: &[Option<f64>], digits: usize) -> String {
    let known: Vec<f64> = xs.iter().flatten().copied().collect();
    let Some(mean) = MeanCi::of(&known) else {
        return "–".into();
    };
    let each = xs
        .iter()
        .map(|x| x.map_or_else(|| "–".into(), |v| format!("{v:.digits$}")))
        .collect::<Vec<_>>()
        .join(", ");
    if xs.len() == 1 {
        each
    } else {
        format!("{} ({each})", pm_bold(&mean, digits))
    }
}

/// `report.md`'s "Per seed" section.
pub fn per_seed_section(s: &mut String, r: &Report) {
    let m = &r.manifest;
    if r.seeds.is_empty() {
        return;
    }
    let figures = table_figures(m);
    let window = training_window(m);
    let _ = writeln!(s, "## Per seed\n");
    let _ = writeln!(
        s,
        "Each arm's figures as mean ± 95 % interval over seeds, then every seed's own value in \
         the order of the seeds named under each team size; bold when the interval excludes \
         zero.{} Every figure of every run, both algorithms' included, is in `seeds.csv`.\n",
        if m.variants.is_empty() {
            ""
        } else {
            " A row *arm − base* is the paired difference of the arm's runs and the base's of \
             the same seed index (same seed, same sides), per figure."
        }
    );
    for &n in &m.team_sizes {
        let rows: Vec<&SeedRow> = r.seeds.iter().filter(|x| x.spec.team_size == n).collect();
        let seeds: Vec<u64> = (0..m.seeds).map(|k| run_seed(m.base_seed, k)).collect();
        let _ = writeln!(
            s,
            "### {n} v {n} (seed{} {})\n",
            if seeds.len() == 1 { "" } else { "s" },
            seeds
                .iter()
                .map(u64::to_string)
                .collect::<Vec<_>>()
                .join(", ")
        );
        let mut head = vec!["arm".to_string()];
        head.extend(figures.iter().map(|f| f.label(m, window)));
        let _ = writeln!(
            s,
            "| {} |\n|{}",
            head.join(" | "),
            " --- |".repeat(head.len())
        );
        // seed_rows gives them by seed index.
        let of_arm = |arm: usize| -> Vec<&SeedRow> {
            rows.iter().copied().filter(|x| x.spec.arm == arm).collect()
        };
        let base = of_arm(0);
        for arm in 0..=m.variants.len() {
            let mine = of_arm(arm);
            if mine.is_empty() {
                continue;
            }
            let mut row = vec![format!("`{}`", arm_name(m, arm))];
            for &f in &figures {
                let xs: Vec<Option<f64>> = mine.iter().map(|x| x.get(m, f)).collect();
                row.push(seeds_cell(&xs, f.digits()));
            }
            let _ = writeln!(s, "| {} |", row.join(" | "));
            if arm == 0 {
                continue;
            }
            let mut row = vec![format!("`{}` − base", arm_name(m, arm))];
            for &f in &figures {
                let diffs: Vec<f64> = mine
                    .iter()
                    .filter_map(|x| {
                        let b = base
                            .iter()
                            .find(|b| b.spec.seed_index == x.spec.seed_index)?;
                        Some(x.get(m, f)? - b.get(m, f)?)
                    })
                    .collect();
                row.push(
                    MeanCi::of(&diffs).map_or_else(|| "–".into(), |d| pm_bold(&d, f.digits())),
                );
            }
            let _ = writeln!(s, "| {} |", row.join(" | "));
        }
        let _ = writeln!(s);
    }
}
