//! The Robot inspector: the selected robot's state, potentials, level and Q-values.

use super::*;

pub(super) fn heat(v: f32, lo: f32, hi: f32) -> egui::Color32 {
    let t = if hi > lo { (v - lo) / (hi - lo) } else { 0.5 };
    let t = t.clamp(0.0, 1.0);
    egui::Color32::from_rgb(
        (40.0 + 200.0 * t) as u8,
        (40.0 + 60.0 * (1.0 - t)) as u8,
        (200.0 * (1.0 - t) + 30.0) as u8,
    )
}

pub(super) fn inspector_section(ui: &mut egui::Ui, front: &mut Front) {
    let Some(id) = front.selected else {
        ui.label("Click a robot to inspect it.");
        return;
    };
    let Some(ins) = front.inspect(id) else {
        ui.label("The selected robot is not on the pitch.");
        return;
    };
    ui.colored_label(
        to_egui(team_color(id.team)),
        format!(
            "{} {} ({}){}",
            id.team.name(),
            id.number,
            ins.kind,
            if ins.learning { ", learning" } else { "" }
        ),
    );
    ui.label(format!(
        "state {} = ball dist {}, ball bearing {}, opp. dist {}, opp. bearing {}, band {}, mate nearer {}",
        ins.state, ins.parts[0], ins.parts[1], ins.parts[2], ins.parts[3], ins.parts[4], ins.parts[5]
    ));
    let p = ins.potentials;
    ui.label(format!(
        "RP_Q {:.2} · RP_T {:.2} · AR_B {:.2} · AR_G {:.2}",
        p.rp_q, p.rp_t, p.ar_b, p.ar_g
    ));
    ui.colored_label(
        to_egui(level_color(ins.level)),
        format!("level {} {}", ins.level.number(), ins.level.name()),
    );
    let (Some(q), Some(probs), Some(counts)) = (ins.q, ins.probs, ins.counts) else {
        ui.label("This kind keeps no Q-table.");
        return;
    };
    ui.label(format!("Q-values of this level (rows: direction, columns: force), β = {:.1}; the chosen action is framed", ins.beta));
    let (lo, hi) = q
        .iter()
        .fold((f32::INFINITY, f32::NEG_INFINITY), |(a, b), &v| {
            (a.min(v), b.max(v))
        });
    egui::Grid::new("q").spacing([2.0, 2.0]).show(ui, |ui| {
        ui.label("");
        for f in FP {
            ui.label(format!("F {f:.2}"));
        }
        ui.end_row();
        for (d, offset) in DP.iter().enumerate() {
            ui.label(format!("{:+.0}°", offset.to_degrees()));
            for f in 0..FP.len() {
                let a = d * FP.len() + f;
                let text = egui::RichText::new(format!(
                    "{:+.2}\n{:.0}% n{}",
                    q[a],
                    100.0 * probs[a],
                    counts[a]
                ))
                .size(10.0)
                .color(egui::Color32::WHITE);
                let mut frame = egui::Frame::new()
                    .fill(heat(q[a], lo, hi))
                    .inner_margin(2.0);
                if a == ins.action {
                    frame = frame.stroke(egui::Stroke::new(2.0, egui::Color32::WHITE));
                }
                frame.show(ui, |ui| ui.label(text));
            }
            ui.end_row();
        }
    });
}
