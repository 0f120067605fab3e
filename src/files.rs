//! Files, for every front-end: atomic writes, reading text that may be gzipped, the names of a
//! run folder's files, and the one policy loader the command line, the app and the browser
//! share.

use std::fs;
use std::io::{Read, Write};
use std::path::{Path, PathBuf};

use thiserror::Error;

use crate::logic::config::{ConfigError, SimConfig, TeamKind};
use crate::logic::policy::{PolicyError, TeamPolicy};
use crate::logic::team::{PerTeam, Team};

/// A file could not be read or written: what was being done, to which file, and why.
#[derive(Debug, Error)]
#[error("{action} {}: {error}", path.display())]
pub struct FileError {
    /// What was being done ("cannot read", "cannot create", ...).
    pub action: &'static str,
    /// The file or folder.
    pub path: PathBuf,
    /// The error (not a `source`: the message already holds it).
    pub error: std::io::Error,
}

impl FileError {
    /// A closure that wraps an I/O error of `action` on `path`.
    pub fn of(action: &'static str, path: &Path) -> impl FnOnce(std::io::Error) -> FileError {
        let path = path.to_path_buf();
        move |error| FileError {
            action,
            path,
            error,
        }
    }
}

/// The policy file of each team in a run folder.
pub const POLICY_FILES: PerTeam<&str> = PerTeam(["blue.policy.json", "yellow.policy.json"]);

/// The name of a team's policy file in a run folder (`blue.policy.json`).
pub fn policy_file_name(team: Team) -> &'static str {
    POLICY_FILES[team]
}

/// A run folder's curve (one row per block of games).
pub const CURVE_FILE: &str = "curve.csv";
/// A run folder's checkpoint evaluation.
pub const EVAL_FILE: &str = "eval.csv";
/// A run folder's totals.
pub const SUMMARY_FILE: &str = "summary.json";

/// The files a finished run writes; any of them present means the folder holds results.
pub const RUN_FILES: [&str; 5] = [
    CURVE_FILE,
    EVAL_FILE,
    SUMMARY_FILE,
    POLICY_FILES.0[0],
    POLICY_FILES.0[1],
];

/// Writes `bytes` to `path` through a temporary file in the same folder and a rename, so
/// readers see either the old file or the whole new one.
pub fn write_atomic(path: &Path, bytes: &[u8]) -> Result<(), FileError> {
    let name = path.file_name().and_then(|n| n.to_str()).unwrap_or("out");
    let tmp = path.with_file_name(format!(".{name}.tmp-{}", std::process::id()));
    {
        // Closed at the end of the block, before the rename.
        let mut f = fs::File::create(&tmp).map_err(FileError::of("cannot create", path))?;
        f.write_all(bytes)
            .map_err(FileError::of("cannot write", path))?;
        f.sync_all().map_err(FileError::of("cannot sync", path))?;
    }
    fs::rename(&tmp, path).map_err(FileError::of("cannot rename into", path))
}

/// A file's text: gzipped files (as `assets/policies/` holds) are unpacked, anything else
/// must be UTF-8.
pub fn text_of(bytes: &[u8]) -> std::io::Result<String> {
    use std::io::{Error, ErrorKind};
    if bytes.starts_with(&[0x1f, 0x8b]) {
        let mut text = String::new();
        flate2::read::GzDecoder::new(bytes).read_to_string(&mut text)?;
        Ok(text)
    } else {
        String::from_utf8(bytes.to_vec()).map_err(|e| {
            Error::new(
                ErrorKind::InvalidData,
                format!("not UTF-8 text (byte {})", e.utf8_error().valid_up_to()),
            )
        })
    }
}

/// Reads the text of the file at `path`, gzipped or not.
pub fn read_text(path: &Path) -> Result<String, FileError> {
    let bytes = fs::read(path).map_err(FileError::of("cannot read", path))?;
    text_of(&bytes).map_err(FileError::of("cannot read", path))
}

/// Why a policy could not be loaded.
#[derive(Debug, Error)]
pub enum LoadError {
    /// The file could not be read.
    #[error(transparent)]
    File(#[from] FileError),
    /// The file is not a valid config.
    #[error("config {}: {reason}", path.display())]
    Config {
        /// The file.
        path: PathBuf,
        /// Why (in the message, and not an error source too: a chain printed with `{:#}`
        /// would say it twice).
        reason: ConfigError,
    },
    /// The file does not hold a policy that fits the team.
    #[error("cannot load {}: {reason}", path.display())]
    Policy {
        /// The file (or the name it came under).
        path: PathBuf,
        /// Why (in the message only, as for `Config`).
        reason: PolicyError,
    },
}

/// Reads a RON config file (gzipped or not): the one config reader of the command line and
/// the experiment (the app reads the bytes it is given with [`text_of`] and
/// [`SimConfig::from_ron`]).
pub fn load_config(path: &Path) -> Result<SimConfig, LoadError> {
    let text = read_text(path)?;
    SimConfig::from_ron(&text).map_err(|reason| LoadError::Config {
        path: path.to_path_buf(),
        reason,
    })
}

/// Parses a policy file's text for `team` of `config` (its kind, size, state encoding and
/// learning set-up must fit).
pub fn parse_policy(text: &str, config: &SimConfig, team: Team) -> Result<TeamPolicy, PolicyError> {
    let t = config.team(team);
    TeamPolicy::from_json(
        text,
        t.kind,
        t.size,
        &config.state,
        config.learning_for(t.kind),
    )
}

/// The team kind a policy file (gzipped or not) was trained as (`aspl` or `q`).
pub fn policy_kind(path: &Path) -> Result<TeamKind, LoadError> {
    let text = read_text(path)?;
    let policy = |reason| LoadError::Policy {
        path: path.to_path_buf(),
        reason,
    };
    let probe: serde_json::Value =
        serde_json::from_str(&text).map_err(|e| policy(PolicyError::NotJson(e.to_string())))?;
    probe
        .get("kind")
        .and_then(|k| serde_json::from_value::<TeamKind>(k.clone()).ok())
        .filter(|k| k.learns())
        .ok_or_else(|| policy(PolicyError::Malformed("no team kind (aspl or q)".into())))
}

/// Loads a policy file (gzipped or not) for `team` of `config`: the one loader of the
/// command line, the app and the browser.
pub fn load_policy(path: &Path, config: &SimConfig, team: Team) -> Result<TeamPolicy, LoadError> {
    let text = read_text(path)?;
    parse_policy(&text, config, team).map_err(|reason| LoadError::Policy {
        path: path.to_path_buf(),
        reason,
    })
}
