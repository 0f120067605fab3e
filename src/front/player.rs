//! The app's replay player: a [`Replay`] in memory, a cursor on one of its frames, playing or
//! paused at a speed. The view draws what the cursor's frame recorded, with the same
//! overlays as live play: levels as recorded, the potential field computed from the
//! recorded positions ([`crate::sim::potentials_at`]), the ball's trail from the frames
//! before it, kicks and collisions from their events.

use std::time::Duration;

use bevy::math::Vec2;

use crate::logic::aspl::Level;
use crate::logic::team::PerTeam;
use crate::replay::{Event, Frame, KickKind, Replay};
use crate::sim::{Clock, RobotView, potentials_at};

/// The speeds a replay offers, × real time.
pub const REPLAY_SPEEDS: [f64; 7] = [0.25, 0.5, 1.0, 2.0, 4.0, 16.0, 64.0];

/// Frames of the ball's trail (2 s, as live play's 120 physics steps).
const TRAIL_FRAMES: usize = 20;
/// Frames a kick or collision mark stays (1.5 s, as live play's 90 steps).
pub const MARK_FRAMES: usize = 15;

/// A kick in a recent frame.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ReplayKick {
    /// Where the ball was.
    pub at: Vec2,
    /// The ball's velocity over the next cycle (m/s), from the recorded positions.
    pub velocity: Vec2,
    /// The kicker's team.
    pub team: crate::logic::team::Team,
    /// Whether the referee called it a pass.
    pub pass: bool,
    /// Frames since (0: this frame).
    pub age: usize,
}

/// A replay being watched.
#[derive(Clone, Debug)]
pub struct Player {
    /// The replay.
    pub replay: Replay,
    /// What it was opened from (a path or a file name), for the panel.
    pub name: String,
    /// The replay's [`Replay::digest`], taken when it was opened.
    pub digest: String,
    cursor: usize,
    /// Playing (else paused).
    pub playing: bool,
    /// × real time (10 frames a second at 1).
    pub speed: f64,
    owed: f64,
}

impl Player {
    /// A player at the replay's first frame, playing at real time.
    pub fn new(name: String, replay: Replay) -> Player {
        Player {
            playing: replay.frames.len() > 1,
            digest: replay.digest(),
            replay,
            name,
            cursor: 0,
            speed: 1.0,
            owed: 0.0,
        }
    }

    /// The frame index the cursor is on.
    pub fn cursor(&self) -> usize {
        self.cursor
    }

    /// Frames in the replay.
    pub fn len(&self) -> usize {
        self.replay.frames.len()
    }

    /// Whether the replay has no frame (a file always has one; see [`Player::open`]).
    pub fn is_empty(&self) -> bool {
        self.replay.frames.is_empty()
    }

    /// The frame under the cursor.
    pub fn frame(&self) -> &Frame {
        &self.replay.frames[self.cursor]
    }

    /// Puts the cursor on frame `i` (clamped to the replay).
    pub fn seek(&mut self, i: usize) {
        self.cursor = i.min(self.len().saturating_sub(1));
        self.owed = 0.0;
    }

    /// Moves the cursor by `delta` frames (clamped).
    pub fn step(&mut self, delta: i64) {
        let to = (self.cursor as i64 + delta).max(0) as usize;
        self.seek(to);
    }

    /// Jumps to the next frame with a goal (or, with `shots`, a goal or a shot); stays put
    /// when there is none. Returns whether it moved.
    pub fn next_event(&mut self, shots: bool) -> bool {
        match self.replay.next_event(self.cursor, shots) {
            Some(i) => {
                self.seek(i);
                true
            }
            None => false,
        }
    }

    /// Jumps back to the previous frame with a goal. Returns whether it moved.
    pub fn previous_goal(&mut self) -> bool {
        match (0..self.cursor)
            .rev()
            .find(|&i| self.replay.frames[i].has_goal())
        {
            Some(i) => {
                self.seek(i);
                true
            }
            None => false,
        }
    }

    /// Advances by the frames `real_dt` is worth at the speed, while playing; stops at the
    /// last frame.
    pub fn advance(&mut self, real_dt: Duration) {
        if !self.playing {
            self.owed = 0.0;
            return;
        }
        let c = &self.replay.header.config;
        let per_s = f64::from(c.physics_hz) / f64::from(c.steps_per_cycle.max(1));
        // A slow frame does not jump further than a quarter second's worth.
        self.owed += (real_dt.as_secs_f64() * per_s * self.speed).min(0.25 * per_s * self.speed);
        // A hair over, so that 0.1 s at 10 frames a second is one frame, not 0.999….
        let n = (self.owed + 1e-9).floor();
        self.owed = (self.owed - n).max(0.0);
        let at_end = self.cursor + n as usize >= self.len() - 1;
        self.cursor = (self.cursor + n as usize).min(self.len() - 1);
        if at_end {
            self.playing = false;
        }
    }

    /// The clock and score of the frame under the cursor.
    pub fn clock(&self) -> Clock {
        let f = self.frame();
        let trials = self.replay.frames[..=self.cursor]
            .iter()
            .flat_map(|f| &f.events)
            .filter(|e| matches!(e, Event::Goal(_) | Event::TimeOut))
            .count() as u32;
        Clock {
            game: self.replay.header.game,
            cycle: f.cycle,
            step: u64::from(f.cycle) * u64::from(self.replay.header.config.steps_per_cycle),
            score: PerTeam(f.score.map(u32::from)),
            trials,
        }
    }

    /// Every robot of the frame under the cursor as the view draws it, with the potentials
    /// of the recorded positions. The drive is not recorded: it is zero.
    pub fn robots(&self) -> Vec<RobotView> {
        let h = &self.replay.header;
        let f = self.frame();
        let bodies: Vec<_> = h
            .robots
            .iter()
            .zip(&f.robots)
            .map(|(id, p)| (*id, p.pos(), p.heading_rad()))
            .collect();
        let potentials = potentials_at(&h.config, &bodies, f.ball_pos());
        bodies
            .iter()
            .zip(&f.robots)
            .zip(potentials)
            .map(|(((id, pos, heading), p), potentials)| RobotView {
                id: *id,
                pos: *pos,
                heading: *heading,
                level: Level::from_index(usize::from(p.level.min(7))),
                potentials,
                drive: Vec2::ZERO,
                learning: h.teams[id.team].learning,
            })
            .collect()
    }

    /// The ball of the frame under the cursor.
    pub fn ball(&self) -> Vec2 {
        self.frame().ball_pos()
    }

    /// The ball's positions over the last 2 s up to the cursor, oldest first
    /// ([`Replay::trail_start`]).
    pub fn trail(&self) -> Vec<Vec2> {
        let from = self.replay.trail_start(self.cursor, TRAIL_FRAMES);
        self.replay.frames[from..=self.cursor]
            .iter()
            .map(Frame::ball_pos)
            .collect()
    }

    /// The kicks of the last [`MARK_FRAMES`] frames up to the cursor.
    pub fn kicks(&self) -> Vec<ReplayKick> {
        let frames = &self.replay.frames;
        let h = &self.replay.header;
        let from = self.cursor.saturating_sub(MARK_FRAMES - 1);
        let mut out = Vec::new();
        for i in from..=self.cursor {
            let next = frames.get(i + 1).unwrap_or(&frames[i]);
            let velocity = (next.ball_pos() - frames[i].ball_pos()) / h.cycle_seconds.max(1e-3);
            for e in &frames[i].events {
                if let Event::Kick { robot, kind } = e
                    && let Some(id) = h.robots.get(usize::from(*robot))
                {
                    out.push(ReplayKick {
                        at: frames[i].ball_pos(),
                        velocity,
                        team: id.team,
                        pass: matches!(kind, KickKind::Pass(_)),
                        age: self.cursor - i,
                    });
                }
            }
        }
        out
    }

    /// The collisions of the last [`MARK_FRAMES`] frames up to the cursor, with their ages.
    pub fn collisions(&self) -> Vec<(Vec2, usize)> {
        let from = self.cursor.saturating_sub(MARK_FRAMES - 1);
        (from..=self.cursor)
            .flat_map(|i| {
                self.replay.frames[i]
                    .events
                    .iter()
                    .filter_map(move |e| match e {
                        Event::Collision { x, y } => Some((
                            Vec2::new(crate::replay::from_mm(*x), crate::replay::from_mm(*y)),
                            self.cursor - i,
                        )),
                        _ => None,
                    })
            })
            .collect()
    }
}
