//! A CPU rasteriser of one top-down match frame into an RGB(A) byte buffer, on tiny-skia:
//! the pitch to scale with its goal pockets and markings, the robots as rotated squares with a
//! heading mark and an optional level ring, the ball and its trail. No GPU and no window; it
//! depends on tiny-skia and std only (and knows the crate's `Pitch` and `Team` to take a shape and a colour).
//!
//! Coordinates are pitch metres, origin at the centre spot, +x towards the goal Blue attacks
//! (drawn on the right), +y up. Image rows run downwards, so y is flipped.

use std::fmt;

use tiny_skia::{Color, FillRule, Paint, PathBuilder, Pixmap, Rect, Stroke, Transform};

/// The largest canvas side, in pixels.
pub const MAX_SIDE: u32 = 4096;

/// The pitch surface (the view's `PITCH_GREEN`).
pub const PITCH_RGB: [u8; 3] = [33, 115, 51];
/// Blue robots (the view's `BLUE`).
pub const BLUE_RGB: [u8; 3] = [38, 89, 242];
/// Yellow robots (the view's `YELLOW`).
pub const YELLOW_RGB: [u8; 3] = [250, 217, 26];
/// The ball (the view's `BALL_ORANGE`).
pub const BALL_RGB: [u8; 3] = [255, 115, 0];
/// The level rings, by zero-based level index (the view's `level_color`, levels 1 to 8).
pub const LEVEL_RGB: [[u8; 3]; 8] = [
    [255, 38, 38],
    [255, 140, 0],
    [242, 242, 242],
    [51, 230, 230],
    [179, 77, 255],
    [77, 255, 77],
    [255, 102, 204],
    [153, 153, 255],
];

/// Outside the pitch (the app's clear colour).
const BACKGROUND_RGB: [u8; 3] = [20, 23, 26];
/// The goal pockets (the view's `GOAL_GREY`).
const GOAL_RGB: [u8; 3] = [77, 82, 77];
/// A robot's heading mark.
const MARK_RGB: [u8; 3] = [26, 26, 26];
/// The pitch markings: white at 85 % opacity (the view's `LINE_WHITE`).
const LINE_RGBA: [u8; 4] = [255, 255, 255, 217];

/// Every colour the rasteriser fills with, opaque (the markings as they land on the pitch):
/// what a fixed palette (a GIF's) must hold exactly; edges blend between them.
pub const FILL_RGB: [[u8; 3]; 16] = [
    BACKGROUND_RGB,
    PITCH_RGB,
    GOAL_RGB,
    MARK_RGB,
    over(LINE_RGBA, PITCH_RGB),
    BLUE_RGB,
    YELLOW_RGB,
    BALL_RGB,
    LEVEL_RGB[0],
    LEVEL_RGB[1],
    LEVEL_RGB[2],
    LEVEL_RGB[3],
    LEVEL_RGB[4],
    LEVEL_RGB[5],
    LEVEL_RGB[6],
    LEVEL_RGB[7],
];

/// `top` over an opaque `bottom`, rounded per channel.
const fn over(top: [u8; 4], bottom: [u8; 3]) -> [u8; 3] {
    let a = top[3] as u32;
    let mut out = [0u8; 3];
    let mut i = 0;
    while i < 3 {
        out[i] = ((top[i] as u32 * a + bottom[i] as u32 * (255 - a) + 127) / 255) as u8;
        i += 1;
    }
    out
}

/// Space kept around the pitch and its goal pockets, in metres (as the view's camera).
const MARGIN_M: f32 = 0.1;
/// Space kept around the pitch and its goal pockets, in pixels, at the least.
const MARGIN_PX: f32 = 2.0;
/// Width of the pitch markings and level rings, in metres (1 px at the least).
const LINE_M: f32 = 0.01;
/// Width of the ball's trail, in metres (1 px at the least).
const TRAIL_M: f32 = 0.005;
/// The smallest ball radius drawn, in pixels, so the ball never vanishes.
const MIN_BALL_PX: f32 = 3.0;
/// The smallest robot edge drawn, in pixels.
const MIN_ROBOT_PX: f32 = 2.0;
/// Level ring radius, in robot edges (as the view).
const RING_RADIUS: f32 = 0.85;

/// The pitch's size, in metres.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PitchShape {
    /// Goal line to goal line, along x.
    pub length_m: f32,
    /// Side wall to side wall, along y.
    pub width_m: f32,
    /// Width of each goal mouth.
    pub goal_width_m: f32,
    /// Depth of each goal pocket behind its goal line.
    pub goal_depth_m: f32,
}

/// A robot's team: picks its colour.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Side {
    /// Drawn in [`BLUE_RGB`].
    Blue,
    /// Drawn in [`YELLOW_RGB`].
    Yellow,
}

impl From<&crate::logic::pitch::Pitch> for PitchShape {
    fn from(p: &crate::logic::pitch::Pitch) -> PitchShape {
        PitchShape {
            length_m: p.length_m,
            width_m: p.width_m,
            goal_width_m: p.goal_width_m,
            goal_depth_m: p.goal_depth_m,
        }
    }
}

impl From<crate::logic::team::Team> for Side {
    fn from(t: crate::logic::team::Team) -> Side {
        match t {
            crate::logic::team::Team::Blue => Side::Blue,
            crate::logic::team::Team::Yellow => Side::Yellow,
        }
    }
}

impl Side {
    /// The body colour.
    pub fn rgb(self) -> [u8; 3] {
        match self {
            Side::Blue => BLUE_RGB,
            Side::Yellow => YELLOW_RGB,
        }
    }
}

/// One robot to draw.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RobotMark {
    /// Its team.
    pub side: Side,
    /// Centre, in pitch metres. A non-finite one is not drawn.
    pub pos: [f32; 2],
    /// Facing angle in radians, counter-clockwise from +x.
    pub heading: f32,
    /// Zero-based ASPL level index (0 to 7), drawn as a ring in [`LEVEL_RGB`] (a larger index
    /// takes the last colour); `None` draws no ring.
    pub level: Option<u8>,
    /// Edge length of the square body, in metres.
    pub size_m: f32,
}

/// Everything one frame shows.
#[derive(Clone, Copy, Debug)]
pub struct Frame<'a> {
    /// The pitch, fitted into the canvas.
    pub pitch: PitchShape,
    /// The robots, drawn in order.
    pub robots: &'a [RobotMark],
    /// Ball centre, in pitch metres. A non-finite one is not drawn.
    pub ball: [f32; 2],
    /// Ball radius, in metres (drawn at least 3 px).
    pub ball_radius_m: f32,
    /// Past ball positions, oldest first, drawn as a thin line that fades towards the oldest;
    /// may be empty.
    pub trail: &'a [[f32; 2]],
}

/// Why a canvas could not be made.
#[derive(Debug)]
pub struct RasterError(pub String);

impl fmt::Display for RasterError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for RasterError {}

/// A drawing surface of a fixed size, reused from frame to frame: the pixel buffers and the
/// path storage are allocated once, and the static pitch layer is redrawn only when the pitch
/// changes.
pub struct Canvas {
    /// The finished frame; opaque everywhere.
    pixmap: Pixmap,
    /// Background, goal pockets, pitch and markings for `layer_pitch`.
    layer: Pixmap,
    /// The pitch `layer` shows, if any yet.
    layer_pitch: Option<PitchShape>,
    /// Path storage kept between shapes.
    path: PathBuilder,
}

impl Canvas {
    /// A canvas of `width` x `height` pixels, filled with the background colour. Each side
    /// must be 1 to [`MAX_SIDE`].
    pub fn new(width: u32, height: u32) -> Result<Canvas, RasterError> {
        let bad = || {
            RasterError(format!(
                "canvas size {width}x{height} is out of range: each side must be 1 to {MAX_SIDE} pixels"
            ))
        };
        if width == 0 || height == 0 || width > MAX_SIDE || height > MAX_SIDE {
            return Err(bad());
        }
        let mut pixmap = Pixmap::new(width, height).ok_or_else(bad)?;
        pixmap.fill(opaque(BACKGROUND_RGB));
        Ok(Canvas {
            layer: pixmap.clone(),
            pixmap,
            layer_pitch: None,
            path: PathBuilder::new(),
        })
    }

    /// Width in pixels.
    pub fn width(&self) -> u32 {
        self.pixmap.width()
    }

    /// Height in pixels.
    pub fn height(&self) -> u32 {
        self.pixmap.height()
    }

    /// Draws `frame` over the whole canvas: the pitch with its goal pockets fitted in with a
    /// margin, aspect kept and centred, then the trail, the robots and the ball on top.
    pub fn draw(&mut self, frame: &Frame) {
        let view = View::fit(&frame.pitch, self.width(), self.height());
        if self.layer_pitch != Some(frame.pitch) {
            self.layer.fill(opaque(BACKGROUND_RGB));
            if let Some(view) = view {
                let mut pen = Pen {
                    pixmap: &mut self.layer,
                    path: &mut self.path,
                };
                pen.pitch(view, &frame.pitch);
            }
            self.layer_pitch = Some(frame.pitch);
        }
        self.pixmap.data_mut().copy_from_slice(self.layer.data());
        let Some(view) = view else {
            return;
        };
        let mut pen = Pen {
            pixmap: &mut self.pixmap,
            path: &mut self.path,
        };
        pen.trail(view, frame.trail);
        for robot in frame.robots {
            pen.robot(view, robot);
        }
        pen.ball(view, frame.ball, frame.ball_radius_m);
    }

    /// The frame as RGB bytes: `height` rows of `width` pixels, top row first (shape
    /// (H, W, 3)).
    pub fn rgb(&self) -> Vec<u8> {
        let mut out = Vec::new();
        self.rgb_into(&mut out);
        out
    }

    /// [`Canvas::rgb`] into `out`, replacing its contents (no allocation once it is large
    /// enough).
    pub fn rgb_into(&self, out: &mut Vec<u8>) {
        let n = self.width() as usize * self.height() as usize * 3;
        out.truncate(n);
        out.resize(n, 0);
        for (o, p) in out
            .chunks_exact_mut(3)
            .zip(self.pixmap.data().chunks_exact(4))
        {
            o.copy_from_slice(&p[..3]);
        }
    }

    /// The frame as RGBA bytes, row-major, top row first. Alpha is 255 everywhere, so the
    /// premultiplied storage equals plain RGBA.
    pub fn rgba(&self) -> &[u8] {
        self.pixmap.data()
    }
}

/// Pitch metres to pixels: scaled, centred, y flipped.
#[derive(Clone, Copy, Debug)]
struct View {
    /// Pixels per metre.
    scale: f32,
    /// The pixel of the centre spot.
    cx: f32,
    cy: f32,
}

impl View {
    /// The largest scale that shows the pitch, its goal pockets and the margin; `None` for a
    /// degenerate pitch or a canvas too small for anything.
    fn fit(pitch: &PitchShape, width: u32, height: u32) -> Option<View> {
        let valid = pitch.length_m > 0.0
            && pitch.width_m > 0.0
            && pitch.goal_width_m.is_finite()
            && pitch.goal_depth_m.is_finite();
        if !valid {
            return None;
        }
        let world_w = pitch.length_m + 2.0 * pitch.goal_depth_m.max(0.0) + 2.0 * MARGIN_M;
        let world_h = pitch.width_m.max(pitch.goal_width_m) + 2.0 * MARGIN_M;
        let scale = ((width as f32 - 2.0 * MARGIN_PX) / world_w)
            .min((height as f32 - 2.0 * MARGIN_PX) / world_h);
        (scale.is_finite() && scale > 0.0).then_some(View {
            scale,
            cx: width as f32 / 2.0,
            cy: height as f32 / 2.0,
        })
    }

    /// The pixel of a point in metres.
    fn px(self, x: f32, y: f32) -> (f32, f32) {
        (self.cx + x * self.scale, self.cy - y * self.scale)
    }

    /// A length in metres, in pixels, at least `min`.
    fn len(self, m: f32, min: f32) -> f32 {
        (m * self.scale).max(min)
    }
}

/// Draws onto one pixmap, reusing one path's storage.
struct Pen<'a> {
    pixmap: &'a mut Pixmap,
    path: &'a mut PathBuilder,
}

impl Pen<'_> {
    /// Fills the path `build` makes (in pixels), anti-aliased.
    fn fill(&mut self, rgba: [u8; 4], rule: FillRule, build: impl FnOnce(&mut PathBuilder)) {
        let mut pb = std::mem::replace(self.path, PathBuilder::new());
        build(&mut pb);
        if let Some(path) = pb.finish() {
            let paint = paint(rgba);
            self.pixmap
                .fill_path(&path, &paint, rule, Transform::identity(), None);
            *self.path = path.clear();
        }
    }

    /// Strokes the path `build` makes (in pixels), `width` px wide, anti-aliased.
    fn stroke(&mut self, rgba: [u8; 4], width: f32, build: impl FnOnce(&mut PathBuilder)) {
        let mut pb = std::mem::replace(self.path, PathBuilder::new());
        build(&mut pb);
        if let Some(path) = pb.finish() {
            let stroke = Stroke {
                width,
                ..Stroke::default()
            };
            let paint = paint(rgba);
            self.pixmap
                .stroke_path(&path, &paint, &stroke, Transform::identity(), None);
            *self.path = path.clear();
        }
    }

    /// Fills the rectangle between two corners given in metres.
    fn rect_m(&mut self, view: View, rgb: [u8; 3], a: (f32, f32), b: (f32, f32)) {
        let (ax, ay) = view.px(a.0, a.1);
        let (bx, by) = view.px(b.0, b.1);
        if let Some(rect) = Rect::from_ltrb(ax.min(bx), ay.min(by), ax.max(bx), ay.max(by)) {
            self.pixmap
                .fill_rect(rect, &paint(with_alpha(rgb)), Transform::identity(), None);
        }
    }

    /// The static layer: goal pockets, pitch surface and markings.
    fn pitch(&mut self, view: View, p: &PitchShape) {
        let (hl, hw) = (p.length_m / 2.0, p.width_m / 2.0);
        let gw = p.goal_width_m.clamp(0.0, p.width_m) / 2.0;
        let gd = p.goal_depth_m.max(0.0);
        for s in [-1.0f32, 1.0] {
            self.rect_m(view, GOAL_RGB, (s * hl, gw), (s * (hl + gd), -gw));
        }
        self.rect_m(view, PITCH_RGB, (-hl, hw), (hl, -hw));

        let line = view.len(LINE_M, 1.0);
        // The outline, round the goal pockets.
        let outline = [
            (-hl, hw),
            (hl, hw),
            (hl, gw),
            (hl + gd, gw),
            (hl + gd, -gw),
            (hl, -gw),
            (hl, -hw),
            (-hl, -hw),
            (-hl, -gw),
            (-hl - gd, -gw),
            (-hl - gd, gw),
            (-hl, gw),
        ];
        self.stroke(LINE_RGBA, line, |pb| {
            polyline(pb, view, &outline);
            pb.close();
        });
        // Halfway line and centre circle.
        self.stroke(LINE_RGBA, line, |pb| {
            polyline(pb, view, &[(0.0, hw), (0.0, -hw)]);
            let (cx, cy) = view.px(0.0, 0.0);
            pb.push_circle(cx, cy, p.width_m * 0.125 * view.scale);
        });
        // Goal areas: as deep as a fourteenth of the length, 1.5 goal widths wide.
        let (depth, half) = (p.length_m / 14.0, (p.goal_width_m * 0.75).min(hw));
        self.stroke(LINE_RGBA, line, |pb| {
            for s in [-1.0f32, 1.0] {
                polyline(
                    pb,
                    view,
                    &[
                        (s * hl, half),
                        (s * (hl - depth), half),
                        (s * (hl - depth), -half),
                        (s * hl, -half),
                    ],
                );
            }
        });
    }

    /// The ball's trail: one segment per step, more opaque towards the newest point.
    fn trail(&mut self, view: View, trail: &[[f32; 2]]) {
        let n = trail.len();
        if n < 2 {
            return;
        }
        let width = view.len(TRAIL_M, 1.0);
        for (i, seg) in trail.windows(2).enumerate() {
            if !seg.iter().flatten().all(|v| v.is_finite()) {
                continue;
            }
            let alpha = 0.1 + 0.8 * (i + 1) as f32 / (n - 1) as f32;
            let [r, g, b] = BALL_RGB;
            let rgba = [r, g, b, (alpha * 255.0).round() as u8];
            self.stroke(rgba, width, |pb| {
                polyline(pb, view, &[(seg[0][0], seg[0][1]), (seg[1][0], seg[1][1])]);
            });
        }
    }

    /// A robot: the square body, the heading mark along its front edge, the level ring.
    fn robot(&mut self, view: View, r: &RobotMark) {
        if !(r.pos[0].is_finite() && r.pos[1].is_finite() && r.heading.is_finite()) {
            return;
        }
        let (x, y) = view.px(r.pos[0], r.pos[1]);
        let size = view.len(r.size_m, MIN_ROBOT_PX);
        let h = size / 2.0;
        let (sin, cos) = bevy::math::ops::sin_cos(r.heading);
        // Robot frame (u forward, v left) to pixels; the image's y runs down.
        let at = |u: f32, v: f32| (x + u * cos - v * sin, y - (u * sin + v * cos));
        let quad = |pb: &mut PathBuilder, u0: f32, u1: f32, v0: f32, v1: f32| {
            let corners = [at(u0, v0), at(u1, v0), at(u1, v1), at(u0, v1)];
            pb.move_to(corners[0].0, corners[0].1);
            for (cx, cy) in &corners[1..] {
                pb.line_to(*cx, *cy);
            }
            pb.close();
        };
        self.fill(with_alpha(r.side.rgb()), FillRule::Winding, |pb| {
            quad(pb, -h, h, -h, h);
        });
        // The view's mark: 0.22 edges deep, 0.8 edges wide, centred 0.35 edges forward.
        self.fill(with_alpha(MARK_RGB), FillRule::Winding, |pb| {
            quad(pb, 0.48 * h, 0.92 * h, -0.8 * h, 0.8 * h);
        });
        if let Some(level) = r.level {
            let rgb = LEVEL_RGB[usize::from(level).min(LEVEL_RGB.len() - 1)];
            let (radius, w) = (RING_RADIUS * size, view.len(LINE_M, 1.0));
            // A filled annulus: no stroker, so no extra path per ring.
            self.fill(with_alpha(rgb), FillRule::EvenOdd, |pb| {
                pb.push_circle(x, y, radius + w / 2.0);
                pb.push_circle(x, y, (radius - w / 2.0).max(0.5));
            });
        }
    }

    /// The ball: a disc at least [`MIN_BALL_PX`] in radius.
    fn ball(&mut self, view: View, ball: [f32; 2], radius_m: f32) {
        if !(ball[0].is_finite() && ball[1].is_finite()) {
            return;
        }
        let (x, y) = view.px(ball[0], ball[1]);
        let radius = view.len(radius_m, MIN_BALL_PX);
        self.fill(with_alpha(BALL_RGB), FillRule::Winding, |pb| {
            pb.push_circle(x, y, radius);
        });
    }
}

/// Appends an open polyline through points in metres.
fn polyline(pb: &mut PathBuilder, view: View, points: &[(f32, f32)]) {
    for (i, &(x, y)) in points.iter().enumerate() {
        let (px, py) = view.px(x, y);
        if i == 0 {
            pb.move_to(px, py);
        } else {
            pb.line_to(px, py);
        }
    }
}

/// An anti-aliased solid paint. Opaque colours replace what is under a fully covered pixel, so
/// interiors come out exact.
fn paint(rgba: [u8; 4]) -> Paint<'static> {
    let mut paint = Paint::default();
    paint.set_color_rgba8(rgba[0], rgba[1], rgba[2], rgba[3]);
    paint.anti_alias = true;
    paint
}

/// An opaque colour as RGBA bytes.
fn with_alpha([r, g, b]: [u8; 3]) -> [u8; 4] {
    [r, g, b, 255]
}

/// An opaque colour.
fn opaque([r, g, b]: [u8; 3]) -> Color {
    Color::from_rgba8(r, g, b, 255)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The middle league's pitch (2.20 m x 1.80 m, 0.40 m goals, 0.15 m pockets).
    const MIDDLE: PitchShape = PitchShape {
        length_m: 2.2,
        width_m: 1.8,
        goal_width_m: 0.4,
        goal_depth_m: 0.15,
    };
    const ROBOT_M: f32 = 0.075;
    const BALL_M: f32 = 0.0427 / 2.0;

    fn robot(side: Side, x: f32, y: f32, heading: f32, level: Option<u8>) -> RobotMark {
        RobotMark {
            side,
            pos: [x, y],
            heading,
            level,
            size_m: ROBOT_M,
        }
    }

    /// Five a side, spread over each half, all levels in use, the ball in the open.
    fn five_a_side() -> Vec<RobotMark> {
        let spots = [
            (0.9, 0.0),
            (0.5, 0.5),
            (0.5, -0.5),
            (0.2, 0.25),
            (0.25, -0.3),
        ];
        let mut robots = Vec::new();
        for (i, &(x, y)) in spots.iter().enumerate() {
            let level = Some(i as u8);
            robots.push(robot(Side::Blue, -x, y, 0.3 * i as f32, level));
            robots.push(robot(Side::Yellow, x, -y, 3.1 + 0.4 * i as f32, level));
        }
        robots
    }

    fn frame<'a>(robots: &'a [RobotMark], ball: [f32; 2], trail: &'a [[f32; 2]]) -> Frame<'a> {
        Frame {
            pitch: MIDDLE,
            robots,
            ball,
            ball_radius_m: BALL_M,
            trail,
        }
    }

    /// The pixels of exactly `rgb`, as (x, y).
    fn pixels(canvas: &Canvas, rgb: [u8; 3]) -> Vec<(usize, usize)> {
        let w = canvas.width() as usize;
        canvas
            .rgb()
            .chunks_exact(3)
            .enumerate()
            .filter(|(_, p)| *p == rgb)
            .map(|(i, _)| (i % w, i / w))
            .collect()
    }

    fn count(canvas: &Canvas, rgb: [u8; 3]) -> usize {
        pixels(canvas, rgb).len()
    }

    fn centroid(points: &[(usize, usize)]) -> (f32, f32) {
        let n = points.len() as f32;
        let sx: usize = points.iter().map(|p| p.0).sum();
        let sy: usize = points.iter().map(|p| p.1).sum();
        (sx as f32 / n, sy as f32 / n)
    }

    #[test]
    fn colours_are_the_views_rounded() {
        let byte = |c: [f32; 3]| c.map(|x| (x * 255.0f32).round() as u8);
        assert_eq!(PITCH_RGB, byte([0.13, 0.45, 0.20]));
        assert_eq!(BLUE_RGB, byte([0.15, 0.35, 0.95]));
        assert_eq!(YELLOW_RGB, byte([0.98, 0.85, 0.10]));
        assert_eq!(BALL_RGB, byte([1.0, 0.45, 0.0]));
        assert_eq!(GOAL_RGB, byte([0.30, 0.32, 0.30]));
        assert_eq!(MARK_RGB, byte([0.1, 0.1, 0.1]));
        assert_eq!(BACKGROUND_RGB, byte([0.08, 0.09, 0.10]));
        let levels = [
            [1.0, 0.15, 0.15],
            [1.0, 0.55, 0.0],
            [0.95, 0.95, 0.95],
            [0.2, 0.9, 0.9],
            [0.7, 0.3, 1.0],
            [0.3, 1.0, 0.3],
            [1.0, 0.4, 0.8],
            [0.6, 0.6, 1.0],
        ];
        assert_eq!(LEVEL_RGB, levels.map(byte));
    }

    #[test]
    fn five_a_side_shows_both_teams_the_ball_and_the_pitch() {
        let mut canvas = Canvas::new(400, 300).unwrap();
        let robots = five_a_side();
        let trail: Vec<[f32; 2]> = (0..30).map(|i| [0.3 - 0.02 * i as f32, 0.1]).collect();
        canvas.draw(&frame(&robots, [0.3, 0.1], &trail));
        let (blue, yellow) = (count(&canvas, BLUE_RGB), count(&canvas, YELLOW_RGB));
        let (ball, pitch) = (count(&canvas, BALL_RGB), count(&canvas, PITCH_RGB));
        println!("400x300: blue {blue}, yellow {yellow}, ball {ball}, pitch {pitch}");
        assert!(blue >= 5 * 30, "blue pixels: {blue}");
        assert!(yellow >= 5 * 30, "yellow pixels: {yellow}");
        assert!(ball >= 5, "ball pixels: {ball}");
        assert!(pitch > 400 * 300 / 2, "pitch pixels: {pitch}");
        assert!(canvas.rgba().chunks_exact(4).all(|p| p[3] == 255));
        // Every robot shows its own exact colour, not only the team as a whole.
        let yellows = pixels(&canvas, YELLOW_RGB);
        let scale = (396.0 / 2.7f32).min(296.0 / 2.0);
        for r in robots.iter().filter(|r| r.side == Side::Yellow) {
            let (x, y) = (200.0 + r.pos[0] * scale, 150.0 - r.pos[1] * scale);
            let near = yellows
                .iter()
                .filter(|p| (p.0 as f32 - x).abs() < 8.0 && (p.1 as f32 - y).abs() < 8.0)
                .count();
            assert!(near >= 20, "robot at {:?}: {near} yellow pixels", r.pos);
        }
    }

    #[test]
    fn a_robot_is_drawn_where_it_is_with_y_up() {
        let mut canvas = Canvas::new(400, 300).unwrap();
        let (w, h) = (400.0, 300.0);
        for (x, y) in [(0.5f32, 0.5f32), (-0.6, -0.4), (0.0, 0.8), (1.0, -0.8)] {
            let robots = [robot(Side::Blue, x, y, 0.7, None)];
            canvas.draw(&frame(&robots, [f32::NAN; 2], &[]));
            let (cx, cy) = centroid(&pixels(&canvas, BLUE_RGB));
            // A robot at +y is in the upper half (rows run down), +x in the right half.
            assert_eq!(
                cy < h / 2.0,
                y > 0.0,
                "robot at ({x}, {y}) drawn at row {cy}"
            );
            assert_eq!(
                cx > w / 2.0,
                x > 0.0,
                "robot at ({x}, {y}) drawn at column {cx}"
            );
            // The fit: (400 - 4) / (2.2 + 0.3 + 0.2) px/m, the tighter of the two sides; the
            // heading mark pulls the centroid back by about a pixel.
            let scale = ((w - 4.0) / 2.7f32).min((h - 4.0) / 2.0);
            let (ex, ey) = (w / 2.0 + x * scale, h / 2.0 - y * scale);
            assert!(
                (cx - ex).abs() < 2.5 && (cy - ey).abs() < 2.5,
                "robot at ({x}, {y}): centroid ({cx}, {cy}), expected ({ex}, {ey})"
            );
        }
    }

    #[test]
    fn the_heading_mark_is_at_the_front() {
        let mut canvas = Canvas::new(800, 600).unwrap();
        // Heading 0 faces +x (right), pi/2 faces +y (up in the image).
        for (heading, dir) in [
            (0.0f32, (1.0f32, 0.0f32)),
            (std::f32::consts::FRAC_PI_2, (0.0, -1.0)),
        ] {
            let robots = [robot(Side::Yellow, 0.3, 0.2, heading, None)];
            canvas.draw(&frame(&robots, [f32::NAN; 2], &[]));
            let (bx, by) = centroid(&pixels(&canvas, YELLOW_RGB));
            let (mx, my) = centroid(&pixels(&canvas, MARK_RGB));
            let along = (mx - bx) * dir.0 + (my - by) * dir.1;
            assert!(
                along > 5.0,
                "heading {heading}: mark {along} px ahead of the body"
            );
        }
    }

    #[test]
    fn level_rings_take_the_level_colour() {
        let mut canvas = Canvas::new(800, 600).unwrap();
        for level in 0..8u8 {
            let robots = [robot(Side::Blue, -0.3, 0.1, 0.0, Some(level))];
            canvas.draw(&frame(&robots, [f32::NAN; 2], &[]));
            let ring = count(&canvas, LEVEL_RGB[usize::from(level)]);
            assert!(ring >= 30, "level {level}: {ring} ring pixels");
        }
        let robots = [robot(Side::Blue, -0.3, 0.1, 0.0, None)];
        canvas.draw(&frame(&robots, [f32::NAN; 2], &[]));
        assert!(LEVEL_RGB.iter().all(|&c| count(&canvas, c) == 0));
    }

    #[test]
    fn an_empty_frame_has_no_robots_or_ball() {
        let mut canvas = Canvas::new(400, 300).unwrap();
        // No ball (non-finite), then a ball off the canvas: the pitch alone either way.
        for ball in [[f32::NAN; 2], [50.0, 50.0]] {
            canvas.draw(&frame(&[], ball, &[]));
            for rgb in [BLUE_RGB, YELLOW_RGB, BALL_RGB] {
                assert_eq!(count(&canvas, rgb), 0, "{rgb:?} in an empty frame");
            }
            assert!(count(&canvas, PITCH_RGB) > 400 * 300 / 2);
            assert!(count(&canvas, GOAL_RGB) > 0);
            // Background in the corners, surface at the centre spot's side.
            let rgb = canvas.rgb();
            assert_eq!(rgb[..3], BACKGROUND_RGB);
            let at = (150 * 400 + 150) * 3;
            assert_eq!(rgb[at..at + 3], PITCH_RGB);
        }
    }

    #[test]
    fn sizes_out_of_range_are_refused_by_name() {
        for (w, h) in [(0, 10), (5000, 10), (10, 0), (10, 4097)] {
            let err = Canvas::new(w, h).err().expect("must fail");
            assert!(err.to_string().contains(&format!("{w}x{h}")), "{err}");
        }
        let c = Canvas::new(MAX_SIDE, 1).unwrap();
        assert_eq!((c.width(), c.height()), (MAX_SIDE, 1));
        assert_eq!(c.rgb().len(), MAX_SIDE as usize * 3);
    }

    #[test]
    fn drawing_is_deterministic() {
        let robots = five_a_side();
        let trail = [[0.0, 0.0], [0.1, 0.05], [0.2, 0.08]];
        let f = frame(&robots, [0.2, 0.08], &trail);
        let mut a = Canvas::new(256, 192).unwrap();
        a.draw(&f);
        let first = a.rgb();
        // Another frame in between, then the same one again, and on a fresh canvas.
        a.draw(&frame(&robots[..3], [-0.5, 0.5], &[]));
        a.draw(&f);
        let mut b = Canvas::new(256, 192).unwrap();
        b.draw(&f);
        assert!(first == a.rgb() && first == b.rgb());
        assert_eq!(a.rgba(), b.rgba());
        let mut out = vec![7; 10];
        a.rgb_into(&mut out);
        assert_eq!(out, first);
        assert_eq!(first.len(), 256 * 192 * 3);
    }

    #[test]
    fn a_change_of_pitch_redraws_it() {
        let mut canvas = Canvas::new(400, 300).unwrap();
        canvas.draw(&frame(&[], [f32::NAN; 2], &[]));
        let middle = count(&canvas, PITCH_RGB);
        let small = PitchShape {
            length_m: 1.5,
            width_m: 1.3,
            ..MIDDLE
        };
        let wide = Frame {
            pitch: small,
            ..frame(&[], [f32::NAN; 2], &[])
        };
        canvas.draw(&wide);
        let mut fresh = Canvas::new(400, 300).unwrap();
        fresh.draw(&wide);
        assert_eq!(canvas.rgba(), fresh.rgba());
        // The smaller pitch is drawn larger: it fills the canvas differently, not the same.
        assert_ne!(count(&canvas, PITCH_RGB), middle);
    }

    #[test]
    fn a_small_canvas_still_shows_the_ball() {
        let mut canvas = Canvas::new(84, 84).unwrap();
        let robots = five_a_side();
        canvas.draw(&frame(&robots, [0.3, 0.1], &[]));
        let ball = pixels(&canvas, BALL_RGB);
        assert!(ball.len() >= 4, "ball pixels at 84x84: {}", ball.len());
        let (cx, cy) = centroid(&ball);
        let scale = (84.0 - 4.0) / 2.7;
        let (ex, ey) = (42.0 + 0.3 * scale, 42.0 - 0.1 * scale);
        assert!(
            (cx - ex).abs() < 1.5 && (cy - ey).abs() < 1.5,
            "ball at ({cx}, {cy})"
        );
        assert!(count(&canvas, BLUE_RGB) > 0 && count(&canvas, YELLOW_RGB) > 0);
    }

    #[test]
    fn degenerate_input_draws_the_background_without_panicking() {
        let mut canvas = Canvas::new(3, 3).unwrap();
        canvas.draw(&frame(&five_a_side(), [0.0, 0.0], &[]));
        assert!(canvas.rgb().chunks_exact(3).all(|p| p == BACKGROUND_RGB));
        let mut canvas = Canvas::new(64, 48).unwrap();
        let nan = RobotMark {
            heading: f32::NAN,
            ..robot(Side::Blue, 0.0, 0.0, 0.0, Some(200))
        };
        let huge = robot(Side::Yellow, 1e30, -1e30, 0.0, Some(3));
        let robots = [nan, huge];
        let trail = [
            [0.0, 0.0],
            [f32::NAN, 1.0],
            [f32::INFINITY, 0.0],
            [0.1, 0.1],
        ];
        canvas.draw(&frame(&robots, [f32::INFINITY, 0.0], &trail));
        let zero = Frame {
            pitch: PitchShape {
                length_m: 0.0,
                ..MIDDLE
            },
            ..frame(&robots, [0.0, 0.0], &trail)
        };
        canvas.draw(&zero);
        assert!(canvas.rgb().chunks_exact(3).all(|p| p == BACKGROUND_RGB));
    }

    /// Not a pass/fail check: prints the cost of a 5 v 5 frame (`--nocapture` to see it).
    #[test]
    fn draw_time_at_256x192() {
        let mut canvas = Canvas::new(256, 192).unwrap();
        let robots = five_a_side();
        let trail: Vec<[f32; 2]> = (0..50).map(|i| [0.02 * i as f32, 0.1]).collect();
        let mut out = Vec::new();
        let start = std::time::Instant::now();
        for i in 0..1000 {
            let t = i as f32 * 0.001;
            canvas.draw(&frame(&robots, [t, 0.1], &trail));
            canvas.rgb_into(&mut out);
        }
        let took = start.elapsed();
        println!(
            "1000 draws of a 5v5 frame at 256x192 (with rgb_into): {took:?}, {:?} per frame",
            took / 1000
        );
        assert_eq!(out.len(), 256 * 192 * 3);
    }
}
