//! Same seed and config, same results, bit for bit; different seeds differ.

mod common;

use aspl_soccer::logic::config::TeamKind;
use aspl_soccer::run::{Summary, simulate};

fn play(seed: u64) -> (Summary, Vec<String>, String) {
    let c = common::config(3, TeamKind::Aspl, TeamKind::Q, 200, seed);
    let opts = common::options(c.clone(), 8, "unused".into());
    let r = simulate(&opts).unwrap();
    let policies = r
        .policies
        .iter()
        .flatten()
        .map(|p| p.to_json(&c.state))
        .collect();
    let mut s = r.summary;
    s.wall_seconds = 0.0;
    s.cycles_per_second = 0.0;
    let games = format!("{:?}", r.games);
    (s, policies, games)
}

#[test]
fn same_seed_same_results_bit_for_bit() {
    let a = play(11);
    let b = play(11);
    assert_eq!(a.0, b.0);
    assert_eq!(a.1, b.1, "policy files identical");
    assert_eq!(a.2, b.2, "every game report identical");
}

#[test]
fn different_seeds_differ() {
    let a = play(11);
    let b = play(12);
    assert_ne!(a.2, b.2);
    assert_ne!(a.1, b.1);
}
