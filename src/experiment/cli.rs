//! The `experiment`, `merge` and `report` subcommands: their flags (clap) and what they
//! print. `main.rs` only routes to them.

use std::path::PathBuf;

use clap::Args;

use super::merge::merge;
use super::report::{Report, write_report};
use super::{ExperimentError, ExperimentOptions, Manifest, Shard, Variant, experiment, file_err};
use crate::logic::config::{SimConfig, TeamKind};
use crate::run::EvalOptions;

/// Flags of `aspl-soccer experiment`.
#[derive(Args, Debug)]
pub struct ExperimentArgs {
    /// Team sizes (robots per team, 1 to 11), comma-separated.
    #[arg(long, value_delimiter = ',', default_value = "1,3,5,11")]
    pub team_sizes: Vec<usize>,
    /// Games per run.
    #[arg(long, default_value_t = 1000)]
    pub games: u32,
    /// Seeds per team size (seed index k plays with seed base + k, sides swapped on odd k).
    #[arg(long, default_value_t = 3)]
    pub seeds: u32,
    /// The experiment folder (resumed if it holds this experiment already).
    #[arg(long, default_value = "runs/paper")]
    pub out: PathBuf,
    /// Worker threads, one run each. Default: all cores.
    #[arg(long)]
    pub jobs: Option<usize>,
    /// A RON config file (see `aspl-soccer config`); team sizes, kinds and seeds are set per run.
    #[arg(long, value_name = "FILE")]
    pub config: Option<PathBuf>,
    /// Run only shard K of N (K from 1), e.g. one task of a cluster job array.
    #[arg(long, value_name = "K/N")]
    pub shard: Option<Shard>,
    /// The algorithm playing blue on even seeds. Default: the config's blue kind (aspl).
    #[arg(long)]
    pub blue: Option<TeamKind>,
    /// The algorithm playing yellow on even seeds. Default: the config's yellow kind (q).
    #[arg(long)]
    pub yellow: Option<TeamKind>,
    /// Base seed. Default: the config's (7).
    #[arg(long)]
    pub seed: Option<u64>,
    /// Decision cycles per game. Default: the config's (3000).
    #[arg(long)]
    pub cycles: Option<u32>,
    /// Games per block of curve.csv (the paper: 20).
    #[arg(long, default_value_t = 20)]
    pub block: u32,
    /// No progress bars and no line per finished run.
    #[arg(long)]
    pub quiet: bool,
    /// An ablation arm: NAME=FILE.ron, a config played over the same team sizes and seeds
    /// as the base config, into runs/NAME/ (repeatable). The report compares the arms.
    #[arg(long = "variant", value_name = "NAME=FILE")]
    pub variants: Vec<String>,
    /// Record training games of every run as replays in its folder's replays/: all, goals
    /// (the 10 s before each goal), every:N (games 0, N, 2N, … and the last) or last:N.
    #[arg(long, value_name = "PLAN", default_value = "none")]
    pub record: crate::run::RecordPlan,
    /// An earlier experiment folder whose finished runs are copied instead of played where
    /// one is the same run (the same full config, games, blocks and evaluation), e.g. the
    /// base of an earlier round beside a new --variant (repeatable). The runs are
    /// deterministic on one build: reuse folders made by the build you run.
    #[arg(long, value_name = "DIR")]
    pub reuse: Vec<PathBuf>,
    #[command(flatten)]
    pub eval: EvalArgs,
}

/// The flags of frozen checkpoint evaluation, shared by `train` and `experiment`.
#[derive(Args, Debug, Clone)]
pub struct EvalArgs {
    /// Evaluate the frozen tables at game 0 and every K games of training (train and
    /// experiment; 0: off).
    #[arg(long, value_name = "K", default_value_t = 100)]
    pub eval_every: u32,
    /// Frozen greedy games per checkpoint and reference opponent.
    #[arg(long, value_name = "M", default_value_t = 20)]
    pub eval_games: u32,
    /// Frozen games per reference opponent at game 0 and at the end of training, the two
    /// checkpoints the learning gain is read from (default: --eval-games). A gain from 20
    /// games a side is mostly evaluation noise; 200 tell it apart (README, "Measuring
    /// learning").
    #[arg(long, value_name = "M", value_parser = clap::value_parser!(u32).range(1..))]
    pub eval_ends_games: Option<u32>,
    /// Decision cycles per evaluation game.
    #[arg(long, value_name = "C", default_value_t = 600)]
    pub eval_cycles: u32,
    /// Seed of the evaluation games (keep it apart from the training seeds).
    #[arg(long, value_name = "S", default_value_t = crate::run::DEFAULT_EVAL_SEED)]
    pub eval_seed: u64,
    /// The reference opponents, comma-separated: scripted, aspl (untrained), random.
    #[arg(long, value_delimiter = ',', default_value = "scripted,aspl")]
    pub eval_opponents: Vec<TeamKind>,
}

impl EvalArgs {
    /// The evaluation these flags ask for.
    pub fn options(&self) -> EvalOptions {
        EvalOptions {
            every: self.eval_every,
            games: self.eval_games,
            // The same count as the other checkpoints is the default, stored as 0, so that
            // such a run is the same run as one made without the flag (--reuse, --resume).
            ends_games: self
                .eval_ends_games
                .filter(|&m| m != self.eval_games)
                .unwrap_or(0),
            cycles: self.eval_cycles,
            seed: self.eval_seed,
            opponents: self.eval_opponents.clone(),
        }
    }
}

/// Reads a config file, naming the file in any error.
fn read_config(p: &std::path::Path) -> Result<SimConfig, ExperimentError> {
    crate::files::load_config(p).map_err(|e| match e {
        crate::files::LoadError::Config { reason, .. } => file_err(p, reason),
        // The message names the file already.
        other => ExperimentError::Invalid(other.to_string()),
    })
}

/// Parses `NAME=FILE.ron` into a variant.
fn parse_variant(arg: &str) -> Result<Variant, ExperimentError> {
    let Some((name, file)) = arg.split_once('=') else {
        return Err(ExperimentError::Invalid(format!(
            "--variant `{arg}`: expected NAME=FILE.ron"
        )));
    };
    Ok(Variant {
        name: name.trim().to_string(),
        config: read_config(std::path::Path::new(file.trim()))?,
    })
}

/// Flags of `aspl-soccer merge`.
#[derive(Args, Debug)]
pub struct MergeArgs {
    /// The shard folders.
    #[arg(required = true)]
    pub shards: Vec<PathBuf>,
    /// The merged experiment folder.
    #[arg(long)]
    pub out: PathBuf,
}

/// Flags of `aspl-soccer report`.
#[derive(Args, Debug)]
pub struct ReportArgs {
    /// A finished experiment folder.
    pub dir: PathBuf,
}

impl ExperimentArgs {
    /// The options these flags ask for.
    pub fn options(&self) -> Result<ExperimentOptions, ExperimentError> {
        let mut config = match &self.config {
            Some(p) => read_config(p)?,
            None => SimConfig::default(),
        };
        let variants = self
            .variants
            .iter()
            .map(|v| parse_variant(v))
            .collect::<Result<Vec<_>, _>>()?;
        if let Some(s) = self.seed {
            config.seed = s;
        }
        if let Some(c) = self.cycles {
            config.cycles_per_game = c;
        }
        let matchup = [
            self.blue.unwrap_or(config.blue.kind),
            self.yellow.unwrap_or(config.yellow.kind),
        ];
        let manifest = Manifest::new(
            &config,
            &self.team_sizes,
            self.seeds,
            self.games,
            self.block,
            matchup,
            self.eval.options(),
            variants,
        )?;
        let jobs = self
            .jobs
            .unwrap_or_else(|| std::thread::available_parallelism().map_or(1, |n| n.get()));
        Ok(ExperimentOptions {
            manifest,
            out: self.out.clone(),
            jobs,
            shard: self.shard,
            progress: !self.quiet,
            record: self.record,
            reuse: self.reuse.clone(),
        })
    }

    /// Runs the experiment and prints what it did.
    pub fn run(&self) -> Result<(), ExperimentError> {
        let opts = self.options()?;
        let o = experiment(&opts)?;
        let mut from: Vec<String> = Vec::new();
        for (_, dir) in &o.reused {
            let d = dir.display().to_string();
            if !from.contains(&d) {
                from.push(d);
            }
        }
        let reused = if o.reused.is_empty() {
            String::new()
        } else {
            format!(", {} taken from {}", o.reused.len(), from.join(", "))
        };
        println!(
            "{} runs played ({} of them redone){reused}, {} already finished, in {:.0} s on {} worker thread(s)",
            o.ran, o.redone, o.skipped, o.wall_seconds, opts.jobs
        );
        match &o.report {
            Some(r) => print_report(r, &opts.out),
            None => println!(
                "{} runs of the experiment are not finished yet (other shards): {}\n\
                 combine the shard folders with `aspl-soccer merge SHARD... --out DIR`",
                o.missing.len(),
                o.missing.join(", ")
            ),
        }
        Ok(())
    }
}

impl MergeArgs {
    /// Merges and prints what it did; runs missing from every shard are an error.
    pub fn run(&self) -> Result<(), ExperimentError> {
        let o = merge(&self.shards, &self.out)?;
        println!(
            "merged into {}: {} runs copied, {} already there",
            self.out.display(),
            o.copied,
            o.present
        );
        match &o.report {
            Some(r) => {
                print_report(r, &self.out);
                Ok(())
            }
            None => Err(ExperimentError::Invalid(format!(
                "{} runs are finished in none of the folders: {}; run their shards (or \
                 `aspl-soccer experiment` with the same arguments on {}) and merge again",
                o.missing.len(),
                o.missing.join(", "),
                self.out.display()
            ))),
        }
    }
}

impl ReportArgs {
    /// Writes the report and prints its claims.
    pub fn run(&self) -> Result<(), ExperimentError> {
        let r = write_report(&self.dir)?;
        print_report(&r, &self.dir);
        Ok(())
    }
}

fn print_report(r: &Report, dir: &std::path::Path) {
    for c in &r.claims {
        println!("{}: {} -> {}", c.claim, c.measured, c.verdict_label());
    }
    println!("report: {}", dir.join("report.md").display());
}
