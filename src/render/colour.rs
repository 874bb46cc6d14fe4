//! Colours as a person picks them (sRGB-encoded) and their linear form for lighting.
//!
//! Scene colours are sRGB because that is what colour pickers, CSS and palettes give; the
//! renderer converts them to linear light before shading and the fragment shader encodes
//! the result back to sRGB (see `docs/rendering.md`).

/// An opaque colour, sRGB-encoded, each channel in 0..=1.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Colour {
    /// Red, sRGB-encoded.
    pub r: f32,
    /// Green, sRGB-encoded.
    pub g: f32,
    /// Blue, sRGB-encoded.
    pub b: f32,
}

impl Colour {
    /// A colour from sRGB channels in 0..=1.
    pub const fn rgb(r: f32, g: f32, b: f32) -> Self {
        Colour { r, g, b }
    }

    /// A colour from 8-bit sRGB channels, as in `#rrggbb`.
    pub const fn from_srgb8(r: u8, g: u8, b: u8) -> Self {
        Colour {
            r: r as f32 / 255.0,
            g: g as f32 / 255.0,
            b: b as f32 / 255.0,
        }
    }

    /// The colour as 8-bit sRGB channels (rounded, clamped), the form a PNG pixel has.
    pub fn to_srgb8(self) -> [u8; 3] {
        let byte = |c: f32| (c.clamp(0.0, 1.0) * 255.0).round() as u8;
        [byte(self.r), byte(self.g), byte(self.b)]
    }

    /// The sRGB channels as `f64`, the form of a wgpu clear colour.
    pub fn to_srgb_f64(self) -> [f64; 3] {
        [f64::from(self.r), f64::from(self.g), f64::from(self.b)]
    }

    /// The colour in linear light, the space the lighting is computed in.
    pub fn to_linear(self) -> [f32; 3] {
        [
            srgb_to_linear(self.r),
            srgb_to_linear(self.g),
            srgb_to_linear(self.b),
        ]
    }

    /// Whether every channel is a finite number in 0..=1.
    pub fn is_valid(self) -> bool {
        [self.r, self.g, self.b]
            .iter()
            .all(|c| c.is_finite() && (0.0..=1.0).contains(c))
    }
}

/// The sRGB decoding curve (IEC 61966-2-1), one channel.
pub fn srgb_to_linear(c: f32) -> f32 {
    if c <= 0.04045 {
        c / 12.92
    } else {
        ((c + 0.055) / 1.055).powf(2.4)
    }
}

/// The sRGB encoding curve (IEC 61966-2-1), one channel; the shader does the same.
pub fn linear_to_srgb(c: f32) -> f32 {
    if c <= 0.003_130_8 {
        c * 12.92
    } else {
        1.055 * c.powf(1.0 / 2.4) - 0.055
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn srgb_round_trips_through_linear() {
        for byte in 0..=255u8 {
            let c = byte as f32 / 255.0;
            let back = linear_to_srgb(srgb_to_linear(c));
            assert!((back - c).abs() < 1e-5, "{byte}: {back} vs {c}");
        }
    }

    #[test]
    fn mid_grey_is_darker_in_linear_light() {
        // sRGB 0.5 is about 21.4 % linear light: the reason shading must not use sRGB values.
        assert!((srgb_to_linear(0.5) - 0.214).abs() < 1e-3);
    }

    #[test]
    fn out_of_range_channels_are_invalid() {
        assert!(Colour::rgb(0.2, 0.3, 0.4).is_valid());
        assert!(!Colour::rgb(1.2, 0.3, 0.4).is_valid());
        assert!(!Colour::rgb(f32::NAN, 0.3, 0.4).is_valid());
    }
}
