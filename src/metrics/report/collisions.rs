//! The body pairs that must not pass through each other (§5 item 9) and their overlap in
//! one frame.

use crate::avatar::Side;
use crate::metrics::body::PosedBody;

/// Two body parts whose capsules are checked against each other.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum BodyPair {
    /// An upper arm and the torso.
    UpperArmTorso(Side),
    /// A forearm and the torso.
    ForearmTorso(Side),
    /// A hand and the torso.
    HandTorso(Side),
    /// A hand and the head (its skull's solids and the neck).
    HandHead(Side),
    /// The two hands.
    HandHand,
}

impl BodyPair {
    /// Every checked pair.
    pub const ALL: [BodyPair; 9] = [
        BodyPair::UpperArmTorso(Side::Left),
        BodyPair::UpperArmTorso(Side::Right),
        BodyPair::ForearmTorso(Side::Left),
        BodyPair::ForearmTorso(Side::Right),
        BodyPair::HandTorso(Side::Left),
        BodyPair::HandTorso(Side::Right),
        BodyPair::HandHead(Side::Left),
        BodyPair::HandHead(Side::Right),
        BodyPair::HandHand,
    ];

    /// How deep the two capsules overlap in `body` (m; 0 when apart or touching, and when
    /// the avatar has no proxy for one of them).
    pub fn depth(self, body: &PosedBody) -> f32 {
        let against = |capsule: &crate::metrics::Capsule, other: Option<_>| {
            other.map_or(0.0, |o| capsule.penetration(&o))
        };
        match self {
            BodyPair::UpperArmTorso(side) => against(&body.arm(side).upper_arm, body.torso),
            BodyPair::ForearmTorso(side) => body
                .torso
                .map_or(0.0, |torso| body.arm(side).forearm.penetration(&torso)),
            BodyPair::HandTorso(side) => against(&body.arm(side).hand, body.torso),
            BodyPair::HandHead(side) => body.head_penetration(&body.arm(side).hand),
            BodyPair::HandHand => body.left.hand.penetration(&body.right.hand),
        }
    }

    /// Whether a notated contact of the hand on `side` makes this overlap expected.
    pub fn involves_hand(self, side: Side) -> bool {
        match self {
            BodyPair::HandTorso(s) | BodyPair::HandHead(s) => s == side,
            BodyPair::HandHand => true,
            BodyPair::UpperArmTorso(_) | BodyPair::ForearmTorso(_) => false,
        }
    }

    /// The pair in words ("right forearm and torso").
    pub fn describe(self) -> String {
        let side = |s: Side| match s {
            Side::Left => "left",
            Side::Right => "right",
        };
        match self {
            BodyPair::UpperArmTorso(s) => format!("{} upper arm and torso", side(s)),
            BodyPair::ForearmTorso(s) => format!("{} forearm and torso", side(s)),
            BodyPair::HandTorso(s) => format!("{} hand and torso", side(s)),
            BodyPair::HandHead(s) => format!("{} hand and head", side(s)),
            BodyPair::HandHand => "the two hands".to_string(),
        }
    }
}
