//! Unit tests of the report on synthetic runs, whose every number is chosen, so each figure
//! can be checked against a hand computation.

use super::*;
use crate::experiment::stats::t_975;
use crate::experiment::{TeamSummary, Variant};
use crate::logic::config::SimConfig;
use crate::run::EvalOptions;

const GAMES: u32 = 4;

/// ASPL against Q at team sizes 1 and 5, 3 seeds, 4 games in blocks of 1, checkpoints at
/// 0, 2 and 4 against scripted and untrained aspl; with `variant`, one arm `v`.
fn manifest(eval: bool, variant: bool) -> Manifest {
    let config = SimConfig {
        cycles_per_game: 100,
        ..SimConfig::default()
    };
    let e = EvalOptions {
        every: 2,
        games: 2,
        cycles: 300,
        ..EvalOptions::default()
    };
    let variants = if variant {
        let mut c = config.clone();
        c.learning.alpha = 0.5;
        vec![Variant {
            name: "v".into(),
            config: c,
        }]
    } else {
        Vec::new()
    };
    Manifest::new(
        &config,
        &[1, 5],
        3,
        GAMES,
        1,
        [TeamKind::Aspl, TeamKind::Q],
        if eval { e } else { EvalOptions::off() },
        variants,
    )
    .unwrap()
}

fn totals(kind: TeamKind) -> TeamSummary {
    TeamSummary {
        kind,
        size: 1,
        stats: Default::default(),
        states_visited: 0,
    }
}

/// The frozen goal difference per game of `alg` against `opp` after `at` games in run `s`:
/// ASPL rises by 0.25 per game trained (plus a seed's wobble, plus 1 in the variant arm at
/// the end), Q stays at −0.5 with a wobble.
fn diff(s: RunSpec, alg: usize, opp: TeamKind, at: u32) -> f64 {
    let wobble = [0.0, 0.1, -0.05][s.seed_index as usize];
    let opp_shift = if opp == TeamKind::Aspl { 0.2 } else { 0.0 };
    match alg {
        0 => {
            let arm = if s.arm == 1 && at == GAMES {
                1.0 + wobble
            } else {
                0.0
            };
            0.25 * f64::from(at) + wobble + opp_shift + arm
        }
        _ => -0.5 + wobble + opp_shift,
    }
}

/// Table 2 counts of `alg` in run `s` (shots, scored, passes, completed, collisions).
fn counts(s: RunSpec, alg: usize) -> [u32; 5] {
    let k = s.seed_index;
    match alg {
        0 => [10 + k, 8, 6, 3 + k, 2],
        _ => [8, 2, 5, 1, 4 + k],
    }
}

fn eval_rows(m: &Manifest, s: RunSpec) -> Vec<EvalRow> {
    let mut rows = Vec::new();
    for at in m.eval.checkpoints(m.games) {
        for alg in 0..2 {
            for &opp in &m.eval.opponents {
                let d = diff(s, alg, opp, at);
                let [
                    shots,
                    shots_scored,
                    passes,
                    passes_completed,
                    collisions_own,
                ] = counts(s, alg);
                rows.push(EvalRow {
                    games_trained: at,
                    team: s.team_of(alg),
                    kind: m.matchup[alg],
                    opponent: opp,
                    games: m.eval.games_at(at, m.games),
                    cycles: 600,
                    // goal_diff_per_game is what the report reads; the goals only match it.
                    goals_for: (2.0 * d.max(0.0)).round() as u32,
                    goals_against: (2.0 * (-d).max(0.0)).round() as u32,
                    goal_diff_per_game: d,
                    shots,
                    shots_scored,
                    passes,
                    passes_completed,
                    collisions_own,
                    kicks: shots + passes,
                });
            }
        }
    }
    rows
}

/// ASPL's training goals in block b (from 1) of run `s`: rising with b, by seed; Q's flat.
fn block_goals(s: RunSpec, alg: usize, b: u32) -> u32 {
    match alg {
        0 => b + s.seed_index,
        _ => 2,
    }
}

fn runs(m: &Manifest) -> Vec<RunData> {
    let mut specs = m.runs();
    specs.sort();
    specs
        .into_iter()
        .map(|s| {
            let curve = (1..=GAMES)
                .map(|b| {
                    let g = [0, 1].map(|side| {
                        // The side's algorithm: side_of is its own inverse.
                        block_goals(s, s.side_of(side), b)
                    });
                    CurveRow {
                        block: b,
                        games: b,
                        blue_goals: g[0],
                        yellow_goals: g[1],
                        blue_shot_success: Some(0.5),
                        yellow_shot_success: None,
                        blue_pass_success: Some(0.25),
                        yellow_pass_success: None,
                        blue_collisions: 1,
                        yellow_collisions: 0,
                        blue_shots: 4,
                        yellow_shots: 0,
                        blue_passes: 4,
                        yellow_passes: 0,
                        collisions_all: 1,
                        blue_states_visited: 0,
                        yellow_states_visited: 0,
                        blue_shots_scored: None,
                        yellow_shots_scored: None,
                        blue_passes_completed: None,
                        yellow_passes_completed: None,
                    }
                })
                .collect();
            let config = m.run_config(s);
            RunData {
                spec: s,
                summary: Summary {
                    mode: crate::run::RunMode::Train,
                    blue: totals(config.blue.kind),
                    yellow: totals(config.yellow.kind),
                    collisions_all: 0,
                    games: m.games,
                    cycles: u64::from(m.games * m.cycles),
                    wall_seconds: 1.0,
                    cycles_per_second: 1.0,
                    seed: config.seed,
                    eval: m.eval.clone(),
                    eval_seconds: 0.0,
                    config,
                },
                curve,
                eval: if eval_algorithms(m).is_empty() {
                    Vec::new()
                } else {
                    eval_rows(m, s)
                },
            }
        })
        .collect()
}

/// Mean and 95 % half-width of `xs`, by hand.
fn by_hand(xs: &[f64]) -> (f64, f64) {
    let n = xs.len() as f64;
    let mean = xs.iter().sum::<f64>() / n;
    let sd = (xs.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / (n - 1.0)).sqrt();
    (mean, t_975(xs.len() - 1).unwrap() * sd / n.sqrt())
}

fn close(m: &MeanCi, xs: &[f64]) {
    let (mean, h) = by_hand(xs);
    assert!((m.mean - mean).abs() < 1e-9, "{m:?} vs {xs:?}");
    assert!((m.half_width.unwrap() - h).abs() < 1e-9, "{m:?} vs {xs:?}");
}

fn seeds() -> [RunSpec; 3] {
    [0, 1, 2].map(|k| RunSpec::base(5, k))
}

#[test]
fn learning_gain_and_its_verdicts_follow_the_checkpoints() {
    let m = manifest(true, true);
    let r = compute_from(m.clone(), &runs(&m)).unwrap();
    // 2 arms × 2 sizes × 2 algorithms × 2 opponents × 3 checkpoints.
    assert_eq!(r.learning_gain.len(), 48);
    let p = r
        .learning_gain
        .iter()
        .find(|p| {
            (p.arm, p.team_size, p.alg, p.opponent, p.games_trained)
                == (0, 5, 0, TeamKind::Scripted, 2)
        })
        .unwrap();
    close(&p.diff, &seeds().map(|s| diff(s, 0, TeamKind::Scripted, 2)));
    assert_eq!(r.gains.len(), 16);
    let g = |arm: usize, alg: usize, opp: TeamKind| {
        r.gains
            .iter()
            .find(|g| (g.arm, g.team_size, g.alg, g.opponent) == (arm, 5, alg, opp))
            .unwrap()
    };
    // ASPL gains 1 goal per game in every seed: reproduced, with a zero-width interval.
    let a = g(0, 0, TeamKind::Scripted);
    assert!((a.gain.mean - 1.0).abs() < 1e-9 && a.gain.half_width.unwrap() < 1e-9);
    assert_eq!(a.verdict, Verdict::Reproduced);
    close(
        &a.last,
        &seeds().map(|s| diff(s, 0, TeamKind::Scripted, GAMES)),
    );
    // Q does not move: no gain.
    assert_eq!(g(0, 1, TeamKind::Aspl).verdict, Verdict::NotReproduced);
    // The variant's ASPL ends 1 + wobble higher, so its gain wobbles: 2 + wobble per seed.
    close(&g(1, 0, TeamKind::Scripted).gain, &[2.0, 2.1, 1.95]);

    let csv = String::from_utf8(gain_csv(&r)).unwrap();
    let mut lines = csv.lines();
    assert_eq!(
        lines.next().unwrap(),
        "arm,team_size,algorithm,opponent,seeds,initial_mean,initial_ci_low,initial_ci_high,\
         final_mean,final_ci_low,final_ci_high,gain_mean,gain_ci_low,gain_ci_high,verdict,\
         late_gain_mean,late_gain_ci_low,late_gain_ci_high"
    );
    // Checkpoints 0, 2 and 4: two after game 0, too few for a late gain (empty cells).
    assert!(r.gains.iter().all(|g| g.late.is_none()));
    assert!(
        lines.next().unwrap().starts_with("base,1,aspl,scripted,3,"),
        "{csv}"
    );
    assert!(csv.contains(",reproduced,,,\n") && csv.contains(",not_reproduced,,,\n"));
    let lg = String::from_utf8(learning_gain_csv(&r)).unwrap();
    assert!(lg.starts_with(
        "arm,team_size,algorithm,opponent,games_trained,seeds,goal_diff_mean,ci_low,ci_high\n\
         base,1,aspl,scripted,0,3,"
    ));
    assert_eq!(lg.lines().count(), 49);
    assert!(lg.contains("\nv,5,q,aspl,4,3,"));
}

#[test]
fn the_late_gain_averages_the_last_three_checkpoints() {
    let mut m = manifest(true, true);
    m.eval.every = 1;
    let r = compute_from(m.clone(), &runs(&m)).unwrap();
    let g = |arm: usize, alg: usize| {
        r.gains
            .iter()
            .find(|g| (g.arm, g.team_size, g.alg, g.opponent) == (arm, 5, alg, TeamKind::Scripted))
            .unwrap()
    };
    // ASPL's d rises 0.25 a game: checkpoints 2, 3, 4 average 0.75 above game 0's.
    close(g(0, 0).late.as_ref().unwrap(), &[0.75, 0.75, 0.75]);
    // The variant's extra 1 + wobble at the last checkpoint counts a third.
    close(
        g(1, 0).late.as_ref().unwrap(),
        &[0.0, 0.1, -0.05].map(|w| 0.75 + (1.0 + w) / 3.0),
    );
    // Q's d is flat: no late gain either.
    assert!(g(0, 1).late.as_ref().unwrap().mean.abs() < 1e-9);
    // The arms carry ASPL's late gain too (vs scripted), in arms.csv and the Arms table.
    let arm = |arm: usize| {
        r.arms
            .iter()
            .find(|a| (a.arm, a.team_size) == (arm, 5))
            .unwrap()
    };
    assert_eq!(arm(0).late_gain, g(0, 0).late);
    assert_eq!(arm(1).late_gain, g(1, 0).late);
    let csv = String::from_utf8(arms_csv(&r)).unwrap();
    assert!(csv.lines().next().unwrap().contains(
        ",aspl_late_gain_vs_scripted_mean,aspl_late_gain_vs_scripted_ci_low,\
         aspl_late_gain_vs_scripted_ci_high,"
    ));
    let md = markdown::markdown(&r, &runs(&m), &Timing::default());
    assert!(md.contains("| late gain |"), "{md}");
    assert!(
        md.contains("| arm | Q + ASPL gain vs scripted | late gain |"),
        "{md}"
    );
}

#[test]
fn table2_comes_from_the_last_quarter_against_untrained_aspl() {
    let m = manifest(true, false);
    let r = compute_from(m.clone(), &runs(&m)).unwrap();
    // Checkpoints 0, 2 and 4: the last quarter (from game 3 on) holds only the last one.
    assert_eq!(
        r.table2_source,
        Table2Source::Eval {
            opponent: TeamKind::Aspl,
            from_games: GAMES,
            games_trained: GAMES
        }
    );
    assert_eq!(r.table2.len(), 8);
    for alg in 0..2 {
        let c = seeds().map(|s| counts(s, alg).map(f64::from));
        let want = [
            c.map(|[s, ss, ..]| 100.0 * ss / s),
            c.map(|[_, _, p, pc, _]| 100.0 * pc / p),
            c.map(|[s, _, p, _, col]| 100.0 * col / (s + p)),
            // 600 cycles of 0.1 s: one minute.
            c.map(|[.., col]| col),
        ];
        for (k, xs) in want.iter().enumerate() {
            let row = r
                .table2
                .iter()
                .find(|t| t.alg == alg && t.metric == TABLE2_METRICS[k])
                .unwrap();
            close(row.measured.as_ref().unwrap(), xs);
        }
    }
    let csv = String::from_utf8(table2_csv(&r)).unwrap();
    assert!(csv.starts_with("metric,algorithm,paper,seeds,mean,ci_low,ci_high,source\n"));
    assert!(csv.contains("\nshooting_success,aspl,82,3,"));
    assert!(csv.contains("\ncollisions_per_minute,q,,3,"));
    assert!(csv.lines().skip(1).all(|l| l.ends_with(",eval")));
    // ASPL shoots and passes better and collides less here: the paper's claims hold.
    for name in ["shooting success", "passing success", "collisions"] {
        let c = r
            .claims
            .iter()
            .find(|c| c.claim.contains(name))
            .unwrap_or_else(|| panic!("no claim on {name}"));
        assert_eq!(c.kind, ClaimKind::Paper);
        assert_eq!(c.verdict, Verdict::Reproduced, "{c:?}");
        assert!(
            c.measured
                .contains("frozen teams after 4 games vs untrained Q + ASPL"),
            "{}",
            c.measured
        );
    }
}

#[test]
fn learning_targets_are_checked_per_team_size() {
    let m = manifest(true, false);
    let r = compute_from(m.clone(), &runs(&m)).unwrap();
    let targets: Vec<&Claim> = r
        .claims
        .iter()
        .filter(|c| c.kind != ClaimKind::Paper)
        .collect();
    // Per size: ASPL's two gains, Q's two, ASPL against Q, the curve: 6; two sizes.
    assert_eq!(targets.len(), 12, "{targets:#?}");
    let find = |n: usize, needle: &str| {
        targets
            .iter()
            .find(|c| c.claim.starts_with(&format!("{n} v {n}")) && c.claim.contains(needle))
            .unwrap_or_else(|| panic!("no {needle} at {n}"))
    };
    let a = find(5, "ASPL's learning gain vs scripted");
    assert_eq!(
        (a.kind, a.verdict),
        (ClaimKind::Target, Verdict::Reproduced)
    );
    assert_eq!(a.verdict_label(), "met");
    let q = find(5, "pure Q's learning gain vs untrained");
    assert_eq!(
        (q.kind, q.verdict),
        (ClaimKind::Measurement, Verdict::NotReproduced)
    );
    // ASPL ends at 1 + wobble, Q at −0.5 + wobble: 1.5 ahead in every seed.
    let c = find(1, "beats pure Q's");
    assert_eq!(c.verdict, Verdict::Reproduced);
    assert!(c.measured.contains("ASPL − Q 1.50"), "{}", c.measured);
    // ASPL's training goals rise from b + k at block 1 to 4 + k at block 4 (2-game windows
    // in 4 games: the first 2 blocks against the last 2).
    let d = find(5, "does not fall");
    assert_eq!(d.verdict, Verdict::Reproduced);
    assert!(d.measured.contains("last − first 4.0"), "{}", d.measured);
    assert!(d.measured.contains("(3 of 3 seeds ≥ 0)"), "{}", d.measured);
}

#[test]
fn arms_are_compared_on_paired_seeds() {
    let m = manifest(true, true);
    let r = compute_from(m.clone(), &runs(&m)).unwrap();
    assert_eq!(r.arms.len(), 4, "2 sizes × 2 arms");
    let base = &r.arms[2];
    let v = &r.arms[3];
    assert_eq!((base.arm, base.team_size, v.arm, v.team_size), (0, 5, 1, 5));
    assert!(base.vs_base.is_none() && base.verdict.is_none());
    // The variant ends 1 + wobble above the base in every seed.
    close(v.vs_base.as_ref().unwrap(), &[1.0, 1.1, 0.95]);
    assert_eq!(v.verdict, Some(ArmVerdict::Better));
    close(
        v.finals[1].1.as_ref().unwrap(),
        &seeds().map(|s| diff(RunSpec { arm: 1, ..s }, 0, TeamKind::Aspl, GAMES)),
    );
    close(&v.train_first, &[3.0, 5.0, 7.0]);
    let csv = String::from_utf8(arms_csv(&r)).unwrap();
    let header = csv.lines().next().unwrap();
    assert_eq!(
        header,
        "arm,team_size,seeds,train_window_games,\
         aspl_gain_vs_scripted_mean,aspl_gain_vs_scripted_ci_low,aspl_gain_vs_scripted_ci_high,\
         aspl_late_gain_vs_scripted_mean,aspl_late_gain_vs_scripted_ci_low,\
         aspl_late_gain_vs_scripted_ci_high,\
         aspl_final_vs_scripted_mean,aspl_final_vs_scripted_ci_low,aspl_final_vs_scripted_ci_high,\
         aspl_final_vs_aspl_mean,aspl_final_vs_aspl_ci_low,aspl_final_vs_aspl_ci_high,\
         q_final_vs_scripted_mean,q_final_vs_scripted_ci_low,q_final_vs_scripted_ci_high,\
         aspl_train_first_goals_mean,aspl_train_first_goals_ci_low,aspl_train_first_goals_ci_high,\
         aspl_train_last_goals_mean,aspl_train_last_goals_ci_low,aspl_train_last_goals_ci_high,\
         aspl_final_vs_scripted_minus_base_mean,aspl_final_vs_scripted_minus_base_ci_low,\
         aspl_final_vs_scripted_minus_base_ci_high,verdict"
    );
    let rows: Vec<&str> = csv.lines().skip(1).collect();
    assert_eq!(rows.len(), 4);
    assert!(rows[3].starts_with("v,5,3,2,") && rows[3].ends_with(",better"));
    assert!(rows[2].starts_with("base,5,3,2,") && rows[2].ends_with(",,,,"));
    // A variant no different from the base is "no clear difference"; one worse, "worse".
    assert_eq!(
        ArmVerdict::of(&MeanCi::of(&[0.1, -0.1, 0.05]).unwrap()),
        ArmVerdict::NoClearDifference
    );
    assert_eq!(
        ArmVerdict::of(&MeanCi::of(&[-1.0, -1.1, -0.9]).unwrap()),
        ArmVerdict::Worse
    );
    assert_eq!(
        ArmVerdict::of(&MeanCi::of(&[5.0]).unwrap()),
        ArmVerdict::NoClearDifference
    );
    let md = markdown::markdown(&r, &runs(&m), &Timing::default());
    assert!(md.contains("## Arms") && md.contains("| `v` |"), "{md}");
    assert!(md.contains("plots/goals-v-size-05.png") && md.contains("plots/gain-v-size-05.png"));
}

#[test]
fn without_evaluation_the_report_falls_back_to_training() {
    let m = manifest(false, true);
    let rs = runs(&m);
    let r = compute_from(m.clone(), &rs).unwrap();
    assert!(r.learning_gain.is_empty() && r.gains.is_empty());
    assert_eq!(r.table2_source, Table2Source::Training { blocks: 1, of: 4 });
    // The last block: blue (ASPL on even seeds, Q on odd ones) shot 4 times at 50 %.
    let shoot = r
        .table2
        .iter()
        .find(|t| t.alg == 0 && t.metric == "shooting_success")
        .unwrap();
    assert_eq!(
        shoot.measured.unwrap().n,
        2,
        "only the seeds ASPL played blue"
    );
    assert!((shoot.measured.unwrap().mean - 50.0).abs() < 1e-9);
    // Blue's one collision in a game of 100 cycles (10 s) is 6 a minute; yellow has none.
    let per_min = r
        .table2
        .iter()
        .find(|t| t.alg == 0 && t.metric == "collisions_per_minute")
        .unwrap();
    assert!(
        (per_min.measured.unwrap().mean - 4.0).abs() < 1e-9,
        "{per_min:?}"
    );
    assert!(
        String::from_utf8(table2_csv(&r))
            .unwrap()
            .contains(",training\n")
    );
    // Only the curve target remains; the arms have training columns only.
    let targets: Vec<&Claim> = r
        .claims
        .iter()
        .filter(|c| c.kind != ClaimKind::Paper)
        .collect();
    assert_eq!(targets.len(), 2);
    assert!(targets.iter().all(|c| c.claim.contains("does not fall")));
    assert!(
        r.arms
            .iter()
            .all(|a| a.gain.is_none() && a.vs_base.is_none())
    );
    let header = String::from_utf8(arms_csv(&r)).unwrap();
    assert!(
        header.starts_with("arm,team_size,seeds,train_window_games,aspl_train_first_goals_mean,")
    );
    let md = markdown::markdown(&r, &rs, &Timing::default());
    assert!(
        md.contains("**Fallback:**") && !md.contains("## Learning gain"),
        "{md}"
    );
}

#[test]
fn the_report_names_the_games_of_the_two_ends() {
    let mut m = manifest(true, false);
    let plain = compute_from(m.clone(), &runs(&m)).unwrap();
    let md = markdown::markdown(&plain, &runs(&m), &Timing::default());
    assert!(md.contains("played 2 greedy games of 300 cycles"), "{md}");
    assert!(md.contains("(the checkpoint after 4 games, 2 games of 300 cycles in all)"));
    m.eval.ends_games = 6;
    let r = compute_from(m.clone(), &runs(&m)).unwrap();
    let md = markdown::markdown(&r, &runs(&m), &Timing::default());
    assert!(
        md.contains(
            "played 2 greedy games (6 at game 0 and at the end, the two the gain is read from) \
             of 300 cycles"
        ),
        "{md}"
    );
    // Table 2 comes from the last checkpoint, the end: its 6 games.
    assert!(md.contains("(the checkpoint after 4 games, 6 games of 300 cycles in all)"));
    // The gain reads the rows' per-game figures, whatever their games.
    assert_eq!(gain_csv(&r), gain_csv(&plain));
}

#[test]
fn the_same_runs_give_the_same_bytes() {
    let m = manifest(true, true);
    let a = compute_from(m.clone(), &runs(&m)).unwrap();
    let b = compute_from(m.clone(), &runs(&m)).unwrap();
    assert_eq!(gain_csv(&a), gain_csv(&b));
    assert_eq!(learning_gain_csv(&a), learning_gain_csv(&b));
    assert_eq!(arms_csv(&a), arms_csv(&b));
    assert_eq!(seeds_csv(&a), seeds_csv(&b));
    assert_eq!(table2_csv(&a), table2_csv(&b));
}

#[test]
fn table2_pools_the_counts_of_every_checkpoint_it_spans() {
    let m = manifest(true, false);
    let mut run = runs(&m).remove(0);
    let k = run.spec.seed_index;
    // ASPL's row at game 2 against the untrained team now scored none of its shots.
    for e in run.eval.iter_mut() {
        if e.kind == TeamKind::Aspl && e.opponent == TeamKind::Aspl && e.games_trained == 2 {
            e.shots_scored = 0;
        }
    }
    let one = table2_eval_figures(&run, 0, TeamKind::Aspl, GAMES, GAMES);
    let both = table2_eval_figures(&run, 0, TeamKind::Aspl, 2, GAMES);
    let shots = f64::from(10 + k);
    assert_eq!(one[0], Some(100.0 * 8.0 / shots));
    assert_eq!(both[0], Some(100.0 * 8.0 / (2.0 * shots)));
    // Two checkpoints of one minute each: the same collisions per minute.
    assert_eq!(one[3], both[3]);
    assert_eq!(
        table2_eval_figures(&run, 0, TeamKind::Random, 0, GAMES),
        [None; 4],
        "no rows against that opponent"
    );
}

#[test]
fn runs_that_do_not_fit_the_manifest_are_refused() {
    let m = manifest(true, false);
    let mut rs = runs(&m);
    rs.pop();
    let e = compute_from(m.clone(), &rs).unwrap_err().to_string();
    assert!(e.contains("size-05-seed-2") && e.contains("0 times"), "{e}");
    let mut rs = runs(&m);
    rs[0].eval.retain(|e| e.games_trained != 2);
    let e = compute_from(m.clone(), &rs).unwrap_err().to_string();
    assert!(
        e.contains("size-01-seed-0") && e.contains("eval.csv") && e.contains("after 2 games"),
        "{e}"
    );
    let mut rs = runs(&m);
    rs[1].eval[0].kind = TeamKind::Random;
    let e = compute_from(m, &rs).unwrap_err().to_string();
    assert!(
        e.contains("size-01-seed-1") && e.contains("expected `aspl`"),
        "{e}"
    );
}

#[test]
fn training_windows_fit_the_run() {
    let mut m = manifest(false, false);
    let w = |m: &Manifest| {
        let t = training_window(m);
        (t.blocks, t.games)
    };
    assert_eq!(w(&m), (2, 2), "4 games of 1: half the run");
    (m.games, m.block) = (1000, 20);
    assert_eq!(w(&m), (5, 100));
    (m.games, m.block) = (30, 20);
    assert_eq!(w(&m), (1, 20), "two blocks, the last of 10 games");
    (m.games, m.block) = (5, 20);
    assert_eq!(w(&m), (1, 5), "one block: both windows are it");
}

#[test]
fn every_run_has_its_own_row_and_the_arms_their_paired_differences() {
    let m = manifest(true, true);
    let rs = runs(&m);
    let r = compute_from(m.clone(), &rs).unwrap();
    assert_eq!(r.seeds.len(), 12, "2 arms × 2 sizes × 3 seeds");
    let row = |arm: usize, k: u32| {
        r.seeds
            .iter()
            .find(|x| {
                x.spec
                    == RunSpec {
                        arm,
                        ..RunSpec::base(5, k)
                    }
            })
            .unwrap()
    };
    let scripted = TeamKind::Scripted;
    let gain = SeedFigure::Gain {
        alg: 0,
        opponent: scripted,
    };
    let lead = SeedFigure::Lead { opponent: scripted };
    let change = SeedFigure::TrainChange { alg: 0 };
    for k in 0..3 {
        let w = [0.0, 0.1, -0.05][k as usize];
        let (b, v) = (row(0, k), row(1, k));
        // ASPL rises 0.25 a game over 4 games; the variant ends 1 + wobble higher.
        assert!((b.get(&m, gain).unwrap() - 1.0).abs() < 1e-9);
        assert!((v.get(&m, gain).unwrap() - (2.0 + w)).abs() < 1e-9);
        let start = SeedFigure::Start {
            alg: 0,
            opponent: scripted,
        };
        assert!((b.get(&m, start).unwrap() - w).abs() < 1e-9);
        // At the end ASPL is at 1 + w, Q at −0.5 + w.
        assert!((b.get(&m, lead).unwrap() - 1.5).abs() < 1e-9);
        // Training windows of 2 blocks: (1 + k) + (2 + k), then (3 + k) + (4 + k).
        let first = b.get(&m, SeedFigure::TrainFirst { alg: 0 }).unwrap();
        assert!((first - f64::from(3 + 2 * k)).abs() < 1e-9);
        assert!((b.get(&m, change).unwrap() - 4.0).abs() < 1e-9);
    }
    let csv = String::from_utf8(seeds_csv(&r)).unwrap();
    let mut lines = csv.lines();
    let header = lines.next().unwrap();
    assert!(
        header.starts_with(
            "arm,team_size,seed_index,seed,aspl_side,q_side,aspl_start_vs_scripted,\
             aspl_final_vs_scripted,aspl_gain_vs_scripted,aspl_start_vs_aspl,"
        ),
        "{header}"
    );
    assert!(
        header.contains(",q_gain_vs_scripted,")
            && header.contains(",aspl_minus_q_final_vs_scripted,")
    );
    assert!(
        header.ends_with(",q_train_last_minus_first_goals"),
        "{header}"
    );
    let rows: Vec<&str> = lines.collect();
    assert_eq!(rows.len(), 12);
    // Seed index 1 swaps the sides; the variant's gain is 2.1 there.
    let v5 = rows
        .iter()
        .find(|l| l.starts_with(&format!("v,5,1,{},yellow,blue,", m.base_seed + 1)))
        .unwrap_or_else(|| panic!("{csv}"));
    let cols: Vec<&str> = header.split(',').collect();
    let at = |line: &str, name: &str| {
        let i = cols.iter().position(|c| *c == name).unwrap();
        line.split(',').nth(i).unwrap().to_string()
    };
    assert_eq!(at(v5, "aspl_gain_vs_scripted"), "2.100");
    assert_eq!(at(v5, "aspl_train_first_goals"), "5.000");
    assert_eq!(at(v5, "q_gain_vs_scripted"), "0.000");
    let md = markdown::markdown(&r, &rs, &Timing::default());
    let section = md
        .split("## Per seed")
        .nth(1)
        .unwrap_or_else(|| panic!("{md}"));
    let seeds_line = format!(
        "### 5 v 5 (seeds {}, {}, {})",
        m.base_seed,
        m.base_seed + 1,
        m.base_seed + 2
    );
    assert!(section.contains(&seeds_line), "{section}");
    let five = section.split(&seeds_line).nth(1).unwrap();
    let paired = five
        .lines()
        .find(|l| l.starts_with("| `v` − base |"))
        .unwrap_or_else(|| panic!("{five}"));
    // The paired gain: 1.0, 1.1, 0.95 above the base, an interval above zero.
    let (mean, h) = by_hand(&[1.0, 1.1, 0.95]);
    assert!(
        paired.contains(&format!("**{mean:.2} ± {h:.2}**")),
        "{paired}"
    );
    let base_line = five.lines().find(|l| l.starts_with("| `base` |")).unwrap();
    // The base's start: the seeds' wobbles, in seed order.
    assert!(base_line.contains("(0.00, 0.10, -0.05)"), "{base_line}");
    // Its gain of 1 in every seed has no spread: an interval of zero width, above zero.
    assert!(
        base_line.contains("**1.00 ± 0.00** (1.00, 1.00, 1.00)"),
        "{base_line}"
    );
    // Without evaluation only the training figures remain.
    let m = manifest(false, false);
    let r = compute_from(m.clone(), &runs(&m)).unwrap();
    let header = String::from_utf8(seeds_csv(&r)).unwrap();
    assert!(header.starts_with(
        "arm,team_size,seed_index,seed,aspl_side,q_side,aspl_train_first_goals,\
         aspl_train_last_goals,aspl_train_last_minus_first_goals,q_train_first_goals,"
    ));
    assert_eq!(table_figures(&m), vec![SeedFigure::TrainChange { alg: 0 }]);
}
