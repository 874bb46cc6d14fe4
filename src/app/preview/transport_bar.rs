//! The transport under the preview: play/pause, frame steps, loop, speed and the time, then
//! the scrub timeline with one segment per performed sign and a tick at each synthesis
//! warning.

use super::transport::{MAX_SPEED, MIN_SPEED, Transport};
use crate::app::panels::WARNING_COLOR;
use crate::synth::Animation;
use egui::{Color32, Rect, Sense, Stroke, Ui};

/// Height of the timeline strip (points): room for a gloss under the segment bar.
const TIMELINE_HEIGHT: f32 = 30.0;
/// Fill of the segments of alternate signs, so neighbouring signs are told apart.
const SEGMENT_COLOURS: [Color32; 2] = [
    Color32::from_rgb(0x3d, 0x6f, 0xa8),
    Color32::from_rgb(0x2f, 0x8a, 0x7b),
];
/// The playhead line.
const PLAYHEAD_COLOUR: Color32 = Color32::from_rgb(0xff, 0xd4, 0x1f);

/// Width of the speed slider (points): the row must fit the narrowest centre panel.
const SPEED_SLIDER_WIDTH: f32 = 90.0;

/// The control row: buttons, loop, speed.
pub fn controls(ui: &mut Ui, transport: &mut Transport, animation: &Animation) {
    let (fps, duration) = (animation.fps(), animation.duration());
    ui.horizontal(|ui| {
        if ui
            .button("|< Frame")
            .on_hover_text("One frame back (pauses)")
            .clicked()
        {
            transport.step(-1, fps, duration);
        }
        let label = if transport.is_playing() {
            "Pause"
        } else {
            "Play"
        };
        if ui
            .add_sized([56.0, 20.0], egui::Button::new(label))
            .on_hover_text("Play or pause (Space when the notation field is not focused)")
            .clicked()
        {
            transport.toggle_play(duration);
        }
        if ui
            .button("Frame >|")
            .on_hover_text("One frame forward (pauses)")
            .clicked()
        {
            transport.step(1, fps, duration);
        }
        let mut looping = transport.is_looping();
        if ui.checkbox(&mut looping, "Loop").changed() {
            transport.set_looping(looping);
        }
        ui.spacing_mut().slider_width = SPEED_SLIDER_WIDTH;
        let mut speed = transport.speed();
        let slider = egui::Slider::new(&mut speed, MIN_SPEED..=MAX_SPEED)
            .logarithmic(true)
            .text("Speed")
            .custom_formatter(|v, _| format!("{v:.2}×"));
        if ui.add(slider).changed() {
            transport.set_speed(speed);
        }
    });
}

/// The scrub timeline: click or drag to move the playhead (pauses). The time and frame are
/// written at its right end.
pub fn timeline(ui: &mut Ui, transport: &mut Transport, animation: &Animation) {
    let width = ui.available_width();
    let (rect, response) =
        ui.allocate_exact_size(egui::vec2(width, TIMELINE_HEIGHT), Sense::click_and_drag());
    let duration = animation.duration();
    let span = duration.max(f32::EPSILON);
    let x_of = |t: f32| rect.left() + (t / span).clamp(0.0, 1.0) * rect.width();
    if let Some(pointer) = response.interact_pointer_pos()
        && (response.clicked() || response.dragged())
    {
        let t = (pointer.x - rect.left()) / rect.width().max(1.0) * span;
        transport.seek(t, duration);
    }
    let painter = ui.painter_at(rect);
    let visuals = ui.visuals();
    painter.rect_filled(rect, 3.0, visuals.extreme_bg_color);
    let bar = Rect::from_min_max(rect.left_top(), egui::pos2(rect.right(), rect.top() + 12.0));
    for (index, sign) in animation.signs.iter().enumerate() {
        let segment = Rect::from_min_max(
            egui::pos2(x_of(sign.start), bar.top()),
            egui::pos2(x_of(sign.end).max(x_of(sign.start) + 1.0), bar.bottom()),
        );
        painter.rect_filled(segment, 2.0, SEGMENT_COLOURS[index % 2]);
        let gloss = if sign.gloss.is_empty() {
            format!("sign {}", sign.index + 1)
        } else {
            sign.gloss.clone()
        };
        painter.text(
            egui::pos2(segment.left() + 2.0, bar.bottom() + 1.0),
            egui::Align2::LEFT_TOP,
            gloss,
            egui::FontId::proportional(11.0),
            visuals.text_color(),
        );
    }
    for time in animation.warnings.iter().filter_map(|w| w.time) {
        let x = x_of(time);
        painter.line_segment(
            [egui::pos2(x, rect.top()), egui::pos2(x, bar.bottom() + 2.0)],
            Stroke::new(2.0, WARNING_COLOR),
        );
    }
    let frame = animation.nearest_frame(transport.time());
    painter.text(
        egui::pos2(rect.right() - 4.0, rect.bottom() - 1.0),
        egui::Align2::RIGHT_BOTTOM,
        format!(
            "{:.2} / {:.2} s · frame {}/{}",
            transport.time(),
            duration,
            frame,
            animation.frames().len() - 1
        ),
        egui::FontId::monospace(11.0),
        visuals.text_color(),
    );
    let x = x_of(transport.time());
    painter.line_segment(
        [egui::pos2(x, rect.top()), egui::pos2(x, rect.bottom())],
        Stroke::new(2.0, PLAYHEAD_COLOUR),
    );
    response.widget_info(|| egui::WidgetInfo::labeled(egui::Role::Slider, true, "Timeline"));
}
