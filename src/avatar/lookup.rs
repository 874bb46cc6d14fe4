//! From a HamNoSys / gestural SiGML location to the avatar's site names:
//! `location="chin" side="right_beside"` → `chin_right_beside`,
//! `digits="2" location="tip"` on the right hand → `r_digit2_tip`.
//!
//! SiGML's left/right are written for a right-handed signer; the names returned here are in
//! the avatar's own frame, so a left-dominant performance mirrors the side first
//! ([`Lateral::mirrored`]) and passes the other limb.

use super::error::LookupError;
use super::locations::{ArmLocation, BodyLocation, DigitPart, HandLocation, Lateral, Surface};
use super::model::Avatar;
use super::sites::Site;
use super::skeleton::Side;

/// A gestural SiGML `side` value.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum SideWord {
    Lateral(Lateral),
    Front,
    Back,
    Surface(Surface),
}

fn side_word(word: &str) -> Result<SideWord, LookupError> {
    match word {
        "front" => Ok(SideWord::Front),
        "back" => Ok(SideWord::Back),
        "centre" => Err(LookupError::UnknownSide(word.to_string())),
        _ => Lateral::from_word(word)
            .map(SideWord::Lateral)
            .or_else(|| Surface::from_word(word).map(SideWord::Surface))
            .ok_or_else(|| LookupError::UnknownSide(word.to_string())),
    }
}

/// For a limb site given a left/right side: the side facing the body's midline is the radial
/// side of the forearm, hand and digits (in the usual signing posture, forearm forward and
/// palm down, the thumb side faces the midline) and the ulnar (medial) side of the upper
/// arm and elbow.
fn limb_surface_towards(limb: Side, towards: Side, upper_arm: bool) -> Surface {
    let towards_midline = towards != limb;
    match (towards_midline, upper_arm) {
        (true, false) | (false, true) => Surface::Radial,
        (false, false) | (true, true) => Surface::Ulnar,
    }
}

/// The site names for one SiGML location on this avatar. `limb` is the arm or hand that
/// carries an arm, hand or digit location (ignored for head and trunk). Several digits
/// (`digits="23"`) give one site per digit.
pub fn site_names(
    location: Option<&str>,
    side: Option<&str>,
    digits: Option<&str>,
    limb: Side,
) -> Result<Vec<String>, LookupError> {
    let side = side.map(side_word).transpose()?;
    let no_side = |location: &str, side: &Option<SideWord>| LookupError::NoSuchSide {
        location: location.to_string(),
        side: match side {
            Some(SideWord::Lateral(l)) => l.word(),
            Some(SideWord::Front) => "front",
            Some(SideWord::Back) => "back",
            Some(SideWord::Surface(s)) => s.word(),
            None => "",
        }
        .to_string(),
    };
    if let Some(digits) = digits.filter(|d| !d.is_empty()) {
        let part = match location {
            None => DigitPart::MidJoint,
            Some(word) => DigitPart::from_word(word)
                .ok_or_else(|| LookupError::UnknownLocation(word.to_string()))?,
        };
        return digits
            .chars()
            .map(|c| {
                let digit = c
                    .to_digit(10)
                    .filter(|d| (1..=5).contains(d))
                    .ok_or_else(|| LookupError::BadDigit(c.to_string()))?
                    as u8;
                digit_site(part, digit, side, limb).ok_or_else(|| no_side(part.word(), &side))
            })
            .collect();
    }
    let word = location.ok_or(LookupError::NoLocation)?;
    if let Some(body) = BodyLocation::from_word(word) {
        return body_site(body, side)
            .map(|n| vec![n])
            .ok_or_else(|| no_side(word, &side));
    }
    if let Some(arm) = ArmLocation::from_word(word) {
        return arm_site(arm, side, limb)
            .map(|n| vec![n])
            .ok_or_else(|| no_side(word, &side));
    }
    if let Some(hand) = HandLocation::from_word(word) {
        return hand_site(hand, side, limb)
            .map(|n| vec![n])
            .ok_or_else(|| no_side(word, &side));
    }
    if let Some(part) = DigitPart::from_word(word) {
        // A finger part without `digits` is on the index finger, HamNoSys's default digit.
        return digit_site(part, 2, side, limb)
            .map(|n| vec![n])
            .ok_or_else(|| no_side(word, &side));
    }
    Err(LookupError::UnknownLocation(word.to_string()))
}

fn body_site(location: BodyLocation, side: Option<SideWord>) -> Option<String> {
    match side {
        None | Some(SideWord::Front) if location.is_sided() => {
            // A sided location without a side is the one on the dominant (SiGML right) side.
            Some(location.site_name(Lateral::RightAt))
        }
        None | Some(SideWord::Front) => Some(location.site_name(Lateral::Centre)),
        Some(SideWord::Lateral(Lateral::Centre)) => None,
        Some(SideWord::Lateral(lateral)) => Some(location.site_name(lateral)),
        Some(SideWord::Back) if location.has_back() => Some(location.back_site_name()),
        Some(SideWord::Back) | Some(SideWord::Surface(_)) => None,
    }
}

fn arm_site(location: ArmLocation, side: Option<SideWord>, limb: Side) -> Option<String> {
    let upper = matches!(location, ArmLocation::UpperArm | ArmLocation::Elbow);
    let surface = match side {
        None | Some(SideWord::Front) => location.default_surface(),
        Some(SideWord::Surface(s)) => s,
        Some(SideWord::Lateral(l)) => limb_surface_towards(limb, l.side()?, upper),
        Some(SideWord::Back) => return None,
    };
    if location == ArmLocation::ElbowInside && surface != Surface::Palmar {
        return None;
    }
    Some(location.site_name(limb, surface))
}

fn hand_site(location: HandLocation, side: Option<SideWord>, limb: Side) -> Option<String> {
    use HandLocation as H;
    let surface = match side {
        None | Some(SideWord::Front) => return Some(location.site_name(limb)),
        Some(SideWord::Surface(s)) => s,
        Some(SideWord::Lateral(l)) if matches!(location, H::Palm | H::HandBack) => {
            limb_surface_towards(limb, l.side()?, false)
        }
        _ => return None,
    };
    let resolved = match (location, surface) {
        (H::WristBack | H::WristPulse, Surface::Palmar) => H::WristPulse,
        (H::WristBack | H::WristPulse, Surface::Dorsal) => H::WristBack,
        (H::Palm | H::HandBack, Surface::Palmar) => H::Palm,
        (H::Palm | H::HandBack, Surface::Dorsal) => H::HandBack,
        (H::Palm | H::HandBack | H::ThumbSide, Surface::Radial) => H::ThumbSide,
        (H::Palm | H::HandBack | H::PinkySide, Surface::Ulnar) => H::PinkySide,
        (H::ThumbBall, Surface::Palmar) => H::ThumbBall,
        _ => return None,
    };
    Some(resolved.site_name(limb))
}

fn digit_site(part: DigitPart, digit: u8, side: Option<SideWord>, limb: Side) -> Option<String> {
    let surface = match side {
        None | Some(SideWord::Front) => None,
        Some(SideWord::Surface(s)) => Some(s),
        Some(SideWord::Lateral(l)) => Some(limb_surface_towards(limb, l.side()?, false)),
        Some(SideWord::Back) => return None,
    };
    let (part, surface) = match (part, surface) {
        (DigitPart::Tip, None) => (DigitPart::Tip, None),
        (DigitPart::Tip | DigitPart::Nail, Some(Surface::Dorsal)) | (DigitPart::Nail, None) => {
            (DigitPart::Nail, None)
        }
        (DigitPart::Tip | DigitPart::Pad | DigitPart::Nail, Some(Surface::Palmar))
        | (DigitPart::Pad, None) => (DigitPart::Pad, None),
        (DigitPart::Pad, Some(Surface::Dorsal)) => (DigitPart::Nail, None),
        (DigitPart::Tip | DigitPart::Nail | DigitPart::Pad, Some(_)) => return None,
        // The knuckle (dorsal) is what "the middle joint" / "the base" means unqualified.
        (DigitPart::MidJoint | DigitPart::Base, None) => (part, Some(Surface::Dorsal)),
        (DigitPart::MidJoint | DigitPart::Base, Some(s)) => (part, Some(s)),
        (DigitPart::Side, None) => (DigitPart::Side, Some(Surface::Radial)),
        (DigitPart::Side, Some(s @ (Surface::Radial | Surface::Ulnar))) => {
            (DigitPart::Side, Some(s))
        }
        (DigitPart::Side, Some(_)) => return None,
    };
    Some(part.site_name(limb, digit, surface))
}

impl Avatar {
    /// The sites for one SiGML location (see [`site_names`]), each checked to exist on this
    /// avatar.
    pub fn resolve_sites(
        &self,
        location: Option<&str>,
        side: Option<&str>,
        digits: Option<&str>,
        limb: Side,
    ) -> Result<Vec<&Site>, LookupError> {
        site_names(location, side, digits, limb)?
            .into_iter()
            .map(|name| self.site(&name).ok_or(LookupError::MissingSite(name)))
            .collect()
    }
}
