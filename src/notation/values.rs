//! The values HamNoSys symbols stand for (a handshape, a direction, a body site, …), each tied
//! to the SiGML name of the symbol that writes it.
//!
//! Every enum here is keyed by the symbol table's canonical names, so the character of a value
//! is looked up in [`super::symbols`] rather than re-typed: the table stays the one source of
//! truth for code points.

use super::symbols;

/// Defines a value enum whose variants are written by one symbol each.
macro_rules! symbol_enum {
    ($(#[$meta:meta])* $name:ident { $($variant:ident = $sigml:literal),+ $(,)? }) => {
        $(#[$meta])*
        #[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
        pub enum $name {
            $(
                #[doc = concat!("Written `", $sigml, "`.")]
                $variant,
            )+
        }

        impl $name {
            /// The canonical SiGML name of the symbol that writes this value.
            pub fn sigml_name(self) -> &'static str {
                match self {
                    $($name::$variant => $sigml,)+
                }
            }

            /// The character that writes this value.
            pub fn code(self) -> char {
                code_of(self.sigml_name())
            }

            /// The value a canonical SiGML name writes, if it is one of this enum's.
            pub fn from_sigml_name(name: &str) -> Option<$name> {
                match name {
                    $($sigml => Some($name::$variant),)+
                    _ => None,
                }
            }
        }
    };
}

/// The character of a canonical symbol name. Names used here come from this module's enums,
/// which the tests check against the table, so a miss is a programming error; it degrades to
/// U+FFFD rather than panicking in a user's editor.
pub(crate) fn code_of(name: &str) -> char {
    symbols::by_name(name).map_or(char::REPLACEMENT_CHARACTER, |m| m.symbol().code)
}

symbol_enum! {
    /// The 12 base handshapes (HamNoSys `HS`).
    HandshapeForm {
        Fist = "hamfist",
        Flat = "hamflathand",
        Finger2 = "hamfinger2",
        Finger23 = "hamfinger23",
        Finger23Spread = "hamfinger23spread",
        Finger2345 = "hamfinger2345",
        Pinch12 = "hampinch12",
        PinchAll = "hampinchall",
        Pinch12Open = "hampinch12open",
        Cee12 = "hamcee12",
        CeeAll = "hamceeall",
        CeeOpen = "hamceeopen",
    }
}

symbol_enum! {
    /// Thumb position modifiers (`THUMBMOD`).
    ThumbPosition {
        Out = "hamthumboutmod",
        Across = "hamthumbacrossmod",
        Open = "hamthumbopenmod",
    }
}

symbol_enum! {
    /// Finger bending modifiers (`BEND`). The names mislead: see `hamnosys-spec.md` §1.2 for
    /// what each means to the avatar (straight = bent at the base joint only, …).
    Bending {
        Straight = "hamfingerstraightmod",
        Bend = "hamfingerbendmod",
        Hook = "hamfingerhookmod",
        DoubleBent = "hamdoublebent",
        DoubleHooked = "hamdoublehooked",
    }
}

symbol_enum! {
    /// Head and trunk sites (`BODYSITE` and `SIDED`).
    BodySite {
        Head = "hamhead",
        HeadTop = "hamheadtop",
        Forehead = "hamforehead",
        Eyebrows = "hameyebrows",
        Eyes = "hameyes",
        Nose = "hamnose",
        Nostrils = "hamnostrils",
        Ear = "hamear",
        Earlobe = "hamearlobe",
        Cheek = "hamcheek",
        Lips = "hamlips",
        Tongue = "hamtongue",
        Teeth = "hamteeth",
        Chin = "hamchin",
        UnderChin = "hamunderchin",
        Neck = "hamneck",
        ShoulderTop = "hamshouldertop",
        Shoulders = "hamshoulders",
        Chest = "hamchest",
        Stomach = "hamstomach",
        BelowStomach = "hambelowstomach",
    }
}

impl BodySite {
    /// Sites that exist on both sides of the head (`SIDED` in the grammar).
    pub fn is_sided(self) -> bool {
        matches!(self, BodySite::Ear | BodySite::Earlobe | BodySite::Cheek)
    }

    /// Sites whose upper or lower part can be selected with `hamdoublebent`/`hamdoublehooked`.
    pub fn has_upper_lower_part(self) -> bool {
        matches!(self, BodySite::Eyes | BodySite::Lips | BodySite::Teeth)
    }
}

symbol_enum! {
    /// Side modifiers of a site (`SIDE`): beside it, or at its left/right side.
    Side {
        Beside = "hamlrbeside",
        At = "hamlrat",
    }
}

symbol_enum! {
    /// Sites on the arm (`ARMSITE`).
    ArmSite {
        UpperArm = "hamupperarm",
        Elbow = "hamelbow",
        ElbowInside = "hamelbowinside",
        LowerArm = "hamlowerarm",
    }
}

symbol_enum! {
    /// Parts of the hand (`HPART`); palm and back of hand also select the palmar/dorsal side.
    HandPart {
        WristBack = "hamwristback",
        WristPulse = "hamwristpulse",
        ThumbBall = "hamthumbball",
        Palm = "hampalm",
        HandBack = "hamhandback",
        ThumbSide = "hamthumbside",
        PinkySide = "hampinkyside",
    }
}

symbol_enum! {
    /// The five digits (`DIGIT`; all but the thumb are `FINGER`).
    Digit {
        Thumb = "hamthumb",
        Index = "hamindexfinger",
        Middle = "hammiddlefinger",
        Ring = "hamringfinger",
        Pinky = "hampinky",
    }
}

impl Digit {
    /// The digit's number as gestural SiGML writes digit lists (thumb = 1 … pinky = 5).
    pub fn number(self) -> u8 {
        match self {
            Digit::Thumb => 1,
            Digit::Index => 2,
            Digit::Middle => 3,
            Digit::Ring => 4,
            Digit::Pinky => 5,
        }
    }
}

symbol_enum! {
    /// Parts of a finger (`FPART`).
    FingerPart {
        Tip = "hamfingertip",
        Nail = "hamfingernail",
        Pad = "hamfingerpad",
        MidJoint = "hamfingermidjoint",
        Base = "hamfingerbase",
        Side = "hamfingerside",
    }
}

symbol_enum! {
    /// The shape a straight movement's path takes along the way.
    ZigzagStyle {
        Wavy = "hamwavy",
        Zigzag = "hamzigzag",
    }
}

symbol_enum! {
    /// The plane an ellipse is flattened in (gestural `ellipse_direction` h, ur, v, ul).
    EllipseDirection {
        Horizontal = "hamellipseh",
        UpRight = "hamellipseur",
        Vertical = "hamellipsev",
        UpLeft = "hamellipseul",
    }
}

symbol_enum! {
    /// A movement growing or shrinking (`SIZECHG`).
    SizeChange {
        Increasing = "hamincreasing",
        Decreasing = "hamdecreasing",
    }
}

symbol_enum! {
    /// Size modifiers (`SIZE`).
    Size {
        Small = "hamsmallmod",
        Large = "hamlargemod",
    }
}

symbol_enum! {
    /// Manner of a movement (`MANNER`).
    Manner {
        Fast = "hamfast",
        Slow = "hamslow",
        Tense = "hamtense",
        Rest = "hamrest",
        Halt = "hamhalt",
    }
}

symbol_enum! {
    /// Wrist movements (`WRISTMOVE`).
    WristMotion {
        Nodding = "hamnodding",
        Swinging = "hamswinging",
        Twisting = "hamtwisting",
        StirClockwise = "hamstircw",
        StirCounterClockwise = "hamstirccw",
    }
}

symbol_enum! {
    /// The obsolete (HamNoSys 2) crossing movements, still in the HamNoSys 4 grammar.
    CrossMotion {
        Plus = "hammovecross",
        X = "hammovex",
    }
}

symbol_enum! {
    /// Contact and distance between hand and site (`CLOSE`, `TOUCH`, `INTERLOCK`, `CROSS`,
    /// `ARMEXTENDED`).
    ContactKind {
        Close = "hamclose",
        Touch = "hamtouch",
        Interlock = "haminterlock",
        Cross = "hamcross",
        ArmExtended = "hamarmextended",
    }
}

symbol_enum! {
    /// Repetition symbols (`REPEAT`).
    Repeat {
        FromStart = "hamrepeatfromstart",
        FromStartSeveral = "hamrepeatfromstartseveral",
        Continue = "hamrepeatcontinue",
        ContinueSeveral = "hamrepeatcontinueseveral",
        Reverse = "hamrepeatreverse",
    }
}

symbol_enum! {
    /// The two symmetry operators.
    SymmetryKind {
        Parallel = "hamsymmpar",
        LeftRight = "hamsymmlr",
    }
}

/// Up or down component of a direction.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Vertical {
    /// `u`.
    Up,
    /// `d`.
    Down,
}

/// Out (away from the signer) or in (towards the signer) component of a direction.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Sagittal {
    /// `o`.
    Out,
    /// `i`.
    In,
}

/// Left or right component of a direction (seen from the signer).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Lateral {
    /// `l`.
    Left,
    /// `r`.
    Right,
}

/// A direction as HamNoSys letters write it: up to one component on each axis. Extended-finger
/// directions, movements and circle axes use the 26 non-zero ones; palm orientations, clock
/// positions and arcs use those in one plane.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub struct Direction {
    /// `u` or `d`, if any.
    pub vertical: Option<Vertical>,
    /// `o` or `i`, if any.
    pub sagittal: Option<Sagittal>,
    /// `l` or `r`, if any.
    pub lateral: Option<Lateral>,
}

impl Direction {
    /// Reads direction letters (`"u"`, `"ol"`, `"dil"`), in any order, each axis at most once.
    pub fn from_letters(letters: &str) -> Option<Direction> {
        let mut d = Direction::default();
        for c in letters.chars() {
            let fresh = match c {
                'u' | 'd' => d.vertical.replace(vertical_of(c)).is_none(),
                'o' | 'i' => d.sagittal.replace(sagittal_of(c)).is_none(),
                'l' | 'r' => d.lateral.replace(lateral_of(c)).is_none(),
                _ => false,
            };
            if !fresh {
                return None;
            }
        }
        (!d.is_zero()).then_some(d)
    }

    /// The letters in HamNoSys order: vertical, then out/in, then left/right (`"uol"`), as
    /// the symbol names and gestural SiGML attribute values write them.
    pub fn letters(self) -> String {
        let mut s = String::with_capacity(3);
        if let Some(v) = self.vertical {
            s.push(if v == Vertical::Up { 'u' } else { 'd' });
        }
        if let Some(v) = self.sagittal {
            s.push(if v == Sagittal::Out { 'o' } else { 'i' });
        }
        if let Some(v) = self.lateral {
            s.push(if v == Lateral::Left { 'l' } else { 'r' });
        }
        s
    }

    /// True when no axis is set (not a direction).
    pub fn is_zero(self) -> bool {
        self.vertical.is_none() && self.sagittal.is_none() && self.lateral.is_none()
    }

    /// The cube corner two diagonal directions name together (`ol` + `uo` → `uol`), when
    /// they share exactly one axis component and each adds one the other lacks.
    pub fn corner(self, other: Direction) -> Option<Direction> {
        let combined = Direction {
            vertical: merge(self.vertical, other.vertical).ok()?,
            sagittal: merge(self.sagittal, other.sagittal).ok()?,
            lateral: merge(self.lateral, other.lateral).ok()?,
        };
        let is_corner = combined.vertical.is_some()
            && combined.sagittal.is_some()
            && combined.lateral.is_some();
        (is_corner && self.axis_count() == 2 && other.axis_count() == 2).then_some(combined)
    }

    fn axis_count(self) -> usize {
        usize::from(self.vertical.is_some())
            + usize::from(self.sagittal.is_some())
            + usize::from(self.lateral.is_some())
    }
}

/// One axis of two directions combined; `None` when they contradict each other.
fn merge<T: PartialEq>(a: Option<T>, b: Option<T>) -> Result<Option<T>, ()> {
    match (a, b) {
        (Some(x), Some(y)) if x != y => Err(()),
        (x, y) => Ok(x.or(y)),
    }
}

fn vertical_of(c: char) -> Vertical {
    if c == 'u' {
        Vertical::Up
    } else {
        Vertical::Down
    }
}

fn sagittal_of(c: char) -> Sagittal {
    if c == 'o' {
        Sagittal::Out
    } else {
        Sagittal::In
    }
}

fn lateral_of(c: char) -> Lateral {
    if c == 'l' {
        Lateral::Left
    } else {
        Lateral::Right
    }
}

/// The families of symbols whose names are a prefix followed by direction letters.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum DirectionFamily {
    /// `hamextfinger…`: extended-finger direction.
    ExtendedFinger,
    /// `hampalm…`: palm orientation.
    Palm,
    /// `hammove…`: straight movement.
    Move,
    /// `hamcircle…`: circular movement (the letters give the axis).
    Circle,
    /// `hamclock…`: clock position on a circle.
    Clock,
    /// `hamarc…`: curvature of a straight movement.
    Arc,
}

impl DirectionFamily {
    /// The name prefix the family's symbols share.
    pub fn prefix(self) -> &'static str {
        match self {
            DirectionFamily::ExtendedFinger => "hamextfinger",
            DirectionFamily::Palm => "hampalm",
            DirectionFamily::Move => "hammove",
            DirectionFamily::Circle => "hamcircle",
            DirectionFamily::Clock => "hamclock",
            DirectionFamily::Arc => "hamarc",
        }
    }

    /// The character writing `direction` in this family (U+FFFD when the family has no such
    /// symbol, e.g. a three-letter palm orientation).
    pub fn code(self, direction: Direction) -> char {
        code_of(&format!("{}{}", self.prefix(), direction.letters()))
    }

    /// Splits a symbol name of this family into its direction, if it is one.
    pub fn direction_of(self, name: &str) -> Option<Direction> {
        name.strip_prefix(self.prefix())
            .and_then(Direction::from_letters)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_value_names_a_symbol_of_the_table() {
        let names = [
            HandshapeForm::CeeOpen.sigml_name(),
            Bending::Hook.sigml_name(),
            BodySite::BelowStomach.sigml_name(),
            HandPart::PinkySide.sigml_name(),
            FingerPart::Side.sigml_name(),
            CrossMotion::X.sigml_name(),
            Repeat::Reverse.sigml_name(),
        ];
        for name in names {
            assert_ne!(code_of(name), char::REPLACEMENT_CHARACTER, "{name}");
        }
    }

    #[test]
    fn direction_letters_round_trip_and_reject_contradictions() {
        let d = Direction::from_letters("dil").unwrap();
        assert_eq!(d.letters(), "dil");
        assert_eq!(Direction::from_letters("lo").unwrap().letters(), "ol");
        assert!(Direction::from_letters("ud").is_none());
        assert!(Direction::from_letters("").is_none());
        assert!(Direction::from_letters("x").is_none());
    }

    #[test]
    fn corners_combine_two_diagonals() {
        let dir = |s| Direction::from_letters(s).unwrap();
        assert_eq!(dir("ol").corner(dir("uo")).unwrap().letters(), "uol");
        assert_eq!(dir("ui").corner(dir("ir")).unwrap().letters(), "uir");
        assert!(dir("u").corner(dir("u")).is_none());
        assert!(dir("ol").corner(dir("or")).is_none());
        assert!(dir("ol").corner(dir("ol")).is_none());
    }

    #[test]
    fn family_codes_match_the_table() {
        assert_eq!(
            DirectionFamily::ExtendedFinger.code(Direction::from_letters("uo").unwrap()),
            '\u{E031}'
        );
        assert_eq!(
            DirectionFamily::Palm.code(Direction::from_letters("d").unwrap()),
            '\u{E03C}'
        );
        assert_eq!(DirectionFamily::Move.direction_of("hammovecross"), None);
        assert_eq!(DirectionFamily::Palm.direction_of("hampalm"), None);
    }
}
