//! `aspl-soccer render`: a replay drawn into a GIF or an MP4 on the CPU, with no GPU and no
//! display, by the same rasteriser as the Python API's `rgb_array` ([`crate::raster`]).
//!
//! A GIF is written with the `gif` crate over a fixed palette (the rasteriser's fill colours
//! and their blends, so the flat colours stay exact), each frame only the rectangle that
//! changed. An MP4 goes through `ffmpeg` on PATH (H.264 by default, whatever the local ffmpeg
//! picks for `.mp4`), fed raw RGB frames on its standard input.

use std::collections::HashMap;
use std::io::Write;
use std::ops::Range;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};

use thiserror::Error;

use crate::files::{FileError, write_atomic};
use crate::logic::pitch::{BALL_RADIUS_M, ROBOT_SIZE_M};
use crate::raster::{Canvas, FILL_RGB, Frame, PitchShape, RobotMark};
use crate::replay::{self, Replay, ReplayError};

/// The smallest frame side, pixels.
pub const MIN_SIDE: u32 = 16;
/// The largest frame side, pixels (the rasteriser's).
pub const MAX_SIDE: u32 = crate::raster::MAX_SIDE;

/// Cycles of the ball's trail drawn behind it (1 s).
const TRAIL_CYCLES: usize = 10;

/// What to render.
#[derive(Clone, Debug, PartialEq)]
pub struct RenderOptions {
    /// `.gif` or `.mp4`.
    pub out: PathBuf,
    /// Only the cycles around each goal (the 10 s before it and 1 s after).
    pub goals_only: bool,
    /// The first cycle drawn (inclusive), by the game's cycle numbers.
    pub from: Option<u32>,
    /// The last cycle drawn (inclusive).
    pub to: Option<u32>,
    /// Width and height, pixels.
    pub size: (u32, u32),
    /// Frames per second: 10 is real time (one frame per 100 ms decision cycle).
    pub fps: u32,
}

/// What was written.
#[derive(Clone, Debug, PartialEq)]
pub struct Rendered {
    /// Frames written.
    pub frames: usize,
    /// The cycle numbers of the first and last frame.
    pub cycles: (u32, u32),
    /// The file's size, bytes.
    pub bytes: u64,
}

/// Why a video could not be made.
#[derive(Debug, Error)]
pub enum RenderError {
    /// The replay could not be read.
    #[error("{path}: {source}")]
    Replay {
        /// The replay file.
        path: PathBuf,
        /// What was wrong.
        source: ReplayError,
    },
    /// The output could not be written.
    #[error(transparent)]
    File(#[from] FileError),
    /// Something about the request.
    #[error("{0}")]
    Invalid(String),
    /// MP4 needs ffmpeg.
    #[error(
        "writing an MP4 needs `ffmpeg` on PATH, and it was not found ({0}); install it \
         (Debian/Ubuntu: apt install ffmpeg) or write a .gif instead"
    )]
    NoFfmpeg(String),
    /// ffmpeg failed.
    #[error("ffmpeg failed: {0}")]
    Ffmpeg(String),
}

/// The container, from the output's extension.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Container {
    Gif,
    Mp4,
}

/// The frames of `r` that `opts` selects: contiguous runs of indices, in order.
pub fn select(r: &Replay, opts: &RenderOptions) -> Result<Vec<Range<usize>>, RenderError> {
    let from = opts.from.unwrap_or(0);
    let to = opts.to.unwrap_or(u32::MAX);
    if from > to {
        return Err(RenderError::Invalid(format!(
            "--from {from} is after --to {to}"
        )));
    }
    let windows = if opts.goals_only {
        r.goal_windows(replay::GOAL_CYCLES_BEFORE, replay::GOAL_CYCLES_AFTER)
    } else {
        std::iter::once(0..r.frames.len()).collect()
    };
    let mut out = Vec::new();
    for w in windows {
        // Frames may skip cycles (a goals replay); a window splits where the cycles jump.
        let mut start = None;
        for i in w.clone() {
            let c = r.frames[i].cycle;
            let inside = (from..=to).contains(&c);
            let joins = i > w.start && r.frames[i - 1].cycle + 1 == c;
            match start {
                Some(s) if !inside || !joins => {
                    out.push(s..i);
                    start = inside.then_some(i);
                }
                None if inside => start = Some(i),
                _ => {}
            }
        }
        if let Some(s) = start {
            out.push(s..w.end);
        }
    }
    if out.is_empty() {
        let what = if opts.goals_only {
            "no goal"
        } else {
            "no frame"
        };
        let span = match (r.frames.first(), r.frames.last()) {
            (Some(a), Some(b)) => format!("its cycles run {} to {}", a.cycle, b.cycle),
            _ => "it has no frames".into(),
        };
        return Err(RenderError::Invalid(format!(
            "the replay has {what} in cycles {from} to {to} ({span})"
        )));
    }
    Ok(out)
}

/// The robots of `frame` as the rasteriser draws them.
pub fn marks(header: &replay::Header, frame: &replay::Frame) -> Vec<RobotMark> {
    header
        .robots
        .iter()
        .zip(&frame.robots)
        .map(|(id, p)| RobotMark {
            side: id.team.into(),
            pos: p.pos().into(),
            heading: p.heading_rad(),
            level: Some(p.level),
            size_m: ROBOT_SIZE_M,
        })
        .collect()
}

/// Draws frame `i` of `r`, with the ball's trail ([`Replay::trail_start`]), into `canvas`.
pub fn draw(canvas: &mut Canvas, r: &Replay, i: usize) {
    let pitch = PitchShape::from(&r.header.config.pitch());
    let f = &r.frames[i];
    let robots = marks(&r.header, f);
    let trail: Vec<[f32; 2]> = r.frames[r.trail_start(i, TRAIL_CYCLES)..=i]
        .iter()
        .map(|f| f.ball_pos().into())
        .collect();
    canvas.draw(&Frame {
        pitch,
        robots: &robots,
        ball: f.ball_pos().into(),
        ball_radius_m: BALL_RADIUS_M,
        trail: &trail,
    });
}

/// Renders the replay at `path` as `opts` says.
pub fn render(path: &Path, opts: &RenderOptions) -> Result<Rendered, RenderError> {
    let container = match opts.out.extension().and_then(|e| e.to_str()) {
        Some(e) if e.eq_ignore_ascii_case("gif") => Container::Gif,
        Some(e) if e.eq_ignore_ascii_case("mp4") => Container::Mp4,
        _ => {
            return Err(RenderError::Invalid(format!(
                "{}: the output must end in .gif or .mp4",
                opts.out.display()
            )));
        }
    };
    let (w, h) = opts.size;
    let sides = MIN_SIDE..=MAX_SIDE;
    if !sides.contains(&w) || !sides.contains(&h) {
        return Err(RenderError::Invalid(format!(
            "--size {w}x{h}: each side must be {MIN_SIDE} to {MAX_SIDE} pixels"
        )));
    }
    if container == Container::Mp4 && (w % 2 == 1 || h % 2 == 1) {
        return Err(RenderError::Invalid(format!(
            "--size {w}x{h}: an MP4 needs an even width and height"
        )));
    }
    if !(1..=50).contains(&opts.fps) {
        return Err(RenderError::Invalid(format!(
            "--fps {}: must be 1 to 50",
            opts.fps
        )));
    }
    let r = Replay::load(path).map_err(|source| RenderError::Replay {
        path: path.to_path_buf(),
        source,
    })?;
    let runs = select(&r, opts)?;
    let mut canvas = Canvas::new(w, h).map_err(|e| RenderError::Invalid(e.to_string()))?;
    let order = runs.iter().flat_map(|run| run.clone());
    let frames = runs.iter().map(|run| run.len()).sum();
    let cycles = (
        r.frames[runs[0].start].cycle,
        r.frames[runs[runs.len() - 1].end - 1].cycle,
    );
    let bytes = match container {
        Container::Gif => {
            let mut gif = GifWriter::new(w, h, opts.fps)?;
            for i in order {
                draw(&mut canvas, &r, i);
                gif.frame(&canvas)?;
            }
            let bytes = gif.finish()?;
            write_atomic(&opts.out, &bytes)?;
            bytes.len() as u64
        }
        Container::Mp4 => mp4(&opts.out, w, h, opts.fps, |out| {
            let mut rgb = Vec::new();
            for i in order {
                draw(&mut canvas, &r, i);
                canvas.rgb_into(&mut rgb);
                out.write_all(&rgb)?;
            }
            Ok(())
        })?,
    };
    Ok(Rendered {
        frames,
        cycles,
        bytes,
    })
}

/// The GIF palette: every fill colour, then their blends with the pitch, the background and
/// each other at a quarter, half and three quarters, as long as there is room.
fn palette() -> Vec<[u8; 3]> {
    let mut p: Vec<[u8; 3]> = FILL_RGB.to_vec();
    let blend = |a: [u8; 3], b: [u8; 3], t: u32| -> [u8; 3] {
        std::array::from_fn(|k| ((u32::from(a[k]) * (4 - t) + u32::from(b[k]) * t + 2) / 4) as u8)
    };
    let bases = FILL_RGB;
    'fill: for (i, a) in bases.iter().enumerate() {
        for b in &bases[..i] {
            for t in 1..4 {
                if p.len() == 256 {
                    break 'fill;
                }
                let c = blend(*a, *b, t);
                if !p.contains(&c) {
                    p.push(c);
                }
            }
        }
    }
    p
}

/// An animated GIF being written into memory, over the fixed [`palette`].
struct GifWriter {
    encoder: gif::Encoder<Vec<u8>>,
    palette: Vec<[u8; 3]>,
    nearest: HashMap<[u8; 3], u8>,
    width: u32,
    height: u32,
    delay: u16,
    previous: Vec<u8>,
    pixels: Vec<u8>,
}

impl GifWriter {
    fn new(width: u32, height: u32, fps: u32) -> Result<GifWriter, RenderError> {
        let palette = palette();
        let flat: Vec<u8> = palette.iter().flatten().copied().collect();
        let gif_err = |e: gif::EncodingError| RenderError::Invalid(format!("GIF: {e}"));
        let mut encoder =
            gif::Encoder::new(Vec::new(), width as u16, height as u16, &flat).map_err(gif_err)?;
        encoder.set_repeat(gif::Repeat::Infinite).map_err(gif_err)?;
        Ok(GifWriter {
            encoder,
            nearest: palette
                .iter()
                .enumerate()
                .map(|(i, c)| (*c, i as u8))
                .collect(),
            palette,
            width,
            height,
            delay: (100 / fps).max(2) as u16,
            previous: Vec::new(),
            pixels: Vec::new(),
        })
    }

    fn index(&mut self, c: [u8; 3]) -> u8 {
        if let Some(&i) = self.nearest.get(&c) {
            return i;
        }
        let d = |p: &[u8; 3]| -> i32 {
            (0..3)
                .map(|k| (i32::from(p[k]) - i32::from(c[k])).pow(2))
                .sum()
        };
        let i = (0..self.palette.len())
            .min_by_key(|&i| d(&self.palette[i]))
            .unwrap_or(0) as u8;
        self.nearest.insert(c, i);
        i
    }

    /// Appends the canvas as the next frame: only the rectangle that changed since the last.
    fn frame(&mut self, canvas: &Canvas) -> Result<(), RenderError> {
        let rgba = canvas.rgba();
        let mut pixels = std::mem::take(&mut self.pixels);
        pixels.clear();
        for p in rgba.chunks_exact(4) {
            pixels.push(self.index([p[0], p[1], p[2]]));
        }
        let (w, h) = (self.width as usize, self.height as usize);
        // The changed rectangle; a whole frame the first time, one pixel when nothing moved.
        let (mut x0, mut y0, mut x1, mut y1) = (w, h, 0, 0);
        if self.previous.len() == pixels.len() {
            for y in 0..h {
                let row = y * w..(y + 1) * w;
                let (a, b) = (&pixels[row.clone()], &self.previous[row]);
                if let Some(first) = (0..w).find(|&x| a[x] != b[x]) {
                    let last = (0..w).rfind(|&x| a[x] != b[x]).unwrap_or(first);
                    (x0, x1) = (x0.min(first), x1.max(last + 1));
                    (y0, y1) = (y0.min(y), y + 1);
                }
            }
            if x0 >= x1 {
                (x0, y0, x1, y1) = (0, 0, 1, 1);
            }
        } else {
            (x0, y0, x1, y1) = (0, 0, w, h);
        }
        let mut sub = Vec::with_capacity((x1 - x0) * (y1 - y0));
        for y in y0..y1 {
            sub.extend_from_slice(&pixels[y * w + x0..y * w + x1]);
        }
        let mut f = gif::Frame::from_indexed_pixels((x1 - x0) as u16, (y1 - y0) as u16, sub, None);
        (f.left, f.top, f.delay) = (x0 as u16, y0 as u16, self.delay);
        f.dispose = gif::DisposalMethod::Keep;
        self.encoder
            .write_frame(&f)
            .map_err(|e| RenderError::Invalid(format!("GIF: {e}")))?;
        self.pixels = std::mem::replace(&mut self.previous, pixels);
        Ok(())
    }

    fn finish(self) -> Result<Vec<u8>, RenderError> {
        self.encoder
            .into_inner()
            .map_err(|e| RenderError::Invalid(format!("GIF: {e}")))
    }
}

/// Pipes raw RGB frames (what `feed` writes) into ffmpeg, which writes `out` (through a
/// temporary file in the same folder, renamed when ffmpeg succeeds). Returns the size.
fn mp4(
    out: &Path,
    width: u32,
    height: u32,
    fps: u32,
    feed: impl FnOnce(&mut dyn Write) -> std::io::Result<()>,
) -> Result<u64, RenderError> {
    let name = out.file_name().and_then(|n| n.to_str()).unwrap_or("out");
    let tmp = out.with_file_name(format!(".{name}.tmp-{}", std::process::id()));
    let mut child = Command::new("ffmpeg")
        .args(["-hide_banner", "-loglevel", "error", "-y", "-f", "rawvideo"])
        .args(["-pix_fmt", "rgb24", "-s", &format!("{width}x{height}")])
        .args([
            "-r",
            &fps.to_string(),
            "-i",
            "-",
            "-an",
            "-pix_fmt",
            "yuv420p",
        ])
        .args(["-movflags", "+faststart", "-f", "mp4"])
        .arg(&tmp)
        .stdin(Stdio::piped())
        .stdout(Stdio::null())
        .stderr(Stdio::piped())
        .spawn()
        .map_err(|e| RenderError::NoFfmpeg(e.to_string()))?;
    let fed = {
        let mut stdin = child.stdin.take().expect("ffmpeg's stdin is piped");
        feed(&mut stdin)
    };
    let output = child
        .wait_with_output()
        .map_err(|e| RenderError::Ffmpeg(e.to_string()))?;
    let failed = |why: String| {
        let _ = std::fs::remove_file(&tmp);
        RenderError::Ffmpeg(why)
    };
    if !output.status.success() {
        return Err(failed(format!(
            "{}: {}",
            output.status,
            String::from_utf8_lossy(&output.stderr).trim()
        )));
    }
    fed.map_err(|e| failed(format!("writing frames: {e}")))?;
    std::fs::rename(&tmp, out).map_err(FileError::of("cannot write", out))?;
    let len = std::fs::metadata(out)
        .map_err(FileError::of("cannot read", out))?
        .len();
    Ok(len)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_palette_holds_every_fill_colour_first_and_fits_a_gif() {
        let p = palette();
        assert!(p.len() <= 256);
        assert_eq!(&p[..FILL_RGB.len()], &FILL_RGB);
        let mut unique = p.clone();
        unique.sort();
        unique.dedup();
        assert_eq!(unique.len(), p.len());
    }
}
