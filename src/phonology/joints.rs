//! Joint codes: how far each joint of a finger (or the thumb) is bent, as gestural SiGML writes
//! them in `mainbend`, `bend1`…`bend5` and `thumbpos`.
//!
//! A code is one amount per joint, base joint first, each on UEA's scale 0 (straight) to 4
//! (fully bent). Real files also write fractional amounts ("0.50.50.5" in the NGT lexicon), so
//! amounts are kept in tenths. The named forms (`bent` = 400, `round` = 222, …) are spellings of
//! particular codes, read and written through the tables below (hamnosys-spec.md §3.4).

use std::fmt;

/// Tenths of a bend unit per unit: amounts are stored as `amount × TENTHS_PER_UNIT`.
const TENTHS_PER_UNIT: u8 = 10;
/// The largest amount on UEA's joint scale (4 = fully bent).
const MAX_UNITS: u8 = 4;

/// Why a joint code could not be read.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
pub enum JointCodeError {
    /// Not a name and not a digit sequence of the right length.
    #[error("'{text}' is neither a known name ({names}) nor {joints} joint amounts 0-4")]
    Unreadable {
        /// The value as written.
        text: String,
        /// The names that would have been accepted.
        names: String,
        /// How many joint amounts were expected.
        joints: usize,
    },
}

/// `N` joint amounts, base joint first, in tenths of UEA's 0–4 scale.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct JointCode<const N: usize> {
    /// Amount per joint in tenths (0 = straight, 40 = fully bent).
    pub tenths: [u8; N],
}

/// Bending of the three finger joints (`mainbend`, `bendN`).
pub type BendCode = JointCode<3>;
/// Position of the thumb's two controlled degrees of freedom (`thumbpos`).
pub type ThumbCode = JointCode<2>;

impl<const N: usize> JointCode<N> {
    /// A code from whole amounts 0–4 per joint (values above 4 are clamped to 4).
    pub const fn from_units(units: [u8; N]) -> JointCode<N> {
        let mut tenths = [0; N];
        let mut index = 0;
        while index < N {
            let unit = if units[index] > MAX_UNITS {
                MAX_UNITS
            } else {
                units[index]
            };
            tenths[index] = unit * TENTHS_PER_UNIT;
            index += 1;
        }
        JointCode { tenths }
    }

    /// Reads a name from `names` or a digit code such as `400` or `0.50.50.5`.
    pub fn parse(
        text: &str,
        names: &[(&str, JointCode<N>)],
    ) -> Result<JointCode<N>, JointCodeError> {
        if let Some((_, code)) = names.iter().find(|(name, _)| *name == text) {
            return Ok(*code);
        }
        Self::parse_digits(text).ok_or_else(|| JointCodeError::Unreadable {
            text: text.to_string(),
            names: names
                .iter()
                .map(|(name, _)| *name)
                .collect::<Vec<_>>()
                .join(", "),
            joints: N,
        })
    }

    /// Reads `N` amounts, each a digit 0–4 optionally followed by `.` and one digit.
    fn parse_digits(text: &str) -> Option<JointCode<N>> {
        let bytes = text.as_bytes();
        let mut tenths = [0u8; N];
        let mut position = 0;
        for slot in tenths.iter_mut() {
            let whole = bytes.get(position)?.checked_sub(b'0')?;
            position += 1;
            let mut amount = whole.checked_mul(TENTHS_PER_UNIT)?;
            if bytes.get(position) == Some(&b'.') {
                let fraction = bytes.get(position + 1)?.checked_sub(b'0')?;
                if fraction > 9 {
                    return None;
                }
                amount += fraction;
                position += 2;
            }
            if amount > MAX_UNITS * TENTHS_PER_UNIT {
                return None;
            }
            *slot = amount;
        }
        (position == bytes.len()).then_some(JointCode { tenths })
    }

    /// The SiGML spelling: the name if `names` has one for this code, else the digits.
    pub fn to_sigml(self, names: &[(&str, JointCode<N>)]) -> String {
        if let Some((name, _)) = names.iter().find(|(_, code)| *code == self) {
            return (*name).to_string();
        }
        self.to_string()
    }

    /// Amount of joint `index` (0 = base) as a fraction of fully bent (0.0–1.0).
    pub fn fraction(self, index: usize) -> f32 {
        f32::from(self.tenths[index]) / f32::from(MAX_UNITS * TENTHS_PER_UNIT)
    }
}

impl<const N: usize> fmt::Display for JointCode<N> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        for amount in self.tenths {
            let whole = amount / TENTHS_PER_UNIT;
            let fraction = amount % TENTHS_PER_UNIT;
            if fraction == 0 {
                write!(f, "{whole}")?;
            } else {
                write!(f, "{whole}.{fraction}")?;
            }
        }
        Ok(())
    }
}

/// `bent`: bent at the base joint only (HamNoSys `hamfingerstraightmod`, §1.2).
pub const BENT: BendCode = BendCode::from_units([4, 0, 0]);
/// `round`: all joints half bent (`hamfingerbendmod`).
pub const ROUND: BendCode = BendCode::from_units([2, 2, 2]);
/// `hooked`: base straight, the other two joints bent (`hamfingerhookmod`).
pub const HOOKED: BendCode = BendCode::from_units([0, 4, 4]);
/// `dblbent`: base and middle joints bent (`hamdoublebent`).
pub const DOUBLE_BENT: BendCode = BendCode::from_units([4, 4, 0]);
/// `dblhooked`: all joints bent (`hamdoublehooked`).
pub const DOUBLE_HOOKED: BendCode = BendCode::from_units([4, 4, 4]);
/// `halfbent`: base joint half bent.
pub const HALF_BENT: BendCode = BendCode::from_units([2, 0, 0]);

/// The named finger bends of gestural SiGML (hamnosys-spec.md §3.4 and §1.2: HamNoSys
/// `hamfingerstraightmod` → `bent`, `hamfingerbendmod` → `round`, `hamfingerhookmod` → `hooked`,
/// `hamdoublebent` → `dblbent`, `hamdoublehooked` → `dblhooked`).
pub const BEND_NAMES: &[(&str, BendCode)] = &[
    ("bent", BENT),
    ("round", ROUND),
    ("hooked", HOOKED),
    ("dblbent", DOUBLE_BENT),
    ("dblhooked", DOUBLE_HOOKED),
    ("halfbent", HALF_BENT),
];

/// `out`: thumb spread out from the hand (`hamthumboutmod`).
pub const THUMB_OUT: ThumbCode = ThumbCode::from_units([4, 0]);
/// `halfout`: thumb half spread.
pub const THUMB_HALF_OUT: ThumbCode = ThumbCode::from_units([2, 0]);
/// `across`: thumb across the palm (`hamthumbacrossmod`).
pub const THUMB_ACROSS: ThumbCode = ThumbCode::from_units([2, 4]);
/// `opposed`: thumb opposed to the fingers (`hamthumbopenmod`).
pub const THUMB_OPPOSED: ThumbCode = ThumbCode::from_units([4, 4]);

/// The named thumb positions of gestural SiGML (hamnosys-spec.md §3.4).
pub const THUMB_NAMES: &[(&str, ThumbCode)] = &[
    ("out", THUMB_OUT),
    ("halfout", THUMB_HALF_OUT),
    ("across", THUMB_ACROSS),
    ("opposed", THUMB_OPPOSED),
];

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bend_names_and_codes_are_the_same_values() {
        assert_eq!(
            BendCode::parse("bent", BEND_NAMES),
            BendCode::parse("400", BEND_NAMES)
        );
        assert_eq!(
            BendCode::parse("444", BEND_NAMES)
                .unwrap()
                .to_sigml(BEND_NAMES),
            "dblhooked"
        );
        assert_eq!(
            BendCode::parse("111", BEND_NAMES)
                .unwrap()
                .to_sigml(BEND_NAMES),
            "111"
        );
    }

    #[test]
    fn fractional_amounts_survive_a_round_trip() {
        let code = BendCode::parse("0.50.50.5", BEND_NAMES).unwrap();
        assert_eq!(code.tenths, [5, 5, 5]);
        assert_eq!(code.to_sigml(BEND_NAMES), "0.50.50.5");
        assert!((code.fraction(0) - 0.125).abs() < 1e-6);
    }

    #[test]
    fn wrong_lengths_and_amounts_are_rejected() {
        assert!(BendCode::parse("40", BEND_NAMES).is_err());
        assert!(BendCode::parse("4000", BEND_NAMES).is_err());
        assert!(BendCode::parse("500", BEND_NAMES).is_err());
        assert!(ThumbCode::parse("sideways", THUMB_NAMES).is_err());
        assert_eq!(
            ThumbCode::parse("24", THUMB_NAMES)
                .unwrap()
                .to_sigml(THUMB_NAMES),
            "across"
        );
    }
}
