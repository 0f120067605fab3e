//! The ablation arms beside the base config (`experiment --variant NAME=FILE.ron`):
//! `arms.csv` and `report.md`'s "Arms" section.
//!
//! Per team size and arm, for the match-up's ASPL algorithm (the first algorithm when the
//! match-up has no ASPL): its learning gain against the reference opponent (at the end and
//! late, over the last checkpoints: [`super::gain`]), its frozen goal
//! difference per game at the end of training against every reference opponent, the other
//! algorithm's (pure Q's) against the reference opponent, and its training goals over the
//! first and the last games ([`super::training_window`]). An arm is compared with the base
//! by the paired difference of the final frozen goal difference against the reference
//! opponent: the runs of one seed index play the same seed on the same sides in every arm,
//! so `arm − base` per seed index, with its mean and 95 % interval, says whether the arm
//! changed the result.

use super::curves::window_goals;
use super::gain::{run_gain, run_late_gain};
use super::{
    Manifest, MeanCi, Report, RunData, arm_name, ci_cells, csv_bytes, eval_algorithms, mean_ci,
    reference_opponent, runs_of, training_window,
};
use crate::logic::config::TeamKind;

/// How an arm compares with the base.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ArmVerdict {
    /// The paired difference's 95 % interval lies above 0.
    Better,
    /// The paired difference's 95 % interval lies below 0.
    Worse,
    /// The interval holds 0 (or there is one seed, and no interval).
    NoClearDifference,
}

impl ArmVerdict {
    /// The verdict of a paired difference `arm − base`.
    pub fn of(diff: &MeanCi) -> ArmVerdict {
        match (diff.low(), diff.high()) {
            (Some(lo), _) if lo > 0.0 => ArmVerdict::Better,
            (_, Some(hi)) if hi < 0.0 => ArmVerdict::Worse,
            _ => ArmVerdict::NoClearDifference,
        }
    }

    /// The words in `report.md`.
    pub fn label(self) -> &'static str {
        match self {
            ArmVerdict::Better => "better",
            ArmVerdict::Worse => "worse",
            ArmVerdict::NoClearDifference => "no clear difference",
        }
    }

    /// The word in `arms.csv`.
    pub fn code(self) -> &'static str {
        match self {
            ArmVerdict::Better => "better",
            ArmVerdict::Worse => "worse",
            ArmVerdict::NoClearDifference => "no_clear_difference",
        }
    }
}

/// One arm at one team size.
#[derive(Clone, Debug, PartialEq)]
pub struct ArmRow {
    /// The arm (0 the base).
    pub arm: usize,
    /// Robots per team.
    pub team_size: usize,
    /// Seeds (runs).
    pub seeds: usize,
    /// The focus algorithm's learning gain against the reference opponent.
    pub gain: Option<MeanCi>,
    /// Its late gain against the reference opponent (none with too few checkpoints).
    pub late_gain: Option<MeanCi>,
    /// The focus algorithm's frozen goal difference per game at the end of training, per
    /// reference opponent (the manifest's order).
    pub finals: Vec<(TeamKind, Option<MeanCi>)>,
    /// The other algorithm's frozen goal difference at the end against the reference
    /// opponent (when it learns).
    pub other_final: Option<MeanCi>,
    /// The focus algorithm's training goals over the first window of games.
    pub train_first: MeanCi,
    /// Its training goals over the last window (scaled to as many games).
    pub train_last: MeanCi,
    /// `arm − base` of the focus algorithm's final frozen goal difference against the
    /// reference opponent, per seed index (none for the base arm or without evaluation).
    pub vs_base: Option<MeanCi>,
    /// The verdict on `vs_base`.
    pub verdict: Option<ArmVerdict>,
}

/// The algorithm the arms are compared on: the match-up's ASPL, else its first.
pub fn focus_algorithm(m: &Manifest) -> usize {
    m.matchup
        .iter()
        .position(|&k| k == TeamKind::Aspl)
        .unwrap_or(0)
}

/// Every arm at every team size, by team size, then arm.
pub fn arms(m: &Manifest, runs: &[RunData]) -> Vec<ArmRow> {
    let f = focus_algorithm(m);
    let other = 1 - f;
    let reference = reference_opponent(m);
    let evaluated = eval_algorithms(m);
    let window = training_window(m);
    let of = |xs: Vec<Option<f64>>| MeanCi::of(&xs.into_iter().flatten().collect::<Vec<_>>());
    let mut out = Vec::new();
    for &n in &m.team_sizes {
        let base = runs_of(runs, 0, n);
        for arm in 0..=m.variants.len() {
            let rs = runs_of(runs, arm, n);
            if rs.is_empty() {
                continue;
            }
            let final_vs = |alg: usize, opp: TeamKind| {
                of(rs
                    .iter()
                    .map(|r| r.frozen_diff(alg, opp, m.games))
                    .collect())
            };
            let with_eval = |alg: usize| reference.filter(|_| evaluated.contains(&alg));
            let gain = with_eval(f)
                .and_then(|opp| of(rs.iter().map(|r| run_gain(m, r, f, opp)).collect()));
            let late_gain = with_eval(f)
                .and_then(|opp| of(rs.iter().map(|r| run_late_gain(m, r, f, opp)).collect()));
            let finals = if evaluated.contains(&f) {
                m.eval
                    .opponents
                    .iter()
                    .map(|&opp| (opp, final_vs(f, opp)))
                    .collect()
            } else {
                Vec::new()
            };
            let other_final = with_eval(other).and_then(|opp| final_vs(other, opp));
            let windows: Vec<(f64, f64)> = rs.iter().map(|r| window_goals(r, f, window)).collect();
            let vs_base = match (arm, with_eval(f)) {
                (1.., Some(opp)) => of(rs
                    .iter()
                    .map(|r| {
                        let b = base
                            .iter()
                            .find(|b| b.spec.seed_index == r.spec.seed_index)?;
                        Some(r.frozen_diff(f, opp, m.games)? - b.frozen_diff(f, opp, m.games)?)
                    })
                    .collect()),
                _ => None,
            };
            out.push(ArmRow {
                arm,
                team_size: n,
                seeds: rs.len(),
                gain,
                late_gain,
                finals,
                other_final,
                train_first: mean_ci(&windows.iter().map(|w| w.0).collect::<Vec<_>>()),
                train_last: mean_ci(&windows.iter().map(|w| w.1).collect::<Vec<_>>()),
                verdict: vs_base.as_ref().map(ArmVerdict::of),
                vs_base,
            });
        }
    }
    out
}

/// `arms.csv`: per team size and arm (`arm`, `team_size`, `seeds`, `train_window_games`),
/// then mean, ci_low and ci_high of, for the focus algorithm F (`aspl`), the other O (`q`)
/// and the reference opponent R (`scripted`): `F_gain_vs_R`, `F_late_gain_vs_R`, `F_final_vs_OPP` per
/// reference opponent, `O_final_vs_R`, `F_train_first_goals`, `F_train_last_goals`,
/// `F_final_vs_R_minus_base`, and the `verdict` (`better`, `worse`,
/// `no_clear_difference`; empty for the base). Without checkpoint evaluation only the
/// training columns are there.
pub fn arms_csv(r: &Report) -> Vec<u8> {
    let m = &r.manifest;
    let f = focus_algorithm(m);
    let (fk, ok) = (m.matchup[f], m.matchup[1 - f]);
    let reference = reference_opponent(m);
    let evaluated = eval_algorithms(m);
    let mut header: Vec<String> = ["arm", "team_size", "seeds", "train_window_games"]
        .map(String::from)
        .to_vec();
    let triple = |h: &mut Vec<String>, name: String| {
        for col in ["mean", "ci_low", "ci_high"] {
            h.push(format!("{name}_{col}"));
        }
    };
    let with_f = reference.filter(|_| evaluated.contains(&f));
    let with_o = reference.filter(|_| evaluated.contains(&(1 - f)));
    if let Some(rk) = with_f {
        triple(&mut header, format!("{fk}_gain_vs_{rk}"));
        triple(&mut header, format!("{fk}_late_gain_vs_{rk}"));
        for opp in &m.eval.opponents {
            triple(&mut header, format!("{fk}_final_vs_{opp}"));
        }
    }
    if let Some(rk) = with_o {
        triple(&mut header, format!("{ok}_final_vs_{rk}"));
    }
    triple(&mut header, format!("{fk}_train_first_goals"));
    triple(&mut header, format!("{fk}_train_last_goals"));
    if let Some(rk) = with_f {
        triple(&mut header, format!("{fk}_final_vs_{rk}_minus_base"));
        header.push("verdict".into());
    }
    let window = training_window(m);
    let rows = r
        .arms
        .iter()
        .map(|a| {
            let mut row = vec![
                arm_name(m, a.arm).to_string(),
                a.team_size.to_string(),
                a.seeds.to_string(),
                window.games.to_string(),
            ];
            if with_f.is_some() {
                row.extend(ci_cells(a.gain.as_ref()));
                row.extend(ci_cells(a.late_gain.as_ref()));
                for opp in &m.eval.opponents {
                    let x = a.finals.iter().find(|(k, _)| k == opp);
                    row.extend(ci_cells(x.and_then(|(_, x)| x.as_ref())));
                }
            }
            if with_o.is_some() {
                row.extend(ci_cells(a.other_final.as_ref()));
            }
            row.extend(ci_cells(Some(&a.train_first)));
            row.extend(ci_cells(Some(&a.train_last)));
            if with_f.is_some() {
                row.extend(ci_cells(a.vs_base.as_ref()));
                row.push(a.verdict.map(ArmVerdict::code).unwrap_or_default().into());
            }
            row
        })
        .collect();
    csv_bytes(header, rows)
}
