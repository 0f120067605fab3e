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
/// returns blue's checkpoint rows against `opponent`: before training and after it.
fn frozen_before_after(
    size: usize,
    blue: TeamKind,
    yellow: TeamKind,
    games: u32,
    cycles: u32,
    seed: u64,
    opponent: TeamKind,
    eval_cycles: u32,
) -> (EvalRow, EvalRow) {
    let c = common::config(size, blue, yellow, cycles, seed);
    let r = simulate(&RunOptions {
        eval: EvalOptions {
            every: games,
            games: 40,
            cycles: eval_cycles,
            seed: 99,
            opponents: vec![opponent],
        },
        ..common::options(c, games, "unused".into())
    })
    .unwrap();
    let blue_rows: Vec<EvalRow> = r
        .eval
        .into_iter()
        .filter(|e| e.team == Team::Blue)
        .collect();
    assert_eq!(blue_rows.len(), 2, "checkpoints at game 0 and game {games}");
    assert_eq!(
        (blue_rows[0].games_trained, blue_rows[1].games_trained),
        (0, games)
    );
    (blue_rows[0].clone(), blue_rows[1].clone())
}

#[test]
fn trained_aspl_beats_its_untrained_self_at_5v5() {
    // ASPL against pure Q, 120 games of 1000 cycles, seeds 21 to 23; then 40 frozen games of
    // 600 cycles against an untrained ASPL team. Measured (every game in a fresh physics
    // world, issue 11): gains 0.45, 1.15, 0.275, mean 0.625 (before that change: 1.1, 2.5,
    // 0.1, mean 1.23). Since the simulation's maths went through libm (the same bits natively
    // and in wasm, issue 13), the same seeds give 0.30, -0.375, 1.425, mean 0.45; seeds 24 to
    // 26 gave 0.525, 0.55, -0.5, and 300 games instead of 120 gave 0.9, -0.5, 0.85 on 21 to
    // 23. At this scale the gain is small beside the spread between seeds (over 1000 games
    // of 3000 cycles it is +2.5 a game and significant, docs/ABLATIONS.md round 13), so the
    // margin is 0.25: a team that never trained gains exactly 0 and fails.
    let gains: Vec<f64> = std::thread::scope(|s| {
        let runs: Vec<_> = [21, 22, 23]
            .map(|seed| {
                s.spawn(move || {
                    frozen_before_after(
                        5,
                        TeamKind::Aspl,
                        TeamKind::Q,
                        120,
                        1000,
                        seed,
                        TeamKind::Aspl,
                        600,
                    )
                })
            })
            .into_iter()
            .collect();
        runs.into_iter()
            .map(|h| {
                let (before, after) = h.join().unwrap();
                assert_eq!(before.opponent, TeamKind::Aspl);
                after.goal_diff_per_game - before.goal_diff_per_game
            })
            .collect()
    });
    let mean = gains.iter().sum::<f64>() / gains.len() as f64;
    eprintln!("5 v 5 gains per seed {gains:?}, mean {mean:.3}");
    assert!(
        mean >= 0.25,
        "frozen goal difference per game gained {gains:?} (mean {mean:.2}) over the untrained tables"
    );
}

#[test]
fn pure_q_learns_to_beat_its_untrained_self() {
    // Untrained pure Q plays uniformly at random. 1 v 1 against random, 300 games of 300
    // cycles (seed 23), then 40 frozen games of 300 cycles against random (seed 99).
    // Measured: 43 : 40 before, 79 : 29 after (36 : 36 and 84 : 19 before the simulation's
    // maths went through libm, issue 13; 32 : 36 and 90 : 35 before issue 11's fresh physics
    // world). An untrained table is the same at both checkpoints and fails both conditions.
    let (before, after) = frozen_before_after(
        1,
        TeamKind::Q,
        TeamKind::Random,
        300,
        300,
        23,
        TeamKind::Random,
        300,
    );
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
