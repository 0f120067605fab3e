//! Running an experiment: which runs are finished, unfinished (cleared, or continued from
//! their checkpoint) or missing, the worker threads that play them, and their timing.

use super::*;

/// What a run's `summary.json` holds: the trainer's own type, read back.
pub use crate::sim::metrics::{Summary, TeamSummary};

/// Where a run stands.
#[derive(Clone, Debug)]
pub enum RunState {
    /// Its `summary.json` parses and belongs to this experiment.
    Finished(Box<Summary>),
    /// Its folder holds nothing.
    Missing,
    /// Its folder holds files but no valid `summary.json` (the reason): it is redone.
    Unfinished(String),
}

/// Reads run `r`'s state in experiment folder `out`. A `summary.json` that parses but was
/// made by another config or game count is an error, not a run to redo: the folder holds
/// someone's results.
pub fn run_state(out: &Path, m: &Manifest, r: RunSpec) -> Result<RunState, ExperimentError> {
    let dir = run_dir(out, m, r);
    let summary = dir.join("summary.json");
    let text = match fs::read_to_string(&summary) {
        Ok(t) => t,
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => {
            let any = fs::read_dir(&dir)
                .map(|mut d| d.next().is_some())
                .unwrap_or(false);
            return Ok(if any {
                RunState::Unfinished("no summary.json".into())
            } else {
                RunState::Missing
            });
        }
        Err(e) => return Err(io_err("cannot read", &summary)(e)),
    };
    let s: Summary = match serde_json::from_str(&text) {
        Ok(s) => s,
        Err(e) => {
            return Ok(RunState::Unfinished(format!(
                "summary.json does not parse: {e}"
            )));
        }
    };
    let want = m.run_config(r);
    if s.config != want || s.games != m.games || s.mode != RunMode::Train || s.eval != m.eval {
        let mut d = Vec::new();
        diff_values(
            "config",
            &serde_json::to_value(&s.config).expect("a config serializes"),
            &serde_json::to_value(&want).expect("a config serializes"),
            &mut d,
        );
        if s.games != m.games {
            d.push(format!("games: {} vs {}", s.games, m.games));
        }
        if s.mode != RunMode::Train {
            d.push(format!("mode: {:?} vs train", s.mode));
        }
        if s.eval != m.eval {
            d.push(format!("eval: {:?} vs {:?}", s.eval, m.eval));
        }
        return Err(file_err(
            &summary,
            format!(
                "was made by a different run than {} asks for ({}); move the folder away",
                MANIFEST_FILE,
                d.join("; ")
            ),
        ));
    }
    Ok(RunState::Finished(Box::new(s)))
}

/// Removes what an unfinished run left in its folder (its result files and temporaries),
/// and nothing else.
pub(super) fn clear_unfinished(dir: &Path) -> Result<(), ExperimentError> {
    let entries = fs::read_dir(dir).map_err(io_err("cannot list", dir))?;
    for e in entries {
        let e = e.map_err(io_err("cannot list", dir))?;
        let name = e.file_name();
        let name = name.to_string_lossy();
        let temp = name.starts_with('.') && name.contains(".tmp-");
        if temp || RUN_FILES.contains(&name.as_ref()) {
            let p = e.path();
            fs::remove_file(&p).map_err(io_err("cannot remove", &p))?;
        }
    }
    Ok(())
}

/// When one run of a session started and ended, in seconds from the session's start.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct RunTiming {
    /// The run's folder name.
    pub run: String,
    /// Robots per team.
    pub team_size: usize,
    /// Start (s).
    pub start_s: f64,
    /// End (s).
    pub end_s: f64,
}

/// One invocation of `experiment` that ran something.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Session {
    /// Worker threads.
    pub jobs: usize,
    /// The shard run, if any (`K/N`).
    pub shard: Option<String>,
    /// Wall-clock seconds of the session.
    pub wall_seconds: f64,
    /// The runs it played.
    pub runs: Vec<RunTiming>,
}

/// `OUT/timing.json`: the sessions that played the experiment's runs. Wall-clock times are
/// the only thing in an experiment folder that differs between two identical experiments.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Timing {
    /// Every session, in order.
    pub sessions: Vec<Session>,
}

impl Timing {
    /// Reads `dir/timing.json` (empty when there is none).
    pub fn load(dir: &Path) -> Result<Timing, ExperimentError> {
        let path = dir.join(TIMING_FILE);
        match fs::read_to_string(&path) {
            Ok(t) => serde_json::from_str(&t).map_err(|e| {
                file_err(
                    &path,
                    format!("does not parse ({e}); repair or remove it (it only holds timings)"),
                )
            }),
            Err(e) if e.kind() == std::io::ErrorKind::NotFound => Ok(Timing::default()),
            Err(e) => Err(io_err("cannot read", &path)(e)),
        }
    }

    /// Writes `dir/timing.json`.
    pub fn save(&self, dir: &Path) -> Result<(), ExperimentError> {
        let json = serde_json::to_string_pretty(self).expect("timings always serialize");
        Ok(write_atomic(&dir.join(TIMING_FILE), json.as_bytes())?)
    }
}

/// What `experiment` is asked to do.
#[derive(Clone, Debug)]
pub struct ExperimentOptions {
    /// The experiment.
    pub manifest: Manifest,
    /// The experiment folder.
    pub out: PathBuf,
    /// Worker threads (at least 1).
    pub jobs: usize,
    /// Only this shard's runs.
    pub shard: Option<Shard>,
    /// Progress bars on stderr and a line per finished run.
    pub progress: bool,
    /// Which training games each run records, into its folder's `replays/`.
    pub record: crate::run::RecordPlan,
    /// Experiment folders whose finished runs are taken instead of played where one is the
    /// same run ([`reusable_run`]): an arm's base played once serves every later arm.
    pub reuse: Vec<PathBuf>,
}

/// What `experiment` did.
#[derive(Clone, Debug)]
pub struct ExperimentOutcome {
    /// Runs played in this session.
    pub ran: usize,
    /// Of those, runs redone because an earlier session left them unfinished.
    pub redone: usize,
    /// Runs copied from the `reuse` folders instead of played: (run, the folder it came from).
    pub reused: Vec<(String, PathBuf)>,
    /// Runs already finished, skipped.
    pub skipped: usize,
    /// Runs of the whole experiment not finished yet (other shards').
    pub missing: Vec<String>,
    /// Wall-clock seconds of this session.
    pub wall_seconds: f64,
    /// The report, written when every run is finished.
    pub report: Option<report::Report>,
}

/// Creates `out` with its manifest, or checks that the manifest already there is `m`.
/// A folder that holds other files but no manifest is refused.
pub(crate) fn claim_experiment_dir(out: &Path, m: &Manifest) -> Result<(), ExperimentError> {
    let path = out.join(MANIFEST_FILE);
    if path.exists() {
        let old = Manifest::load(out)?;
        return old.ensure_same(m, out);
    }
    if out.exists() {
        let mut entries = fs::read_dir(out).map_err(io_err("cannot list", out))?;
        if entries.next().is_some() {
            return Err(file_err(
                out,
                format!("is not empty and holds no {MANIFEST_FILE}; choose a new or empty folder"),
            ));
        }
    }
    fs::create_dir_all(out.join(RUNS_DIR)).map_err(io_err("cannot create", out))?;
    write_atomic(&path, m.to_json().as_bytes())?;
    Ok(())
}

/// Runs the experiment (or its shard), skipping finished runs and redoing unfinished ones,
/// then writes the report if every run of the experiment is finished.
pub fn experiment(opts: &ExperimentOptions) -> Result<ExperimentOutcome, ExperimentError> {
    let m = &opts.manifest;
    m.validate()?;
    if opts.jobs == 0 {
        return Err(ExperimentError::Invalid("--jobs must be at least 1".into()));
    }
    // A run taken from another experiment brings its files, not this one's replays.
    if !opts.reuse.is_empty() && opts.record != crate::run::RecordPlan::Nothing {
        return Err(ExperimentError::Invalid(
            "--reuse and --record together: a run taken from another experiment has none of \
             this one's replays; record in an experiment of its own"
                .into(),
        ));
    }
    let sources = opts
        .reuse
        .iter()
        .map(|d| Ok((d, Manifest::load(d)?)))
        .collect::<Result<Vec<_>, ExperimentError>>()?;
    claim_experiment_dir(&opts.out, m)?;
    let mut timing = Timing::load(&opts.out)?;
    let mut pending = Vec::new();
    let (mut skipped, mut redone) = (0, 0);
    let mut reused = Vec::new();
    for r in m.shard_runs(opts.shard) {
        let state = run_state(&opts.out, m, r)?;
        if let RunState::Finished(_) = state {
            skipped += 1;
            continue;
        }
        let here = run_dir(&opts.out, m, r);
        if let RunState::Unfinished(_) = state {
            clear_unfinished(&here)?;
        }
        let mut found = None;
        for (dir, source) in &sources {
            if let Some(src) = reusable_run(m, r, dir, source)? {
                found = Some((*dir, src));
                break;
            }
        }
        if let Some((dir, src)) = found {
            copy_run(&src, &here)?;
            reused.push((r.name_in(m), dir.clone()));
            continue;
        }
        if let RunState::Unfinished(why) = state {
            if opts.progress {
                eprintln!("redoing {} ({why})", r.name_in(m));
            }
            redone += 1;
        }
        pending.push(r);
    }
    let start = Instant::now();
    let runs = execute(opts, &pending)?;
    let wall_seconds = start.elapsed().as_secs_f64();
    if !runs.is_empty() {
        timing.sessions.push(Session {
            jobs: opts.jobs,
            shard: opts.shard.map(|s| s.to_string()),
            wall_seconds,
            runs,
        });
        timing.save(&opts.out)?;
    }
    let mut missing = Vec::new();
    for r in m.runs() {
        if !matches!(run_state(&opts.out, m, r)?, RunState::Finished(_)) {
            missing.push(r.name_in(m));
        }
    }
    let report = if missing.is_empty() {
        Some(report::write_report(&opts.out)?)
    } else {
        None
    };
    Ok(ExperimentOutcome {
        ran: pending.len(),
        redone,
        reused,
        skipped,
        missing,
        wall_seconds,
        report,
    })
}

/// The folder of a finished run of experiment `source` (in `dir`) that is the same run as
/// `r` of `m`: the same full config (seed, sides and team size included), game count,
/// blocks and checkpoint evaluation, so that playing `r` would write the same files. Runs
/// are deterministic on one build; a folder made by another build may hold other results
/// for the same run (`aspl-soccer fingerprint` tells whether two builds play alike).
pub fn reusable_run(
    m: &Manifest,
    r: RunSpec,
    dir: &Path,
    source: &Manifest,
) -> Result<Option<PathBuf>, ExperimentError> {
    if source.games != m.games || source.block != m.block || source.eval != m.eval {
        return Ok(None);
    }
    let want = m.run_config(r);
    for s in source.runs() {
        if s.team_size != r.team_size || source.run_config(s) != want {
            continue;
        }
        if let RunState::Finished(_) = run_state(dir, source, s)? {
            return Ok(Some(run_dir(dir, source, s)));
        }
    }
    Ok(None)
}

/// Copies a finished run's files from `src` into the run folder `to`, its `summary.json`
/// last (as the trainer writes it): an interrupted copy leaves an unfinished run, never a
/// finished one with files missing.
pub(super) fn copy_run(src: &Path, to: &Path) -> Result<(), ExperimentError> {
    fs::create_dir_all(to).map_err(io_err("cannot create", to))?;
    let order = RUN_FILES
        .iter()
        .filter(|f| **f != "summary.json")
        .chain(std::iter::once(&"summary.json"));
    for f in order {
        let from = src.join(f);
        if from.exists() {
            let bytes = fs::read(&from).map_err(io_err("cannot read", &from))?;
            write_atomic(&to.join(f), &bytes)?;
        }
    }
    Ok(())
}

/// Plays `pending` on `opts.jobs` worker threads, in order (each worker takes the next run
/// when it is free), with one progress bar per running job and a total.
fn execute(
    opts: &ExperimentOptions,
    pending: &[RunSpec],
) -> Result<Vec<RunTiming>, ExperimentError> {
    let m = &opts.manifest;
    let target = if opts.progress {
        ProgressDrawTarget::stderr()
    } else {
        ProgressDrawTarget::hidden()
    };
    let multi = MultiProgress::with_draw_target(target);
    let units: u64 = pending
        .iter()
        .map(|r| r.cost_per_game() * u64::from(m.games))
        .sum();
    let total = multi.add(ProgressBar::new(units));
    total.set_style(
        ProgressStyle::with_template(
            "{prefix:>16} {bar:30} {percent:>3}%  {msg}  [{elapsed_precise} < {eta_precise}]",
        )
        .expect("a valid template"),
    );
    total.set_prefix("total");
    total.set_message(format!("0/{} runs", pending.len()));
    let run_style = ProgressStyle::with_template("{prefix:>16} {bar:30} {pos}/{len} games  {msg}")
        .expect("a valid template");
    let start = Instant::now();
    let next = AtomicUsize::new(0);
    let done = AtomicUsize::new(0);
    let stop = AtomicBool::new(false);
    let timings = Mutex::new(Vec::new());
    let errors = Mutex::new(Vec::new());
    let workers = opts.jobs.min(pending.len());
    std::thread::scope(|scope| {
        for _ in 0..workers {
            scope.spawn(|| {
                while !stop.load(Ordering::SeqCst) {
                    let i = next.fetch_add(1, Ordering::SeqCst);
                    let Some(&r) = pending.get(i) else { break };
                    let bar = multi.insert_before(&total, ProgressBar::new(u64::from(m.games)));
                    bar.set_style(run_style.clone());
                    bar.set_prefix(format!("{0} v {0} seed {1}", r.team_size, r.seed_index));
                    let t0 = start.elapsed().as_secs_f64();
                    let cost = r.cost_per_game();
                    let result = run_with_progress(
                        &RunOptions {
                            record: opts.record,
                            ..m.run_options(&opts.out, r)
                        },
                        bar.clone(),
                        &mut || {
                            total.inc(cost);
                        },
                    );
                    multi.remove(&bar);
                    let t1 = start.elapsed().as_secs_f64();
                    match result {
                        Ok(res) => {
                            let n = done.fetch_add(1, Ordering::SeqCst) + 1;
                            total.set_message(format!("{n}/{} runs", pending.len()));
                            if opts.progress {
                                let s = &res.summary;
                                multi.suspend(|| {
                                    eprintln!(
                                        "done {} ({n}/{}): blue {} {} : {} {} yellow in {:.0} s",
                                        r.name_in(m),
                                        pending.len(),
                                        s.blue.kind,
                                        s.blue.stats.goals,
                                        s.yellow.stats.goals,
                                        s.yellow.kind,
                                        s.wall_seconds
                                    );
                                });
                            }
                            timings.lock().expect("no worker panics").push((
                                i,
                                RunTiming {
                                    run: r.name_in(m),
                                    team_size: r.team_size,
                                    start_s: t0,
                                    end_s: t1,
                                },
                            ));
                        }
                        Err(e) => {
                            stop.store(true, Ordering::SeqCst);
                            errors
                                .lock()
                                .expect("no worker panics")
                                .push(format!("run {}: {e}", r.name_in(m)));
                        }
                    }
                }
            });
        }
    });
    total.finish_and_clear();
    let errors = errors.into_inner().expect("no worker panics");
    if !errors.is_empty() {
        return Err(ExperimentError::Invalid(errors.join("\n")));
    }
    let mut timings = timings.into_inner().expect("no worker panics");
    timings.sort_by_key(|(i, _)| *i);
    Ok(timings.into_iter().map(|(_, t)| t).collect())
}
