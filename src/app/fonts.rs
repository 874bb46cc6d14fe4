//! The HamNoSys font in egui: a dedicated font family, because egui's default monospace font
//! (Hack) has Powerline glyphs at U+E0A0–E0B3, inside the HamNoSys range, which would win over
//! a fallback font (docs: shared reference "rust-stack", §5).

use crate::notation::Symbol;
use egui::{FontData, FontDefinitions, FontFamily, FontId};
use std::sync::Arc;

/// `fonts/HamNoSysUnicode.ttf`, shipped unmodified (see `fonts/README.md`).
pub const HAMNOSYS_FONT: &[u8] = include_bytes!("../../fonts/HamNoSysUnicode.ttf");

/// The name of the font family that draws HamNoSys text.
pub const HAMNOSYS_FAMILY: &str = "HamNoSys";

/// Glyph size in the notation field: large enough that the small modifier marks (thumb,
/// bending, ellipse) are legible at 100 % scaling.
pub const FIELD_GLYPH_SIZE: f32 = 48.0;

/// Glyph size on palette buttons: the smallest at which every handshape stays distinct.
pub const PALETTE_GLYPH_SIZE: f32 = 28.0;

/// The font family for HamNoSys text.
pub fn hamnosys_family() -> FontFamily {
    FontFamily::Name(HAMNOSYS_FAMILY.into())
}

/// The HamNoSys font at `size` points.
pub fn hamnosys_font(size: f32) -> FontId {
    FontId::new(size, hamnosys_family())
}

/// Registers the HamNoSys family: the HamNoSys font first, then the proportional fonts for
/// anything it lacks.
pub fn install(ctx: &egui::Context) {
    let mut fonts = FontDefinitions::default();
    fonts.font_data.insert(
        HAMNOSYS_FAMILY.to_owned(),
        Arc::new(FontData::from_static(HAMNOSYS_FONT)),
    );
    let mut family = vec![HAMNOSYS_FAMILY.to_owned()];
    family.extend(
        fonts
            .families
            .get(&FontFamily::Proportional)
            .into_iter()
            .flatten()
            .cloned(),
    );
    fonts.families.insert(hamnosys_family(), family);
    ctx.set_fonts(fonts);
}

/// A short visible label for the symbols that have no visible glyph (the SiGML layout tokens
/// and the space), so they can be seen and clicked; `None` for symbols drawn as glyphs.
pub fn invisible_symbol_label(symbol: &Symbol) -> Option<&'static str> {
    Some(match symbol.name {
        "hamtab" => "TAB",
        "hamlinefeed" => "LF",
        "hampagebreak" => "FF",
        "hamreturn" => "CR",
        "hamnbs" => "NBSP",
        "hamspace" => "space",
        _ => return None,
    })
}
