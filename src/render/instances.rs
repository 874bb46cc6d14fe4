//! Turns a [`Scene`] into the records the GPU draws: one instance per shape, per overlay
//! dot and per overlay segment, plus the per-frame uniform.

use crate::render::camera::OrbitCamera;
use crate::render::colour::Colour;
use crate::render::lighting::{FloorGrid, RenderStyle};
use crate::render::scene::{Geometry, Scene, Shading};
use bytemuck::{Pod, Zeroable};
use glam::{Mat3, Mat4, Quat, Vec3, Vec4};

/// How far overlay marks are pulled towards the eye before the depth test, metres: 1 cm
/// is more than the meshes' chord error (under 1 mm for a 3 cm limb), so a site on the skin
/// shows whole, and less than a finger's thickness (≈ 1.6 cm), so a finger still hides
/// sites behind it.
pub const OVERLAY_DEPTH_PULL: f32 = 0.01;

/// Which procedural mesh a shape is instanced from.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum MeshKind {
    /// Spheres and ellipsoids.
    Ellipsoid = 0,
    /// Capsules.
    Capsule = 1,
    /// Rounded boxes.
    RoundedBox = 2,
}

/// Number of [`MeshKind`]s.
pub const MESH_KINDS: usize = 3;

/// Per-frame values; the layout matches `Frame` in shaders/frame.wgsl.
#[repr(C)]
#[derive(Clone, Copy, Debug, Pod, Zeroable)]
pub struct FrameUniform {
    view_proj: [[f32; 4]; 4],
    eye: [f32; 4],
    key_direction: [f32; 4],
    key_radiance: [f32; 4],
    fill_direction: [f32; 4],
    fill_radiance: [f32; 4],
    sky_ambient: [f32; 4],
    ground_ambient: [f32; 4],
    specular: [f32; 4],
    viewport: [f32; 4],
}

/// One shape; the layout matches the instance attributes of shaders/mesh.wgsl.
#[repr(C)]
#[derive(Clone, Copy, Debug, Pod, Zeroable)]
pub struct MeshInstance {
    model: [[f32; 4]; 4],
    normal: [[f32; 4]; 3],
    albedo: [f32; 4],
    extension: [f32; 4],
}

/// One overlay dot; matches `PointIn` in shaders/overlay.wgsl.
#[repr(C)]
#[derive(Clone, Copy, Debug, Pod, Zeroable)]
pub struct PointInstance {
    position_diameter: [f32; 4],
    colour: [f32; 4],
}

/// One overlay segment; matches `LineIn` in shaders/overlay.wgsl.
#[repr(C)]
#[derive(Clone, Copy, Debug, Pod, Zeroable)]
pub struct LineInstance {
    from_width: [f32; 4],
    to: [f32; 4],
    colour: [f32; 4],
}

/// Everything one frame draws, grouped the way it is drawn.
#[derive(Default)]
pub struct FrameInstances {
    /// Shapes, by [`MeshKind`].
    pub meshes: [Vec<MeshInstance>; MESH_KINDS],
    /// Depth-tested dots, then always-on-top dots (split at `points_depth_tested`).
    pub points: Vec<PointInstance>,
    /// How many of `points` are depth-tested.
    pub points_depth_tested: u32,
    /// Depth-tested segments (floor grid first), then always-on-top segments.
    pub lines: Vec<LineInstance>,
    /// How many of `lines` are depth-tested.
    pub lines_depth_tested: u32,
}

/// The per-frame uniform for a camera, style and target size.
pub fn frame_uniform(
    camera: &OrbitCamera,
    style: &RenderStyle,
    width: u32,
    height: u32,
) -> FrameUniform {
    let aspect = width as f32 / height as f32;
    let lighting = &style.lighting;
    // The lights are given in view space; the shader works in world space.
    let view_to_world = Mat3::from_mat4(camera.view()).transpose();
    let world_direction = |v: Vec3| (view_to_world * v).normalize_or_zero().extend(0.0).into();
    FrameUniform {
        view_proj: camera.view_projection(aspect).to_cols_array_2d(),
        eye: camera.eye().extend(1.0).into(),
        key_direction: world_direction(lighting.key_direction),
        key_radiance: lighting.key_radiance.extend(0.0).into(),
        fill_direction: world_direction(lighting.fill_direction),
        fill_radiance: lighting.fill_radiance.extend(0.0).into(),
        sky_ambient: lighting.sky_ambient.extend(0.0).into(),
        ground_ambient: lighting.ground_ambient.extend(0.0).into(),
        specular: [
            lighting.specular_strength,
            lighting.shininess.max(1.0),
            lighting.fill_wrap.max(0.0),
            0.0,
        ],
        viewport: [width as f32, height as f32, OVERLAY_DEPTH_PULL, 0.0],
    }
}

fn linear_with(colour: Colour, w: f32) -> [f32; 4] {
    let [r, g, b] = colour.to_linear();
    [r, g, b, w]
}

/// `cap_scale` scales the +Y half of the mesh (the far end of a tapered capsule); 1 for
/// every other shape.
fn mesh_instance(
    model: Mat4,
    extension: Vec3,
    cap_scale: f32,
    colour: Colour,
    shading: Shading,
) -> MeshInstance {
    let normal = Mat3::from_mat4(model).inverse().transpose();
    MeshInstance {
        model: model.to_cols_array_2d(),
        normal: [
            normal.x_axis.extend(0.0).into(),
            normal.y_axis.extend(0.0).into(),
            normal.z_axis.extend(0.0).into(),
        ],
        albedo: linear_with(colour, if shading == Shading::Flat { 1.0 } else { 0.0 }),
        extension: extension.extend(cap_scale).into(),
    }
}

/// The mesh and instance record of one shape.
fn shape_instance(
    geometry: &Geometry,
    colour: Colour,
    shading: Shading,
) -> (MeshKind, MeshInstance) {
    match *geometry {
        Geometry::Capsule {
            a,
            b,
            radius_a,
            radius_b,
        } => {
            let axis = b - a;
            let length = axis.length();
            // The capsule mesh's axis is local +Y; a zero-length capsule is a sphere.
            let rotation = if length > 0.0 {
                Quat::from_rotation_arc(Vec3::Y, axis / length)
            } else {
                Quat::IDENTITY
            };
            // Local units are radius_a; the +Y cap (at b) is scaled by radius_b / radius_a.
            let model = Mat4::from_scale_rotation_translation(
                Vec3::splat(radius_a),
                rotation,
                (a + b) * 0.5,
            );
            let extension = Vec3::new(0.0, 0.5 * length / radius_a, 0.0);
            (
                MeshKind::Capsule,
                mesh_instance(model, extension, radius_b / radius_a, colour, shading),
            )
        }
        Geometry::Ellipsoid {
            centre,
            semi_axes,
            rotation,
        } => {
            let model = Mat4::from_scale_rotation_translation(semi_axes, rotation, centre);
            (
                MeshKind::Ellipsoid,
                mesh_instance(model, Vec3::ZERO, 1.0, colour, shading),
            )
        }
        Geometry::RoundedBox {
            centre,
            half_extents,
            rotation,
            corner_radius,
        } => {
            let model =
                Mat4::from_scale_rotation_translation(Vec3::splat(corner_radius), rotation, centre);
            let extension = (half_extents - Vec3::splat(corner_radius)) / corner_radius;
            (
                MeshKind::RoundedBox,
                mesh_instance(model, extension, 1.0, colour, shading),
            )
        }
    }
}

fn point_instance(position: Vec3, colour: Colour, opacity: f32, diameter_px: f32) -> PointInstance {
    PointInstance {
        position_diameter: position.extend(diameter_px).into(),
        colour: linear_with(colour, opacity),
    }
}

fn line_instance(
    from: Vec3,
    to: Vec3,
    colour: Colour,
    opacity: f32,
    width_px: f32,
) -> LineInstance {
    LineInstance {
        from_width: from.extend(width_px).into(),
        to: Vec4::from((to, 0.0)).into(),
        colour: linear_with(colour, opacity),
    }
}

/// Width of floor grid lines in pixels: hairlines, a hint rather than content.
const FLOOR_LINE_WIDTH_PX: f32 = 1.0;
/// Most lines per floor direction, so a tiny spacing cannot flood the GPU (200 lines of
/// 1.5 cm cover the default 3 m grid).
const FLOOR_MAX_LINES_PER_AXIS: u32 = 200;

fn floor_lines(floor: &FloorGrid, out: &mut Vec<LineInstance>) {
    if !(floor.spacing.is_finite()
        && floor.spacing > 0.0
        && floor.half_size.is_finite()
        && floor.half_size > 0.0)
    {
        return;
    }
    let steps =
        ((floor.half_size / floor.spacing).floor() as u32).min(FLOOR_MAX_LINES_PER_AXIS / 2);
    let [cx, cz] = floor.centre;
    let reach = steps as f32 * floor.spacing;
    for i in 0..=2 * steps {
        let offset = -reach + i as f32 * floor.spacing;
        // Lines fade towards the edge so the grid has no hard border.
        let fade = 1.0 - (offset.abs() / (reach + floor.spacing)).powi(2);
        let opacity = floor.opacity * fade;
        let y = floor.height;
        out.push(line_instance(
            Vec3::new(cx + offset, y, cz - reach),
            Vec3::new(cx + offset, y, cz + reach),
            floor.colour,
            opacity,
            FLOOR_LINE_WIDTH_PX,
        ));
        out.push(line_instance(
            Vec3::new(cx - reach, y, cz + offset),
            Vec3::new(cx + reach, y, cz + offset),
            floor.colour,
            opacity,
            FLOOR_LINE_WIDTH_PX,
        ));
    }
}

/// Every instance of a (validated) scene, grouped for drawing.
pub fn frame_instances(scene: &Scene, style: &RenderStyle) -> FrameInstances {
    let mut frame = FrameInstances::default();
    for shape in &scene.shapes {
        let (kind, instance) = shape_instance(&shape.geometry, shape.colour, shape.shading);
        frame.meshes[kind as usize].push(instance);
    }
    if let Some(floor) = &style.floor {
        floor_lines(floor, &mut frame.lines);
    }
    for depth_tested in [true, false] {
        for layer in scene
            .overlays
            .iter()
            .filter(|layer| layer.depth_test == depth_tested)
        {
            frame.points.extend(
                layer
                    .points
                    .iter()
                    .map(|p| point_instance(p.position, p.colour, p.opacity, p.diameter_px)),
            );
            frame.lines.extend(
                layer
                    .lines
                    .iter()
                    .map(|l| line_instance(l.from, l.to, l.colour, l.opacity, l.width_px)),
            );
        }
        if depth_tested {
            frame.points_depth_tested = frame.points.len() as u32;
            frame.lines_depth_tested = frame.lines.len() as u32;
        }
    }
    frame
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::render::scene::{OverlayLayer, Shape};

    fn place(instance: &MeshInstance, unit: Vec3, segment: Vec3) -> Vec3 {
        let model = Mat4::from_cols_array_2d(&instance.model);
        let cap_scale = if segment.y > 0.0 {
            instance.extension[3]
        } else {
            1.0
        };
        model.transform_point3(
            unit * cap_scale + segment * Vec3::from_slice(&instance.extension[..3]),
        )
    }

    #[test]
    fn capsule_instance_reaches_both_end_caps() {
        let a = Vec3::new(0.1, 1.0, 0.2);
        let b = Vec3::new(0.4, 1.2, 0.0);
        let (kind, instance) = shape_instance(
            &Geometry::Capsule {
                a,
                b,
                radius_a: 0.03,
                radius_b: 0.02,
            },
            Colour::rgb(1.0, 0.0, 0.0),
            Shading::Smooth,
        );
        assert_eq!(kind, MeshKind::Capsule);
        // The tip of the +Y cap is radius_b beyond `b` along the axis.
        let tip = place(&instance, Vec3::Y, Vec3::ONE);
        let expected = b + (b - a).normalize() * 0.02;
        assert!(tip.abs_diff_eq(expected, 1e-5), "{tip} vs {expected}");
        let other_tip = place(&instance, -Vec3::Y, -Vec3::ONE);
        assert!(other_tip.abs_diff_eq(a - (b - a).normalize() * 0.03, 1e-5));
    }

    #[test]
    fn rounded_box_instance_has_the_requested_size() {
        let half = Vec3::new(0.04, 0.05, 0.01);
        let geometry = Geometry::RoundedBox {
            centre: Vec3::ZERO,
            half_extents: half,
            rotation: Quat::IDENTITY,
            corner_radius: 0.005,
        };
        let (_, instance) = shape_instance(&geometry, Colour::rgb(0.5, 0.5, 0.5), Shading::Flat);
        let face_centre = place(&instance, Vec3::X, Vec3::new(1.0, 1.0, 1.0) * Vec3::X);
        assert!((face_centre.x - half.x).abs() < 1e-6, "{face_centre}");
        let corner = place(&instance, Vec3::ONE.normalize(), Vec3::ONE);
        assert!(corner.cmple(half).all());
        assert_eq!(instance.albedo[3], 1.0, "flat shading flag");
    }

    #[test]
    fn overlays_are_grouped_depth_tested_first() {
        let mut scene = Scene::new();
        let mut on_top = OverlayLayer::new(false);
        on_top.point(Vec3::ZERO, Colour::rgb(1.0, 1.0, 0.0), 8.0);
        let mut tested = OverlayLayer::new(true);
        tested.point(Vec3::X, Colour::rgb(0.0, 1.0, 0.0), 8.0);
        tested.point(Vec3::Y, Colour::rgb(0.0, 1.0, 0.0), 8.0);
        tested.line(Vec3::X, Vec3::Y, Colour::rgb(0.0, 1.0, 0.0), 2.0);
        scene.overlays = vec![on_top, tested];
        scene
            .shapes
            .push(Shape::sphere(Vec3::ZERO, 1.0, Colour::rgb(0.5, 0.5, 0.5)));
        let style = RenderStyle {
            floor: Some(FloorGrid::at(0.0, [0.0, 0.0])),
            ..RenderStyle::default()
        };
        let frame = frame_instances(&scene, &style);
        assert_eq!(frame.points.len(), 3);
        assert_eq!(frame.points_depth_tested, 2);
        assert_eq!(frame.points[2].position_diameter[..3], [0.0, 0.0, 0.0]);
        // 13 lines each way for the default 3 m grid at 25 cm, then the overlay line.
        assert_eq!(frame.lines_depth_tested, 2 * 13 + 1);
        assert_eq!(frame.lines.len(), 2 * 13 + 1);
        assert_eq!(frame.meshes[MeshKind::Ellipsoid as usize].len(), 1);
    }
}
