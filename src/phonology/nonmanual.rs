//! Non-manual tiers (`sign_nonmanual`): shoulders, body, head, eye gaze, face, mouth, extra.
//! Each tier is a sequence of items, optionally separated by neutral pauses, where an item is
//! one movement or several performed together.

use super::keyword::keyword_enum;
use super::motion::Timing;
use super::unknown::UnknownAttributes;

keyword_enum! {
    /// The tiers, in the order `sign_nonmanual` lists them.
    pub enum TierKind {
        /// Shoulder movements.
        Shoulder = "shoulder_tier",
        /// Body movements.
        Body = "body_tier",
        /// Head movements.
        Head = "head_tier",
        /// Eye gaze.
        EyeGaze = "eyegaze_tier",
        /// Eyebrows, eyelids, nose.
        FacialExpression = "facialexpr_tier",
        /// Mouth pictures and gestures.
        Mouthing = "mouthing_tier",
        /// Anything else.
        Extra = "extra_tier",
    }
}

impl TierKind {
    /// The element that groups simultaneous items on this tier. `head_par`, `body_par`,
    /// `facial_expr_par` and `mouthing_par` are what the NGT lexicon uses; the other three
    /// follow the same pattern.
    pub fn par_element(self) -> &'static str {
        match self {
            TierKind::Shoulder => "shoulder_par",
            TierKind::Body => "body_par",
            TierKind::Head => "head_par",
            TierKind::EyeGaze => "eyegaze_par",
            TierKind::FacialExpression => "facial_expr_par",
            TierKind::Mouthing => "mouthing_par",
            TierKind::Extra => "extra_par",
        }
    }
}

keyword_enum! {
    /// Kinds of non-manual item (element names).
    pub enum ItemKind {
        /// `movement=`: UL UR UB HL HR HB SL SR SB …
        ShoulderMovement = "shoulder_movement",
        /// `movement=`: RL RR TL TR TF TB SI HE ST RD …
        BodyMovement = "body_movement",
        /// `movement=`: NO SH SR SL TR TL NF NB PF PB LI …
        HeadMovement = "head_movement",
        /// `direction=`: AD FR HD HI HC UP DN LE RI NO RO LU LD RU RD.
        EyeGaze = "eye_gaze",
        /// `movement=`: RB RR RL FU …
        EyeBrows = "eye_brows",
        /// `movement=`: WB WR WL SB SR SL CB CR CL TB TR TL BB.
        EyeLids = "eye_lids",
        /// `movement=`: WR TW WI.
        Nose = "nose",
        /// `movement=`: D01…T17.
        MouthGesture = "mouth_gesture",
        /// `picture=`: SAMPA-like mouthing text.
        MouthPicture = "mouth_picture",
        /// `mouthmetatype=`: holdprevious | stretchprevious.
        MouthMeta = "mouth_meta",
        /// `movement=`: anything else.
        ExtraMovement = "extra_movement",
    }
}

impl ItemKind {
    /// The attribute that carries this item's value.
    pub fn value_attribute(self) -> &'static str {
        match self {
            ItemKind::EyeGaze => "direction",
            ItemKind::MouthPicture => "picture",
            ItemKind::MouthMeta => "mouthmetatype",
            _ => "movement",
        }
    }

    /// The tier this kind of item belongs on.
    pub fn tier(self) -> TierKind {
        match self {
            ItemKind::ShoulderMovement => TierKind::Shoulder,
            ItemKind::BodyMovement => TierKind::Body,
            ItemKind::HeadMovement => TierKind::Head,
            ItemKind::EyeGaze => TierKind::EyeGaze,
            ItemKind::EyeBrows | ItemKind::EyeLids | ItemKind::Nose => TierKind::FacialExpression,
            ItemKind::MouthGesture | ItemKind::MouthPicture | ItemKind::MouthMeta => {
                TierKind::Mouthing
            }
            ItemKind::ExtraMovement => TierKind::Extra,
        }
    }
}

/// One non-manual movement.
#[derive(Clone, Debug, PartialEq)]
pub struct NonmanualItem {
    /// What kind of item.
    pub kind: ItemKind,
    /// Its code or mouthing text (the kind's value attribute); `None` if the file omits it.
    pub value: Option<String>,
    /// Timing; the NGT lexicon puts `speed=` on mouth and face items.
    pub timing: Timing,
    /// Attributes kept as read but not understood.
    pub unknown: UnknownAttributes,
}

/// One step of a tier.
#[derive(Clone, Debug, PartialEq)]
pub enum TierStep {
    /// A neutral pause (`<neutral/>`).
    Neutral,
    /// One item.
    Item(NonmanualItem),
    /// Items at the same time (`*_par`).
    Parallel(Vec<NonmanualItem>),
}

keyword_enum! {
    /// When a tier starts relative to the manual part (`presynchronization`).
    pub enum PreSync {
        /// Starts a little after the hands.
        SlightDelay = "slight_delay",
        /// Starts a little before the hands.
        StartSlightlyAhead = "start_slightly_ahead",
    }
}

keyword_enum! {
    /// When a tier ends relative to the manual part (`postsynchronization`).
    pub enum PostSync {
        /// Ends after the hands.
        LastsLonger = "lasts_longer",
        /// Ends before the hands.
        EndsBefore = "ends_before",
    }
}

/// One tier.
#[derive(Clone, Debug, PartialEq)]
pub struct Tier {
    /// Which tier.
    pub kind: TierKind,
    /// Start synchronisation; `None` = with the hands.
    pub pre_sync: Option<PreSync>,
    /// End synchronisation; `None` = with the hands.
    pub post_sync: Option<PostSync>,
    /// Stretch the mouth picture to the manual duration (`fitpicturetomanual`, mouthing only).
    pub fit_picture_to_manual: bool,
    /// The steps in order.
    pub steps: Vec<TierStep>,
    /// Attributes kept as read but not understood.
    pub unknown: UnknownAttributes,
}

/// `sign_nonmanual`: the tiers present.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Nonmanual {
    /// Tiers in the order read and written (the DTD lists them in [`TierKind`] order; real
    /// files do not always follow it, and the order carries no meaning).
    pub tiers: Vec<Tier>,
}
