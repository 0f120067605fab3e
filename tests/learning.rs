//! Learning works, measured the way that cannot be fooled (SPEC section 7): the learning
//! team's tables are frozen before and after training and play greedy games against a fixed
//! opponent on held-out seeds. A team that never trained has the same frozen tables at both
//! checkpoints, so its gain is exactly zero and these tests fail for it. The figures the
//! margins were set from are in the comments (release and test builds give the same bits).

mod common;

use aspl_soccer::logic::config::TeamKind;
use aspl_soccer::logic::pitch::Team;
use aspl_soccer::run::{EvalOptions, EvalRow, RunOptions, simulate};

/// Trains `blue` against `yellow` for `games` games of `cycles` cycles (seed `seed`) and
/// returns, for each of `opponents` in order, blue's checkpoint rows against it: before
/// training and after it.
fn frozen_before_after(
    size: usize,
    blue: TeamKind,
    yellow: TeamKind,
    games: u32,
    cycles: u32,
    seed: u64,
    opponents: &[TeamKind],
    eval_cycles: u32,
) -> Vec<(EvalRow, EvalRow)> {
    let c = common::config(size, blue, yellow, cycles, seed);
    let r = simulate(&RunOptions {
        eval: EvalOptions {
            every: games,
            games: 40,
            ends_games: 0,
            cycles: eval_cycles,
            seed: 99,
            opponents: opponents.to_vec(),
        },
        ..common::options(c, games, "unused".into())
    })
    .unwrap();
    opponents
        .iter()
        .map(|&opponent| {
            let rows: Vec<EvalRow> = r
                .eval
                .iter()
                .filter(|e| e.team == Team::Blue && e.opponent == opponent)
                .cloned()
                .collect();
            assert_eq!(
                rows.len(),
                2,
                "checkpoints at game 0 and game {games} against {opponent:?}"
            );
            assert_eq!((rows[0].games_trained, rows[1].games_trained), (0, games));
            (rows[0].clone(), rows[1].clone())
        })
        .collect()
}

#[test]
fn trained_aspl_beats_its_untrained_self_at_3v3() {
    // ASPL against pure Q at 3 v 3, 200 games of 1000 cycles, seeds 21 to 23; then 40 frozen
    // games of 600 cycles against `scripted` and 40 against an untrained ASPL team. Measured
    // on the default (greedy pessimism 2.0, docs/ABLATIONS.md round 27): gains against
    // scripted 1.05, 0.45, 0.20 (mean 0.57) and against the untrained team 0.725, 0.70, 0.225
    // (mean 0.55); seeds 24 to 26, not used to set the margin, gave 0.525, 0.475, 1.475 and
    // 0.875, 0.70, 2.95. A team that never trained gains exactly 0 against both and fails.
    //
    // Until round 27 this test trained 5 v 5 for 120 games (gains 0.30, -0.375, 1.425 on
    // greedy pessimism 1.0). With 2.0 the same seeds gave -1.225, -0.225, -0.575: at that
    // budget the sterner greedy choice keeps the team near its untrained play, and the few
    // actions it trusts early do not help; over 1000 games of 3000 cycles it is the steadier
    // learner (rounds 23-26).
    let gains: Vec<(f64, f64)> = std::thread::scope(|s| {
        let runs: Vec<_> = [21, 22, 23]
            .map(|seed| {
                s.spawn(move || {
                    frozen_before_after(
                        3,
                        TeamKind::Aspl,
                        TeamKind::Q,
                        200,
                        1000,
                        seed,
                        &[TeamKind::Scripted, TeamKind::Aspl],
                        600,
                    )
                })
            })
            .into_iter()
            .collect();
        runs.into_iter()
            .map(|h| {
                let gain = |(before, after): &(EvalRow, EvalRow)| {
                    after.goal_diff_per_game - before.goal_diff_per_game
                };
                let rows = h.join().unwrap();
                (gain(&rows[0]), gain(&rows[1]))
            })
            .collect()
    });
    let mean = |f: fn(&(f64, f64)) -> f64| gains.iter().map(f).sum::<f64>() / gains.len() as f64;
    let (scripted, untrained) = (mean(|g| g.0), mean(|g| g.1));
    eprintln!(
        "3 v 3 gains per seed (against scripted, against untrained ASPL) {gains:?}, means \
         {scripted:.3}, {untrained:.3}"
    );
    assert!(
        scripted >= 0.25 && untrained >= 0.25,
        "frozen goal difference per game gained {gains:?} (means {scripted:.2} against scripted, \
         {untrained:.2} against the untrained team) over the untrained tables"
    );
}

#[test]
fn pure_q_learns_to_beat_its_untrained_self() {
    // Untrained pure Q plays uniformly at random. 1 v 1 against random, 300 games of 300
    // cycles (seed 23), then 40 frozen games of 300 cycles against random (seed 99).
    // Measured: 43 : 40 before, 93 : 30 after (79 : 29 with greedy pessimism 1.0, before
    // docs/ABLATIONS.md round 27; 36 : 36 and 84 : 19 before the simulation's maths went
    // through libm, issue 13; 32 : 36 and 90 : 35 before issue 11's fresh physics world). An
    // untrained table is the same at both checkpoints and fails both conditions.
    let (before, after) = frozen_before_after(
        1,
        TeamKind::Q,
        TeamKind::Random,
        300,
        300,
        23,
        &[TeamKind::Random],
        300,
    )
    .remove(0);
    eprintln!(
        "pure Q 1 v 1: {}:{} untrained, {}:{} trained",
        before.goals_for, before.goals_against, after.goals_for, after.goals_against
    );
    assert!(
        2 * after.goals_for >= 3 * before.goals_for.max(1)
            && after.goal_diff_per_game >= before.goal_diff_per_game + 1.0,
        "trained {}:{}, untrained {}:{}",
        after.goals_for,
        after.goals_against,
        before.goals_for,
        before.goals_against
    );
}
