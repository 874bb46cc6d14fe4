//! Each hand's configuration as it is performed: the posture's cumulative `handconfig` steps
//! combined for that hand, mirrored where the notation says so.
//!
//! HamNoSys is written for a right-handed signer: "left" and "right" are the non-dominant and
//! dominant sides. So a left-dominant performance mirrors every direction left↔right (except
//! those marked absolute, `abs_extfidir` / `abs_palmor`). Under a symmetry operator the
//! non-dominant hand takes the dominant hand's shared configuration mirrored left↔right
//! (HamNoSys: the non-dominant hand's configuration is the mirror image of the dominant's for
//! both `hamsymmpar` and `hamsymmlr`; the operators differ in how the movements relate), and
//! additionally up↔down (`ud_symm`) and in↔out (`oi_symm`). Configuration steps written for
//! the non-dominant hand alone (`split_handconfig`) are taken as written.

use crate::phonology::direction::{Lateral, Sagittal, Vertical};
use crate::phonology::hand::HandConfigStep;
use crate::phonology::{Direction, HandConfig, Posture, SignFlags};

/// Which axes to mirror a configuration's directions in.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Mirror {
    /// Left ↔ right.
    pub lr: bool,
    /// Up ↔ down.
    pub ud: bool,
    /// In ↔ out.
    pub oi: bool,
}

impl Mirror {
    fn any(self) -> bool {
        self.lr || self.ud || self.oi
    }

    fn direction(self, d: Direction) -> Direction {
        Direction {
            lateral: d.lateral.map(|l| match (self.lr, l) {
                (true, Lateral::Left) => Lateral::Right,
                (true, Lateral::Right) => Lateral::Left,
                (false, l) => l,
            }),
            vertical: d.vertical.map(|v| match (self.ud, v) {
                (true, Vertical::Up) => Vertical::Down,
                (true, Vertical::Down) => Vertical::Up,
                (false, v) => v,
            }),
            sagittal: d.sagittal.map(|s| match (self.oi, s) {
                (true, Sagittal::Out) => Sagittal::In,
                (true, Sagittal::In) => Sagittal::Out,
                (false, s) => s,
            }),
        }
    }
}

/// `config` with its orientation mirrored: `notation` is the mirroring a left-dominant
/// signer applies (skipped for absolute directions), `symmetry` the non-dominant hand's.
pub fn mirrored(config: &HandConfig, notation: bool, symmetry: Mirror) -> HandConfig {
    let fingers = Mirror {
        lr: symmetry.lr ^ (notation && !config.abs_ext_finger_dir),
        ..symmetry
    };
    let palm = Mirror {
        lr: symmetry.lr ^ (notation && !config.abs_palm_dir),
        ..symmetry
    };
    let mut out = config.clone();
    if fingers.any() {
        out.ext_finger_dir = config.ext_finger_dir.map(|d| fingers.direction(d));
        out.second_ext_finger_dir = config.second_ext_finger_dir.map(|d| fingers.direction(d));
    }
    if palm.any() {
        out.palm_dir = config.palm_dir.map(|d| palm.direction(d));
        out.second_palm_dir = config.second_palm_dir.map(|d| palm.direction(d));
    }
    out
}

/// The symmetry the non-dominant hand's shared configuration takes.
pub fn symmetry(flags: &SignFlags) -> Mirror {
    Mirror {
        lr: flags.both_hands,
        ud: flags.both_hands && flags.ud_symm,
        oi: flags.both_hands && flags.oi_symm,
    }
}

/// The dominant-role hand's configuration (shared and dominant split steps in order).
pub fn dominant_config(posture: &Posture, left_dominant: bool) -> HandConfig {
    combine(posture, true, left_dominant, Mirror::default())
}

/// The non-dominant hand's configuration: shared steps mirrored by `symmetry`, its own split
/// steps as written.
pub fn nondominant_config(posture: &Posture, left_dominant: bool, symmetry: Mirror) -> HandConfig {
    combine(posture, false, left_dominant, symmetry)
}

fn combine(posture: &Posture, dominant: bool, left_dominant: bool, symmetry: Mirror) -> HandConfig {
    let mut config = HandConfig::default();
    for step in &posture.hands {
        match step {
            HandConfigStep::Shared(shared) => {
                config.overlay(&mirrored(shared, left_dominant, symmetry));
            }
            HandConfigStep::Split {
                dominant: mine,
                nondominant: theirs,
            } => {
                let own = if dominant { mine } else { theirs };
                config.overlay(&mirrored(own, left_dominant, Mirror::default()));
            }
        }
    }
    config
}

/// Whether the posture says anything for the non-dominant hand alone.
pub fn has_split(posture: &Posture) -> bool {
    posture
        .hands
        .iter()
        .any(|step| matches!(step, HandConfigStep::Split { .. }))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn config(fingers: &str, palm: &str) -> HandConfig {
        HandConfig {
            ext_finger_dir: Some(Direction::parse(fingers).unwrap()),
            palm_dir: Some(Direction::parse(palm).unwrap()),
            ..HandConfig::default()
        }
    }

    #[test]
    fn symmetry_mirrors_the_named_axes_only() {
        let c = config("uol", "dr");
        let lr = mirrored(
            &c,
            false,
            Mirror {
                lr: true,
                ..Mirror::default()
            },
        );
        assert_eq!(lr.ext_finger_dir, Some(Direction::parse("uor").unwrap()));
        assert_eq!(lr.palm_dir, Some(Direction::parse("dl").unwrap()));
        let all = mirrored(
            &c,
            false,
            Mirror {
                lr: true,
                ud: true,
                oi: true,
            },
        );
        assert_eq!(all.ext_finger_dir, Some(Direction::parse("dir").unwrap()));
    }

    #[test]
    fn a_left_dominant_signer_mirrors_all_but_absolute_directions() {
        let mut c = config("ol", "l");
        c.abs_palm_dir = true;
        let m = mirrored(&c, true, Mirror::default());
        assert_eq!(m.ext_finger_dir, Some(Direction::parse("or").unwrap()));
        assert_eq!(m.palm_dir, Some(Direction::parse("l").unwrap()));
        // Under symmetry as well, the two mirrorings cancel for the non-dominant hand.
        let n = mirrored(
            &c,
            true,
            Mirror {
                lr: true,
                ..Mirror::default()
            },
        );
        assert_eq!(n.ext_finger_dir, Some(Direction::parse("ol").unwrap()));
    }
}
