//! The 3D view inside the editor: the scene rendered by the same [`SceneRenderer`] the
//! command line uses, on eframe's wgpu device, into an offscreen target registered with egui
//! as a native texture. Drag orbits, right or middle drag pans, the wheel zooms, a double
//! click returns to the chosen preset; hovering a site dot names the site.

use super::overlays::FrameContent;
use crate::avatar::{Avatar, Pose};
use crate::render::avatar_scene::framing;
use crate::render::{
    CameraPreset, Framing, OffscreenTarget, OrbitCamera, RenderStyle, SceneRenderer, gpu,
};
use egui::{Color32, PointerButton, Rect, Sense, Ui};

/// Orbit per point of drag (rad): half a turn across a 570-point-wide view.
const ORBIT_RADIANS_PER_POINT: f32 = 0.0055;
/// Zoom per point of wheel scroll: one notch (≈ 50 points in egui) moves the eye by 10 %.
const ZOOM_PER_SCROLL_POINT: f32 = 0.002;
/// How near (points) the pointer must be to a site dot for its name to show.
const SITE_HOVER_RADIUS: f32 = 7.0;
/// The preset the preview opens with: the interlocutor's view.
pub const INITIAL_PRESET: CameraPreset = CameraPreset::Front;

/// A renderer at one multisample count and its target.
struct Pass {
    renderer: SceneRenderer,
    target: Option<OffscreenTarget>,
}

/// What the GPU side holds between frames: the multisampled pass for still frames and, when
/// the adapter multisamples, a single-sample pass for frames in motion (playing, orbiting):
/// on a software rasteriser 4× MSAA costs about 2.2× (docs/performance.md), which would hold
/// a large view under 30 fps, and the jagged edges are not seen in motion.
struct GpuView {
    passes: Vec<Pass>,
    texture: Option<egui::TextureId>,
    /// Which pass's target the texture shows.
    showing: Option<usize>,
}

impl GpuView {
    fn new(device: &wgpu::Device, adapter: &wgpu::Adapter) -> GpuView {
        let samples = gpu::supported_sample_count(adapter);
        let counts: &[u32] = if samples > 1 { &[samples, 1] } else { &[1] };
        GpuView {
            passes: counts
                .iter()
                .map(|&count| Pass {
                    renderer: SceneRenderer::new(device, count),
                    target: None,
                })
                .collect(),
            texture: None,
            showing: None,
        }
    }
}

/// What a frame shows besides the camera and size: an unchanged key, camera and size mean
/// the texture already holds the frame and nothing is rendered.
#[derive(Clone, Debug, PartialEq)]
pub struct FrameKey {
    /// The animation's generation.
    pub generation: u64,
    /// The playhead (s).
    pub time: f32,
    /// Overlay switches.
    pub overlays: super::Overlays,
    /// Revision of the avatar.
    pub avatar_revision: u64,
    /// The highlighted site.
    pub highlighted_site: Option<String>,
}

/// The 3D view's state: camera, preset, and the renderer on eframe's device.
pub struct Viewport {
    camera: Option<OrbitCamera>,
    preset: CameraPreset,
    framing: Option<(u64, Framing)>,
    gpu: Option<GpuView>,
    drawn: Option<(FrameKey, OrbitCamera, (u32, u32), usize)>,
    /// Why the view cannot render, once it has failed (shown instead of the image).
    failure: Option<String>,
}

impl Default for Viewport {
    fn default() -> Self {
        Viewport {
            camera: None,
            preset: INITIAL_PRESET,
            framing: None,
            gpu: None,
            drawn: None,
            failure: None,
        }
    }
}

/// What the view reports after a frame.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct ViewportOutput {
    /// The site under the pointer, if the sites are shown and one is.
    pub hovered_site: Option<String>,
    /// True while the user drags the camera (the caller keeps repainting).
    pub interacting: bool,
}

impl Viewport {
    /// The preset the camera was last set to.
    pub fn preset(&self) -> CameraPreset {
        self.preset
    }

    /// The current camera, once the view has been shown.
    pub fn camera(&self) -> Option<OrbitCamera> {
        self.camera
    }

    /// Moves the camera to `preset` (framed on the avatar's rest pose).
    pub fn set_preset(&mut self, preset: CameraPreset) {
        self.preset = preset;
        self.camera = None;
    }

    /// The framing of `avatar` at rest, recomputed when the avatar changes.
    fn framing(&mut self, avatar: &Avatar, revision: u64) -> Framing {
        if let Some((seen, framing)) = self.framing
            && seen == revision
        {
            return framing;
        }
        let rest = avatar
            .skeleton
            .forward_kinematics(&Pose::rest(&avatar.skeleton));
        let scene = crate::render::scene_from_pose(avatar, &Pose::rest(&avatar.skeleton));
        let framing = framing(avatar, &rest, &scene).unwrap_or(Framing {
            centre: glam::Vec3::new(0.0, 1.2, 0.0),
            radius: 0.6,
            signer_eyes: glam::Vec3::new(0.0, 1.6, 0.1),
        });
        self.framing = Some((revision, framing));
        framing
    }

    /// Draws the view into `rect`: handles camera input, renders `content` when it or the
    /// camera changed (without multisampling while `playing` or while the camera moves),
    /// shows the image, and names the hovered site.
    pub fn show(
        &mut self,
        ui: &mut Ui,
        rect: Rect,
        render_state: Option<&egui_wgpu::RenderState>,
        content: &FrameContent<'_>,
        key: FrameKey,
        playing: bool,
    ) -> ViewportOutput {
        let aspect = rect.width().max(1.0) / rect.height().max(1.0);
        let framing = self.framing(content.avatar, key.avatar_revision);
        let preset = self.preset;
        let camera = self
            .camera
            .get_or_insert_with(|| OrbitCamera::preset(preset, &framing, aspect));
        let response = ui
            .allocate_rect(rect, Sense::click_and_drag())
            .on_hover_cursor(egui::CursorIcon::Grab);
        response.widget_info(|| egui::WidgetInfo::labeled(egui::Role::Image, true, "3D preview"));
        if response.clicked() || response.drag_started() {
            // Away from the notation field, so Space plays and pauses.
            response.request_focus();
        }
        let mut output = ViewportOutput::default();
        let delta = response.drag_delta();
        if response.dragged_by(PointerButton::Primary) {
            camera.orbit(
                -delta.x * ORBIT_RADIANS_PER_POINT,
                delta.y * ORBIT_RADIANS_PER_POINT,
            );
            output.interacting = true;
        } else if response.dragged_by(PointerButton::Secondary)
            || response.dragged_by(PointerButton::Middle)
        {
            let height = rect.height().max(1.0);
            camera.pan(-delta.x / height, delta.y / height);
            output.interacting = true;
        }
        if response.hovered() {
            let scroll = ui.input(|i| i.smooth_scroll_delta.y);
            if scroll != 0.0 {
                camera.zoom((-scroll * ZOOM_PER_SCROLL_POINT).exp());
                output.interacting = true;
            }
        }
        if response.double_clicked() {
            *camera = OrbitCamera::preset(preset, &framing, aspect);
        }
        let camera = *camera;

        let painter = ui.painter_at(rect);
        painter.rect_filled(rect, 0.0, background());
        match render_state {
            None => {
                painter.text(
                    rect.center(),
                    egui::Align2::CENTER_CENTER,
                    "no graphics device: the 3D preview is off",
                    egui::FontId::proportional(14.0),
                    ui.visuals().weak_text_color(),
                );
            }
            Some(state) => match self.render(
                ui,
                rect,
                state,
                content,
                (key, camera),
                playing || output.interacting,
            ) {
                Ok(texture) => {
                    painter.image(
                        texture,
                        rect,
                        Rect::from_min_max(egui::pos2(0.0, 0.0), egui::pos2(1.0, 1.0)),
                        Color32::WHITE,
                    );
                }
                Err(message) => {
                    painter.text(
                        rect.center(),
                        egui::Align2::CENTER_CENTER,
                        format!("the preview cannot render: {message}"),
                        egui::FontId::proportional(14.0),
                        super::super::panels::ERROR_COLOR,
                    );
                }
            },
        }

        if content.overlays.sites
            && let Some(pointer) = response.hover_pos()
        {
            output.hovered_site = hovered_site(content, &camera, rect, pointer);
            if let Some(name) = &output.hovered_site {
                site_label(&painter, pointer, name);
            }
        }
        output
    }

    /// Renders when the content, the camera, the size or the motion changed; returns the
    /// texture.
    fn render(
        &mut self,
        ui: &Ui,
        rect: Rect,
        state: &egui_wgpu::RenderState,
        content: &FrameContent<'_>,
        (key, camera): (FrameKey, OrbitCamera),
        moving: bool,
    ) -> Result<egui::TextureId, String> {
        if let Some(failure) = &self.failure {
            return Err(failure.clone());
        }
        let pixels_per_point = ui.ctx().pixels_per_point();
        let size = (
            (rect.width() * pixels_per_point).round().max(1.0) as u32,
            (rect.height() * pixels_per_point).round().max(1.0) as u32,
        );
        let gpu = self
            .gpu
            .get_or_insert_with(|| GpuView::new(&state.device, &state.adapter));
        let index = if moving { gpu.passes.len() - 1 } else { 0 };
        let pass = &mut gpu.passes[index];
        let resized = pass.target.as_ref().is_none_or(|t| t.size() != size);
        if resized {
            let target = pass
                .renderer
                .create_target(&state.device, size.0, size.1)
                .map_err(|e| e.to_string())?;
            pass.target = Some(target);
        }
        let Some(target) = pass.target.as_ref() else {
            return Err("no render target".to_owned());
        };
        if resized || gpu.showing != Some(index) {
            let mut egui_renderer = state.renderer.write();
            match gpu.texture {
                Some(id) => egui_renderer.update_egui_texture_from_wgpu_texture(
                    &state.device,
                    target.colour_view(),
                    wgpu::FilterMode::Linear,
                    id,
                ),
                None => {
                    gpu.texture = Some(egui_renderer.register_native_texture(
                        &state.device,
                        target.colour_view(),
                        wgpu::FilterMode::Linear,
                    ));
                }
            }
            gpu.showing = Some(index);
            self.drawn = None;
        }
        let Some(texture) = gpu.texture else {
            return Err("no texture".to_owned());
        };
        let drawn = (key, camera, size, index);
        if self.drawn.as_ref() != Some(&drawn) {
            let scene = content.scene();
            let rendered = pass.renderer.render(
                &state.device,
                &state.queue,
                target,
                &scene,
                &camera,
                &RenderStyle::default(),
            );
            if let Err(error) = rendered {
                let message = error.to_string();
                self.failure = Some(message.clone());
                return Err(message);
            }
            self.drawn = Some(drawn);
        }
        Ok(texture)
    }
}

/// The view's background while nothing is rendered: the renderer's backdrop colour.
fn background() -> Color32 {
    let [r, g, b] = crate::render::lighting::DEFAULT_BACKGROUND.to_srgb8();
    Color32::from_rgb(r, g, b)
}

/// The site nearest to the eye among those drawn within [`SITE_HOVER_RADIUS`] of `pointer`.
fn hovered_site(
    content: &FrameContent<'_>,
    camera: &OrbitCamera,
    rect: Rect,
    pointer: egui::Pos2,
) -> Option<String> {
    let view_projection = camera.view_projection(rect.width().max(1.0) / rect.height().max(1.0));
    content
        .avatar
        .sites
        .iter()
        .filter_map(|site| {
            let ndc = view_projection.project_point3(site.world(content.world).0);
            if !(0.0..=1.0).contains(&ndc.z) {
                return None;
            }
            let screen = egui::pos2(
                rect.left() + (ndc.x + 1.0) * 0.5 * rect.width(),
                rect.top() + (1.0 - ndc.y) * 0.5 * rect.height(),
            );
            (screen.distance(pointer) <= SITE_HOVER_RADIUS).then_some((ndc.z, &site.name))
        })
        .min_by(|a, b| a.0.total_cmp(&b.0))
        .map(|(_, name)| name.clone())
}

/// A site's name in a dark box beside the pointer.
fn site_label(painter: &egui::Painter, pointer: egui::Pos2, name: &str) {
    let galley = painter.layout_no_wrap(
        name.to_owned(),
        egui::FontId::proportional(13.0),
        Color32::WHITE,
    );
    let at = pointer + egui::vec2(12.0, -galley.size().y - 6.0);
    let frame = Rect::from_min_size(at, galley.size()).expand(3.0);
    painter.rect_filled(frame, 3.0, Color32::from_black_alpha(200));
    painter.galley(at, galley, Color32::WHITE);
}
