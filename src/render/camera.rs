//! The orbit camera of the preview: it circles a target point, and presets frame the body
//! from the front, the side, above, or from the signer's own eyes.
//!
//! Angles follow the H-Anim frame (+Y up, the avatar faces +Z, +X is the avatar's left):
//! yaw 0 puts the eye in front of the avatar (on +Z), positive yaw swings it towards the
//! avatar's left (+X), positive pitch raises it.

use glam::{Mat4, Vec3};
use std::f32::consts::{FRAC_PI_2, PI};

/// Vertical field of view of the presets that look at the whole body: 35° is a moderate
/// telephoto (≈ a 37 mm lens on full frame), little perspective distortion of the face.
pub const DEFAULT_VERTICAL_FOV: f32 = 35.0 * PI / 180.0;
/// Vertical field of view of the signer's-view preset: wide (60°) so both hands stay in
/// view when they move out to the sides of the signing space.
pub const SIGNER_VIEW_VERTICAL_FOV: f32 = 60.0 * PI / 180.0;
/// How far the pitch may approach straight up/down: 89.5° keeps the view's up vector
/// defined while the top preset still looks essentially straight down.
pub const PITCH_LIMIT: f32 = 89.5 * PI / 180.0;
/// Margin around the framed sphere in the presets: 10 % of free space around the body.
const FRAMING_MARGIN: f32 = 1.1;
/// Near plane as a fraction of the orbit distance: 1/50 leaves ample depth precision
/// (Depth32Float) while letting the target come close to the eye.
const NEAR_FRACTION: f32 = 0.02;
/// Far plane as a multiple of the orbit distance: the floor grid at 10× still shows.
const FAR_MULTIPLE: f32 = 20.0;
/// Closest and farthest orbit distance zoom allows, metres: 5 cm shows a fingertip, 50 m
/// is far beyond any useful framing of a person.
const DISTANCE_RANGE: (f32, f32) = (0.05, 50.0);
/// Average vertex (head top) to pupil height of adults, metres (≈ 12 cm in anthropometric
/// tables); used to place the signer's eyes when only a bounding box is known.
pub const HEAD_TOP_TO_EYES: f32 = 0.12;
/// Signer's view: the looked-at point relative to the signer's eyes, metres: the centre of
/// the signing space in front of the chest, 40 cm below the eyes and 30 cm in front of them.
const SIGNER_VIEW_TARGET_FROM_EYES: Vec3 = Vec3::new(0.0, -0.40, 0.30);
/// Signer's view: where the eye is relative to the signer's eyes, metres: 20 cm above and
/// 5 cm behind them, over the head (which this view does not draw), so the view is nearly
/// the signer's own — looking steeply down at the hands, shoulders at the edges — and the
/// chest, which hides a hand held against it from eye height, stays out of the way.
const SIGNER_VIEW_EYE_FROM_EYES: Vec3 = Vec3::new(0.0, 0.20, -0.05);

/// A camera that orbits a target point.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct OrbitCamera {
    /// The point looked at and orbited around.
    pub target: Vec3,
    /// Rotation about +Y, radians; 0 looks at the avatar's front.
    pub yaw: f32,
    /// Elevation of the eye above the target's horizontal plane, radians.
    pub pitch: f32,
    /// Distance from the eye to the target, metres.
    pub distance: f32,
    /// Vertical field of view, radians.
    pub vertical_fov: f32,
}

/// The standard views of the preview.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum CameraPreset {
    /// Facing the signer, as an interlocutor sees them.
    Front,
    /// From the signer's right (the dominant hand's side of a right-handed signer).
    Side,
    /// From above, the signer's front at the bottom of the image.
    Top,
    /// The signer's own view, from just behind the eyes, looking down at the signing space:
    /// left and right as the signer has them (the head is not drawn in it).
    SignerView,
}

impl CameraPreset {
    /// Every preset, in the order the editor lists them.
    pub const ALL: [CameraPreset; 4] = [
        CameraPreset::Front,
        CameraPreset::Side,
        CameraPreset::Top,
        CameraPreset::SignerView,
    ];
}

/// What a preset frames: a sphere around the body and where the signer's eyes are.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Framing {
    /// Centre of the region to show.
    pub centre: Vec3,
    /// Radius of the region to show.
    pub radius: f32,
    /// The signer's eyes (midpoint between them), for the signer's-view preset.
    pub signer_eyes: Vec3,
}

impl Framing {
    /// A framing of an axis-aligned box, with the eyes estimated [`HEAD_TOP_TO_EYES`] below
    /// its top centre (for scenes that do not know where the eyes are).
    pub fn from_bounds(min: Vec3, max: Vec3) -> Self {
        let centre = (min + max) * 0.5;
        Framing {
            centre,
            radius: ((max - min).length() * 0.5).max(DISTANCE_RANGE.0),
            signer_eyes: Vec3::new(centre.x, max.y - HEAD_TOP_TO_EYES, centre.z),
        }
    }
}

impl OrbitCamera {
    /// The camera of a preset, framing `framing` for an image of the given aspect ratio
    /// (width / height).
    pub fn preset(preset: CameraPreset, framing: &Framing, aspect: f32) -> Self {
        if preset == CameraPreset::SignerView {
            let target = framing.signer_eyes + SIGNER_VIEW_TARGET_FROM_EYES;
            let backward = SIGNER_VIEW_EYE_FROM_EYES - SIGNER_VIEW_TARGET_FROM_EYES;
            let direction = backward.normalize();
            return OrbitCamera {
                target,
                yaw: direction.x.atan2(direction.z),
                pitch: direction.y.asin(),
                distance: backward.length(),
                vertical_fov: SIGNER_VIEW_VERTICAL_FOV,
            };
        }
        let (yaw, pitch) = match preset {
            CameraPreset::Front => (0.0, 0.0),
            CameraPreset::Side => (-FRAC_PI_2, 0.0),
            CameraPreset::Top => (0.0, PITCH_LIMIT),
            CameraPreset::SignerView => unreachable!("handled above"),
        };
        let vertical_fov = DEFAULT_VERTICAL_FOV;
        // The narrower of the two fields of view must hold the framed sphere.
        let half_vertical = vertical_fov * 0.5;
        let half_horizontal = (half_vertical.tan() * aspect.max(f32::EPSILON)).atan();
        let half_fov = half_vertical.min(half_horizontal);
        let distance = (framing.radius * FRAMING_MARGIN / half_fov.sin())
            .clamp(DISTANCE_RANGE.0, DISTANCE_RANGE.1);
        OrbitCamera {
            target: framing.centre,
            yaw,
            pitch,
            distance,
            vertical_fov,
        }
    }

    /// Unit vector from the target towards the eye.
    fn backward(&self) -> Vec3 {
        let (sin_yaw, cos_yaw) = self.yaw.sin_cos();
        let (sin_pitch, cos_pitch) = self.pitch.sin_cos();
        Vec3::new(cos_pitch * sin_yaw, sin_pitch, cos_pitch * cos_yaw)
    }

    /// Where the eye is.
    pub fn eye(&self) -> Vec3 {
        self.target + self.backward() * self.distance
    }

    /// The world → view matrix (right-handed, looking down −Z).
    pub fn view(&self) -> Mat4 {
        glam::camera::rh::view::look_at_mat4(self.eye(), self.target, Vec3::Y)
    }

    /// The view → clip matrix for wgpu (depth 0..1) at the given aspect ratio.
    pub fn projection(&self, aspect: f32) -> Mat4 {
        glam::camera::rh::proj::directx::perspective(
            self.vertical_fov,
            aspect.max(f32::EPSILON),
            self.distance * NEAR_FRACTION,
            self.distance * FAR_MULTIPLE,
        )
    }

    /// Projection times view.
    pub fn view_projection(&self, aspect: f32) -> Mat4 {
        self.projection(aspect) * self.view()
    }

    /// Swings the eye around the target (mouse drag), keeping the pitch within
    /// ±[`PITCH_LIMIT`].
    pub fn orbit(&mut self, delta_yaw: f32, delta_pitch: f32) {
        self.yaw = (self.yaw + delta_yaw).rem_euclid(2.0 * PI);
        self.pitch = (self.pitch + delta_pitch).clamp(-PITCH_LIMIT, PITCH_LIMIT);
    }

    /// Moves the target and eye together in the view plane. `right` and `up` are fractions
    /// of the image height (a drag of the whole height moves by what the view shows).
    pub fn pan(&mut self, right: f32, up: f32) {
        let visible_height = 2.0 * self.distance * (self.vertical_fov * 0.5).tan();
        let forward = -self.backward();
        let screen_right = forward.cross(Vec3::Y).normalize_or_zero();
        let screen_up = screen_right.cross(forward);
        self.target += (screen_right * right + screen_up * up) * visible_height;
    }

    /// Moves the eye towards (factor < 1) or away from (factor > 1) the target.
    pub fn zoom(&mut self, factor: f32) {
        if factor.is_finite() && factor > 0.0 {
            self.distance = (self.distance * factor).clamp(DISTANCE_RANGE.0, DISTANCE_RANGE.1);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn framing() -> Framing {
        Framing::from_bounds(Vec3::new(-0.4, 0.9, -0.2), Vec3::new(0.4, 1.75, 0.3))
    }

    /// Where a world point lands in normalised device coordinates.
    fn ndc(camera: &OrbitCamera, point: Vec3) -> Vec3 {
        camera.view_projection(1.0).project_point3(point)
    }

    #[test]
    fn front_view_shows_the_avatars_left_on_the_right_of_the_image() {
        let camera = OrbitCamera::preset(CameraPreset::Front, &framing(), 1.0);
        assert!(camera.eye().z > framing().centre.z);
        let left_hand = framing().centre + Vec3::X * 0.3;
        assert!(ndc(&camera, left_hand).x > 0.0);
    }

    #[test]
    fn side_view_looks_from_the_avatars_right() {
        let camera = OrbitCamera::preset(CameraPreset::Side, &framing(), 1.0);
        assert!(camera.eye().x < framing().centre.x - 1.0);
        // The avatar faces +Z, which is to the right in a view from its right side.
        let in_front = framing().centre + Vec3::Z * 0.3;
        assert!(ndc(&camera, in_front).x > 0.0);
    }

    #[test]
    fn top_view_puts_the_front_at_the_bottom() {
        let camera = OrbitCamera::preset(CameraPreset::Top, &framing(), 1.0);
        assert!(camera.eye().y > framing().centre.y + 1.0);
        let in_front = framing().centre + Vec3::Z * 0.3;
        assert!(ndc(&camera, in_front).y < 0.0);
    }

    #[test]
    fn signer_view_looks_from_the_signers_eyes_down_at_the_hands() {
        let framing = framing();
        let camera = OrbitCamera::preset(CameraPreset::SignerView, &framing, 1.0);
        let eye = camera.eye();
        assert!(
            eye.distance(framing.signer_eyes) < 0.25,
            "near the signer's eyes: {eye}"
        );
        assert!(eye.z < framing.signer_eyes.z, "just behind them: {eye}");
        assert!(eye.y > framing.signer_eyes.y, "above them: {eye}");
        // The chest (20 cm below the eyes, 10 cm in front) is below the line of sight to
        // the hands, so it cannot hide them.
        let chest = framing.signer_eyes + Vec3::new(0.0, -0.3, 0.1);
        assert!(
            ndc(&camera, chest).y
                < ndc(&camera, framing.signer_eyes + Vec3::new(0.0, -0.35, 0.35)).y
        );
        // Hands in front of the chest are in view, the right hand on the right of the image
        // as the signer sees it (+X is the signer's left).
        let right_hand = framing.signer_eyes + Vec3::new(-0.15, -0.35, 0.35);
        let left_hand = framing.signer_eyes + Vec3::new(0.15, -0.35, 0.35);
        let (r, l) = (ndc(&camera, right_hand), ndc(&camera, left_hand));
        for p in [r, l] {
            assert!(
                p.x.abs() < 1.0 && p.y.abs() < 1.0 && (0.0..1.0).contains(&p.z),
                "{p}"
            );
        }
        assert!(
            r.x > l.x,
            "the signer's right hand is on the right, as the signer sees it"
        );
    }

    #[test]
    fn presets_keep_the_framed_sphere_inside_the_image() {
        for aspect in [0.5, 1.0, 1.6] {
            for preset in [CameraPreset::Front, CameraPreset::Side, CameraPreset::Top] {
                let f = framing();
                let camera = OrbitCamera::preset(preset, &f, aspect);
                let vp = camera.view_projection(aspect);
                for direction in [Vec3::X, -Vec3::X, Vec3::Y, -Vec3::Y, Vec3::Z, -Vec3::Z] {
                    let p = vp.project_point3(f.centre + direction * f.radius);
                    assert!(
                        p.x.abs() <= 1.0 && p.y.abs() <= 1.0,
                        "{preset:?} {aspect}: {p}"
                    );
                }
            }
        }
    }

    #[test]
    fn orbit_clamps_pitch_and_zoom_clamps_distance() {
        let mut camera = OrbitCamera::preset(CameraPreset::Front, &framing(), 1.0);
        camera.orbit(0.0, 10.0);
        assert_eq!(camera.pitch, PITCH_LIMIT);
        camera.zoom(1e-9);
        assert_eq!(camera.distance, DISTANCE_RANGE.0);
        camera.zoom(f32::NAN);
        assert_eq!(camera.distance, DISTANCE_RANGE.0);
    }

    #[test]
    fn pan_moves_the_target_along_the_image_axes() {
        let mut camera = OrbitCamera::preset(CameraPreset::Front, &framing(), 1.0);
        let before = camera.target;
        camera.pan(0.5, 0.0);
        let moved = camera.target - before;
        assert!(
            moved.x > 0.0 && moved.y.abs() < 1e-6 && moved.z.abs() < 1e-6,
            "{moved}"
        );
        camera.pan(0.0, -0.5);
        assert!(camera.target.y < before.y);
    }
}
