//! Learning works: trained teams beat untrained or random ones by a clear margin.

mod common;

use aspl_soccer::logic::config::TeamKind;
use aspl_soccer::run::{RunOptions, run, simulate};

/// Trains `blue` against random for `games` short games, then evaluates the frozen policy
/// against random; returns (blue goals, yellow goals) of the evaluation.
fn train_then_eval(size: usize, blue: TeamKind, games: u32, eval_games: u32, seed: u64) -> (u32, u32) {
    let dir = tempfile::tempdir().unwrap();
    let c = common::config(size, blue, TeamKind::Random, 300, seed);
    run(&common::options(c.clone(), games, dir.path().to_path_buf())).unwrap();
    let eval = RunOptions {
        load: [Some(dir.path().join("blue.policy.json")), None],
        learn: false,
        ..common::options(c, eval_games, dir.path().join("eval"))
    };
    let s = run(&eval).unwrap().summary;
    (s.blue.goals, s.yellow.goals)
}

#[test]
fn aspl_beats_random_at_1v1() {
    let (b, y) = train_then_eval(1, TeamKind::Aspl, 200, 40, 21);
    assert!(b >= 3 * y.max(1) && b >= 20, "aspl {b} : {y} random");
}

#[test]
fn aspl_beats_random_at_5v5() {
    let (b, y) = train_then_eval(5, TeamKind::Aspl, 200, 40, 22);
    assert!(b >= 3 * y.max(1) && b >= 20, "aspl {b} : {y} random");
}

#[test]
fn pure_q_learns_to_beat_random() {
    // Untrained pure Q plays uniformly at random; after training it must score clearly more
    // than its untrained self against the same opponent and seed.
    let c = common::config(1, TeamKind::Q, TeamKind::Random, 300, 23);
    let before = simulate(&RunOptions {
        learn: false,
        ..common::options(c, 40, "unused".into())
    })
    .unwrap()
    .summary;
    let (after_b, after_y) = train_then_eval(1, TeamKind::Q, 300, 40, 23);
    assert!(
        after_b >= 2 * before.blue.goals.max(1) && after_b > after_y,
        "trained {after_b}:{after_y}, untrained {}:{}",
        before.blue.goals,
        before.yellow.goals
    );
}
