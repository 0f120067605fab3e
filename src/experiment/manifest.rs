//! What an experiment is: its [`Manifest`] (the grid of runs, arms and their configs) and
//! the names of its runs.

use super::*;
use crate::logic::team::Team;

/// Shard K of N (K from 1): the runs whose position in [`Manifest::runs`] is K − 1 modulo N.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Shard {
    /// Which shard, 1 to `count`.
    pub index: usize,
    /// How many shards.
    pub count: usize,
}

impl FromStr for Shard {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        let bad = || format!("--shard `{s}`: expected K/N with 1 <= K <= N, e.g. 1/4");
        let (k, n) = s.split_once('/').ok_or_else(bad)?;
        let index: usize = k.trim().parse().map_err(|_| bad())?;
        let count: usize = n.trim().parse().map_err(|_| bad())?;
        if index == 0 || count == 0 || index > count {
            return Err(bad());
        }
        Ok(Shard { index, count })
    }
}

impl fmt::Display for Shard {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}/{}", self.index, self.count)
    }
}

/// One run of the grid.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct RunSpec {
    /// The arm: 0 the base config, `i` the manifest's variant `i − 1`.
    pub arm: usize,
    /// Robots per team.
    pub team_size: usize,
    /// Which seed, from 0.
    pub seed_index: u32,
}

impl RunSpec {
    /// The run of the base arm at `team_size` and `seed_index`.
    pub fn base(team_size: usize, seed_index: u32) -> RunSpec {
        RunSpec {
            arm: 0,
            team_size,
            seed_index,
        }
    }

    /// The run's folder name in its arm's folder.
    pub fn leaf(&self) -> String {
        format!("size-{:02}-seed-{}", self.team_size, self.seed_index)
    }

    /// The run's name: its folder under `runs/` (`size-NN-seed-K` for the base arm,
    /// `VARIANT/size-NN-seed-K` for a variant's).
    pub fn name_in(&self, m: &Manifest) -> String {
        match self.arm {
            0 => self.leaf(),
            i => format!("{}/{}", m.variants[i - 1].name, self.leaf()),
        }
    }

    /// Whether the match-up's sides are swapped (odd seed indices).
    pub fn swapped(&self) -> bool {
        self.seed_index % 2 == 1
    }

    /// The side (0 blue, 1 yellow) on which the match-up's algorithm `alg` (0 or 1) plays.
    pub fn side_of(&self, alg: usize) -> usize {
        if self.swapped() { 1 - alg } else { alg }
    }

    /// The team as which the match-up's algorithm `alg` (0 or 1) plays.
    pub fn team_of(&self, alg: usize) -> Team {
        Team::BOTH[self.side_of(alg)]
    }

    /// Relative cost of one game: a decision cycle costs about (2 + n) × 13 µs at n a side
    /// (1 v 1: 38 µs, 5 v 5: 90 µs, 11 v 11: 155 µs on the development machine).
    pub(super) fn cost_per_game(&self) -> u64 {
        2 + self.team_size as u64
    }
}

/// One arm of an ablation (`experiment --variant NAME=FILE.ron`): a config played over the
/// same team sizes and seeds as the base config, into `runs/NAME/`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Variant {
    /// The arm's name (letters, digits, `-`, `_`; not `base`).
    pub name: String,
    /// Its config; team sizes, kinds, seed and cycles per game are set per run as for the
    /// base config.
    pub config: SimConfig,
}

/// The name of the base arm in reports.
pub const BASE_ARM: &str = "base";

/// The seed of seed index `index`: `base + index`, so seed index 0 replays `train --seed base`.
pub fn run_seed(base: u64, index: u32) -> u64 {
    base.wrapping_add(u64::from(index))
}

/// What an experiment is: `OUT/experiment.json`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Manifest {
    /// Always [`MANIFEST_FORMAT`].
    pub format: String,
    /// Always [`MANIFEST_VERSION`].
    pub version: u32,
    /// Team sizes, ascending.
    pub team_sizes: Vec<usize>,
    /// Seeds per team size.
    pub seeds: u32,
    /// Games per run.
    pub games: u32,
    /// Decision cycles per game (equal to `config.cycles_per_game`).
    pub cycles: u32,
    /// Games per block of `curve.csv` (the paper: 20).
    pub block: u32,
    /// Seed index k plays with seed `base_seed + k`.
    pub base_seed: u64,
    /// The two algorithms: `matchup[0]` plays blue on even seed indices, yellow on odd ones.
    pub matchup: [TeamKind; 2],
    /// The config of the first run (team size `team_sizes[0]`, seed index 0); the other runs
    /// differ from it only in team sizes, seed and sides.
    pub config: SimConfig,
    /// The frozen checkpoint evaluation of every run (off in version-1 manifests).
    #[serde(default = "EvalOptions::off")]
    pub eval: EvalOptions,
    /// The ablation arms besides the base config (none in version-1 manifests).
    #[serde(default)]
    pub variants: Vec<Variant>,
}

impl Manifest {
    /// The experiment of `team_sizes` × `seeds` runs of `games` games on `base` (whose seed is
    /// the base seed and whose cycles per game are used). Team sizes are sorted; bad input is
    /// an error naming it.
    pub fn new(
        base: &SimConfig,
        team_sizes: &[usize],
        seeds: u32,
        games: u32,
        block: u32,
        matchup: [TeamKind; 2],
        eval: EvalOptions,
        variants: Vec<Variant>,
    ) -> Result<Manifest, ExperimentError> {
        let mut sizes = team_sizes.to_vec();
        sizes.sort_unstable();
        if let Some(w) = sizes.windows(2).find(|w| w[0] == w[1]) {
            return Err(ExperimentError::Invalid(format!(
                "--team-sizes: team size {} is given twice",
                w[0]
            )));
        }
        let mut m = Manifest {
            format: MANIFEST_FORMAT.into(),
            version: MANIFEST_VERSION,
            team_sizes: sizes,
            seeds,
            games,
            cycles: base.cycles_per_game,
            block,
            base_seed: base.seed,
            matchup,
            config: base.clone(),
            eval,
            variants: variants
                .into_iter()
                .map(|mut v| {
                    // Only the method differs between arms: one seed and game length.
                    v.config.seed = base.seed;
                    v.config.cycles_per_game = base.cycles_per_game;
                    v
                })
                .collect(),
        };
        if let Some(&first) = m.team_sizes.first() {
            m.config = m.run_config(RunSpec::base(first, 0));
            for i in 0..m.variants.len() {
                m.variants[i].config = m.run_config(RunSpec {
                    arm: i + 1,
                    team_size: first,
                    seed_index: 0,
                });
            }
        }
        m.validate()?;
        Ok(m)
    }

    /// Checks every field; the error names the first bad one.
    pub fn validate(&self) -> Result<(), ExperimentError> {
        let bad = |s: String| Err(ExperimentError::Invalid(s));
        if self.format != MANIFEST_FORMAT || !(1..=MANIFEST_VERSION).contains(&self.version) {
            return bad(format!(
                "not a {MANIFEST_FORMAT} manifest of version 1 to {MANIFEST_VERSION} (format `{}`, version {})",
                self.format, self.version
            ));
        }
        let mut names = vec![BASE_ARM];
        for v in &self.variants {
            let ok = !v.name.is_empty()
                && v.name
                    .chars()
                    .all(|c| c.is_ascii_alphanumeric() || c == '-' || c == '_');
            if !ok {
                return bad(format!(
                    "--variant `{}`: a variant's name takes letters, digits, - and _ only",
                    v.name
                ));
            }
            if names.contains(&v.name.as_str()) {
                return bad(format!(
                    "--variant `{}`: the name is taken (by the base arm or another variant)",
                    v.name
                ));
            }
            names.push(&v.name);
        }
        if self.team_sizes.is_empty() {
            return bad("--team-sizes is empty: give at least one team size, e.g. 1,3,5,11".into());
        }
        if let Some(n) = self
            .team_sizes
            .iter()
            .find(|n| !(1..=MAX_TEAM_SIZE).contains(*n))
        {
            return bad(format!(
                "--team-sizes: team size {n} is not in 1..={MAX_TEAM_SIZE}"
            ));
        }
        if !self.team_sizes.is_sorted() || self.team_sizes.windows(2).any(|w| w[0] == w[1]) {
            return bad("team_sizes must be ascending, without repeats".into());
        }
        if self.seeds == 0 {
            return bad("--seeds must be at least 1".into());
        }
        if self.games == 0 {
            return bad("--games must be at least 1".into());
        }
        if self.block == 0 {
            return bad("--block must be at least 1".into());
        }
        let [a, b] = self.matchup;
        if a == b {
            return bad(format!(
                "the match-up must compare two different kinds (both are `{a}`)"
            ));
        }
        for k in self.matchup {
            if matches!(k, TeamKind::Human | TeamKind::External) {
                return bad(format!(
                    "`{k}` needs the desktop app or the Python API; an experiment takes aspl, q, scripted or random"
                ));
            }
        }
        if self.eval.every > 0 && (self.eval.games == 0 || self.eval.cycles == 0) {
            return bad("--eval-games and --eval-cycles must be at least 1".into());
        }
        if self.cycles != self.config.cycles_per_game {
            return bad(format!(
                "cycles {} differs from config.cycles_per_game {}",
                self.cycles, self.config.cycles_per_game
            ));
        }
        for r in self.runs() {
            self.run_config(r).validate()?;
        }
        Ok(())
    }

    /// Every run, in the order they are scheduled: largest team size first (the longest
    /// runs), then by arm and seed index.
    pub fn runs(&self) -> Vec<RunSpec> {
        let mut runs = Vec::new();
        for &team_size in self.team_sizes.iter().rev() {
            for arm in 0..=self.variants.len() {
                for seed_index in 0..self.seeds {
                    runs.push(RunSpec {
                        arm,
                        team_size,
                        seed_index,
                    });
                }
            }
        }
        runs
    }

    /// The arms' names: `base`, then the variants'.
    pub fn arm_names(&self) -> Vec<&str> {
        std::iter::once(BASE_ARM)
            .chain(self.variants.iter().map(|v| v.name.as_str()))
            .collect()
    }

    /// The runs of `shard` (all runs without one).
    pub fn shard_runs(&self, shard: Option<Shard>) -> Vec<RunSpec> {
        let runs = self.runs();
        match shard {
            None => runs,
            Some(s) => runs
                .into_iter()
                .enumerate()
                .filter(|(i, _)| i % s.count == s.index - 1)
                .map(|(_, r)| r)
                .collect(),
        }
    }

    /// The full config of run `r`.
    pub fn run_config(&self, r: RunSpec) -> SimConfig {
        let mut c = match r.arm {
            0 => self.config.clone(),
            i => self.variants[i - 1].config.clone(),
        };
        c.seed = run_seed(self.base_seed, r.seed_index);
        c.blue.size = r.team_size;
        c.yellow.size = r.team_size;
        c.blue.kind = self.matchup[r.side_of(0)];
        c.yellow.kind = self.matchup[r.side_of(1)];
        c
    }

    /// The options that play run `r` into `out`'s run folder.
    pub fn run_options(&self, out: &Path, r: RunSpec) -> RunOptions {
        RunOptions {
            config: self.run_config(r),
            games: self.games,
            block: self.block,
            out: run_dir(out, self, r),
            force: false,
            load: PerTeam::new(None, None),
            learn: true,
            progress: false,
            eval: self.eval.clone(),
            checkpoint_every: crate::run::DEFAULT_CHECKPOINT_EVERY,
            resume: crate::run::Resume::IfSame,
            record: crate::run::RecordPlan::Nothing,
        }
    }

    /// Reads and checks `dir/experiment.json`.
    pub fn load(dir: &Path) -> Result<Manifest, ExperimentError> {
        let path = dir.join(MANIFEST_FILE);
        let text = fs::read_to_string(&path).map_err(io_err("cannot read", &path))?;
        let m: Manifest = serde_json::from_str(&text)
            .map_err(|e| file_err(&path, format!("not a valid experiment manifest: {e}")))?;
        m.validate().map_err(|e| file_err(&path, e))?;
        Ok(m)
    }

    /// The manifest as pretty JSON.
    pub fn to_json(&self) -> String {
        serde_json::to_string_pretty(self).expect("a manifest always serializes")
    }

    /// The fields (dotted paths) in which `other` differs from `self`.
    pub fn differences(&self, other: &Manifest) -> Vec<String> {
        let a = serde_json::to_value(self).expect("a manifest always serializes");
        let b = serde_json::to_value(other).expect("a manifest always serializes");
        let mut out = Vec::new();
        diff_values("", &a, &b, &mut out);
        out
    }

    /// Errors unless `other` (read from `what`) is the same experiment.
    pub(crate) fn ensure_same(&self, other: &Manifest, what: &Path) -> Result<(), ExperimentError> {
        let d = self.differences(other);
        if d.is_empty() {
            return Ok(());
        }
        Err(file_err(
            what,
            format!(
                "holds a different experiment (differs in {}); use another folder",
                d.join("; ")
            ),
        ))
    }
}

/// Collects the paths where two JSON values differ, as `path: a vs b`.
pub(super) fn diff_values(
    path: &str,
    a: &serde_json::Value,
    b: &serde_json::Value,
    out: &mut Vec<String>,
) {
    use serde_json::Value;
    match (a, b) {
        (Value::Object(x), Value::Object(y)) => {
            let mut keys: Vec<&String> = x.keys().chain(y.keys()).collect();
            keys.sort();
            keys.dedup();
            for k in keys {
                let p = if path.is_empty() {
                    k.clone()
                } else {
                    format!("{path}.{k}")
                };
                match (x.get(k), y.get(k)) {
                    (Some(u), Some(v)) => diff_values(&p, u, v, out),
                    _ => out.push(format!("{p}: present in only one")),
                }
            }
        }
        _ if a != b => out.push(format!("{path}: {a} vs {b}")),
        _ => {}
    }
}

/// Run `r`'s folder in experiment folder `out`.
pub fn run_dir(out: &Path, m: &Manifest, r: RunSpec) -> PathBuf {
    out.join(RUNS_DIR).join(r.name_in(m))
}
