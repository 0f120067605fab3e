//! `aspl-soccer merge`: combine the folders of an experiment's shards into one.
//!
//! Every folder must hold the same manifest. A finished run is copied (its `summary.json`
//! last, like the trainer writes it) unless the destination has it already; a run finished
//! in two folders must have the same `curve.csv` in both, or the merge stops: the runs are
//! deterministic, so a difference means different builds or a corrupted folder. Nothing in
//! the destination is overwritten except the unfinished leftovers of a run that is copied.

use std::fs;
use std::path::{Path, PathBuf};

use super::execute::copy_run;
use super::report::{self, Report};
use super::{
    ExperimentError, Manifest, RunState, Timing, claim_experiment_dir, clear_unfinished, file_err,
    io_err, run_dir, run_state,
};

/// What `merge` did.
#[derive(Clone, Debug)]
pub struct MergeOutcome {
    /// Runs copied into the destination.
    pub copied: usize,
    /// Runs the destination already had.
    pub present: usize,
    /// Runs finished in no folder.
    pub missing: Vec<String>,
    /// The report, written when every run is there.
    pub report: Option<Report>,
}

fn same_path(a: &Path, b: &Path) -> bool {
    match (fs::canonicalize(a), fs::canonicalize(b)) {
        (Ok(x), Ok(y)) => x == y,
        _ => false,
    }
}

fn read(path: &Path) -> Result<Vec<u8>, ExperimentError> {
    fs::read(path).map_err(io_err("cannot read", path))
}

/// Merges the experiment folders `shards` into `out`, then writes the report if every run
/// is finished.
pub fn merge(shards: &[PathBuf], out: &Path) -> Result<MergeOutcome, ExperimentError> {
    let Some(first) = shards.first() else {
        return Err(ExperimentError::Invalid(
            "merge: give at least one shard folder".into(),
        ));
    };
    let m = Manifest::load(first)?;
    for s in &shards[1..] {
        m.ensure_same(&Manifest::load(s)?, s)?;
    }
    claim_experiment_dir(out, &m)?;
    let sources: Vec<&PathBuf> = shards.iter().filter(|s| !same_path(s, out)).collect();
    let (mut copied, mut present) = (0, 0);
    let mut missing = Vec::new();
    for r in m.runs() {
        let mut finished = Vec::new();
        for s in &sources {
            if let RunState::Finished(_) = run_state(s, &m, r)? {
                finished.push(run_dir(s, &m, r));
            }
        }
        let here = run_dir(out, &m, r);
        let out_state = run_state(out, &m, r)?;
        let done = matches!(out_state, RunState::Finished(_));
        let mut reference = done.then(|| here.clone());
        for src in &finished {
            let Some(refdir) = &reference else {
                reference = Some(src.clone());
                continue;
            };
            if read(&refdir.join("curve.csv"))? != read(&src.join("curve.csv"))? {
                return Err(file_err(
                    &src.join("curve.csv"),
                    format!(
                        "differs from {}: the same run gave different results (different builds?)",
                        refdir.join("curve.csv").display()
                    ),
                ));
            }
        }
        if done {
            present += 1;
            continue;
        }
        let Some(src) = finished.first() else {
            missing.push(r.name_in(&m));
            continue;
        };
        if let RunState::Unfinished(_) = out_state {
            clear_unfinished(&here)?;
        }
        copy_run(src, &here)?;
        copied += 1;
    }
    let mut timing = Timing::load(out)?;
    for s in &sources {
        for sess in Timing::load(s)?.sessions {
            if !timing.sessions.contains(&sess) {
                timing.sessions.push(sess);
            }
        }
    }
    if !timing.sessions.is_empty() {
        timing.save(out)?;
    }
    let report = if missing.is_empty() {
        Some(report::write_report(out)?)
    } else {
        None
    };
    Ok(MergeOutcome {
        copied,
        present,
        missing,
        report,
    })
}
