//! End to end: the real app in a real window under Xvfb with Mesa's software Vulkan, which
//! saves a screenshot and quits; the picture must show the pitch, both teams, the ball and
//! the panel.
//!
//! Needs `xvfb-run` (packages `xvfb`, `mesa-vulkan-drivers`, `libvulkan1`; `.ci/run`
//! installs them). Without it the test says so and passes, unless `ASPL_REQUIRE_WINDOW=1`
//! (as in CI), when it fails.
#![cfg(feature = "gui")]

use std::path::Path;
use std::process::Command;

fn have(tool: &str) -> bool {
    Command::new("sh")
        .args(["-c", &format!("command -v {tool}")])
        .output()
        .is_ok_and(|o| o.status.success())
}

/// Pixels within `tol` of `rgb` in each channel.
fn count(img: &[u8], rgb: [u8; 3], tol: u8) -> usize {
    img.chunks_exact(3)
        .filter(|p| (0..3).all(|i| p[i].abs_diff(rgb[i]) <= tol))
        .count()
}

fn decode(path: &Path) -> (usize, usize, Vec<u8>) {
    let decoder = png::Decoder::new(std::io::BufReader::new(std::fs::File::open(path).unwrap()));
    let mut reader = decoder.read_info().unwrap();
    let mut buf = vec![0; reader.output_buffer_size().unwrap()];
    let info = reader.next_frame(&mut buf).unwrap();
    assert_eq!(
        info.color_type,
        png::ColorType::Rgb,
        "the app writes RGB PNGs"
    );
    buf.truncate(info.buffer_size());
    (info.width as usize, info.height as usize, buf)
}

fn srgb8(c: bevy::color::Color) -> [u8; 3] {
    let s = c.to_srgba();
    [s.red, s.green, s.blue].map(|v| (v * 255.0).round() as u8)
}

#[test]
fn the_app_draws_pitch_teams_ball_and_panel() {
    if !have("xvfb-run") {
        assert!(
            std::env::var("ASPL_REQUIRE_WINDOW").is_err(),
            "ASPL_REQUIRE_WINDOW is set but xvfb-run is missing"
        );
        eprintln!("skipped: no xvfb-run (install xvfb, mesa-vulkan-drivers, libvulkan1)");
        return;
    }
    let dir = tempfile::tempdir().unwrap();
    let shot = dir.path().join("app.png");
    let out = Command::new("xvfb-run")
        .args(["-a", "-s", "-screen 0 1280x800x24"])
        .arg(env!("CARGO_BIN_EXE_aspl-soccer"))
        .args([
            "--frames",
            "120",
            "--window",
            "1280x800",
            "--all-overlays",
            "--screenshot",
        ])
        .arg(&shot)
        .output()
        .unwrap();
    let stdout = String::from_utf8_lossy(&out.stdout);
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(
        out.status.success(),
        "app failed\nstdout:\n{stdout}\nstderr:\n{stderr}"
    );
    assert!(!stderr.contains("panicked"), "{stderr}");
    assert!(stdout.contains("cycles/s"), "no figures printed: {stdout}");
    let (w, h, img) = decode(&shot);
    assert_eq!((w, h), (1280, 800));
    let total = w * h;
    let green = count(&img, srgb8(aspl_soccer::app::PITCH_GREEN), 12);
    let blue = count(&img, srgb8(aspl_soccer::app::BLUE), 20);
    let yellow = count(&img, srgb8(aspl_soccer::app::YELLOW), 20);
    let ball = count(&img, srgb8(aspl_soccer::app::BALL_ORANGE), 20);
    eprintln!("green {green}, blue {blue}, yellow {yellow}, ball {ball} of {total}");
    // The pitch colour dominates the picture.
    assert!(
        green * 3 > total,
        "pitch green covers only {green} of {total} pixels"
    );
    assert!(blue > 100, "blue robots: {blue} pixels");
    assert!(yellow > 100, "yellow robots: {yellow} pixels");
    assert!(ball > 10, "ball: {ball} pixels");
    // The panel: egui's dark panel fill covers most of the right-hand strip.
    let strip: Vec<u8> = img
        .chunks_exact(w * 3)
        .flat_map(|row| row[(w - 250) * 3..].to_vec())
        .collect();
    let panel = count(&strip, [27, 27, 27], 6);
    assert!(
        panel * 3 > strip.len() / 3,
        "panel fill covers {panel} of {} pixels",
        strip.len() / 3
    );
}
