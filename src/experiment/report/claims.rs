//! The claims the report checks on the base arm, each with a verdict.
//!
//! The paper's (when the match-up is ASPL against pure Q): at 1 v 1 nearly equal totals and
//! ASPL's earlier maximum (figure 4), at 11 v 11 ASPL clearly ahead (figure 6), and at 5 v 5
//! Table 2's shooting and passing success higher for ASPL and its collisions lower (from
//! the frozen evaluation when there is one, see [`mod@super::table2`]).
//!
//! The project's learning targets, per team size: with checkpoint evaluation, (a) ASPL's
//! learning gain against every reference opponent is positive with its interval above 0,
//! (b) pure Q's gain the same (a measurement, reported beside them), (c) at the end of
//! training ASPL's frozen goal difference against the reference opponent beats pure Q's
//! (the per-seed difference in the same runs); and always (d) ASPL's training curve does
//! not fall: its goals over the last games are at least those over the first, in every
//! seed.

use super::curves::{run_peak, total, window_goals};
use super::gain::run_gain;
use super::table2::{TABLE2_PAPER, TABLE2_TEAM_SIZE, Table2Source, run_figures, source_words};
use super::{
    Claim, ClaimKind, Manifest, MeanCi, RunData, Verdict, eval_algorithms, mean_ci, opponent_name,
    pm, reference_opponent, runs_of, training_window, verdict_positive,
};
use crate::logic::config::TeamKind;

/// The paper's claims and the project's learning targets, on the base arm.
pub fn claims(m: &Manifest, runs: &[RunData], source: &Table2Source) -> Vec<Claim> {
    let mut out = paper_claims(m, runs, *source);
    out.extend(learning_targets(m, runs));
    out
}

fn paper(claim: String, paper: String, measured: String, verdict: Verdict) -> Claim {
    Claim {
        kind: ClaimKind::Paper,
        claim,
        paper,
        measured,
        verdict,
    }
}

/// The paper's claims against the runs (ASPL against pure Q only).
fn paper_claims(m: &Manifest, runs: &[RunData], source: Table2Source) -> Vec<Claim> {
    let (Some(ia), Some(iq)) = (
        m.matchup.iter().position(|&k| k == TeamKind::Aspl),
        m.matchup.iter().position(|&k| k == TeamKind::Q),
    ) else {
        return Vec::new();
    };
    let mut out = Vec::new();
    let rs1 = runs_of(runs, 0, 1);
    if !rs1.is_empty() {
        // "Nearly equal": within 10 % of the larger total, in every seed's mean.
        let rel: Vec<f64> = rs1
            .iter()
            .map(|r| (total(r, ia) - total(r, iq)).abs() / total(r, ia).max(total(r, iq)).max(1.0))
            .collect();
        let rel = mean_ci(&rel);
        let a = mean_ci(&rs1.iter().map(|r| total(r, ia)).collect::<Vec<_>>());
        let q = mean_ci(&rs1.iter().map(|r| total(r, iq)).collect::<Vec<_>>());
        out.push(paper(
            "1 v 1: both algorithms score nearly equally".into(),
            "figure 4: the curves nearly coincide".into(),
            format!(
                "total goals ASPL {}, Q {}; gap {:.0} % of the larger (nearly equal: ≤ 10 %)",
                pm(&a, 0),
                pm(&q, 0),
                100.0 * rel.mean
            ),
            if rel.mean <= 0.10 {
                Verdict::Reproduced
            } else {
                Verdict::NotReproduced
            },
        ));
        let pa = mean_ci(&rs1.iter().map(|r| run_peak(r, ia)).collect::<Vec<_>>());
        let pq = mean_ci(&rs1.iter().map(|r| run_peak(r, iq)).collect::<Vec<_>>());
        let diff = mean_ci(
            &rs1.iter()
                .map(|r| run_peak(r, iq) - run_peak(r, ia))
                .collect::<Vec<_>>(),
        );
        out.push(paper(
            "1 v 1: ASPL reaches its maximum sooner".into(),
            "about game 550 (ASPL) against 600 (Q)".into(),
            format!(
                "game {} (ASPL) against {} (Q); Q − ASPL {}",
                pm(&pa, 0),
                pm(&pq, 0),
                pm(&diff, 0)
            ),
            verdict_positive(&diff),
        ));
    }
    let rs11 = runs_of(runs, 0, 11);
    if !rs11.is_empty() {
        let a = mean_ci(&rs11.iter().map(|r| total(r, ia)).collect::<Vec<_>>());
        let q = mean_ci(&rs11.iter().map(|r| total(r, iq)).collect::<Vec<_>>());
        let diff = mean_ci(
            &rs11
                .iter()
                .map(|r| total(r, ia) - total(r, iq))
                .collect::<Vec<_>>(),
        );
        out.push(paper(
            "11 v 11: ASPL scores clearly more".into(),
            "figure 6: the ASPL curve lies well above".into(),
            format!(
                "total goals ASPL {}, Q {}; ASPL − Q {}",
                pm(&a, 0),
                pm(&q, 0),
                pm(&diff, 0)
            ),
            verdict_positive(&diff),
        ));
    }
    let rs5 = runs_of(runs, 0, TABLE2_TEAM_SIZE);
    if !rs5.is_empty() {
        let names = ["shooting success", "passing success", "collisions"];
        for (k, name) in names.iter().enumerate() {
            // Shooting and passing: ASPL higher; collisions: ASPL lower.
            let sign = if k == 2 { -1.0 } else { 1.0 };
            let fig = |r: &RunData, alg: usize| run_figures(r, alg, source)[k];
            let a: Vec<f64> = rs5.iter().filter_map(|r| fig(r, ia)).collect();
            let q: Vec<f64> = rs5.iter().filter_map(|r| fig(r, iq)).collect();
            let d: Vec<f64> = rs5
                .iter()
                .filter_map(|r| fig(r, ia).zip(fig(r, iq)).map(|(x, y)| sign * (x - y)))
                .collect();
            let (pq, pa) = TABLE2_PAPER[k];
            let claim = format!(
                "{TABLE2_TEAM_SIZE} v {TABLE2_TEAM_SIZE}: {name}, ASPL {}",
                if k == 2 { "lower" } else { "higher" }
            );
            let figures = format!("Q {pq:.0}, ASPL {pa:.0} per 100");
            let (Some(ma), Some(mq), Some(md)) = (MeanCi::of(&a), MeanCi::of(&q), MeanCi::of(&d))
            else {
                out.push(paper(
                    claim,
                    figures,
                    "no attempts in some runs".into(),
                    Verdict::NotReproduced,
                ));
                continue;
            };
            out.push(paper(
                claim,
                figures,
                format!(
                    "Q {}, ASPL {} per 100 ({}; {} of {} runs with attempts by both)",
                    pm(&mq, 1),
                    pm(&ma, 1),
                    source_words(source),
                    md.n,
                    rs5.len()
                ),
                verdict_positive(&md),
            ));
        }
    }
    out
}

/// The project's learning targets on the base arm, per team size.
fn learning_targets(m: &Manifest, runs: &[RunData]) -> Vec<Claim> {
    let ia = m.matchup.iter().position(|&k| k == TeamKind::Aspl);
    let iq = m.matchup.iter().position(|&k| k == TeamKind::Q);
    let evaluated = eval_algorithms(m);
    let evaluated_of = |alg: Option<usize>| alg.filter(|a| evaluated.contains(a));
    let window = training_window(m);
    let mut out = Vec::new();
    for &n in &m.team_sizes {
        let rs = runs_of(runs, 0, n);
        if rs.is_empty() {
            continue;
        }
        // (a) and (b): each learning algorithm's gain against each reference opponent.
        for (alg, kind) in [
            (evaluated_of(ia), ClaimKind::Target),
            (evaluated_of(iq), ClaimKind::Measurement),
        ] {
            let Some(alg) = alg else { continue };
            let who = if kind == ClaimKind::Target {
                "ASPL"
            } else {
                "pure Q"
            };
            for &opp in &m.eval.opponents {
                let at = |g: u32| {
                    MeanCi::of(
                        &rs.iter()
                            .filter_map(|r| r.frozen_diff(alg, opp, g))
                            .collect::<Vec<_>>(),
                    )
                };
                let gain = MeanCi::of(
                    &rs.iter()
                        .filter_map(|r| run_gain(m, r, alg, opp))
                        .collect::<Vec<_>>(),
                );
                let (Some(d0), Some(d1), Some(gain)) = (at(0), at(m.games), gain) else {
                    continue;
                };
                let claim = format!(
                    "{n} v {n}: {who}'s learning gain vs {} is positive",
                    opponent_name(opp)
                );
                let asks = if kind == ClaimKind::Target {
                    "target: frozen goal difference per game after training minus at game 0, \
                     interval above 0"
                } else {
                    "measured beside the targets (no target)"
                };
                out.push(Claim {
                    kind,
                    claim,
                    paper: asks.into(),
                    measured: format!(
                        "{} at game 0, {} after {} games; gain {} goals per game",
                        pm(&d0, 2),
                        pm(&d1, 2),
                        m.games,
                        pm(&gain, 2)
                    ),
                    verdict: verdict_positive(&gain),
                });
            }
        }
        // (c): trained ASPL against trained pure Q, each against the reference opponent.
        if let (Some(a), Some(q), Some(opp)) =
            (evaluated_of(ia), evaluated_of(iq), reference_opponent(m))
        {
            let fin = |r: &RunData, alg: usize| r.frozen_diff(alg, opp, m.games);
            let ma = MeanCi::of(&rs.iter().filter_map(|r| fin(r, a)).collect::<Vec<_>>());
            let mq = MeanCi::of(&rs.iter().filter_map(|r| fin(r, q)).collect::<Vec<_>>());
            let md = MeanCi::of(
                &rs.iter()
                    .filter_map(|r| Some(fin(r, a)? - fin(r, q)?))
                    .collect::<Vec<_>>(),
            );
            if let (Some(ma), Some(mq), Some(md)) = (ma, mq, md) {
                let claim = format!(
                    "{n} v {n}: after training, ASPL's frozen goal difference vs {} beats \
                     pure Q's",
                    opponent_name(opp)
                );
                out.push(Claim {
                    kind: ClaimKind::Target,
                    claim,
                    paper: "target: ASPL − pure Q per seed (same runs) > 0, interval above 0"
                        .into(),
                    measured: format!(
                        "ASPL {}, pure Q {} goals per game; ASPL − Q {}",
                        pm(&ma, 2),
                        pm(&mq, 2),
                        pm(&md, 2)
                    ),
                    verdict: verdict_positive(&md),
                });
            }
        }
        // (d): ASPL's own training curve, first games against last.
        if let Some(a) = ia {
            let w: Vec<(f64, f64)> = rs.iter().map(|r| window_goals(r, a, window)).collect();
            let d: Vec<f64> = w.iter().map(|(first, last)| last - first).collect();
            let not_falling = d.iter().filter(|&&x| x >= 0.0).count();
            let first = mean_ci(&w.iter().map(|x| x.0).collect::<Vec<_>>());
            let last = mean_ci(&w.iter().map(|x| x.1).collect::<Vec<_>>());
            let md = mean_ci(&d);
            let k = window.games;
            let measured = format!(
                "first {k} games {}, last {k} games {} goals; last − first {} \
                 ({not_falling} of {} seeds ≥ 0)",
                pm(&first, 1),
                pm(&last, 1),
                pm(&md, 1),
                d.len()
            );
            out.push(Claim {
                kind: ClaimKind::Target,
                claim: format!("{n} v {n}: ASPL's training curve does not fall"),
                paper: format!(
                    "target: goals in the last {k} training games ≥ in the first {k}, in every \
                     seed"
                ),
                measured,
                verdict: if not_falling == d.len() {
                    Verdict::Reproduced
                } else if md.mean >= 0.0 {
                    Verdict::DirectionOnly
                } else {
                    Verdict::NotReproduced
                },
            });
        }
    }
    out
}
