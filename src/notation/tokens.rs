//! Token classes: what role each symbol plays in the grammar (`HS`, `THUMBMOD`, `EXT`, …),
//! derived once from the symbol table's names.

use std::sync::LazyLock;

use super::symbols::{self, Symbol};
use super::values::*;

/// The grammar class of a symbol, with the value it carries. Classes follow the terminals of
/// the EBNF in `hamnosys-spec.md` §2; symbols outside the sign grammar are [`Class::Outside`].
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Class {
    /// `HS`: a base handshape.
    Handshape(HandshapeForm),
    /// `THUMBMOD`.
    ThumbMod(ThumbPosition),
    /// `BEND` (also oi-symmetry after a symmetry operator, upper/lower part after a site).
    Bend(Bending),
    /// `EXT`: one of the 18 extended-finger direction symbols.
    ExtFinger(Direction),
    /// `PALM`: one of the 8 palm orientation symbols.
    Palm(Direction),
    /// `hamorirelative`.
    OriRelative,
    /// `BODYSITE` or `SIDED`: a head or trunk site.
    BodySite(BodySite),
    /// `SIDE`.
    Side(Side),
    /// `hamneutralspace`.
    NeutralSpace,
    /// `ARMSITE`.
    ArmSite(ArmSite),
    /// `HPART` (palm and handback also select a side).
    HandPart(HandPart),
    /// `DIGIT` (thumb) or `FINGER` (the others).
    Digit(Digit),
    /// `FPART`.
    FingerPart(FingerPart),
    /// `hamcoreftag`.
    CorefTag,
    /// `hamcorefref`.
    CorefRef,
    /// `MOVE`: a straight movement.
    Move(Direction),
    /// `CIRCLE`: a circular movement about the given axis.
    Circle(Direction),
    /// `CLOCK`: a clock position.
    Clock(Direction),
    /// `hamclockfull`.
    ClockFull,
    /// `ARC`.
    Arc(Direction),
    /// `hamwavy` / `hamzigzag`.
    Zigzag(ZigzagStyle),
    /// `ELLIPSE`.
    Ellipse(EllipseDirection),
    /// `SIZECHG`.
    SizeChange(SizeChange),
    /// `SIZE` (`hamlargemod` is also ud-symmetry and the opposed-finger mark).
    Size(Size),
    /// `MANNER`.
    Manner(Manner),
    /// `WRISTMOVE`.
    WristMove(WristMotion),
    /// `hamfingerplay`.
    FingerPlay,
    /// `hamreplace`.
    Replace,
    /// `MOVECROSS` / `MOVEX` (obsolete crossing movements).
    CrossMove(CrossMotion),
    /// `hamnomotion`.
    NoMotion,
    /// Contact and distance symbols.
    Contact(ContactKind),
    /// `hambehind`.
    Behind,
    /// `hambrushing`.
    Brushing,
    /// `REPEAT`.
    Repeat(Repeat),
    /// `hamalternatingmotion`.
    Alternating,
    /// `hamseqbegin` `[`.
    SeqBegin,
    /// `hamseqend` `]`.
    SeqEnd,
    /// `hamparbegin` `(`.
    ParBegin,
    /// `hamparend` `)`.
    ParEnd,
    /// `hamfusionbegin`.
    FusionBegin,
    /// `hamfusionend`.
    FusionEnd,
    /// `hambetween`.
    Between,
    /// `hamplus`.
    Plus,
    /// `hamsymmpar` / `hamsymmlr`.
    Symmetry(SymmetryKind),
    /// `hamnondominant`.
    Nondominant,
    /// `hamnonipsi`.
    NonIpsi,
    /// `hametc`.
    Etc,
    /// A symbol the sign grammar has no place for.
    Outside(OutsideKind),
}

/// Symbols that are HamNoSys (or SiGML) but not part of a sign's grammar.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum OutsideKind {
    /// Sentence punctuation: space, `!`, `,`, `.`, `?`.
    Punctuation,
    /// `hamaltbegin` `{`.
    AltBegin,
    /// `hammetaalt` `|`.
    MetaAlt,
    /// `hamaltend` `}`.
    AltEnd,
    /// `hammime`.
    Mime,
    /// `hamversion40`.
    Version,
    /// The SiGML-only layout tokens (tab, line feed, page break, return, non-breaking space).
    Layout,
    /// The four HamNoSys 2 wrist orientations.
    ObsoleteWrist,
}

/// One symbol of the input with its class.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Token {
    /// The character as written.
    pub code: char,
    /// Its position (symbol index) in the input.
    pub index: usize,
    /// Its grammar class, or `None` for a character that is no HamNoSys symbol.
    pub class: Option<Class>,
}

impl Token {
    /// The symbol's SiGML name, or `U+XXXX` for a character that is not a symbol.
    pub fn name(&self) -> String {
        match symbols::by_char(self.code) {
            Some(symbol) => symbol.name.to_string(),
            None => format!("U+{:04X}", self.code as u32),
        }
    }
}

/// First code point of the private-use block HamNoSys occupies.
const PUA_FIRST: u32 = 0xE000;
/// Number of code points of that block the table uses (U+E000–U+E0FF).
const PUA_LEN: usize = 0x100;

struct ClassTable {
    /// Classes of U+E000–U+E0FF by offset (the hot path).
    pua: [Option<Class>; PUA_LEN],
    /// The few symbols outside the block (ASCII punctuation, layout tokens).
    other: Vec<(char, Class)>,
}

static CLASSES: LazyLock<ClassTable> = LazyLock::new(|| {
    let mut table = ClassTable {
        pua: [None; PUA_LEN],
        other: Vec::new(),
    };
    for symbol in symbols::all() {
        let Some(class) = class_of_symbol(symbol) else {
            continue;
        };
        match (symbol.code as u32).checked_sub(PUA_FIRST) {
            Some(offset) if (offset as usize) < PUA_LEN => table.pua[offset as usize] = Some(class),
            _ => table.other.push((symbol.code, class)),
        }
    }
    table
});

/// The grammar class of a character, or `None` if it is not a HamNoSys symbol.
pub fn classify(code: char) -> Option<Class> {
    let table = &*CLASSES;
    match (code as u32).checked_sub(PUA_FIRST) {
        Some(offset) if (offset as usize) < PUA_LEN => table.pua[offset as usize],
        _ => table
            .other
            .iter()
            .find(|(c, _)| *c == code)
            .map(|&(_, class)| class),
    }
}

/// Splits a HamNoSys string into classified tokens, one per character.
pub fn tokenize(text: &str) -> Vec<Token> {
    text.chars()
        .enumerate()
        .map(|(index, code)| Token {
            code,
            index,
            class: classify(code),
        })
        .collect()
}

/// Derives a symbol's class from its canonical name (and, for the meta symbols, its category).
fn class_of_symbol(symbol: &Symbol) -> Option<Class> {
    let name = symbol.name;
    let by_value = HandshapeForm::from_sigml_name(name)
        .map(Class::Handshape)
        .or_else(|| ThumbPosition::from_sigml_name(name).map(Class::ThumbMod))
        .or_else(|| Bending::from_sigml_name(name).map(Class::Bend))
        .or_else(|| BodySite::from_sigml_name(name).map(Class::BodySite))
        .or_else(|| Side::from_sigml_name(name).map(Class::Side))
        .or_else(|| ArmSite::from_sigml_name(name).map(Class::ArmSite))
        .or_else(|| HandPart::from_sigml_name(name).map(Class::HandPart))
        .or_else(|| Digit::from_sigml_name(name).map(Class::Digit))
        .or_else(|| FingerPart::from_sigml_name(name).map(Class::FingerPart))
        .or_else(|| ZigzagStyle::from_sigml_name(name).map(Class::Zigzag))
        .or_else(|| EllipseDirection::from_sigml_name(name).map(Class::Ellipse))
        .or_else(|| SizeChange::from_sigml_name(name).map(Class::SizeChange))
        .or_else(|| Size::from_sigml_name(name).map(Class::Size))
        .or_else(|| Manner::from_sigml_name(name).map(Class::Manner))
        .or_else(|| WristMotion::from_sigml_name(name).map(Class::WristMove))
        .or_else(|| CrossMotion::from_sigml_name(name).map(Class::CrossMove))
        .or_else(|| ContactKind::from_sigml_name(name).map(Class::Contact))
        .or_else(|| Repeat::from_sigml_name(name).map(Class::Repeat))
        .or_else(|| SymmetryKind::from_sigml_name(name).map(Class::Symmetry));
    if by_value.is_some() {
        return by_value;
    }
    let families = [
        (
            DirectionFamily::ExtendedFinger,
            Class::ExtFinger as fn(Direction) -> Class,
        ),
        (DirectionFamily::Palm, Class::Palm),
        (DirectionFamily::Move, Class::Move),
        (DirectionFamily::Circle, Class::Circle),
        (DirectionFamily::Clock, Class::Clock),
        (DirectionFamily::Arc, Class::Arc),
    ];
    for (family, make) in families {
        if let Some(direction) = family.direction_of(name) {
            return Some(make(direction));
        }
    }
    Some(match name {
        "hamorirelative" => Class::OriRelative,
        "hamneutralspace" => Class::NeutralSpace,
        "hamcoreftag" => Class::CorefTag,
        "hamcorefref" => Class::CorefRef,
        "hamclockfull" => Class::ClockFull,
        "hamfingerplay" => Class::FingerPlay,
        "hamreplace" => Class::Replace,
        "hamnomotion" => Class::NoMotion,
        "hambehind" => Class::Behind,
        "hambrushing" => Class::Brushing,
        "hamalternatingmotion" => Class::Alternating,
        "hamseqbegin" => Class::SeqBegin,
        "hamseqend" => Class::SeqEnd,
        "hamparbegin" => Class::ParBegin,
        "hamparend" => Class::ParEnd,
        "hamfusionbegin" => Class::FusionBegin,
        "hamfusionend" => Class::FusionEnd,
        "hambetween" => Class::Between,
        "hamplus" => Class::Plus,
        "hamnondominant" => Class::Nondominant,
        "hamnonipsi" => Class::NonIpsi,
        "hametc" => Class::Etc,
        "hamaltbegin" => Class::Outside(OutsideKind::AltBegin),
        "hammetaalt" => Class::Outside(OutsideKind::MetaAlt),
        "hamaltend" => Class::Outside(OutsideKind::AltEnd),
        "hammime" => Class::Outside(OutsideKind::Mime),
        "hamversion40" => Class::Outside(OutsideKind::Version),
        "hamspace" | "hamexclaim" | "hamcomma" | "hamfullstop" | "hamquery" => {
            Class::Outside(OutsideKind::Punctuation)
        }
        "hamwristtopulse" | "hamwristtoback" | "hamwristtothumb" | "hamwristtopinky" => {
            Class::Outside(OutsideKind::ObsoleteWrist)
        }
        _ if !symbol.is_hamburg_symbol => Class::Outside(OutsideKind::Layout),
        _ => return None,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_symbol_of_the_table_has_a_class() {
        for symbol in symbols::all() {
            assert!(classify(symbol.code).is_some(), "{}", symbol.name);
        }
    }

    #[test]
    fn class_counts_match_the_grammar() {
        let count = |pred: fn(Class) -> bool| {
            symbols::all()
                .iter()
                .filter(|s| pred(classify(s.code).unwrap()))
                .count()
        };
        assert_eq!(count(|c| matches!(c, Class::Handshape(_))), 12);
        assert_eq!(count(|c| matches!(c, Class::ExtFinger(_))), 18);
        assert_eq!(count(|c| matches!(c, Class::Palm(_))), 8);
        assert_eq!(count(|c| matches!(c, Class::Move(_))), 18);
        assert_eq!(count(|c| matches!(c, Class::Circle(_))), 18);
        assert_eq!(count(|c| matches!(c, Class::Clock(_))), 8);
        assert_eq!(count(|c| matches!(c, Class::Arc(_))), 4);
        assert_eq!(count(|c| matches!(c, Class::BodySite(_))), 21);
        assert_eq!(count(|c| matches!(c, Class::HandPart(_))), 7);
        assert_eq!(
            count(|c| matches!(c, Class::Outside(OutsideKind::Layout))),
            5
        );
    }

    #[test]
    fn names_with_direction_letters_are_not_confused() {
        assert_eq!(classify('\u{E067}'), Some(Class::HandPart(HandPart::Palm)));
        assert_eq!(classify('\u{E0AE}'), Some(Class::CrossMove(CrossMotion::X)));
        assert_eq!(classify('\u{E0B8}'), Some(Class::ClockFull));
        assert_eq!(classify('a'), None);
    }
}
