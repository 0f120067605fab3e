//! Replays: a recorded game, one frame per decision cycle.
//!
//! ## The file (version 1)
//!
//! A replay file is one gzip stream (`.replay.gz`) holding, in order:
//!
//! 1. **The header**: one line of JSON ([`Header`]): `"format": "aspl-soccer-replay"`, the
//!    format `version`, the crate version that wrote it, the full config, the seed, the game's
//!    index in its run, the robots in frame order, each team's kind and the provenance of its
//!    tables, and what was kept (the whole game or the goals).
//! 2. **Records**, each a little-endian `u32` byte length and a [postcard] encoding of a
//!    [`Record`]: a [`Frame`] per decision cycle, then one [`Record::End`] with the final
//!    score. A file without its end record is truncated and is refused.
//!
//! A frame keeps every robot's pose in whole millimetres and milliradians (`i16`), its ASPL
//! level (rule ε's, 0 to 7) and the action it executes as one index over the 200 actions
//! (`level · 25 + d · 5 + f`), the ball's position, the score, and the cycle's events
//! ([`Event`]: kick-offs, goals, time-outs, kicks with the referee's shot or pass
//! classification, collisions). Poses are sampled after the cycle's first physics step, the
//! one in which its actions are chosen. A 3000-cycle 5 v 5 game is about 100 KB.
//!
//! [`ReplayReader`] reads the records one at a time (a replay need not fit in memory);
//! [`Replay::read`] reads a whole file. A reader opens every version up to [`VERSION`]; a
//! test keeps a committed version-1 file opening.

use std::fmt;
use std::io::{BufRead, BufReader, Read, Write};
use std::path::Path;

use bevy::math::Vec2;
use flate2::Compression;
use flate2::read::GzDecoder;
use flate2::write::GzEncoder;
use serde::{Deserialize, Serialize};
use thiserror::Error;

use crate::files::{FileError, write_atomic};
use crate::logic::config::{SimConfig, TeamKind};
use crate::logic::team::{PerTeam, RobotId, Team};

/// The header's `format`.
pub const FORMAT: &str = "aspl-soccer-replay";
/// The newest format version, the one written.
pub const VERSION: u32 = 1;
/// The end of a replay file's name.
pub const EXTENSION: &str = "replay.gz";
/// Cycles a goals replay keeps before each goal (10 s), the goal's own included.
pub const GOAL_CYCLES_BEFORE: u32 = 100;
/// Cycles a goals replay keeps after each goal (1 s).
pub const GOAL_CYCLES_AFTER: u32 = 10;
/// The largest record accepted (a frame of 22 robots with many events is under 1 KB).
const MAX_RECORD: u32 = 1 << 20;

/// Where a team's tables came from.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct Provenance {
    /// A policy file's path, `"embedded"` (the app's shipped policies), `"fresh"` (untrained
    /// tables) or `"trained in this run"`.
    pub source: String,
    /// Games the tables had been trained for when the game began.
    pub games_trained: u64,
}

/// One team of the recorded game.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct TeamInfo {
    /// Its kind.
    pub kind: TeamKind,
    /// Its robots.
    pub size: usize,
    /// Whether it learned during the game.
    pub learning: bool,
    /// Its tables' provenance (`None` for kinds without tables).
    pub policy: Option<Provenance>,
}

impl TeamInfo {
    /// Team `team` of `config`, learning or not, with tables from `tables` = (source, games
    /// trained when the game began), `None` for a kind without tables.
    pub fn of(
        config: &SimConfig,
        team: Team,
        learning: bool,
        tables: Option<(String, u64)>,
    ) -> TeamInfo {
        TeamInfo {
            kind: config.team(team).kind,
            size: config.team(team).size,
            learning,
            policy: tables.map(|(source, games_trained)| Provenance {
                source,
                games_trained,
            }),
        }
    }
}

/// What a replay keeps.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Kept {
    /// Every cycle of the game.
    Game,
    /// The cycles around each goal: `before` cycles up to it and `after` past it.
    Goals {
        /// Cycles kept before each goal, the goal's own included.
        before: u32,
        /// Cycles kept after each goal.
        after: u32,
    },
}

/// The first line of a replay file.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Header {
    /// [`FORMAT`].
    pub format: String,
    /// The format version.
    pub version: u32,
    /// The aspl-soccer version that wrote it.
    pub crate_version: String,
    /// The match's full config.
    pub config: SimConfig,
    /// The match's seed (also in `config`).
    pub seed: u64,
    /// The game's 0-based index in its run.
    pub game: u32,
    /// The robots, in the order of every frame's poses.
    pub robots: Vec<RobotId>,
    /// The two teams.
    pub teams: PerTeam<TeamInfo>,
    /// Whole game or goals only.
    pub kept: Kept,
    /// Seconds per decision cycle.
    pub cycle_seconds: f32,
}

impl Header {
    /// A header of the current version for game `game` of `config`.
    pub fn new(config: &SimConfig, game: u32, teams: PerTeam<TeamInfo>, kept: Kept) -> Header {
        Header {
            format: FORMAT.into(),
            version: VERSION,
            crate_version: env!("CARGO_PKG_VERSION").into(),
            config: config.clone(),
            seed: config.seed,
            game,
            robots: robot_order(config),
            teams,
            kept,
            cycle_seconds: config.steps_per_cycle as f32 / config.physics_hz,
        }
    }
}

/// The robots of `config` in frame order: Blue's by number, then Yellow's (the order of
/// [`RobotId`]).
pub fn robot_order(config: &SimConfig) -> Vec<RobotId> {
    let mut ids: Vec<RobotId> = Team::BOTH
        .into_iter()
        .flat_map(|team| {
            (1..=config.team(team).size as u8).map(move |number| RobotId { team, number })
        })
        .collect();
    ids.sort();
    ids
}

/// Metres to whole millimetres, saturating.
pub fn to_mm(m: f32) -> i16 {
    (m * 1000.0)
        .round()
        .clamp(f32::from(i16::MIN), f32::from(i16::MAX)) as i16
}

/// Whole millimetres to metres.
pub fn from_mm(mm: i16) -> f32 {
    f32::from(mm) / 1000.0
}

/// One robot in one frame.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub struct Pose {
    /// Position, mm.
    pub x: i16,
    /// Position, mm.
    pub y: i16,
    /// Heading, mrad, counter-clockwise from +x.
    pub heading: i16,
    /// Rule ε's level, 0-based (0 = level 1, Avoid).
    pub level: u8,
    /// The executed action over the 200: `level · 25 + d · 5 + f` (the level of the action,
    /// which for ASPL is ε's).
    pub action: u8,
}

impl Pose {
    /// A pose from metres and radians.
    pub fn new(pos: Vec2, heading: f32, level: u8, action: u8) -> Pose {
        Pose {
            x: to_mm(pos.x),
            y: to_mm(pos.y),
            heading: (heading * 1000.0).round() as i16,
            level,
            action,
        }
    }

    /// Position, m.
    pub fn pos(&self) -> Vec2 {
        Vec2::new(from_mm(self.x), from_mm(self.y))
    }

    /// Heading, rad.
    pub fn heading_rad(&self) -> f32 {
        f32::from(self.heading) / 1000.0
    }
}

/// What a kick was, by the referee's geometry.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum KickKind {
    /// A shot at the opponent goal.
    Shot,
    /// A pass to the teammate with this shirt number.
    Pass(u8),
    /// Neither.
    Other,
}

/// Something that happened in a cycle.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum Event {
    /// Robots and ball went to the kick-off positions (a game's start, after a goal or a
    /// stuck ball).
    KickOff,
    /// This team scored.
    Goal(Team),
    /// A trial ended without a goal (the game's time ran out, or the ball was stuck).
    TimeOut,
    /// The robot at this index of [`Header::robots`] kicked.
    Kick {
        /// Index into the header's robots.
        robot: u8,
        /// Shot, pass or neither.
        kind: KickKind,
    },
    /// A collision episode between two robots began here (mm).
    Collision {
        /// mm.
        x: i16,
        /// mm.
        y: i16,
    },
}

/// One decision cycle.
#[derive(Clone, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub struct Frame {
    /// The cycle's 0-based index in the game.
    pub cycle: u32,
    /// The score when the cycle began, Blue then Yellow.
    pub score: [u16; 2],
    /// The ball, mm.
    pub ball: [i16; 2],
    /// Every robot, in [`Header::robots`] order.
    pub robots: Vec<Pose>,
    /// What happened during the cycle, in order.
    pub events: Vec<Event>,
}

impl Frame {
    /// The ball, m.
    pub fn ball_pos(&self) -> Vec2 {
        Vec2::new(from_mm(self.ball[0]), from_mm(self.ball[1]))
    }

    /// Whether a goal was scored in this cycle.
    pub fn has_goal(&self) -> bool {
        self.events.iter().any(|e| matches!(e, Event::Goal(_)))
    }

    /// Whether a shot was kicked in this cycle.
    pub fn has_shot(&self) -> bool {
        self.events.iter().any(|e| {
            matches!(
                e,
                Event::Kick {
                    kind: KickKind::Shot,
                    ..
                }
            )
        })
    }
}

/// The last record: how the game ended.
#[derive(Clone, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub struct End {
    /// Cycles the game lasted.
    pub cycles: u32,
    /// Final score, Blue then Yellow.
    pub score: [u16; 2],
    /// Trials played.
    pub trials: u32,
}

impl End {
    /// How recorded `frames` end: the last cycle, its score with its own goals, and the
    /// trials that ended while recording (a whole game's frames: the game's end).
    pub fn of(frames: &[Frame]) -> End {
        let Some(last) = frames.last() else {
            return End::default();
        };
        let mut score = last.score;
        for e in &last.events {
            if let Event::Goal(t) = e {
                score[t.index()] = score[t.index()].saturating_add(1);
            }
        }
        let trials = frames
            .iter()
            .flat_map(|f| &f.events)
            .filter(|e| matches!(e, Event::Goal(_) | Event::TimeOut))
            .count() as u32;
        End {
            cycles: last.cycle + 1,
            score,
            trials,
        }
    }
}

/// One record after the header.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum Record {
    /// A decision cycle.
    Frame(Frame),
    /// The end of the file.
    End(End),
}

/// Why a replay could not be read or written.
#[derive(Debug, Error)]
pub enum ReplayError {
    /// The file could not be read or written.
    #[error(transparent)]
    File(#[from] FileError),
    /// Not a gzip stream, or not a replay.
    #[error("not an aspl-soccer replay: {0}")]
    Foreign(String),
    /// A version this build does not know.
    #[error(
        "replay format version {0} is newer than this build reads (up to {VERSION}); \
         open it with a newer aspl-soccer"
    )]
    TooNew(u32),
    /// The header does not parse.
    #[error("the replay's header is broken: {0}")]
    Header(String),
    /// The records stop before the end record.
    #[error("the replay is truncated after {frames} frames ({why})")]
    Truncated {
        /// Frames read before it broke off.
        frames: usize,
        /// What broke.
        why: String,
    },
    /// A record does not decode.
    #[error("the replay is damaged at frame {frames}: {why}")]
    Damaged {
        /// Frames read before it.
        frames: usize,
        /// What is wrong.
        why: String,
    },
}

/// Writes a replay as it is recorded, into any writer (a file is best written through
/// [`Replay::save`], which is atomic).
pub struct ReplayWriter<W: Write> {
    gz: GzEncoder<W>,
    buf: Vec<u8>,
}

impl<W: Write> ReplayWriter<W> {
    /// Starts a replay with `header`.
    pub fn new(out: W, header: &Header) -> std::io::Result<ReplayWriter<W>> {
        let mut gz = GzEncoder::new(out, Compression::default());
        let line = serde_json::to_string(header).expect("a header always serializes");
        gz.write_all(line.as_bytes())?;
        gz.write_all(b"\n")?;
        Ok(ReplayWriter {
            gz,
            buf: Vec::new(),
        })
    }

    fn record(&mut self, r: &Record) -> std::io::Result<()> {
        self.buf.clear();
        let bytes = postcard::to_extend(r, std::mem::take(&mut self.buf))
            .expect("a record always serializes");
        self.gz.write_all(&(bytes.len() as u32).to_le_bytes())?;
        self.gz.write_all(&bytes)?;
        self.buf = bytes;
        Ok(())
    }

    /// Appends a frame.
    pub fn frame(&mut self, f: &Frame) -> std::io::Result<()> {
        self.record(&Record::Frame(f.clone()))
    }

    /// Writes the end record and closes the stream.
    pub fn finish(mut self, end: &End) -> std::io::Result<W> {
        self.record(&Record::End(end.clone()))?;
        self.gz.finish()
    }
}

/// Reads a replay one frame at a time: the header first, then an iterator of frames; the
/// end record is [`ReplayReader::end`] once the frames are done.
pub struct ReplayReader<R: Read> {
    header: Header,
    input: BufReader<GzDecoder<R>>,
    frames: usize,
    end: Option<End>,
    failed: bool,
}

/// What a header line says of itself before it is parsed whole.
#[derive(Deserialize)]
struct Stamp {
    format: Option<String>,
    version: Option<u32>,
}

impl<R: Read> ReplayReader<R> {
    /// Opens a replay stream and reads its header.
    pub fn new(input: R) -> Result<ReplayReader<R>, ReplayError> {
        let mut input = BufReader::new(GzDecoder::new(input));
        let mut line = Vec::new();
        // A header is a few KB; a foreign file without a newline must not fill the memory.
        (&mut input)
            .take(1 << 20)
            .read_until(b'\n', &mut line)
            .map_err(|e| ReplayError::Foreign(format!("not a gzip stream ({e})")))?;
        if line.last() != Some(&b'\n') {
            return Err(ReplayError::Foreign("no header line".into()));
        }
        let stamp: Stamp = serde_json::from_slice(&line)
            .map_err(|_| ReplayError::Foreign("its first line is not a replay header".into()))?;
        if stamp.format.as_deref() != Some(FORMAT) {
            return Err(ReplayError::Foreign(format!(
                "its header's format is {:?}, not \"{FORMAT}\"",
                stamp.format.unwrap_or_default()
            )));
        }
        let version = stamp
            .version
            .ok_or_else(|| ReplayError::Header("no version".into()))?;
        if version > VERSION || version == 0 {
            return Err(ReplayError::TooNew(version));
        }
        // Version 1 is the only one so far; a version 2 reader converts older headers here.
        let header: Header =
            serde_json::from_slice(&line).map_err(|e| ReplayError::Header(e.to_string()))?;
        header
            .config
            .validate()
            .map_err(|e| ReplayError::Header(format!("its config is invalid: {e}")))?;
        if header.robots != robot_order(&header.config) {
            return Err(ReplayError::Header(
                "its robots do not match its config's teams".into(),
            ));
        }
        Ok(ReplayReader {
            header,
            input,
            frames: 0,
            end: None,
            failed: false,
        })
    }

    /// The header.
    pub fn header(&self) -> &Header {
        &self.header
    }

    /// The end record, once every frame has been read.
    pub fn end(&self) -> Option<&End> {
        self.end.as_ref()
    }

    fn truncated(&self, why: impl fmt::Display) -> ReplayError {
        ReplayError::Truncated {
            frames: self.frames,
            why: why.to_string(),
        }
    }

    fn next_record(&mut self) -> Result<Record, ReplayError> {
        let mut len = [0u8; 4];
        self.input
            .read_exact(&mut len)
            .map_err(|e| self.truncated(e))?;
        let len = u32::from_le_bytes(len);
        if len > MAX_RECORD {
            return Err(ReplayError::Damaged {
                frames: self.frames,
                why: format!("a record of {len} bytes"),
            });
        }
        let mut bytes = vec![0u8; len as usize];
        self.input
            .read_exact(&mut bytes)
            .map_err(|e| self.truncated(e))?;
        postcard::from_bytes(&bytes).map_err(|e| ReplayError::Damaged {
            frames: self.frames,
            why: e.to_string(),
        })
    }
}

impl<R: Read> Iterator for ReplayReader<R> {
    type Item = Result<Frame, ReplayError>;

    fn next(&mut self) -> Option<Self::Item> {
        if self.end.is_some() || self.failed {
            return None;
        }
        let record = self.next_record();
        let robots = self.header.robots.len();
        match record {
            Ok(Record::Frame(f)) if f.robots.len() != robots => {
                self.failed = true;
                Some(Err(ReplayError::Damaged {
                    frames: self.frames,
                    why: format!("{} poses for {robots} robots", f.robots.len()),
                }))
            }
            Ok(Record::Frame(f)) => {
                self.frames += 1;
                Some(Ok(f))
            }
            Ok(Record::End(e)) => {
                // Nothing follows the end but the gzip trailer, whose checksum is read here.
                let mut rest = Vec::new();
                if let Err(err) = self.input.read_to_end(&mut rest) {
                    self.failed = true;
                    return Some(Err(self.truncated(err)));
                }
                if !rest.is_empty() {
                    self.failed = true;
                    return Some(Err(ReplayError::Damaged {
                        frames: self.frames,
                        why: format!("{} bytes after the end record", rest.len()),
                    }));
                }
                self.end = Some(e);
                None
            }
            Err(e) => {
                self.failed = true;
                Some(Err(e))
            }
        }
    }
}

/// A whole replay in memory.
#[derive(Clone, Debug, PartialEq)]
pub struct Replay {
    /// The header.
    pub header: Header,
    /// Every frame, in order.
    pub frames: Vec<Frame>,
    /// How the game ended.
    pub end: End,
}

impl Replay {
    /// Recorded `frames` of game `game` of `config` as a replay of the current version, the
    /// end taken from the frames ([`End::of`]).
    pub fn of_game(
        config: &SimConfig,
        game: u32,
        teams: PerTeam<TeamInfo>,
        frames: Vec<Frame>,
    ) -> Replay {
        Replay {
            header: Header::new(config, game, teams, Kept::Game),
            end: End::of(&frames),
            frames,
        }
    }

    /// Only the frames around each goal ([`Replay::goal_windows`]); `None` without a goal.
    pub fn goals_only(self, before: u32, after: u32) -> Option<Replay> {
        let windows = self.goal_windows(before, after);
        if windows.is_empty() {
            return None;
        }
        let frames = windows
            .into_iter()
            .flat_map(|w| self.frames[w].to_vec())
            .collect();
        Some(Replay {
            header: Header {
                kept: Kept::Goals { before, after },
                ..self.header
            },
            frames,
            end: self.end,
        })
    }

    /// Reads a whole replay; a truncated or damaged one is an error.
    pub fn read(input: impl Read) -> Result<Replay, ReplayError> {
        let mut reader = ReplayReader::new(input)?;
        let frames = reader.by_ref().collect::<Result<Vec<_>, _>>()?;
        let end = reader
            .end
            .take()
            .ok_or_else(|| reader.truncated("no end"))?;
        Ok(Replay {
            header: reader.header,
            frames,
            end,
        })
    }

    /// Reads the replay file at `path`.
    pub fn load(path: &Path) -> Result<Replay, ReplayError> {
        let file = std::fs::File::open(path).map_err(FileError::of("cannot read", path))?;
        Replay::read(file)
    }

    /// The file's bytes.
    pub fn to_bytes(&self) -> Vec<u8> {
        let mut w = ReplayWriter::new(Vec::new(), &self.header).expect("writing to memory");
        for f in &self.frames {
            w.frame(f).expect("writing to memory");
        }
        w.finish(&self.end).expect("writing to memory")
    }

    /// A digest of the play (every frame and the end record as the file encodes them, not
    /// the header): the first 8 bytes of their BLAKE3 hash, 16 hex digits. Two replays of the
    /// same play agree on it whatever their headers say (a re-simulation names a URL where
    /// `eval` names a path), on every build and target.
    pub fn digest(&self) -> String {
        let mut h = blake3::Hasher::new();
        let mut buf = Vec::new();
        let records = self.frames.iter().cloned().map(Record::Frame);
        for r in records.chain([Record::End(self.end.clone())]) {
            buf.clear();
            buf = postcard::to_extend(&r, buf).expect("a record always serializes");
            h.update(&(buf.len() as u32).to_le_bytes());
            h.update(&buf);
        }
        h.finalize().as_bytes()[..8]
            .iter()
            .map(|b| format!("{b:02x}"))
            .collect()
    }

    /// What the replay holds, as JSON for a person or a script: the header without the
    /// config (the format, versions, seed, game, teams and their tables' provenance, what was
    /// kept), the frames, the end and the [`Replay::digest`].
    pub fn info(&self) -> serde_json::Value {
        let h = &self.header;
        serde_json::json!({
            "format": h.format,
            "version": h.version,
            "crate_version": h.crate_version,
            "seed": h.seed,
            "game": h.game,
            "teams": h.teams,
            "kept": h.kept,
            "cycle_seconds": h.cycle_seconds,
            "frames": self.frames.len(),
            "end": self.end,
            "digest": self.digest(),
        })
    }

    /// Writes the replay to `path`, atomically.
    pub fn save(&self, path: &Path) -> Result<(), ReplayError> {
        Ok(write_atomic(path, &self.to_bytes())?)
    }

    /// The index of the first frame after `at` with a goal (`shots`: or a shot), if any.
    pub fn next_event(&self, at: usize, shots: bool) -> Option<usize> {
        (at + 1..self.frames.len())
            .find(|&i| self.frames[i].has_goal() || (shots && self.frames[i].has_shot()))
    }

    /// Where the ball's trail ending at frame `i` begins, `max` frames long at most: it does
    /// not reach back past the end of a trial (the kick-off after it moves the ball) nor over
    /// a gap in the cycles (a goals replay).
    pub fn trail_start(&self, i: usize, max: usize) -> usize {
        let f = &self.frames;
        let ends_trial = |f: &Frame| {
            f.events
                .iter()
                .any(|e| matches!(e, Event::Goal(_) | Event::TimeOut))
        };
        let mut from = i;
        while from > 0
            && i - from + 1 < max
            && f[from - 1].cycle + 1 == f[from].cycle
            && !ends_trial(&f[from - 1])
        {
            from -= 1;
        }
        from
    }

    /// The frame indices around each goal: `before` frames up to and including the goal's
    /// and `after` past it, merged where they overlap, in order.
    pub fn goal_windows(&self, before: u32, after: u32) -> Vec<std::ops::Range<usize>> {
        goal_windows(&self.frames, before, after)
    }
}

/// [`Replay::goal_windows`] over a list of frames.
pub fn goal_windows(frames: &[Frame], before: u32, after: u32) -> Vec<std::ops::Range<usize>> {
    let mut out: Vec<std::ops::Range<usize>> = Vec::new();
    for (i, f) in frames.iter().enumerate() {
        if !f.has_goal() {
            continue;
        }
        let from = i.saturating_sub(before.saturating_sub(1) as usize);
        let to = (i + 1 + after as usize).min(frames.len());
        match out.last_mut() {
            Some(last) if last.end >= from => last.end = last.end.max(to),
            _ => out.push(from..to),
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    fn header() -> Header {
        let mut c = SimConfig::default();
        c.blue.size = 1;
        c.yellow.size = 1;
        let team = |kind| TeamInfo {
            kind,
            size: 1,
            learning: false,
            policy: None,
        };
        Header::new(
            &c,
            3,
            PerTeam::new(team(TeamKind::Aspl), team(TeamKind::Scripted)),
            Kept::Game,
        )
    }

    fn frame(cycle: u32, goal: bool) -> Frame {
        Frame {
            cycle,
            score: [0, 0],
            ball: [cycle as i16, -5],
            robots: vec![
                Pose::new(Vec2::new(0.1, -0.2), 1.5, 2, 60),
                Pose::new(Vec2::new(-0.5, 0.3), -3.1, 7, 199),
            ],
            events: if goal {
                vec![Event::Goal(Team::Blue), Event::KickOff]
            } else {
                vec![Event::Kick {
                    robot: 1,
                    kind: KickKind::Pass(2),
                }]
            },
        }
    }

    fn replay(n: u32) -> Replay {
        Replay {
            header: header(),
            frames: (0..n).map(|c| frame(c, c % 7 == 6)).collect(),
            end: End {
                cycles: n,
                score: [2, 1],
                trials: 3,
            },
        }
    }

    #[test]
    fn a_replay_reads_back_as_written() {
        let r = replay(40);
        let back = Replay::read(r.to_bytes().as_slice()).unwrap();
        assert_eq!(back, r);
    }

    #[test]
    fn the_reader_streams_frames_then_the_end() {
        let r = replay(5);
        let bytes = r.to_bytes();
        let mut reader = ReplayReader::new(bytes.as_slice()).unwrap();
        assert_eq!(reader.header().game, 3);
        assert!(reader.end().is_none());
        let cycles: Vec<u32> = reader.by_ref().map(|f| f.unwrap().cycle).collect();
        assert_eq!(cycles, [0, 1, 2, 3, 4]);
        assert_eq!(reader.end().unwrap().score, [2, 1]);
    }

    #[test]
    fn poses_keep_millimetres_and_milliradians() {
        let p = Pose::new(Vec2::new(1.0996, -0.0004), -std::f32::consts::PI, 3, 80);
        assert_eq!((p.x, p.y, p.heading), (1100, 0, -3142));
        assert!((p.pos() - Vec2::new(1.1, 0.0)).length() < 1e-6);
        assert_eq!(to_mm(100.0), i16::MAX);
        assert_eq!(to_mm(f32::NAN), 0);
    }

    #[test]
    fn every_truncation_is_refused_with_a_message() {
        let bytes = replay(30).to_bytes();
        for cut in [0, 10, bytes.len() / 3, bytes.len() / 2, bytes.len() - 9] {
            let err = Replay::read(&bytes[..cut]).unwrap_err().to_string();
            assert!(
                err.contains("truncated") || err.contains("not an aspl-soccer replay"),
                "cut at {cut}: {err}"
            );
        }
    }

    #[test]
    fn foreign_and_newer_files_are_named() {
        let err = Replay::read(&b"hello"[..]).unwrap_err().to_string();
        assert!(err.contains("not a gzip stream"), "{err}");
        let gz = |text: &str| {
            let mut e = GzEncoder::new(Vec::new(), Compression::fast());
            e.write_all(text.as_bytes()).unwrap();
            e.finish().unwrap()
        };
        let err = Replay::read(gz("{\"format\":\"aspl-soccer-checkpoint\"}\n").as_slice())
            .unwrap_err()
            .to_string();
        assert!(err.contains("aspl-soccer-checkpoint"), "{err}");
        let err =
            Replay::read(gz("{\"format\":\"aspl-soccer-replay\",\"version\":9}\n").as_slice())
                .unwrap_err()
                .to_string();
        assert!(err.contains("version 9 is newer"), "{err}");
        let err =
            Replay::read(gz("{\"format\":\"aspl-soccer-replay\",\"version\":1}\n").as_slice())
                .unwrap_err()
                .to_string();
        assert!(err.contains("header is broken"), "{err}");
    }

    #[test]
    fn a_frame_with_the_wrong_robots_is_damage() {
        let mut r = replay(4);
        r.frames[2].robots.pop();
        let err = Replay::read(r.to_bytes().as_slice())
            .unwrap_err()
            .to_string();
        assert!(err.contains("damaged at frame 2"), "{err}");
    }

    #[test]
    fn goal_windows_merge_and_stay_inside() {
        let r = replay(30); // goals at frames 6, 13, 20, 27
        assert_eq!(r.goal_windows(3, 1), [4..8, 11..15, 18..22, 25..29]);
        assert_eq!(r.goal_windows(10, 5).first(), Some(&(0..30)));
        assert_eq!(r.goal_windows(10, 5).len(), 1);
        assert_eq!(r.next_event(6, false), Some(13));
        assert_eq!(r.next_event(27, false), None);
        assert_eq!(r.next_event(0, true), Some(6));
    }
}
