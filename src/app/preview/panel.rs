//! The preview panel: camera presets and overlay switches above the 3D view, the transport
//! and timeline under it, then the synthesis warnings (click one to see its moment and, for
//! the edited sign, its symbols).

use super::overlays::{FrameContent, Overlays};
use super::performance::{Freshness, Performance, PreviewSource, performable};
use super::synthesizer::Synthesizer;
use super::transport::Transport;
use super::transport_bar;
use super::viewport::{FrameKey, Viewport};
use crate::app::panels::WARNING_COLOR;
use crate::app::session::Session;
use crate::avatar::Avatar;
use crate::notation::Span;
use crate::render::CameraPreset;
use crate::render::animation_overlays::HandTrajectories;
use egui::Ui;

/// Height kept under the view for the transport row and the timeline (points).
const CONTROLS_HEIGHT: f32 = 66.0;
/// Smallest height of the 3D view (points).
const MIN_VIEW_HEIGHT: f32 = 120.0;
/// Height of the warnings list before it scrolls: about three rows.
const WARNINGS_HEIGHT: f32 = 62.0;

/// What the preview asks of the editor.
#[derive(Clone, Debug, PartialEq)]
pub enum PreviewAction {
    /// Select these symbols of the edited sign (a clicked warning's span).
    SelectSpan(Span),
}

/// The whole preview: what it performs, the animation, the playhead, the view.
pub struct Preview {
    source: PreviewSource,
    performance: Performance,
    transport: Transport,
    overlays: Overlays,
    viewport: Viewport,
    trajectories: (u64, HandTrajectories),
    synthesizer: Synthesizer,
    /// The session and sign last performed: when it changes, the old animation is no
    /// "last good version" of the new sign.
    subject: Option<(u64, usize)>,
    /// The site under the pointer in the last frame.
    hovered_site: Option<String>,
}

impl Preview {
    /// The preview of `avatar` at rest; playing from the start with `autoplay`, else paused.
    pub fn new(avatar: &Avatar, autoplay: bool) -> Preview {
        let performance = Performance::new(avatar);
        let trajectories = (
            performance.generation(),
            HandTrajectories::of(avatar, performance.animation()),
        );
        let mut transport = Transport::default();
        if !autoplay {
            transport.pause();
        }
        Preview {
            source: PreviewSource::CurrentSign,
            performance,
            transport,
            overlays: Overlays::default(),
            viewport: Viewport::default(),
            trajectories,
            synthesizer: Synthesizer::default(),
            subject: None,
            hovered_site: None,
        }
    }

    /// What the preview plays.
    pub fn source(&self) -> &PreviewSource {
        &self.source
    }

    /// Plays `source` from its start.
    pub fn set_source(&mut self, source: PreviewSource) {
        if source != self.source {
            self.source = source;
            let duration = self.performance.animation().duration();
            self.transport.seek(0.0, duration);
            self.transport.toggle_play(duration);
        }
    }

    /// The animation shown and whether it is current.
    pub fn performance(&self) -> &Performance {
        &self.performance
    }

    /// The playhead.
    pub fn transport(&self) -> &Transport {
        &self.transport
    }

    /// The playhead, to drive it (keyboard shortcuts).
    pub fn transport_mut(&mut self) -> &mut Transport {
        &mut self.transport
    }

    /// The site whose name the view shows (under the pointer, with the sites overlay on).
    pub fn hovered_site(&self) -> Option<&str> {
        self.hovered_site.as_deref()
    }

    /// The view's camera, once the view has been shown.
    pub fn camera(&self) -> Option<crate::render::OrbitCamera> {
        self.viewport.camera()
    }

    /// The overlay switches.
    pub fn overlays_mut(&mut self) -> &mut Overlays {
        &mut self.overlays
    }

    /// Re-synthesizes if the sign, the source or the avatar changed (every frame; cheap when
    /// nothing did), keeps the playhead inside the animation, and advances it by `elapsed`
    /// seconds of real time.
    pub fn update(&mut self, session: &Session, avatar: &Avatar, revision: u64, elapsed: f32) {
        let subject = (session.id(), session.current_index());
        if self.subject != Some(subject) {
            if self.subject.is_some() && self.source == PreviewSource::CurrentSign {
                self.performance.forget(avatar);
                self.transport.seek_keeping_play(0.0);
            }
            self.subject = Some(subject);
        }
        let input = performable(session, &self.source);
        let synthesizer = &mut self.synthesizer;
        let perform = |avatar: &Avatar, signs: &[crate::synth::perform::SignInput]| {
            synthesizer.perform(avatar, revision, signs)
        };
        if self.performance.update(avatar, revision, input, perform) {
            let animation = self.performance.animation();
            self.transport.fit(animation.duration());
            self.trajectories = (
                self.performance.generation(),
                HandTrajectories::of(avatar, animation),
            );
        }
        self.transport
            .advance(elapsed, self.performance.animation().duration());
    }

    /// Draws the panel into `ui`.
    pub fn show(
        &mut self,
        ui: &mut Ui,
        render_state: Option<&egui_wgpu::RenderState>,
        avatar: &Avatar,
        revision: u64,
        highlighted_site: Option<&str>,
    ) -> Option<PreviewAction> {
        self.toolbar(ui);
        self.status(ui);
        let animation = self.performance.animation();
        let time = self.transport.time();
        let pose = animation.sample(time);
        let world = avatar.skeleton.forward_kinematics(&pose);
        let content = FrameContent {
            avatar,
            world: &world,
            animation,
            trajectories: &self.trajectories.1,
            time,
            overlays: self.overlays,
            highlighted_site,
        };
        let key = FrameKey {
            generation: self.performance.generation(),
            time,
            overlays: self.overlays,
            avatar_revision: revision,
            highlighted_site: highlighted_site.map(str::to_owned),
        };
        let warnings_height = if animation.warnings.is_empty() {
            0.0
        } else {
            WARNINGS_HEIGHT
        };
        let height =
            (ui.available_height() - CONTROLS_HEIGHT - warnings_height).max(MIN_VIEW_HEIGHT);
        let rect =
            egui::Rect::from_min_size(ui.cursor().min, egui::vec2(ui.available_width(), height));
        let playing = self.transport.is_playing() && animation.duration() > 0.0;
        let output = self
            .viewport
            .show(ui, rect, render_state, &content, key, playing);
        self.hovered_site = output.hovered_site;
        if output.interacting || playing {
            ui.ctx().request_repaint();
        }
        ui.add_space(4.0);
        let animation = self.performance.animation();
        transport_bar::controls(ui, &mut self.transport, animation);
        transport_bar::timeline(ui, &mut self.transport, animation);
        self.warnings(ui)
    }

    fn toolbar(&mut self, ui: &mut Ui) {
        ui.horizontal_wrapped(|ui| {
            ui.label("View");
            for preset in CameraPreset::ALL {
                let selected = self.viewport.preset() == preset;
                if ui
                    .selectable_label(selected, preset_label(preset))
                    .clicked()
                {
                    self.viewport.set_preset(preset);
                }
            }
            ui.separator();
            ui.menu_button("Overlays", |ui| {
                for (label, switch) in self.overlays.switches() {
                    ui.checkbox(switch, label);
                }
            });
        });
    }

    fn status(&self, ui: &mut Ui) {
        if let PreviewSource::Sequence(signs) = &self.source {
            ui.label(format!(
                "Playing a sequence of {} signs (back to the edited sign: select it in the lexicon or the signs list)",
                signs.len()
            ));
        }
        match self.performance.freshness() {
            Freshness::Current => {}
            Freshness::Rest => {
                ui.weak("Nothing to perform: the avatar stands at rest.");
            }
            Freshness::Stale(errors) => {
                ui.colored_label(
                    WARNING_COLOR,
                    format!(
                        "The notation has {}: showing the last version that could be performed.",
                        errors_text(errors)
                    ),
                );
            }
            Freshness::Unperformable(errors) => {
                ui.colored_label(
                    WARNING_COLOR,
                    format!(
                        "The notation has {}: nothing to perform until it is fixed.",
                        errors_text(errors)
                    ),
                );
            }
        }
    }

    /// The synthesis warnings as buttons; a click moves the playhead to the warning's time
    /// and asks for its span to be selected when it is on the edited sign.
    fn warnings(&mut self, ui: &mut Ui) -> Option<PreviewAction> {
        let animation = self.performance.animation();
        if animation.warnings.is_empty() {
            return None;
        }
        let mut clicked = None;
        egui::ScrollArea::vertical()
            .id_salt("synthesis warnings")
            .max_height(WARNINGS_HEIGHT)
            .auto_shrink([false, true])
            .show(ui, |ui| {
                for (index, warning) in animation.warnings.iter().enumerate() {
                    let when = warning
                        .time
                        .map_or_else(String::new, |t| format!("{t:.2} s  "));
                    let text = format!("{when}{}: {}", warning.kind.as_str(), warning.message);
                    let button = egui::Button::new(egui::RichText::new(text).color(WARNING_COLOR))
                        .frame(false);
                    if ui.add(button).clicked() {
                        clicked = Some(index);
                    }
                }
            });
        let warning = &animation.warnings[clicked?];
        if let Some(time) = warning.time {
            self.transport.seek(time, animation.duration());
        }
        let on_edited_sign = self.source == PreviewSource::CurrentSign && warning.sign == 0;
        warning
            .span
            .filter(|_| on_edited_sign)
            .map(PreviewAction::SelectSpan)
    }
}

/// "1 error", "3 errors".
fn errors_text(count: usize) -> String {
    if count == 1 {
        "1 error".to_owned()
    } else {
        format!("{count} errors")
    }
}

/// The preset's name on its button.
fn preset_label(preset: CameraPreset) -> &'static str {
    match preset {
        CameraPreset::Front => "Front",
        CameraPreset::Side => "Side",
        CameraPreset::Top => "Top",
        CameraPreset::SignerView => "Signer's view",
    }
}
