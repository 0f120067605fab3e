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

/// The fingerprint (`aspl-soccer fingerprint`, the browser test's cross-build check) is the
/// same for one plan, tells seeds apart and says where two runs part.
#[test]
fn a_fingerprint_repeats_and_tells_seeds_apart() {
    use aspl_soccer::sim::{Fingerprint, FingerprintPlan};
    let plan = |seed| FingerprintPlan::new(2, 2, 150, seed, 50);
    let a = Fingerprint::of(&plan(5)).unwrap();
    let b = Fingerprint::of(&plan(5)).unwrap();
    assert_eq!(a, b);
    assert_eq!(a.cycles, 300);
    let at: Vec<u64> = a.checkpoints.iter().map(|c| c.cycle).collect();
    assert_eq!(at, [50, 100, 150, 200, 250, 300]);
    assert_eq!(a.hash.len(), 16);
    assert_eq!(a.first_difference(&b), None);
    let c = Fingerprint::of(&plan(6)).unwrap();
    assert_ne!(a.hash, c.hash);
    // Seeds 5 and 6 play different noise from the first cycle on.
    assert_eq!(a.first_difference(&c).map(|c| c.cycle), Some(50));
    // A bad plan is the config's error, not a panic.
    let mut bad = plan(5);
    bad.config.blue.size = 0;
    let e = Fingerprint::of(&bad).unwrap_err().to_string();
    assert!(e.contains("size"), "{e}");
}

/// glam runs its scalar code natively, as it does in wasm (rapier's `enhanced-determinism`
/// sets glam's `scalar-math`; with SIMD, `Vec4` would be 16-byte aligned): the same operations
/// in the same order on both targets.
#[test]
fn glam_is_scalar_as_in_the_browser() {
    assert_eq!(std::mem::align_of::<bevy::math::Vec4>(), 4);
}
