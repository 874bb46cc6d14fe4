//! The sites panel: calibrate the current avatar's significant sites. The avatar picker on
//! top; the sites listed in groups with a search by name or parent joint; the selected site
//! (highlighted in the preview) edited numerically — parent joint, offset in mm with nudge
//! buttons and arrow keys, outward normal; undo/redo, revert of the site or the avatar, save
//! and save as a new avatar. Every edit goes through [`CurrentAvatar`], so the preview re-synthesizes at
//! once.

use super::ERROR_COLOR;
use super::avatar_picker::{self, AvatarPick};
use crate::app::avatar_state::CurrentAvatar;
use crate::app::site_list::{self, SiteGroup};
use crate::avatar::{AvatarLibrary, JointId, Site, Skeleton};
use egui::{Id, RichText, Ui};
use glam::Vec3;

/// Millimetres per metre: offsets are stored in metres and edited in millimetres.
const MM_PER_M: f32 = 1000.0;
/// The nudge steps (mm): 1 mm is about the smallest correction one sees on the body at the
/// preview's scale; 5 mm, about a quarter of a finger's breadth, for coarse moves.
pub const NUDGE_STEPS_MM: [f32; 2] = [1.0, 5.0];
/// Drag speed of the offset fields: 0.1 mm per pointer pixel, the files' precision.
const OFFSET_DRAG_SPEED: f64 = 0.1;
/// Drag speed of the normal's angles: half a degree per pointer pixel, so a drag across the
/// panel turns it by about a right angle.
const NORMAL_DRAG_SPEED_DEGREES: f64 = 0.5;
/// The sites list never shrinks below this (about six rows), however tall the editor below.
const MIN_LIST_HEIGHT: f32 = 120.0;
/// Height of the parent joint combo's list: about fifteen of the 59 joints.
const JOINT_LIST_HEIGHT: f32 = 300.0;
/// Width of an offset field: "-123.4 mm", so the nudge buttons line up.
const OFFSET_FIELD_WIDTH: f32 = 76.0;
/// Axis names in offset and normal rows.
const AXES: [&str; 3] = ["x", "y", "z"];

/// What the panel asks the editor to do (dialogs and questions live in the editor).
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum SitesAction {
    /// Switch to another avatar.
    Pick(AvatarPick),
    /// Write the avatar back to its file.
    Save,
    /// Ask for a file and write the avatar there as a new avatar.
    SaveAsNew,
}

/// The sites panel's own state (what is selected lives in [`CurrentAvatar`]).
#[derive(Debug, Default)]
pub struct SitesPanel {
    shown: bool,
    query: String,
    /// Why the last edit or load was refused, shown in red until the next success.
    problem: Option<String>,
    /// The panel's area last frame, to route Ctrl+Z here after a click in it.
    rect: Option<egui::Rect>,
    /// True from a click in the panel until a click elsewhere.
    active: bool,
    /// Height of what is drawn below the list last frame, so the list takes the rest.
    below_list: f32,
}

/// The search box's id.
pub fn search_id() -> Id {
    Id::unique("signloom.sites.search")
}

impl SitesPanel {
    /// True when the panel is open.
    pub fn is_shown(&self) -> bool {
        self.shown
    }

    /// Opens or closes the panel.
    pub fn set_shown(&mut self, shown: bool) {
        self.shown = shown;
        self.active &= shown;
    }

    /// Makes the panel take undo and the arrow keys until the next click elsewhere (a site
    /// picked in the preview).
    pub fn activate(&mut self) {
        self.active = self.shown;
    }

    /// The problem shown in red (a refused edit, a file that failed to load).
    pub fn problem(&self) -> Option<&str> {
        self.problem.as_deref()
    }

    /// Shows `problem` in the panel (or clears it).
    pub fn set_problem(&mut self, problem: Option<String>) {
        self.problem = problem;
    }

    /// True when the user's last click was in the panel: undo and redo go to site edits.
    pub fn is_active(&self, ctx: &egui::Context) -> bool {
        if let Some(rect) = self.rect
            && let Some(pressed) = ctx.input(|i| {
                i.pointer
                    .any_pressed()
                    .then(|| i.pointer.interact_pos())
                    .flatten()
            })
        {
            return self.shown && rect.contains(pressed);
        }
        self.shown && self.active
    }

    /// The arrow-key nudge asked for this frame, in metres (consumed): ←/→ along x (→ is +x,
    /// the avatar's left, to the right in the front view), ↑/↓ along y, Page Up/Page Down along
    /// z (forward/back); 1 mm, 5 mm with Shift. Only while the panel is active, a site is
    /// selected and no text is being typed.
    pub fn keyboard_nudge(&self, ctx: &egui::Context, current: &CurrentAvatar) -> Option<Vec3> {
        if !self.is_active(ctx) || current.highlighted_site().is_none() || ctx.text_edit_focused() {
            return None;
        }
        const KEYS: [(egui::Key, Vec3); 6] = [
            (egui::Key::ArrowRight, Vec3::X),
            (egui::Key::ArrowLeft, Vec3::NEG_X),
            (egui::Key::ArrowUp, Vec3::Y),
            (egui::Key::ArrowDown, Vec3::NEG_Y),
            (egui::Key::PageUp, Vec3::Z),
            (egui::Key::PageDown, Vec3::NEG_Z),
        ];
        let [small, large] = NUDGE_STEPS_MM;
        ctx.input_mut(|input| {
            KEYS.iter().find_map(|(key, direction)| {
                // Shift first: a plain key also matches with Shift held.
                if input.consume_key(egui::Modifiers::SHIFT, *key) {
                    Some(*direction * large / MM_PER_M)
                } else if input.consume_key(egui::Modifiers::NONE, *key) {
                    Some(*direction * small / MM_PER_M)
                } else {
                    None
                }
            })
        })
    }

    /// Draws the panel.
    pub fn show(
        &mut self,
        ui: &mut Ui,
        current: &mut CurrentAvatar,
        library: &AvatarLibrary,
    ) -> Option<SitesAction> {
        self.active = self.is_active(ui.ctx());
        self.rect = Some(ui.max_rect());
        let mut action = avatar_picker::show(ui, current, library).map(SitesAction::Pick);
        if !current.warnings().is_empty() {
            egui::CollapsingHeader::new(format!("{} loading warnings", current.warnings().len()))
                .id_salt("signloom.sites.warnings")
                .show(ui, |ui| {
                    for warning in current.warnings() {
                        ui.label(warning.to_string());
                    }
                });
        }
        if let Some(problem) = &self.problem {
            ui.colored_label(ERROR_COLOR, problem);
        }
        ui.separator();
        self.search(ui, current);
        self.list(ui, current);
        let below_top = ui.cursor().top();
        ui.separator();
        if let Some(name) = current.highlighted_site().map(str::to_owned) {
            self.site_editor(ui, current, &name);
            ui.separator();
        }
        if let Some(file_action) = self.avatar_buttons(ui, current) {
            action = Some(file_action);
        }
        self.below_list = ui.cursor().top() - below_top;
        action
    }

    fn search(&mut self, ui: &mut Ui, current: &CurrentAvatar) {
        ui.horizontal(|ui| {
            let label = ui.label("Find site");
            ui.add(
                egui::TextEdit::singleline(&mut self.query)
                    .id(search_id())
                    .hint_text("site or joint, e.g. nose, r_digit2")
                    .desired_width(f32::INFINITY),
            )
            .labelled_by(label.id);
        });
        ui.weak(format!(
            "{} sites on {}",
            current.avatar().sites.len(),
            current.avatar().name
        ));
    }

    fn list(&mut self, ui: &mut Ui, current: &mut CurrentAvatar) {
        let highlighted = current.highlighted_site().map(str::to_owned);
        let searching = !self.query.trim().is_empty();
        let mut clicked = None;
        let height = (ui.available_height() - self.below_list).max(MIN_LIST_HEIGHT);
        egui::ScrollArea::vertical()
            .id_salt("signloom.sites.list")
            .max_height(height)
            .auto_shrink([false, true])
            .show(ui, |ui| {
                let groups = site_list::grouped(current.avatar(), &self.query);
                if groups.is_empty() {
                    ui.weak("no site or joint matches");
                }
                for (group, sites) in groups {
                    let holds_selection = highlighted
                        .as_deref()
                        .is_some_and(|name| SiteGroup::of(name) == group);
                    egui::CollapsingHeader::new(format!("{} ({})", group.title(), sites.len()))
                        .id_salt(("signloom.sites.group", group))
                        .open(searching.then_some(true))
                        .default_open(holds_selection)
                        .show(ui, |ui| {
                            for site in sites {
                                let selected = highlighted.as_deref() == Some(site.name.as_str());
                                let modified = current.is_site_modified(&site.name);
                                let text = if modified {
                                    RichText::new(format!("{} *", site.name)).strong()
                                } else {
                                    RichText::new(&site.name)
                                };
                                let joint = current.avatar().skeleton.get(site.parent).name;
                                let response = ui
                                    .selectable_label(selected, text)
                                    .on_hover_text(format!("on joint {joint}"));
                                if response.clicked() {
                                    clicked = Some(site.name.clone());
                                }
                            }
                        });
                }
            });
        if let Some(name) = clicked {
            current.highlight(Some(&name));
        }
    }

    /// The selected site's editor: what the widgets ask for is applied once, at the end.
    fn site_editor(&mut self, ui: &mut Ui, current: &mut CurrentAvatar, name: &str) {
        let Some(site) = current.site(name).cloned() else {
            return;
        };
        let skeleton = &current.avatar().skeleton;
        ui.horizontal(|ui| {
            ui.strong(format!("Site {name}"));
            if current.is_site_modified(name) {
                ui.weak("(modified)");
            }
        });
        let rest = site.rest_position(skeleton) * MM_PER_M;
        ui.weak(format!(
            "at rest: {:.1}, {:.1}, {:.1} mm (+x = the avatar's left, +y up, +z forward)",
            rest.x, rest.y, rest.z
        ));
        let mut input = EditorInput::default();
        parent_row(ui, skeleton, &site, &mut input);
        offset_rows(ui, skeleton.get(site.parent).name, &site, &mut input);
        normal_row(ui, &site, &mut input);
        ui.horizontal(|ui| {
            if ui
                .add_enabled(
                    current.is_site_modified(name),
                    egui::Button::new("Revert site"),
                )
                .on_hover_text("back to the saved avatar's site")
                .clicked()
            {
                input.edit = Some(SiteEdit::Revert);
            }
            if ui.button("Deselect").clicked() {
                input.deselect = true;
            }
        });
        self.apply(current, name, input);
    }

    /// Carries out the editor's input on the site `name`; a refused edit is shown in red.
    fn apply(&mut self, current: &mut CurrentAvatar, name: &str, input: EditorInput) {
        if let Some(edit) = input.edit {
            let result = match edit {
                // A drag frame or a typed value continues the open undo step.
                SiteEdit::Offset(offset) => current.set_site_offset(name, offset),
                SiteEdit::Normal(normal) => current.set_site_normal(name, normal),
                // A click is one step of its own.
                SiteEdit::Parent(parent) => {
                    current.seal_edits();
                    current.set_site_parent(name, parent)
                }
                SiteEdit::Nudge(delta) => {
                    current.seal_edits();
                    current.nudge_site(name, delta)
                }
                SiteEdit::Revert => current.revert_site(name),
            };
            if matches!(
                edit,
                SiteEdit::Parent(_) | SiteEdit::Nudge(_) | SiteEdit::Revert
            ) {
                current.seal_edits();
            }
            self.problem = result.err().map(|error| error.to_string());
        }
        if input.drag_ended {
            current.seal_edits();
        }
        if input.deselect {
            current.highlight(None);
        }
    }

    fn avatar_buttons(&mut self, ui: &mut Ui, current: &mut CurrentAvatar) -> Option<SitesAction> {
        let mut action = None;
        ui.horizontal_wrapped(|ui| {
            if ui
                .add_enabled(current.can_undo(), egui::Button::new("Undo"))
                .on_hover_text("undo the last site edit (Ctrl+Z after a click in this panel)")
                .clicked()
            {
                current.undo();
            }
            if ui
                .add_enabled(current.can_redo(), egui::Button::new("Redo"))
                .on_hover_text(
                    "redo the site edit undone (Ctrl+Shift+Z after a click in this panel)",
                )
                .clicked()
            {
                current.redo();
            }
            if ui
                .add_enabled(current.is_modified(), egui::Button::new("Revert avatar"))
                .on_hover_text("every site back as last saved (undoable)")
                .clicked()
            {
                current.revert();
            }
            ui.end_row();
            let save_hint = if current.can_save_in_place() {
                format!("write {} (atomically)", current.source())
            } else {
                "a built-in avatar cannot be overwritten: save as a new avatar".to_owned()
            };
            if ui
                .add_enabled(
                    current.is_modified() && current.can_save_in_place(),
                    egui::Button::new("Save avatar"),
                )
                .on_hover_text(save_hint.as_str())
                .on_disabled_hover_text(save_hint.as_str())
                .clicked()
            {
                action = Some(SitesAction::Save);
            }
            if ui
                .button("Save as new avatar…")
                .on_hover_text("write every site to a new avatar file")
                .clicked()
            {
                action = Some(SitesAction::SaveAsNew);
            }
        });
        action
    }
}

/// One change of the selected site asked for by the editor's widgets this frame.
#[derive(Clone, Copy, Debug)]
enum SiteEdit {
    /// Hang it from another joint (offset re-expressed).
    Parent(JointId),
    /// A new offset (m), dragged or typed.
    Offset(Vec3),
    /// A nudge button (m).
    Nudge(Vec3),
    /// A new outward normal.
    Normal(Vec3),
    /// Back to the saved copy.
    Revert,
}

/// What the site editor's widgets reported this frame.
#[derive(Debug, Default)]
struct EditorInput {
    edit: Option<SiteEdit>,
    /// A drag ended or a typed value was left: the undo step closes.
    drag_ended: bool,
    deselect: bool,
}

/// The parent joint combo (every joint of the skeleton).
fn parent_row(ui: &mut Ui, skeleton: &Skeleton, site: &Site, input: &mut EditorInput) {
    ui.horizontal(|ui| {
        let label = ui.label("Parent joint");
        egui::ComboBox::from_id_salt("signloom.sites.parent")
            .selected_text(skeleton.get(site.parent).name)
            .height(JOINT_LIST_HEIGHT)
            .show_ui(ui, |ui| {
                for (index, joint) in skeleton.joints().iter().enumerate() {
                    let is_parent = index == site.parent.0;
                    if ui.selectable_label(is_parent, joint.name).clicked() && !is_parent {
                        input.edit = Some(SiteEdit::Parent(JointId(index)));
                    }
                }
            })
            .response
            .labelled_by(label.id)
            .on_hover_text("the offset is re-expressed so that the site does not move");
    });
}

/// The offset in mm, one row per axis: the value and the nudge buttons.
fn offset_rows(ui: &mut Ui, parent: &str, site: &Site, input: &mut EditorInput) {
    ui.label(format!("Offset from {parent} (mm)"));
    let mut offset_mm = site.offset * MM_PER_M;
    for (axis, axis_name) in AXES.iter().enumerate() {
        ui.horizontal(|ui| {
            ui.label(*axis_name);
            let response = ui
                .add_sized(
                    value_size(ui, OFFSET_FIELD_WIDTH),
                    egui::DragValue::new(&mut offset_mm[axis])
                        .speed(OFFSET_DRAG_SPEED)
                        .fixed_decimals(1)
                        .suffix(" mm"),
                )
                .accessible_name(format!("offset {axis_name} (mm)"));
            if response.changed() {
                input.edit = Some(SiteEdit::Offset(offset_mm / MM_PER_M));
            }
            input.drag_ended |= response.drag_stopped() || response.lost_focus();
            let steps = NUDGE_STEPS_MM
                .iter()
                .rev()
                .map(|s| -s)
                .chain(NUDGE_STEPS_MM);
            for step in steps {
                if let Some(delta_mm) = nudge_button(ui, axis, axis_name, step) {
                    input.edit = Some(SiteEdit::Nudge(delta_mm / MM_PER_M));
                }
            }
        });
    }
}

/// The outward normal: its components, and the turn and tilt angles that edit it.
fn normal_row(ui: &mut Ui, site: &Site, input: &mut EditorInput) {
    ui.label(format!(
        "Outward normal: {:.3}, {:.3}, {:.3}",
        site.normal.x, site.normal.y, site.normal.z
    ));
    let (mut azimuth, mut elevation) = normal_angles(site.normal);
    let mut changed = false;
    ui.horizontal(|ui| {
        for (value, label, range, hint) in [
            (
                &mut azimuth,
                "turn",
                -180.0..=180.0,
                "about the vertical: 0° forward (+z), 90° to the avatar's left (+x)",
            ),
            (
                &mut elevation,
                "tilt",
                -90.0..=90.0,
                "up from the horizontal: 90° straight up (+y)",
            ),
        ] {
            let label = ui.label(label).on_hover_text(hint);
            let response = ui
                .add(
                    egui::DragValue::new(value)
                        .speed(NORMAL_DRAG_SPEED_DEGREES)
                        .range(range)
                        .fixed_decimals(1)
                        .suffix("°"),
                )
                .labelled_by(label.id)
                .on_hover_text(hint);
            changed |= response.changed();
            input.drag_ended |= response.drag_stopped() || response.lost_focus();
        }
    });
    if changed {
        input.edit = Some(SiteEdit::Normal(normal_from_angles(azimuth, elevation)));
    }
}

/// A unit normal as the two angles the panel edits (degrees): the turn about the vertical
/// from forward (+z) towards the avatar's left (+x), and the tilt up from the horizontal.
/// Angles rather than components, because a unit vector's components cannot be dragged one
/// at a time: renormalising undoes the drag of the largest one.
pub fn normal_angles(normal: Vec3) -> (f32, f32) {
    let normal = normal.normalize_or(Vec3::Z);
    let azimuth = normal.x.atan2(normal.z).to_degrees();
    let elevation = normal.y.clamp(-1.0, 1.0).asin().to_degrees();
    (azimuth, elevation)
}

/// The unit normal of [`normal_angles`]'s two angles (degrees).
pub fn normal_from_angles(azimuth: f32, elevation: f32) -> Vec3 {
    let (azimuth, elevation) = (azimuth.to_radians(), elevation.to_radians());
    Vec3::new(
        elevation.cos() * azimuth.sin(),
        elevation.sin(),
        elevation.cos() * azimuth.cos(),
    )
}

/// A value field's size: `width` wide, as tall as a button.
fn value_size(ui: &Ui, width: f32) -> egui::Vec2 {
    egui::vec2(width, ui.spacing().interact_size.y)
}

/// One nudge button ("+1", "−5"); returns the move (mm, along `axis`) when clicked.
fn nudge_button(ui: &mut Ui, axis: usize, axis_name: &str, step_mm: f32) -> Option<Vec3> {
    let text = if step_mm < 0.0 {
        format!("−{}", -step_mm)
    } else {
        format!("+{step_mm}")
    };
    let clicked = ui
        .small_button(text.as_str())
        .on_hover_text(format!("move the site {text} mm along {axis_name}"))
        .accessible_name(format!("nudge {axis_name} {text} mm"))
        .clicked();
    clicked.then(|| {
        let mut delta = Vec3::ZERO;
        delta[axis] = step_mm;
        delta
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn normal_angles_name_directions_as_the_panel_says() {
        assert_eq!(normal_angles(Vec3::Z), (0.0, 0.0));
        let (left, _) = normal_angles(Vec3::X);
        assert!((left - 90.0).abs() < 1e-4);
        let (_, up) = normal_angles(Vec3::Y);
        assert!((up - 90.0).abs() < 1e-4);
        for normal in [
            Vec3::new(0.3, -0.5, 0.8),
            Vec3::new(-0.9, 0.1, -0.2),
            Vec3::NEG_Z,
        ] {
            let normal = normal.normalize();
            let (azimuth, elevation) = normal_angles(normal);
            assert!((normal_from_angles(azimuth, elevation) - normal).length() < 1e-5);
        }
    }
}
