//! The vocabulary of places HamNoSys can name on a body, and the site-naming scheme built
//! from it: `<location>[_<side>]` for head and trunk (`chin_right_beside`),
//! `<l|r>_<location>_<surface>` for arms (`r_lowerarm_dorsal`), `<l|r>_<hand part>` for
//! hands (`l_palm`) and `<l|r>_digit<n>_<part>[_<surface>]` for digits (`r_digit2_tip`).
//! Location and side words are the gestural SiGML attribute values, so a SiGML location maps
//! to a site name by string concatenation.

use super::skeleton::Side;

macro_rules! vocabulary {
    ($(#[$meta:meta])* $name:ident { $($(#[$vmeta:meta])* $variant:ident = $word:literal),+ $(,)? }) => {
        $(#[$meta])*
        #[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
        pub enum $name { $($(#[$vmeta])* $variant),+ }

        impl $name {
            /// Every value, in HamNoSys order.
            pub const ALL: &'static [$name] = &[$($name::$variant),+];

            /// The gestural SiGML word for this value.
            pub fn word(self) -> &'static str {
                match self { $($name::$variant => $word),+ }
            }

            /// The value whose gestural SiGML word is `word`.
            pub fn from_word(word: &str) -> Option<$name> {
                match word { $($word => Some($name::$variant),)+ _ => None }
            }
        }
    };
}

vocabulary! {
    /// Head and trunk locations (HamNoSys `hamhead` … `hambelowstomach`, plus the gestural
    /// upper/lower parts of eyelids, lips and teeth).
    BodyLocation {
        /// The head in general.
        Head = "head",
        /// Top of the head.
        HeadTop = "headtop",
        /// Forehead.
        Forehead = "forehead",
        /// Eyebrows.
        Eyebrows = "eyebrows",
        /// Eyes.
        Eyes = "eyes",
        /// Upper eyelid.
        UpperEyelid = "uppereyelid",
        /// Lower eyelid.
        LowerEyelid = "lowereyelid",
        /// Nose.
        Nose = "nose",
        /// Nostrils (below the nose).
        Nostrils = "nostrils",
        /// Ear (sided).
        Ear = "ear",
        /// Earlobe (sided).
        Earlobe = "earlobe",
        /// Cheek (sided).
        Cheek = "cheek",
        /// Lips / mouth.
        Lips = "lips",
        /// Upper lip.
        UpperLip = "upperlip",
        /// Lower lip.
        LowerLip = "lowerlip",
        /// Tongue.
        Tongue = "tongue",
        /// Teeth.
        Teeth = "teeth",
        /// Upper teeth.
        UpperTeeth = "upperteeth",
        /// Lower teeth.
        LowerTeeth = "lowerteeth",
        /// Chin.
        Chin = "chin",
        /// Under the chin.
        UnderChin = "underchin",
        /// Neck.
        Neck = "neck",
        /// Top of the shoulder.
        ShoulderTop = "shouldertop",
        /// Shoulder line.
        Shoulders = "shoulders",
        /// Chest.
        Chest = "chest",
        /// Stomach.
        Stomach = "stomach",
        /// Below the stomach.
        BelowStomach = "belowstomach",
    }
}

impl BodyLocation {
    /// Locations that exist once per side (HamNoSys `SIDED`): they have no centre site, and
    /// without a side they mean the one on the dominant side.
    pub fn is_sided(self) -> bool {
        matches!(
            self,
            BodyLocation::Ear | BodyLocation::Earlobe | BodyLocation::Cheek
        )
    }

    /// Locations with a site on the back of the body (`side="back"`).
    pub fn has_back(self) -> bool {
        matches!(
            self,
            BodyLocation::Head
                | BodyLocation::Neck
                | BodyLocation::Shoulders
                | BodyLocation::Chest
                | BodyLocation::Stomach
                | BodyLocation::BelowStomach
        )
    }

    /// Site name for this location at a left–right position (`Centre` → the bare word).
    pub fn site_name(self, lateral: Lateral) -> String {
        match lateral {
            Lateral::Centre => self.word().to_string(),
            other => format!("{}_{}", self.word(), other.word()),
        }
    }

    /// Site name of the back of this location (`chest_back`).
    pub fn back_site_name(self) -> String {
        format!("{}_back", self.word())
    }
}

vocabulary! {
    /// The five left–right positions of HamNoSys (`hamlrbeside`, `hamlrat`, none), in the
    /// avatar's own frame (SiGML "right" = the dominant side of a right-handed signer).
    Lateral {
        /// Beside the location, on the avatar's left.
        LeftBeside = "left_beside",
        /// At the left part of the location.
        LeftAt = "left_at",
        /// The location itself.
        Centre = "centre",
        /// At the right part of the location.
        RightAt = "right_at",
        /// Beside the location, on the avatar's right.
        RightBeside = "right_beside",
    }
}

impl Lateral {
    /// The side of the body this position is on (None for the centre).
    pub fn side(self) -> Option<Side> {
        match self {
            Lateral::LeftBeside | Lateral::LeftAt => Some(Side::Left),
            Lateral::Centre => None,
            Lateral::RightAt | Lateral::RightBeside => Some(Side::Right),
        }
    }

    /// True for the two `beside` positions.
    pub fn is_beside(self) -> bool {
        matches!(self, Lateral::LeftBeside | Lateral::RightBeside)
    }

    /// The mirror image (left ↔ right), for performing a right-handed notation with the
    /// left hand dominant.
    pub fn mirrored(self) -> Lateral {
        match self {
            Lateral::LeftBeside => Lateral::RightBeside,
            Lateral::LeftAt => Lateral::RightAt,
            Lateral::Centre => Lateral::Centre,
            Lateral::RightAt => Lateral::LeftAt,
            Lateral::RightBeside => Lateral::LeftBeside,
        }
    }

    /// The `at` or `beside` position on a given side.
    pub fn on(side: Side, beside: bool) -> Lateral {
        match (side, beside) {
            (Side::Left, false) => Lateral::LeftAt,
            (Side::Left, true) => Lateral::LeftBeside,
            (Side::Right, false) => Lateral::RightAt,
            (Side::Right, true) => Lateral::RightBeside,
        }
    }
}

vocabulary! {
    /// The four sides of a limb or digit (HamNoSys `hampalm`/`hamhandback`/`hamthumbside`/
    /// `hampinkyside` after an arm or digit location). Anatomical, so they follow the limb.
    Surface {
        /// Palm side (anterior for the upper arm and elbow).
        Palmar = "palmar",
        /// Back-of-hand side (posterior for the upper arm and elbow).
        Dorsal = "dorsal",
        /// Thumb side (lateral for the upper arm).
        Radial = "radial",
        /// Little-finger side (medial for the upper arm).
        Ulnar = "ulnar",
    }
}

vocabulary! {
    /// Arm locations (HamNoSys `hamupperarm` … `hamlowerarm`).
    ArmLocation {
        /// Upper arm.
        UpperArm = "upperarm",
        /// Elbow.
        Elbow = "elbow",
        /// Inside of the elbow (the crease).
        ElbowInside = "elbowinside",
        /// Lower arm (forearm).
        LowerArm = "lowerarm",
    }
}

impl ArmLocation {
    /// Site name of this location on one arm and surface; `elbowinside` has one site only
    /// and ignores the surface.
    pub fn site_name(self, side: Side, surface: Surface) -> String {
        match self {
            ArmLocation::ElbowInside => format!("{}elbowinside", side.prefix()),
            other => format!("{}{}_{}", side.prefix(), other.word(), surface.word()),
        }
    }

    /// The surface meant when HamNoSys gives none: the outer side a signer reaches for
    /// (back of the upper arm's outside, the point of the elbow, the top of the forearm).
    pub fn default_surface(self) -> Surface {
        match self {
            ArmLocation::UpperArm => Surface::Radial,
            ArmLocation::Elbow | ArmLocation::LowerArm => Surface::Dorsal,
            ArmLocation::ElbowInside => Surface::Palmar,
        }
    }
}

vocabulary! {
    /// Parts of the hand (HamNoSys `hamwristback` … `hampinkyside`).
    HandLocation {
        /// Back of the wrist.
        WristBack = "wristback",
        /// Wrist, pulse side.
        WristPulse = "wristpulse",
        /// Ball of the thumb.
        ThumbBall = "thumbball",
        /// Palm.
        Palm = "palm",
        /// Back of the hand.
        HandBack = "handback",
        /// Thumb (radial) edge of the hand.
        ThumbSide = "thumbside",
        /// Little-finger (ulnar) edge of the hand.
        PinkySide = "pinkyside",
    }
}

impl HandLocation {
    /// Site name on one hand (`r_palm`).
    pub fn site_name(self, side: Side) -> String {
        format!("{}{}", side.prefix(), self.word())
    }
}

vocabulary! {
    /// Parts of a digit (HamNoSys `hamfingertip` … `hamfingerside`).
    DigitPart {
        /// Fingertip.
        Tip = "tip",
        /// Fingernail.
        Nail = "nail",
        /// Finger pad (palmar side of the distal phalanx).
        Pad = "pad",
        /// Middle joint (PIP; the thumb's IP).
        MidJoint = "midjoint",
        /// Base (MCP knuckle).
        Base = "base",
        /// Side of the finger.
        Side = "side",
    }
}

impl DigitPart {
    /// The surfaces this part has sites for; empty for the parts that have one site only
    /// (tip, nail, pad).
    pub fn surfaces(self) -> &'static [Surface] {
        match self {
            DigitPart::Tip | DigitPart::Nail | DigitPart::Pad => &[],
            DigitPart::MidJoint | DigitPart::Base => &[
                Surface::Palmar,
                Surface::Dorsal,
                Surface::Radial,
                Surface::Ulnar,
            ],
            DigitPart::Side => &[Surface::Radial, Surface::Ulnar],
        }
    }

    /// Site name on one hand's digit (1 = thumb … 5 = little finger); `surface` is ignored
    /// for parts without surfaces.
    pub fn site_name(self, side: Side, digit: u8, surface: Option<Surface>) -> String {
        let base = format!("{}digit{digit}_{}", side.prefix(), self.word());
        match surface {
            Some(s) if !self.surfaces().is_empty() => format!("{base}_{}", s.word()),
            _ => base,
        }
    }
}
