//! How a frame looks apart from its content: background, lights, floor grid.
//!
//! The lights are fixed to the camera, like a photographer's studio lights that move with
//! the camera: whichever way the transcriber orbits, the side of the body they look at is
//! lit the same way, so handshapes read equally well from every preset.

use crate::render::colour::Colour;
use glam::Vec3;

/// The lights, in view space (+X right, +Y up, +Z towards the viewer), all in linear light.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Lighting {
    /// Direction towards the key light, view space.
    pub key_direction: Vec3,
    /// Key light colour and strength (linear RGB, 1 = full albedo at normal incidence).
    pub key_radiance: Vec3,
    /// Direction towards the fill light, view space.
    pub fill_direction: Vec3,
    /// Fill light colour and strength (linear RGB).
    pub fill_radiance: Vec3,
    /// Wrap of the fill light (0 is plain Lambert): with w > 0 its light reaches
    /// (w / (1 + w)) past the terminator, which hides the crease a plain Lambert terminator
    /// draws across a smooth surface.
    pub fill_wrap: f32,
    /// Ambient light on surfaces facing straight up (linear RGB).
    pub sky_ambient: Vec3,
    /// Ambient light on surfaces facing straight down (linear RGB).
    pub ground_ambient: Vec3,
    /// Strength of the key light's highlight (Blinn-Phong), 0 for none.
    pub specular_strength: f32,
    /// Blinn-Phong exponent: larger is a smaller, sharper highlight.
    pub shininess: f32,
}

impl Default for Lighting {
    /// Three-point studio lighting: a warm key from the upper left in front, a cool, weaker
    /// fill from the right, and a sky/ground hemisphere so shadowed sides never go black.
    /// The strengths sum to about 1.2 at the brightest point, so light skin does not clip.
    fn default() -> Self {
        Lighting {
            key_direction: Vec3::new(-0.6, 0.65, 0.45).normalize(),
            key_radiance: Vec3::new(0.92, 0.89, 0.83),
            fill_direction: Vec3::new(0.75, -0.1, 0.45).normalize(),
            fill_radiance: Vec3::new(0.14, 0.16, 0.19),
            fill_wrap: 0.6,
            sky_ambient: Vec3::new(0.15, 0.16, 0.18),
            ground_ambient: Vec3::new(0.05, 0.045, 0.04),
            specular_strength: 0.12,
            shininess: 24.0,
        }
    }
}

/// A grid of lines on a horizontal floor, so the viewer can tell up from down and judge
/// depth in side and top views.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FloorGrid {
    /// Height of the floor (y), metres.
    pub height: f32,
    /// Centre of the grid in the floor plane (x, z).
    pub centre: [f32; 2],
    /// Half the side of the square grid, metres.
    pub half_size: f32,
    /// Distance between lines, metres.
    pub spacing: f32,
    /// Line colour.
    pub colour: Colour,
    /// Line opacity.
    pub opacity: f32,
}

/// Default floor grid spacing: 25 cm squares, a scale a viewer reads against a body.
pub const FLOOR_GRID_SPACING: f32 = 0.25;
/// Default floor grid half size: 1.5 m each way covers a person's reach with room to spare.
pub const FLOOR_GRID_HALF_SIZE: f32 = 1.5;

impl FloorGrid {
    /// A faint default grid at `height`, centred under (x, z).
    pub fn at(height: f32, centre: [f32; 2]) -> Self {
        FloorGrid {
            height,
            centre,
            half_size: FLOOR_GRID_HALF_SIZE,
            spacing: FLOOR_GRID_SPACING,
            colour: Colour::from_srgb8(0xa4, 0xab, 0xb5),
            opacity: 0.6,
        }
    }
}

/// Everything about a frame's look that is not the scene itself.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RenderStyle {
    /// Colour where nothing is drawn.
    pub background: Colour,
    /// The lights.
    pub lighting: Lighting,
    /// The floor grid, if any.
    pub floor: Option<FloorGrid>,
}

/// Default background: a mid slate (#5f6773). Lighter than the avatar's dark clothing and
/// darker than its skin, so both the body's outline and the hands stand out against it, as
/// in signing videos shot against a plain mid-tone backdrop.
pub const DEFAULT_BACKGROUND: Colour = Colour::from_srgb8(0x5f, 0x67, 0x73);

impl Default for RenderStyle {
    fn default() -> Self {
        RenderStyle {
            background: DEFAULT_BACKGROUND,
            lighting: Lighting::default(),
            floor: None,
        }
    }
}
