//! The native command line: with no subcommand the desktop app (feature `gui`); otherwise
//! train, evaluate, print or check the config, benchmark, and the experiment's verbs.

use std::path::{Path, PathBuf};
use std::process::ExitCode;

use anyhow::Result;
use clap::{Args, Parser, Subcommand};

use aspl_soccer::bench::bench;
use aspl_soccer::experiment;
use aspl_soccer::front::Speed;
use aspl_soccer::logic::config::{DEFAULT_CONFIG_RON, MAX_TEAM_SIZE, SimConfig, TeamKind};
use aspl_soccer::logic::team::PerTeam;
use aspl_soccer::run::{Resume, RunError, RunOptions, run};

/// Robot soccer with Action Selection Priority Levels and Q-learning.
#[derive(Parser)]
#[command(version, about, args_conflicts_with_subcommands = true)]
struct Cli {
    #[command(subcommand)]
    command: Option<Command>,
    #[command(flatten)]
    app: AppArgs,
}

/// The desktop app's flags (used when no subcommand is given).
#[derive(Args)]
struct AppArgs {
    /// Start with this many robots per team (1 to 11) instead of 5.
    #[arg(long, value_parser = clap::value_parser!(u8).range(1..=MAX_TEAM_SIZE as i64))]
    team_size: Option<u8>,
    /// Start at this speed: 1x, 4x, 16x or max.
    #[arg(long)]
    speed: Option<Speed>,
    /// Turn every overlay on.
    #[arg(long)]
    all_overlays: bool,
    /// Quit after this many frames and print the frame time and cycles per second.
    #[arg(long)]
    frames: Option<u32>,
    /// Save a PNG screenshot of the window after --frames frames (default 120), then quit.
    #[arg(long, value_name = "PNG")]
    screenshot: Option<PathBuf>,
    /// Window size in logical pixels, WIDTHxHEIGHT.
    #[arg(long, value_name = "WxH", value_parser = parse_size)]
    window: Option<(u32, u32)>,
}

fn parse_size(s: &str) -> Result<(u32, u32), String> {
    parse_dims(s, 200, 8192)
}

fn parse_video_size(s: &str) -> Result<(u32, u32), String> {
    use aspl_soccer::video::{MAX_SIDE, MIN_SIDE};
    parse_dims(s, MIN_SIDE, MAX_SIDE)
}

/// `WIDTHxHEIGHT`, each side from `min` to `max`.
fn parse_dims(s: &str, min: u32, max: u32) -> Result<(u32, u32), String> {
    let (w, h) = s
        .split_once('x')
        .ok_or_else(|| format!("`{s}` is not WIDTHxHEIGHT"))?;
    let parse = |v: &str| {
        v.parse::<u32>()
            .ok()
            .filter(|n| (min..=max).contains(n))
            .ok_or_else(|| format!("`{v}` in `{s}` is not a size from {min} to {max}"))
    };
    Ok((parse(w)?, parse(h)?))
}

/// Opens the app's window with `options`, or says first why there is no display (winit
/// panics deep inside the window's construction).
#[cfg(feature = "gui")]
fn open_window(options: aspl_soccer::app::AppOptions) -> Result<()> {
    #[cfg(target_os = "linux")]
    if let Some(problem) = aspl_soccer::app::display_problem(
        std::env::var_os("DISPLAY").as_deref(),
        std::env::var_os("WAYLAND_DISPLAY").as_deref(),
    ) {
        anyhow::bail!(problem);
    }
    let exit = aspl_soccer::app::run(options, aspl_soccer::front::Front::with_embedded_policies());
    anyhow::ensure!(exit.is_success(), "the app stopped with an error");
    Ok(())
}

#[cfg(feature = "gui")]
fn run_app(a: AppArgs) -> Result<()> {
    open_window(aspl_soccer::app::AppOptions {
        team_size: a.team_size.map(usize::from),
        speed: a.speed,
        all_overlays: a.all_overlays,
        frames: a.frames,
        screenshot: a.screenshot,
        size: a.window,
        ..Default::default()
    })
}

#[cfg(feature = "gui")]
fn run_replay(
    name: String,
    replay: aspl_soccer::replay::Replay,
    window: Option<(u32, u32)>,
    frames: Option<u32>,
    screenshot: Option<PathBuf>,
) -> Result<()> {
    open_window(aspl_soccer::app::AppOptions {
        frames,
        screenshot,
        size: window,
        replay: Some((name, replay)),
        ..Default::default()
    })
}

#[cfg(not(feature = "gui"))]
fn run_replay(
    name: String,
    _: aspl_soccer::replay::Replay,
    _: Option<(u32, u32)>,
    _: Option<u32>,
    _: Option<PathBuf>,
) -> Result<()> {
    anyhow::bail!(
        "this build has no desktop app (built without the `gui` feature); \
         `aspl-soccer render {name} --out game.gif` draws the replay without one"
    )
}

#[cfg(not(feature = "gui"))]
fn run_app(_: AppArgs) -> Result<()> {
    anyhow::bail!(
        "this build has no desktop app (built without the `gui` feature); \
         use a subcommand such as `train` (see --help)"
    )
}

#[derive(Subcommand)]
enum Command {
    /// Play games and learn; write curve.csv, summary.json and the policies to --out.
    Train(MatchArgs),
    /// Play games with frozen, greedy policies (no learning); write curve.csv and summary.json.
    Eval(MatchArgs),
    /// Print the documented default config (RON), or check a config file.
    Config {
        /// Check this file instead: print the config it resolves to, or the error.
        #[arg(long, value_name = "FILE")]
        check: Option<PathBuf>,
    },
    /// Measure decision cycles per second against bare rapier, single-threaded.
    Bench {
        /// Team sizes to measure.
        #[arg(long, value_delimiter = ',', default_value = "1,5,11")]
        sizes: Vec<usize>,
        /// Games per measurement.
        #[arg(long, default_value_t = 2)]
        games: u32,
        /// Decision cycles per game.
        #[arg(long, default_value_t = 3000)]
        cycles: u32,
        /// Runs per measurement; the fastest is reported.
        #[arg(long, default_value_t = 3)]
        repeats: u32,
    },
    /// Play a short seeded match of two learning teams and print its fingerprint (JSON): a
    /// hash of every cycle's exact state and of the tables. The browser build gives the same
    /// for the same arguments (README, "Determinism").
    Fingerprint {
        /// Robots per team.
        #[arg(long, default_value_t = 3)]
        team_size: usize,
        /// Games to play (ASPL against pure Q, both learning from empty tables).
        #[arg(long, default_value_t = aspl_soccer::sim::DEFAULT_FINGERPRINT_GAMES)]
        games: u32,
        /// Decision cycles per game.
        #[arg(long, default_value_t = aspl_soccer::sim::DEFAULT_FINGERPRINT_CYCLES)]
        cycles: u32,
        /// The match's seed.
        #[arg(long, default_value_t = 2026)]
        seed: u64,
        /// A checkpoint (the hash so far) every this many cycles.
        #[arg(long, default_value_t = 100)]
        every: u32,
    },
    /// Reproduce the paper: one training run per (team size, seed), in parallel, then the report.
    Experiment(experiment::cli::ExperimentArgs),
    /// Combine the folders of an experiment's shards into one, then write the report.
    Merge(experiment::cli::MergeArgs),
    /// Write the report (CSV tables, plots, report.md) of a finished experiment folder.
    Report(experiment::cli::ReportArgs),
    /// Draw a replay into a GIF or an MP4 (through ffmpeg) on the CPU: no GPU, no display.
    Render(RenderArgs),
    /// Watch a replay in the desktop app (play, pause, speed, scrub, step, jump to goals).
    Replay {
        /// The replay file (`.replay.gz`, from `--record`).
        file: PathBuf,
        /// Window size in logical pixels, WIDTHxHEIGHT.
        #[arg(long, value_name = "WxH", value_parser = parse_size)]
        window: Option<(u32, u32)>,
        /// Quit after this many frames (with --screenshot: save it first).
        #[arg(long)]
        frames: Option<u32>,
        /// Save a PNG screenshot of the window after --frames frames, then quit.
        #[arg(long, value_name = "PNG")]
        screenshot: Option<PathBuf>,
        /// Print what the replay holds instead of opening it (JSON: the header without the
        /// config, the frames, the final score and a digest of the play, which two
        /// recordings of the same play share; no window needed).
        #[arg(long, conflicts_with_all = ["window", "frames", "screenshot"])]
        info: bool,
    },
}

#[derive(Args)]
struct RenderArgs {
    /// The replay file (`.replay.gz`, from `--record`).
    replay: PathBuf,
    /// The video to write: `.gif`, or `.mp4` (needs ffmpeg on PATH).
    #[arg(long, value_name = "FILE")]
    out: PathBuf,
    /// Only the cycles around each goal: the 10 s before it and 1 s after.
    #[arg(long)]
    goals_only: bool,
    /// The first cycle to draw (the game's cycle numbers, 10 per second).
    #[arg(long, value_name = "C")]
    from: Option<u32>,
    /// The last cycle to draw (inclusive).
    #[arg(long, value_name = "C")]
    to: Option<u32>,
    /// Frame size, WIDTHxHEIGHT pixels.
    #[arg(long, value_name = "WxH", default_value = "480x360", value_parser = parse_video_size)]
    size: (u32, u32),
    /// Frames per second; 10 is real time (a frame per 100 ms cycle).
    #[arg(long, default_value_t = 10)]
    fps: u32,
}

fn render(a: RenderArgs) -> Result<()> {
    let opts = aspl_soccer::video::RenderOptions {
        out: a.out,
        goals_only: a.goals_only,
        from: a.from,
        to: a.to,
        size: a.size,
        fps: a.fps,
    };
    let r = aspl_soccer::video::render(&a.replay, &opts)?;
    println!(
        "{} frames (cycles {} to {}) -> {} ({:.0} KB)",
        r.frames,
        r.cycles.0,
        r.cycles.1,
        opts.out.display(),
        r.bytes as f64 / 1024.0
    );
    Ok(())
}

#[derive(Args)]
struct MatchArgs {
    /// Robots per team (both teams), 1 to 11. Default: the config's (5).
    #[arg(long, value_parser = clap::value_parser!(u8).range(1..=MAX_TEAM_SIZE as i64))]
    team_size: Option<u8>,
    /// Blue's kind: aspl, q, scripted or random. Default: the config's (aspl).
    #[arg(long)]
    blue: Option<TeamKind>,
    /// Yellow's kind: aspl, q, scripted or random. Default: the config's (q).
    #[arg(long)]
    yellow: Option<TeamKind>,
    /// Games to play.
    #[arg(long, default_value_t = 100)]
    games: u32,
    /// Seed of every random draw. Default: the config's (7).
    #[arg(long)]
    seed: Option<u64>,
    /// Decision cycles per game. Default: the config's (3000).
    #[arg(long)]
    cycles: Option<u32>,
    /// The run folder.
    #[arg(long, default_value = "runs/train")]
    out: PathBuf,
    /// A RON config file (see `aspl-soccer config`); the flags above override it.
    #[arg(long, value_name = "FILE")]
    config: Option<PathBuf>,
    /// Start Blue from this policy file.
    #[arg(long, value_name = "FILE")]
    load_blue: Option<PathBuf>,
    /// Start Yellow from this policy file.
    #[arg(long, value_name = "FILE")]
    load_yellow: Option<PathBuf>,
    /// Games per row of curve.csv.
    #[arg(long, default_value_t = 20)]
    block: u32,
    /// Overwrite results already in --out.
    #[arg(long)]
    force: bool,
    /// No progress bar.
    #[arg(long)]
    quiet: bool,
    /// Training: write a checkpoint (OUT/checkpoint.json) every N games, and at Ctrl-C
    /// (0: only at Ctrl-C).
    #[arg(long, value_name = "N", default_value_t = aspl_soccer::run::DEFAULT_CHECKPOINT_EVERY)]
    checkpoint_every: u32,
    /// Training: continue the interrupted run in this folder from its checkpoint, to the same
    /// results as if it had not stopped (the run's own config, games and evaluation apply).
    #[arg(
        long,
        value_name = "OUT",
        conflicts_with_all = ["team_size", "blue", "yellow", "seed", "cycles", "config",
            "load_blue", "load_yellow", "force"]
    )]
    resume: Option<PathBuf>,
    /// Record games as replays in OUT/replays/: all, goals (the 10 s before each goal),
    /// every:N (games 0, N, 2N, … and the last) or last:N. Watch one with `aspl-soccer
    /// replay FILE`, or make a video with `aspl-soccer render FILE`.
    #[arg(long, value_name = "PLAN", default_value = "none")]
    record: aspl_soccer::run::RecordPlan,
    #[command(flatten)]
    eval: experiment::cli::EvalArgs,
}

fn load_config(path: &Path) -> Result<SimConfig> {
    Ok(aspl_soccer::files::load_config(path)?)
}

fn match_options(a: MatchArgs, learn: bool) -> Result<RunOptions> {
    anyhow::ensure!(
        learn || a.resume.is_none(),
        "--resume continues a training run; use it with `train`"
    );
    let mut config = match &a.config {
        Some(p) => load_config(p)?,
        None => SimConfig::default(),
    };
    if let Some(n) = a.team_size {
        config.blue.size = usize::from(n);
        config.yellow.size = usize::from(n);
    }
    if let Some(k) = a.blue {
        config.blue.kind = k;
    }
    if let Some(k) = a.yellow {
        config.yellow.kind = k;
    }
    if let Some(s) = a.seed {
        config.seed = s;
    }
    if let Some(c) = a.cycles {
        config.cycles_per_game = c;
    }
    config.validate()?;
    Ok(RunOptions {
        config,
        games: a.games,
        block: a.block,
        force: a.force,
        load: PerTeam::new(a.load_blue, a.load_yellow),
        learn,
        progress: !a.quiet,
        eval: a.eval.options(),
        checkpoint_every: a.checkpoint_every,
        record: a.record,
        resume: if a.resume.is_some() {
            Resume::Adopt
        } else {
            Resume::No
        },
        out: a.resume.unwrap_or(a.out),
    })
}

fn print_run(opts: &RunOptions) -> Result<()> {
    let r = run(opts)?;
    let s = &r.summary;
    println!(
        "{} games ({} cycles) in {:.1} s, {:.0} cycles/s: blue {} {} : {} {} yellow -> {}",
        s.games,
        s.cycles,
        s.wall_seconds,
        s.cycles_per_second,
        s.blue.kind,
        s.blue.stats.goals,
        s.yellow.stats.goals,
        s.yellow.kind,
        opts.out.display()
    );
    Ok(())
}

fn real_main() -> Result<()> {
    let cli = Cli::parse();
    let Some(command) = cli.command else {
        return run_app(cli.app);
    };
    match command {
        Command::Train(a) => print_run(&match_options(a, true)?)?,
        Command::Eval(a) => print_run(&match_options(a, false)?)?,
        Command::Experiment(a) => a.run()?,
        Command::Merge(a) => a.run()?,
        Command::Report(a) => a.run()?,
        Command::Render(a) => render(a)?,
        Command::Replay {
            file,
            window,
            frames,
            screenshot,
            info,
        } => {
            // Read it before a window opens: a broken file is a message, not an empty window.
            let replay = aspl_soccer::replay::Replay::load(&file)
                .map_err(|e| anyhow::anyhow!("{}: {e}", file.display()))?;
            if info {
                println!("{}", serde_json::to_string_pretty(&replay.info())?);
                return Ok(());
            }
            run_replay(
                file.display().to_string(),
                replay,
                window,
                frames,
                screenshot,
            )?;
        }
        Command::Config { check: None } => print!("{DEFAULT_CONFIG_RON}"),
        Command::Config { check: Some(p) } => println!("{}", load_config(&p)?.to_ron()),
        Command::Fingerprint {
            team_size,
            games,
            cycles,
            seed,
            every,
        } => {
            let plan =
                aspl_soccer::sim::FingerprintPlan::new(team_size, games, cycles, seed, every);
            let f = aspl_soccer::sim::Fingerprint::of(&plan)?;
            println!("{}", serde_json::to_string_pretty(&f)?);
        }
        Command::Bench {
            sizes,
            games,
            cycles,
            repeats,
        } => {
            println!("team size | sim cycles/s | rapier-only cycles/s | floor / sim");
            for n in sizes {
                anyhow::ensure!(
                    (1..=MAX_TEAM_SIZE).contains(&n),
                    "--sizes: team size {n} is not in 1..={MAX_TEAM_SIZE}"
                );
                let row = bench(n, games.max(1), cycles.max(1), repeats);
                println!(
                    "{:>9} | {:>12.0} | {:>20.0} | {:>5.2}x",
                    n,
                    row.sim_cycles_per_second,
                    row.floor_cycles_per_second,
                    row.ratio()
                );
            }
        }
    }
    Ok(())
}

pub fn main() -> ExitCode {
    // The first Ctrl-C lets runs finish their game and write a checkpoint; a second one
    // stops at once.
    let _ = ctrlc::set_handler(|| {
        static ONCE: std::sync::atomic::AtomicBool = std::sync::atomic::AtomicBool::new(false);
        if ONCE.swap(true, std::sync::atomic::Ordering::SeqCst) {
            std::process::exit(130);
        }
        eprintln!("\nstopping after the current game (Ctrl-C again to stop now)");
        aspl_soccer::run::interrupt();
    });
    match real_main() {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: {e:#}");
            let interrupted = e
                .chain()
                .any(|c| matches!(c.downcast_ref(), Some(RunError::Interrupted { .. })));
            ExitCode::from(if interrupted { 130 } else { 1 })
        }
    }
}
