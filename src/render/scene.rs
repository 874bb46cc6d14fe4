//! The renderer's input: a plain list of shapes and overlays.
//!
//! A [`Scene`] knows nothing about skeletons or signs: whoever has a body (the avatar, a
//! test, a benchmark) describes it as capsules, ellipsoids and rounded boxes, and marks
//! points and paths as overlays. That keeps the renderer independent of the avatar types.

use crate::render::colour::Colour;
use glam::{Quat, Vec3};
use std::fmt;

/// How a shape's surface normal is chosen for lighting.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum Shading {
    /// Normals interpolated across the surface: round shapes look round.
    #[default]
    Smooth,
    /// One normal per triangle: facets show, which helps read a surface's orientation.
    Flat,
}

/// The solid geometry of one shape, in world coordinates (metres, +Y up).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Geometry {
    /// A body segment: spherical caps of radius `radius_a` around `a` and `radius_b`
    /// around `b`, joined by a cylinder (equal radii) or a cone (a tapering forearm).
    Capsule {
        /// Centre of one end.
        a: Vec3,
        /// Centre of the other end.
        b: Vec3,
        /// Radius at `a`.
        radius_a: f32,
        /// Radius at `b`.
        radius_b: f32,
    },
    /// An ellipsoid (a sphere when the semi-axes are equal), e.g. the head.
    Ellipsoid {
        /// Centre.
        centre: Vec3,
        /// Semi-axis lengths along the ellipsoid's own x, y, z.
        semi_axes: Vec3,
        /// Rotation from the ellipsoid's own axes to the world.
        rotation: Quat,
    },
    /// A box with rounded edges and corners, e.g. the palm or the torso.
    RoundedBox {
        /// Centre.
        centre: Vec3,
        /// Half of the box's size along its own x, y, z.
        half_extents: Vec3,
        /// Rotation from the box's own axes to the world.
        rotation: Quat,
        /// Radius of the rounded edges; at most the smallest half extent.
        corner_radius: f32,
    },
}

/// One solid, lit, depth-tested shape.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Shape {
    /// Where and how big it is.
    pub geometry: Geometry,
    /// Its surface colour.
    pub colour: Colour,
    /// Smooth or faceted normals.
    pub shading: Shading,
}

impl Shape {
    /// A smooth capsule of constant radius between the end centres `a` and `b`.
    pub fn capsule(a: Vec3, b: Vec3, radius: f32, colour: Colour) -> Self {
        Self::tapered_capsule(a, b, radius, radius, colour)
    }

    /// A smooth capsule whose radius goes from `radius_a` at `a` to `radius_b` at `b`.
    pub fn tapered_capsule(a: Vec3, b: Vec3, radius_a: f32, radius_b: f32, colour: Colour) -> Self {
        Shape {
            geometry: Geometry::Capsule {
                a,
                b,
                radius_a,
                radius_b,
            },
            colour,
            shading: Shading::Smooth,
        }
    }

    /// A smooth ellipsoid with the given semi-axes, rotated by `rotation`.
    pub fn ellipsoid(centre: Vec3, semi_axes: Vec3, rotation: Quat, colour: Colour) -> Self {
        Shape {
            geometry: Geometry::Ellipsoid {
                centre,
                semi_axes,
                rotation,
            },
            colour,
            shading: Shading::Smooth,
        }
    }

    /// A smooth sphere.
    pub fn sphere(centre: Vec3, radius: f32, colour: Colour) -> Self {
        Self::ellipsoid(centre, Vec3::splat(radius), Quat::IDENTITY, colour)
    }

    /// A smooth rounded box.
    pub fn rounded_box(
        centre: Vec3,
        half_extents: Vec3,
        rotation: Quat,
        corner_radius: f32,
        colour: Colour,
    ) -> Self {
        Shape {
            geometry: Geometry::RoundedBox {
                centre,
                half_extents,
                rotation,
                corner_radius,
            },
            colour,
            shading: Shading::Smooth,
        }
    }

    /// The same shape with another shading.
    pub fn with_shading(self, shading: Shading) -> Self {
        Shape { shading, ..self }
    }

    /// The axis-aligned box (min, max) that contains the shape.
    pub fn bounds(&self) -> (Vec3, Vec3) {
        match self.geometry {
            Geometry::Capsule {
                a,
                b,
                radius_a,
                radius_b,
            } => (
                (a - radius_a).min(b - radius_b),
                (a + radius_a).max(b + radius_b),
            ),
            Geometry::Ellipsoid {
                centre,
                semi_axes,
                rotation,
            } => {
                // Exact: along world axis i the extent is |row i of (R · diag(semi_axes))|.
                let m = glam::Mat3::from_quat(rotation) * glam::Mat3::from_diagonal(semi_axes);
                let half = Vec3::new(m.row(0).length(), m.row(1).length(), m.row(2).length());
                (centre - half, centre + half)
            }
            Geometry::RoundedBox {
                centre,
                half_extents,
                rotation,
                ..
            } => {
                let m = glam::Mat3::from_quat(rotation);
                let abs = glam::Mat3::from_cols(m.x_axis.abs(), m.y_axis.abs(), m.z_axis.abs());
                let half = abs * half_extents;
                (centre - half, centre + half)
            }
        }
    }

    fn problem(&self) -> Option<String> {
        if !self.colour.is_valid() {
            return Some(format!(
                "colour {:?} has a channel outside 0..=1",
                self.colour
            ));
        }
        match self.geometry {
            Geometry::Capsule {
                a,
                b,
                radius_a,
                radius_b,
            } => {
                if !a.is_finite() || !b.is_finite() {
                    Some(format!("capsule end {a} or {b} is not a finite point"))
                } else {
                    [radius_a, radius_b]
                        .into_iter()
                        .find(|r| !(r.is_finite() && *r > 0.0))
                        .map(|radius| format!("capsule radius {radius} must be a positive length"))
                }
            }
            Geometry::Ellipsoid {
                centre,
                semi_axes,
                rotation,
            } => {
                if !centre.is_finite() {
                    Some(format!("ellipsoid centre {centre} is not a finite point"))
                } else if !(semi_axes.is_finite() && semi_axes.min_element() > 0.0) {
                    Some(format!(
                        "ellipsoid semi-axes {semi_axes} must be positive lengths"
                    ))
                } else {
                    rotation_problem(rotation)
                }
            }
            Geometry::RoundedBox {
                centre,
                half_extents,
                rotation,
                corner_radius,
            } => {
                if !centre.is_finite() {
                    Some(format!("box centre {centre} is not a finite point"))
                } else if !(half_extents.is_finite() && half_extents.min_element() > 0.0) {
                    Some(format!(
                        "box half extents {half_extents} must be positive lengths"
                    ))
                } else if !(corner_radius.is_finite()
                    && corner_radius > 0.0
                    && corner_radius <= half_extents.min_element())
                {
                    Some(format!(
                        "box corner radius {corner_radius} must be positive and at most the \
                         smallest half extent {}",
                        half_extents.min_element()
                    ))
                } else {
                    rotation_problem(rotation)
                }
            }
        }
    }
}

/// How far a rotation quaternion's length may be from 1 before it is refused: it must be a
/// rotation, not a scale; 1e-3 allows quaternions written with 4 significant digits.
const UNIT_QUATERNION_TOLERANCE: f32 = 1e-3;

fn rotation_problem(rotation: Quat) -> Option<String> {
    if rotation.is_finite() && (rotation.length() - 1.0).abs() <= UNIT_QUATERNION_TOLERANCE {
        None
    } else {
        Some(format!("rotation {rotation} is not a unit quaternion"))
    }
}

/// A marker drawn as a round dot of constant size on screen (a site, a target).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct OverlayPoint {
    /// Where it is, in world coordinates.
    pub position: Vec3,
    /// Its colour.
    pub colour: Colour,
    /// 1 is opaque, 0 invisible.
    pub opacity: f32,
    /// Diameter on screen, in pixels of the target image.
    pub diameter_px: f32,
}

/// A straight segment drawn with constant width on screen (a hand path, a grid line).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct OverlayLine {
    /// One end, in world coordinates.
    pub from: Vec3,
    /// The other end, in world coordinates.
    pub to: Vec3,
    /// Its colour.
    pub colour: Colour,
    /// 1 is opaque, 0 invisible.
    pub opacity: f32,
    /// Width on screen, in pixels of the target image.
    pub width_px: f32,
}

/// A group of overlay points and lines drawn after the shapes.
#[derive(Clone, Debug, PartialEq, Default)]
pub struct OverlayLayer {
    /// When true the body hides the overlay where it is in front of it (sites on the far
    /// side of the head disappear); when false the overlay is always on top.
    pub depth_test: bool,
    /// Dots.
    pub points: Vec<OverlayPoint>,
    /// Segments.
    pub lines: Vec<OverlayLine>,
}

impl OverlayLayer {
    /// An empty layer, depth-tested or always on top.
    pub fn new(depth_test: bool) -> Self {
        OverlayLayer {
            depth_test,
            ..Default::default()
        }
    }

    /// Adds an opaque dot.
    pub fn point(&mut self, position: Vec3, colour: Colour, diameter_px: f32) {
        self.points.push(OverlayPoint {
            position,
            colour,
            opacity: 1.0,
            diameter_px,
        });
    }

    /// Adds an opaque segment.
    pub fn line(&mut self, from: Vec3, to: Vec3, colour: Colour, width_px: f32) {
        self.lines.push(OverlayLine {
            from,
            to,
            colour,
            opacity: 1.0,
            width_px,
        });
    }

    /// Adds opaque segments joining consecutive points of a path (a polyline).
    pub fn polyline(&mut self, path: &[Vec3], colour: Colour, width_px: f32) {
        for pair in path.windows(2) {
            self.line(pair[0], pair[1], colour, width_px);
        }
    }
}

/// Everything to draw in one frame.
#[derive(Clone, Debug, PartialEq, Default)]
pub struct Scene {
    /// Solid shapes, lit and depth-tested.
    pub shapes: Vec<Shape>,
    /// Overlay layers, drawn in order after the shapes.
    pub overlays: Vec<OverlayLayer>,
}

impl Scene {
    /// An empty scene.
    pub fn new() -> Self {
        Self::default()
    }

    /// The axis-aligned box (min, max) holding every shape, or `None` if there are none;
    /// the camera presets frame it.
    pub fn shape_bounds(&self) -> Option<(Vec3, Vec3)> {
        self.shapes
            .iter()
            .map(Shape::bounds)
            .reduce(|(min_a, max_a), (min_b, max_b)| (min_a.min(min_b), max_a.max(max_b)))
    }

    /// Checks every shape and overlay, naming the first one the renderer cannot draw.
    pub fn validate(&self) -> Result<(), SceneError> {
        for (index, shape) in self.shapes.iter().enumerate() {
            if let Some(problem) = shape.problem() {
                return Err(SceneError {
                    element: SceneElement::Shape(index),
                    problem,
                });
            }
        }
        for (layer, overlay) in self.overlays.iter().enumerate() {
            for (index, point) in overlay.points.iter().enumerate() {
                let problem = if !point.position.is_finite() {
                    Some(format!("position {} is not a finite point", point.position))
                } else {
                    mark_problem(point.colour, point.opacity, point.diameter_px, "diameter")
                };
                if let Some(problem) = problem {
                    return Err(SceneError {
                        element: SceneElement::OverlayPoint { layer, index },
                        problem,
                    });
                }
            }
            for (index, line) in overlay.lines.iter().enumerate() {
                let problem = if !line.from.is_finite() || !line.to.is_finite() {
                    Some(format!(
                        "end {} or {} is not a finite point",
                        line.from, line.to
                    ))
                } else {
                    mark_problem(line.colour, line.opacity, line.width_px, "width")
                };
                if let Some(problem) = problem {
                    return Err(SceneError {
                        element: SceneElement::OverlayLine { layer, index },
                        problem,
                    });
                }
            }
        }
        Ok(())
    }
}

fn mark_problem(colour: Colour, opacity: f32, size_px: f32, size_name: &str) -> Option<String> {
    if !colour.is_valid() {
        Some(format!("colour {colour:?} has a channel outside 0..=1"))
    } else if !(opacity.is_finite() && (0.0..=1.0).contains(&opacity)) {
        Some(format!("opacity {opacity} must be within 0..=1"))
    } else if !(size_px.is_finite() && size_px > 0.0) {
        Some(format!("{size_name} {size_px} px must be positive"))
    } else {
        None
    }
}

/// Which element of a scene a [`SceneError`] is about.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum SceneElement {
    /// `Scene::shapes[i]`.
    Shape(usize),
    /// `Scene::overlays[layer].points[index]`.
    OverlayPoint {
        /// Layer index.
        layer: usize,
        /// Point index within the layer.
        index: usize,
    },
    /// `Scene::overlays[layer].lines[index]`.
    OverlayLine {
        /// Layer index.
        layer: usize,
        /// Line index within the layer.
        index: usize,
    },
}

impl fmt::Display for SceneElement {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            SceneElement::Shape(i) => write!(f, "shape {i}"),
            SceneElement::OverlayPoint { layer, index } => {
                write!(f, "overlay layer {layer}, point {index}")
            }
            SceneElement::OverlayLine { layer, index } => {
                write!(f, "overlay layer {layer}, line {index}")
            }
        }
    }
}

/// A shape or overlay the renderer cannot draw, and which one it is.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[error("{element}: {problem}")]
pub struct SceneError {
    /// The offending element.
    pub element: SceneElement,
    /// What is wrong with it.
    pub problem: String,
}

#[cfg(test)]
mod tests {
    use super::*;

    const GREY: Colour = Colour::rgb(0.5, 0.5, 0.5);

    #[test]
    fn bounds_cover_every_shape() {
        let mut scene = Scene::new();
        assert_eq!(scene.shape_bounds(), None);
        scene
            .shapes
            .push(Shape::capsule(Vec3::ZERO, Vec3::Y, 0.1, GREY));
        scene
            .shapes
            .push(Shape::sphere(Vec3::new(1.0, 0.0, 0.0), 0.5, GREY));
        let (min, max) = scene.shape_bounds().unwrap();
        assert!(min.abs_diff_eq(Vec3::new(-0.1, -0.5, -0.5), 1e-6), "{min}");
        assert!(max.abs_diff_eq(Vec3::new(1.5, 1.1, 0.5), 1e-6), "{max}");
    }

    #[test]
    fn rotated_ellipsoid_bounds_follow_its_long_axis() {
        let quarter_turn = Quat::from_rotation_z(std::f32::consts::FRAC_PI_2);
        let shape = Shape::ellipsoid(Vec3::ZERO, Vec3::new(2.0, 0.5, 0.5), quarter_turn, GREY);
        let (min, max) = shape.bounds();
        assert!(max.abs_diff_eq(Vec3::new(0.5, 2.0, 0.5), 1e-5), "{max}");
        assert!(min.abs_diff_eq(-max, 1e-6));
    }

    #[test]
    fn invalid_elements_are_named() {
        let mut scene = Scene::new();
        scene.shapes.push(Shape::sphere(Vec3::ZERO, 0.1, GREY));
        scene
            .shapes
            .push(Shape::capsule(Vec3::ZERO, Vec3::X, -0.1, GREY));
        let error = scene.validate().unwrap_err();
        assert_eq!(error.element, SceneElement::Shape(1));
        assert!(error.to_string().contains("radius -0.1"), "{error}");

        scene.shapes.pop();
        let mut layer = OverlayLayer::new(false);
        layer.point(Vec3::ZERO, GREY, 6.0);
        layer.line(Vec3::ZERO, Vec3::new(f32::NAN, 0.0, 0.0), GREY, 2.0);
        scene.overlays.push(layer);
        let error = scene.validate().unwrap_err();
        assert_eq!(
            error.element,
            SceneElement::OverlayLine { layer: 0, index: 0 }
        );
    }

    #[test]
    fn box_corner_radius_must_fit_the_box() {
        let shape = Shape::rounded_box(
            Vec3::ZERO,
            Vec3::new(0.1, 0.2, 0.01),
            Quat::IDENTITY,
            0.02,
            GREY,
        );
        let scene = Scene {
            shapes: vec![shape],
            overlays: vec![],
        };
        let error = scene.validate().unwrap_err();
        assert!(error.problem.contains("corner radius"), "{error}");
    }

    #[test]
    fn a_scaled_quaternion_is_not_a_rotation() {
        let scene = Scene {
            shapes: vec![Shape::ellipsoid(
                Vec3::ZERO,
                Vec3::ONE,
                Quat::from_xyzw(0.0, 0.0, 0.0, 2.0),
                GREY,
            )],
            overlays: vec![],
        };
        assert!(scene.validate().is_err());
    }
}
