//! Learning works: after a few hundred short games a trained ASPL team beats a random team by
//! a clear margin at 1 v 1 and 5 v 5, the 1 v 1 learning curve rises, and trained pure Q beats
//! its untrained self. The figures these margins were set from are in the README.

mod common;

use aspl_soccer::logic::config::TeamKind;
use aspl_soccer::run::{CurveRow, RunOptions, run, simulate};

fn goals(curve: &[CurveRow], blocks: std::ops::Range<usize>) -> u32 {
    curve[blocks].iter().map(|r| r.blue_goals).sum()
}

/// Trains `blue` against random for 300 games of 300 cycles (seed 21), then plays the frozen
/// policy against random for `eval_games` games (seed 99). Returns the training curve (blocks
/// of 50 games) and the evaluation's (blue, yellow) goals.
fn train_then_eval(size: usize, blue: TeamKind, eval_games: u32) -> (Vec<CurveRow>, u32, u32) {
    let dir = tempfile::tempdir().unwrap();
    let c = common::config(size, blue, TeamKind::Random, 300, 21);
    let trained = run(&RunOptions {
        block: 50,
        ..common::options(c.clone(), 300, dir.path().to_path_buf())
    })
    .unwrap();
    let eval = RunOptions {
        load: [Some(dir.path().join("blue.policy.json")), None],
        learn: false,
        config: aspl_soccer::SimConfig { seed: 99, ..c },
        ..common::options(Default::default(), eval_games, dir.path().join("eval"))
    };
    let s = run(&eval).unwrap().summary;
    (trained.curve, s.blue.stats.goals, s.yellow.stats.goals)
}

#[test]
fn trained_aspl_beats_random_at_1v1_and_its_curve_rises() {
    // Measured (release build, same seeds): trained 204 : 25; goals per 50 training games
    // 67, 109, 117, 130, 171, 150.
    let (curve, b, y) = train_then_eval(1, TeamKind::Aspl, 40);
    assert!(
        b >= 2 * y.max(1) && b >= 40,
        "trained aspl {b} : {y} random"
    );
    let (first, last) = (goals(&curve, 0..2), goals(&curve, 4..6));
    assert!(
        last as f64 >= 1.3 * first as f64,
        "first 100 games {first} goals, last 100 {last}"
    );
}

#[test]
fn trained_aspl_beats_random_at_5v5() {
    // Measured (release build, same seeds): trained 125 : 39, untrained 124 : 32.
    let (_, b, y) = train_then_eval(5, TeamKind::Aspl, 100);
    assert!(
        2 * b >= 3 * y && b >= y + 25,
        "trained aspl {b} : {y} random"
    );
}

#[test]
fn pure_q_learns_to_beat_its_untrained_self() {
    // Untrained pure Q plays uniformly at random; after training it must score clearly more
    // than its untrained self against the same opponent and seed.
    let c = common::config(1, TeamKind::Q, TeamKind::Random, 300, 23);
    let before = simulate(&RunOptions {
        learn: false,
        ..common::options(c.clone(), 40, "unused".into())
    })
    .unwrap()
    .summary;
    let dir = tempfile::tempdir().unwrap();
    run(&common::options(c.clone(), 300, dir.path().to_path_buf())).unwrap();
    let eval = RunOptions {
        load: [Some(dir.path().join("blue.policy.json")), None],
        learn: false,
        ..common::options(c, 40, dir.path().join("eval"))
    };
    let after = run(&eval).unwrap().summary;
    assert!(
        after.blue.stats.goals >= 2 * before.blue.stats.goals.max(1),
        "trained {}:{}, untrained {}:{}",
        after.blue.stats.goals,
        after.yellow.stats.goals,
        before.blue.stats.goals,
        before.yellow.stats.goals
    );
}
