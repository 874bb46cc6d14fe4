//! Locations: where a posture places the hand — a site on the body or arm, a site on the other
//! hand, the two hands relative to each other (a constellation), a split between the hands,
//! or a location tagged earlier (co-reference).

use super::hand::{Digits, FingerPart};
use super::keyword::keyword_enum;
use super::unknown::UnknownAttributes;

keyword_enum! {
    /// Sites on the head, trunk and arm, and neutral space (`location_bodyarm location=`).
    pub enum BodySite {
        /// `hamhead`
        Head = "head",
        /// `hamheadtop`
        HeadTop = "headtop",
        /// `hamforehead`
        Forehead = "forehead",
        /// `hameyebrows`
        Eyebrows = "eyebrows",
        /// `hameyes`
        Eyes = "eyes",
        /// `hameyes` + `hamdoublebent`: upper eyelid.
        UpperEyelid = "uppereyelid",
        /// `hameyes` + `hamdoublehooked`: lower eyelid.
        LowerEyelid = "lowereyelid",
        /// `hamnose`
        Nose = "nose",
        /// `hamnostrils`
        Nostrils = "nostrils",
        /// `hamear`
        Ear = "ear",
        /// `hamearlobe`
        Earlobe = "earlobe",
        /// `hamcheek`
        Cheek = "cheek",
        /// `hamlips`
        Lips = "lips",
        /// `hamlips` + `hamdoublebent`
        UpperLip = "upperlip",
        /// `hamlips` + `hamdoublehooked`
        LowerLip = "lowerlip",
        /// `hamtongue`
        Tongue = "tongue",
        /// `hamteeth`
        Teeth = "teeth",
        /// `hamteeth` + `hamdoublebent`
        UpperTeeth = "upperteeth",
        /// `hamteeth` + `hamdoublehooked`
        LowerTeeth = "lowerteeth",
        /// `hamchin`
        Chin = "chin",
        /// `hamunderchin`
        UnderChin = "underchin",
        /// `hamneck`
        Neck = "neck",
        /// `hamshouldertop`
        ShoulderTop = "shouldertop",
        /// `hamshoulders`
        Shoulders = "shoulders",
        /// `hamchest`
        Chest = "chest",
        /// `hamstomach`
        Stomach = "stomach",
        /// `hambelowstomach`
        BelowStomach = "belowstomach",
        /// `hamupperarm`
        UpperArm = "upperarm",
        /// `hamelbow`
        Elbow = "elbow",
        /// `hamelbowinside`
        ElbowInside = "elbowinside",
        /// `hamlowerarm`
        LowerArm = "lowerarm",
        /// `hamneutralspace`: in front of the body, no contact.
        NeutralSpace = "neutralspace",
    }
}

keyword_enum! {
    /// Sites on a hand or arm (`location_hand location=`): the other hand as a place, or the
    /// part of the moving hand that makes contact.
    pub enum HandSite {
        /// `hamupperarm`
        UpperArm = "upperarm",
        /// `hamelbow`
        Elbow = "elbow",
        /// `hamelbowinside`
        ElbowInside = "elbowinside",
        /// `hamlowerarm`
        LowerArm = "lowerarm",
        /// `hamwristback`
        WristBack = "wristback",
        /// `hamwristpulse`
        WristPulse = "wristpulse",
        /// `hamthumbball`
        ThumbBall = "thumbball",
        /// `hampalm`
        Palm = "palm",
        /// `hamhandback`
        HandBack = "handback",
        /// `hamthumbside`
        ThumbSide = "thumbside",
        /// `hampinkyside`
        PinkySide = "pinkyside",
        /// `hamfingertip` (with `digits`)
        Tip = "tip",
        /// `hamfingernail`
        Nail = "nail",
        /// `hamfingerpad`
        Pad = "pad",
        /// `hamfingermidjoint`
        MidJoint = "midjoint",
        /// `hamfingerbase`
        Base = "base",
        /// `hamfingerside`
        Side = "side",
    }
}

impl From<FingerPart> for HandSite {
    fn from(part: FingerPart) -> HandSite {
        match part {
            FingerPart::Tip => HandSite::Tip,
            FingerPart::Nail => HandSite::Nail,
            FingerPart::Pad => HandSite::Pad,
            FingerPart::MidJoint => HandSite::MidJoint,
            FingerPart::Base => HandSite::Base,
            FingerPart::Side => HandSite::Side,
        }
    }
}

keyword_enum! {
    /// Which side of a site (`side=`): beside or at the signer's left/right (HamNoSys
    /// `hamlrbeside` / `hamlrat`), or a face of a limb.
    pub enum Side {
        /// Beside the site, on the left.
        LeftBeside = "left_beside",
        /// At the left part of the site.
        LeftAt = "left_at",
        /// At the right part of the site.
        RightAt = "right_at",
        /// Beside the site, on the right.
        RightBeside = "right_beside",
        /// The front face.
        Front = "front",
        /// The back face.
        Back = "back",
        /// The back of hand/arm (`hamhandback` after a hand or arm site).
        Dorsal = "dorsal",
        /// The palm side (`hampalm` after a hand or arm site).
        Palmar = "palmar",
        /// The thumb side.
        Radial = "radial",
        /// The little-finger side.
        Ulnar = "ulnar",
    }
}

impl Side {
    /// The same side with the signer's left and right exchanged.
    pub fn mirrored_lr(self) -> Side {
        match self {
            Side::LeftBeside => Side::RightBeside,
            Side::LeftAt => Side::RightAt,
            Side::RightAt => Side::LeftAt,
            Side::RightBeside => Side::LeftBeside,
            other => other,
        }
    }
}

keyword_enum! {
    /// How the hand relates to a site (`contact=`).
    pub enum Contact {
        /// `hamtouch`: touching.
        Touch = "touch",
        /// `hamclose`: close to, not touching.
        Close = "close",
        /// `hamarmextended`: at arm's length (body locations only).
        ArmExtended = "armextended",
        /// `haminterlock`: fingers interlocked (hand locations only).
        Interlock = "interlock",
        /// `hamcross`: crossed (hand locations only).
        Cross = "cross",
    }
}

/// A location on the head, trunk or arm, or in neutral space (`location_bodyarm`).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct BodyArmLocation {
    /// The site; `None` only in the tolerant reader's output for a file that omits it.
    pub site: Option<BodySite>,
    /// Second site: between the two (`hambetween`).
    pub second_site: Option<BodySite>,
    /// Side of the site.
    pub side: Option<Side>,
    /// Side of the second site.
    pub second_side: Option<Side>,
    /// The site is approximate (`approx_location`, HamNoSys `hametc`).
    pub approx: bool,
    /// Approximate second site.
    pub second_approx: bool,
    /// Behind the body (`hambehind`).
    pub behind: bool,
    /// Touch, close or arm's length; `None` = the HamNoSys default distance (see defaults).
    pub contact: Option<Contact>,
    /// Tag this location for later co-reference (`def_locname`, HamNoSys digit +
    /// `hamcoreftag`).
    pub define_name: Option<String>,
    /// Which part of the moving hand is at the site (`location_hand` child).
    pub hand_part: Option<Box<HandLocation>>,
    /// Attributes kept as read but not understood.
    pub unknown: UnknownAttributes,
}

/// A site on a hand or arm (`location_hand`): on the other hand when it is a posture's
/// location, on the moving hand when it says which part makes contact.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct HandLocation {
    /// The site.
    pub site: Option<HandSite>,
    /// Second site: between the two.
    pub second_site: Option<HandSite>,
    /// Digits the site is on (for finger parts, or digits alone).
    pub digits: Option<Digits>,
    /// Digits of the second site.
    pub second_digits: Option<Digits>,
    /// Side of the site.
    pub side: Option<Side>,
    /// Side of the second site.
    pub second_side: Option<Side>,
    /// The site is approximate.
    pub approx: bool,
    /// Touch, close, interlock or cross.
    pub contact: Option<Contact>,
    /// Tag this location for later co-reference.
    pub define_name: Option<String>,
    /// Which part of the moving hand is at the site (nested `location_hand`).
    pub hand_part: Option<Box<HandLocation>>,
    /// Attributes kept as read but not understood.
    pub unknown: UnknownAttributes,
}

/// The two hands relative to each other (`handconstellation`): optionally which part of each
/// hand meets the other, and optionally where in front of the body the pair is.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct HandConstellation {
    /// Touch, close, interlock or cross; `None` = the default distance.
    pub contact: Option<Contact>,
    /// The part of the dominant hand at the non-dominant one, and the part of the
    /// non-dominant hand at the dominant one.
    pub pair: Option<Box<(HandLocation, HandLocation)>>,
    /// Where the pair is; `None` = neutral space.
    pub at: Option<BodyArmLocation>,
    /// Attributes kept as read but not understood.
    pub unknown: UnknownAttributes,
}

/// A posture's location.
#[derive(Clone, Debug, PartialEq)]
pub enum Location {
    /// On the body or arm, or in neutral space.
    BodyArm(BodyArmLocation),
    /// On the other hand.
    Hand(HandLocation),
    /// The hands relative to each other.
    Constellation(HandConstellation),
    /// Dominant and non-dominant hand each have their own location (`split_location`). The
    /// non-dominant one is `None` when a file gives only the dominant hand's (the NGT lexicon
    /// does this once): the non-dominant hand then stays where it is.
    Split(Box<(Location, Option<Location>)>),
    /// A location tagged earlier with this name (`use_locname`, HamNoSys digit +
    /// `hamcorefref`).
    UseName(String),
}
