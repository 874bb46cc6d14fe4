//! Closed vocabularies of gestural SiGML attribute values as Rust enums.
//!
//! Every such vocabulary is spelled exactly once, in a `keyword_enum!` invocation that pairs
//! each variant with its SiGML spelling, so reading and writing cannot drift apart.

/// Declares an enum whose variants are SiGML keywords, with `parse` (exact spelling) and
/// `as_str` (the spelling written back), plus `ALL` for exhaustive tests and help texts.
macro_rules! keyword_enum {
    (
        $(#[$meta:meta])*
        $vis:vis enum $name:ident {
            $( $(#[$vmeta:meta])* $variant:ident = $spelling:literal ),+ $(,)?
        }
    ) => {
        $(#[$meta])*
        #[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
        $vis enum $name {
            $( $(#[$vmeta])* $variant ),+
        }

        impl $name {
            /// Every value, in declaration order.
            pub const ALL: &'static [$name] = &[ $( $name::$variant ),+ ];

            /// The value spelled `text` in SiGML, if it is one.
            pub fn parse(text: &str) -> Option<$name> {
                match text {
                    $( $spelling => Some($name::$variant), )+
                    _ => None,
                }
            }

            /// The SiGML spelling of this value.
            pub fn as_str(self) -> &'static str {
                match self {
                    $( $name::$variant => $spelling ),+
                }
            }
        }

        impl $crate::phonology::keyword::Keyword for $name {
            const ALL: &'static [$name] = $name::ALL;

            fn parse(text: &str) -> Option<$name> {
                $name::parse(text)
            }

            fn as_str(self) -> &'static str {
                $name::as_str(self)
            }
        }

        impl std::fmt::Display for $name {
            fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                f.write_str(self.as_str())
            }
        }
    };
}

pub(crate) use keyword_enum;

/// A closed vocabulary of SiGML attribute values (every `keyword_enum!` type), so readers and
/// writers can treat them alike.
pub trait Keyword: Copy + 'static {
    /// Every value.
    const ALL: &'static [Self];
    /// The value spelled `text`, if any.
    fn parse(text: &str) -> Option<Self>;
    /// The SiGML spelling.
    fn as_str(self) -> &'static str;
}
