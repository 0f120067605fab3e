//! The golden run: a seeded training run's files hash to the committed values in
//! `tests/golden/run.hashes`. Any change of behaviour (a rule, a default, the order of two
//! random draws) changes them, so it is a deliberate, reviewed update of that file, never
//! silent drift. To accept a change: `ASPL_UPDATE_GOLDEN=1 cargo test --test golden`, and say
//! in the commit why the results moved.

mod common;

use std::path::Path;

use aspl_soccer::logic::config::TeamKind;
use aspl_soccer::run::{EvalOptions, run};

const HASHES: &str = "tests/golden/run.hashes";

fn hash(bytes: &[u8]) -> String {
    blake3::hash(bytes).to_hex().to_string()
}

/// The run's files and their hashes, `summary.json` without its wall-clock fields.
fn golden_run(out: &Path) -> String {
    let c = common::config(3, TeamKind::Aspl, TeamKind::Q, 200, 17);
    let mut opts = common::options(c, 6, out.to_path_buf());
    opts.block = 2;
    opts.eval = EvalOptions {
        every: 3,
        games: 2,
        cycles: 100,
        ..EvalOptions::default()
    };
    run(&opts).unwrap();
    let mut lines = Vec::new();
    for f in [
        "curve.csv",
        "eval.csv",
        "blue.policy.json",
        "yellow.policy.json",
    ] {
        let bytes = std::fs::read(out.join(f)).unwrap();
        lines.push(format!("{}  {f}", hash(&bytes)));
    }
    let mut summary: serde_json::Value =
        serde_json::from_slice(&std::fs::read(out.join("summary.json")).unwrap()).unwrap();
    for wall in ["wall_seconds", "cycles_per_second", "eval_seconds"] {
        summary.as_object_mut().unwrap().remove(wall);
    }
    let text = serde_json::to_string_pretty(&summary).unwrap();
    lines.push(format!(
        "{}  summary.json (without wall-clock fields)",
        hash(text.as_bytes())
    ));
    lines.join("\n") + "\n"
}

#[test]
fn a_seeded_run_hashes_to_the_committed_values() {
    let dir = tempfile::tempdir().unwrap();
    let got = golden_run(&dir.path().join("run"));
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join(HASHES);
    if std::env::var_os("ASPL_UPDATE_GOLDEN").is_some() {
        std::fs::write(&path, &got).unwrap();
        return;
    }
    let want = std::fs::read_to_string(&path).unwrap_or_default();
    assert_eq!(
        got, want,
        "the golden run's results moved (see {HASHES}); if the change is meant, rerun with \
         ASPL_UPDATE_GOLDEN=1 and say why in the commit"
    );
}
