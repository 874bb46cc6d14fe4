//! Attributes a gestural SiGML reader did not understand, kept so that writing the sign back
//! loses nothing (real lexicons carry player-specific extensions such as `amount=` on
//! non-manual items, and values outside the DTD such as `extfidir="uuo"`).

/// Attribute name/value pairs in the order they were read; written back after the known
/// attributes of the same element. Empty for anything produced by the lowering.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct UnknownAttributes(pub Vec<(String, String)>);

impl UnknownAttributes {
    /// Keeps one more attribute.
    pub fn push(&mut self, name: impl Into<String>, value: impl Into<String>) {
        self.0.push((name.into(), value.into()));
    }

    /// True when nothing was kept.
    pub fn is_empty(&self) -> bool {
        self.0.is_empty()
    }

    /// The kept attributes in reading order.
    pub fn iter(&self) -> impl Iterator<Item = (&str, &str)> {
        self.0
            .iter()
            .map(|(name, value)| (name.as_str(), value.as_str()))
    }
}
