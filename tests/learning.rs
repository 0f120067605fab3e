//! Learning works: the learning curves rise, and trained teams beat untrained ones.
//!
//! What these tests hold, measured on this machine (see the README's "What is true"):
//! at 1 v 1 an ASPL team with the neutral parameters of SPEC 6 already beats a random team
//! by far, and short training does not yet make its greedy policy better than those neutral
//! parameters; at 5 v 5 neither beats random clearly. So the learning itself is tested by the
//! rise of the training curve and by pure Q against its untrained self.

mod common;

use aspl_soccer::logic::config::TeamKind;
use aspl_soccer::run::{RunOptions, run, simulate};

fn goals(curve: &[aspl_soccer::run::CurveRow], blocks: std::ops::Range<usize>) -> (u32, u32) {
    curve[blocks]
        .iter()
        .fold((0, 0), |(b, y), r| (b + r.blue_goals, y + r.yellow_goals))
}

#[test]
fn aspl_learning_curve_rises_at_1v1() {
    // 1000 games of 200 cycles against random, goals summed every 100 games.
    let c = common::config(1, TeamKind::Aspl, TeamKind::Random, 200, 21);
    let opts = RunOptions {
        block: 100,
        ..common::options(c, 1000, "unused".into())
    };
    let r = simulate(&opts).unwrap();
    let (first, _) = goals(&r.curve, 0..2);
    let (last, _) = goals(&r.curve, 8..10);
    assert!(
        last as f64 >= 1.5 * first as f64,
        "first 200 games {first}, last 200 games {last}"
    );
}

#[test]
fn aspl_with_neutral_parameters_beats_random_at_1v1() {
    // At 5 v 5 it does not (about even, measured): see the README's "What is true".
    let c = common::config(1, TeamKind::Aspl, TeamKind::Random, 300, 31);
    let s = simulate(&RunOptions {
        learn: false,
        ..common::options(c, 20, "unused".into())
    })
    .unwrap()
    .summary;
    let (b, y) = (s.blue.goals, s.yellow.goals);
    assert!(b >= 3 * y.max(1) && b >= 20, "aspl {b} : {y} random");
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
        after.blue.goals >= 2 * before.blue.goals.max(1),
        "trained {}:{}, untrained {}:{}",
        after.blue.goals,
        after.yellow.goals,
        before.blue.goals,
        before.yellow.goals
    );
}
