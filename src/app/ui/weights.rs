//! The Weights section: the four potential coefficients, the rule ε's thresholds and the
//! homes Search drives to.

use super::*;

/// A slider with its default value marked beside it.
pub(super) fn slider(
    ui: &mut egui::Ui,
    value: &mut f32,
    range: std::ops::RangeInclusive<f32>,
    label: &str,
    default: f32,
) {
    ui.horizontal(|ui| {
        ui.add(egui::Slider::new(value, range).text(label));
        let mark = if (*value - default).abs() < 1e-6 {
            "= default"
        } else {
            "default"
        };
        if ui
            .small_button(format!("{mark} {default}"))
            .on_hover_text("reset to the default")
            .clicked()
        {
            *value = default;
        }
    });
}

pub(super) fn weights_section(ui: &mut egui::Ui, front: &mut Front) {
    let d = crate::logic::field::PotentialWeights::default();
    let w = &mut front.draft.potentials;
    ui.label("Potential coefficients (paper: all 1)");
    slider(ui, &mut w.opponent, 0.0..=5.0, "w_Q opponents", d.opponent);
    slider(ui, &mut w.teammate, 0.0..=5.0, "w_T teammates", d.teammate);
    slider(ui, &mut w.ball, 0.0..=5.0, "w_B ball", d.ball);
    slider(ui, &mut w.goal, 0.0..=5.0, "w_G goal", d.goal);
    let t0 = crate::logic::aspl::Thresholds::default();
    let t = &mut front.draft.rule.thresholds;
    ui.separator();
    ui.label("Rule ε thresholds");
    slider(
        ui,
        &mut t.possession_ar_b,
        1.0..=100.0,
        "possession AR_B ≥",
        t0.possession_ar_b,
    );
    slider(
        ui,
        &mut t.shoot_ar_g,
        0.1..=10.0,
        "shoot AR_G ≥",
        t0.shoot_ar_g,
    );
    slider(
        ui,
        &mut t.shoot_zone,
        0.0..=1.0,
        "shoot within (pitch lengths; 0 off)",
        t0.shoot_zone,
    );
    slider(
        ui,
        &mut t.press_rp_q,
        0.1..=20.0,
        "pressed RP_Q ≥",
        t0.press_rp_q,
    );
    slider(
        ui,
        &mut t.avoid_rp_q,
        0.1..=30.0,
        "avoid RP_Q ≥",
        t0.avoid_rp_q,
    );
    slider(
        ui,
        &mut t.defensive_zone,
        0.0..=1.0,
        "defensive zone",
        t0.defensive_zone,
    );
    slider(
        ui,
        &mut t.pass_margin,
        0.0..=10.0,
        "pass margin",
        t0.pass_margin,
    );
    let r = &mut front.draft.rule;
    ui.checkbox(&mut r.lane_homes, "Search homes guard the lane to the ball")
        .on_hover_text(
            "rule.lane_homes: the field players' formation turns about the own goal centre \
             to face the ball and draws in towards the goal as the ball comes into the own \
             half (docs/ABLATIONS.md round 45); off: the kick-off spots",
        );
    if r.lane_homes {
        slider(
            ui,
            &mut r.lane_least_scale,
            0.05..=1.0,
            "least draw-in (1: turn only)",
            crate::logic::aspl::DEFAULT_LANE_LEAST_SCALE,
        );
    }
    ui.horizontal(|ui| {
        if ui.button("Reset weights").clicked() {
            front.apply(UiAction::ResetWeights);
        }
        if ui.button("Reset rule ε").clicked() {
            front.apply(UiAction::ResetRule);
        }
    });
    ui.label("Changes take effect on the next decision cycle.");
}
