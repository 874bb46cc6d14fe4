//! One test per construct of the HamNoSys 4 sign grammar: the AST says what the notation
//! says, and the sign prints back unchanged.

mod notation_support;

use notation_support::{accepted, sign};
use signloom::notation::ast::*;
use signloom::notation::values::*;

fn hand_config(sign: &Sign) -> &TwoHandConfig {
    match &sign.config.posture {
        Posture::Hands {
            hands: Hands::One(config),
            ..
        } => config,
        other => panic!("not one hand configuration: {other:?}"),
    }
}

fn shape(sign: &Sign) -> &Handshape {
    match &hand_config(sign).shape {
        PerHand::Both(shape) => shape,
        PerHand::Split(_) => panic!("split shape"),
    }
}

fn parts(sign: &Sign) -> &OrientationParts {
    match &hand_config(sign).orientation {
        Some(PerHandOrientation::Parts(parts)) => parts,
        other => panic!("no orientation parts: {other:?}"),
    }
}

fn location(sign: &Sign) -> &Location2 {
    match &sign.config.posture {
        Posture::Hands {
            location: Some(l), ..
        } => l,
        other => panic!("no location: {other:?}"),
    }
}

fn body(sign: &Sign) -> &BodyLocation {
    match location(sign) {
        Location2::One(l) => match l.as_ref() {
            Location::Body(b) => b,
            other => panic!("not a body location: {other:?}"),
        },
        other => panic!("not one location: {other:?}"),
    }
}

fn motion(action: &Action) -> &Motion {
    match &action.kind {
        ActionKind::Motion(m) => m,
        other => panic!("not a motion: {other:?}"),
    }
}

fn letters(d: Direction) -> String {
    d.letters()
}

#[test]
fn symmetry_operator_with_all_modifiers() {
    let s = sign(
        "symmlr,fingerstraightmod,largemod,alternatingmotion,nonipsi,flathand,extfingero,palml,chest,movel",
    );
    let sym = s.symmetry.as_ref().unwrap();
    assert_eq!(sym.operator.value, SymmetryKind::LeftRight);
    let axes: Vec<_> = sym.axes.iter().map(|a| a.value).collect();
    assert_eq!(axes, [SymmetryAxis::OutIn, SymmetryAxis::UpDown]);
    assert!(sym.alternating.is_some() && sym.non_ipsi.is_some());
    assert!(s.is_two_handed());
    // The other order of the two axes is kept too.
    let s = sign("symmpar,largemod,fingerstraightmod,pinch12open,extfingeru,palml,cheek,movedo");
    let axes: Vec<_> = s.symmetry.unwrap().axes.iter().map(|a| a.value).collect();
    assert_eq!(axes, [SymmetryAxis::UpDown, SymmetryAxis::OutIn]);
}

#[test]
fn nondominant_prefix_and_placeholder() {
    let s = sign("nondominant,pinch12open,extfingeru,palml,cheek,movedo");
    assert!(s.nondominant.is_some());
    assert_eq!(
        shape(&s).base.form.value,
        ShapeForm::Form(HandshapeForm::Pinch12Open)
    );
    let s = sign("nondominant,thumboutmod,extfingeru,palml");
    assert!(s.nondominant.is_none());
    assert_eq!(shape(&s).base.form.value, ShapeForm::Nondominant);
}

#[test]
fn hold_over_prefix() {
    let s = sign("nomotion,flathand,extfingero,palmd,chest,moveo");
    assert!(s.hold_over.is_some());
    assert_eq!(s.actions.len(), 1);
}

#[test]
fn base_shape_modifiers_in_both_orders() {
    let s = sign("finger2345,thumbopenmod,doublebent,extfingeru,palml");
    let base = &shape(&s).base;
    assert_eq!(base.thumb.unwrap().value, ThumbPosition::Open);
    assert_eq!(base.bending.unwrap().value, Bending::DoubleBent);
    let s = sign("finger2345,doublebent,thumboutmod,extfingeru,palml");
    assert_eq!(shape(&s).base.thumb.unwrap().value, ThumbPosition::Out);
    let s = sign("fist,etc,thumbacrossmod,extfingero,palml");
    assert!(shape(&s).base.etc.is_some());
}

#[test]
fn handshape_between_two_forms() {
    let s = sign("flathand,fingerbendmod,between,fist,thumboutmod,extfingero,palmd");
    let between = shape(&s).between.as_ref().unwrap();
    assert_eq!(
        between.second.form.value,
        ShapeForm::Form(HandshapeForm::Fist)
    );
    assert_eq!(between.second.thumb.unwrap().value, ThumbPosition::Out);
}

#[test]
fn selected_and_opposed_fingers() {
    let s = sign("finger2345,indexfinger,middlefinger,extfingero,palml");
    let fingers: Vec<_> = shape(&s)
        .fingers
        .selected
        .iter()
        .map(|f| f.finger.value)
        .collect();
    assert_eq!(fingers, [Digit::Index, Digit::Middle]);
    let s = sign("pinchall,middlefinger,largemod,extfingero,palml");
    assert!(shape(&s).fingers.selected[0].opposed.is_some());
}

#[test]
fn per_digit_bending() {
    let s = sign("finger2345,thumb,fingerbendmod,pinky,fingerhookmod,extfingeru,palmr");
    let bendings: Vec<_> = shape(&s)
        .fingers
        .bendings
        .iter()
        .map(|b| (b.digit.value, b.bending.value))
        .collect();
    assert_eq!(
        bendings,
        [(Digit::Thumb, Bending::Bend), (Digit::Pinky, Bending::Hook)]
    );
}

#[test]
fn finger_crossing() {
    let s = sign("finger23,indexfinger,fingertip,middlefinger,extfingeru,palml");
    let contact = &shape(&s).fingers.contacts[0];
    assert_eq!(contact.first.value, Digit::Index);
    assert_eq!(contact.part.value, FingerPart::Tip);
    assert_eq!(contact.second.value, Digit::Middle);
    assert!(shape(&s).fingers.selected.is_empty());
}

#[test]
fn thumb_specials() {
    let s = sign("fist,indexfinger,between,middlefinger,extfingeru,palml");
    assert!(matches!(
        shape(&s).fingers.thumb,
        Some(ThumbSpecial::BetweenFingers { .. })
    ));
    let s = sign("fist,thumb,extfingeru,palml");
    assert!(matches!(
        shape(&s).fingers.thumb,
        Some(ThumbSpecial::Enclosed(_))
    ));
    let s = sign("fist,between,extfingeru,palml");
    assert!(matches!(
        shape(&s).fingers.thumb,
        Some(ThumbSpecial::Between(_))
    ));
    let s = sign("finger2,fingernail,extfingero,palml");
    assert!(matches!(
        shape(&s).fingers.thumb,
        Some(ThumbSpecial::Contact(Leaf {
            value: FingerPart::Nail,
            ..
        }))
    ));
}

#[test]
fn corner_combinations_give_all_26_directions() {
    let pairs = [
        ("ol", "uo"),
        ("ol", "do"),
        ("or", "uo"),
        ("or", "do"),
        ("il", "ui"),
        ("il", "di"),
        ("ir", "ui"),
        ("ir", "di"),
        ("ui", "il"),
        ("ui", "ir"),
        ("di", "il"),
        ("di", "ir"),
        ("do", "ol"),
        ("do", "or"),
        ("uo", "ol"),
        ("uo", "or"),
    ];
    let mut directions = std::collections::BTreeSet::new();
    for (a, b) in pairs {
        let s = sign(&format!("flathand,extfinger{a},extfinger{b},palmd"));
        let ext = match &parts(&s).extended {
            PerHand::Both(e) => e,
            PerHand::Split(_) => panic!(),
        };
        assert!(ext.direction.second.is_some(), "{a}+{b}");
        let d = letters(ext.direction.direction());
        assert_eq!(d.len(), 3, "{a}+{b} → {d}");
        directions.insert(d);
    }
    assert_eq!(directions.len(), 8);
    for single in [
        "u", "ur", "r", "dr", "d", "dl", "l", "ul", "ol", "o", "or", "il", "i", "ir", "ui", "di",
        "do", "uo",
    ] {
        sign(&format!("flathand,extfinger{single},palmd"));
        directions.insert(single.to_string());
    }
    assert_eq!(directions.len(), 26);
}

#[test]
fn extended_finger_between_and_relative() {
    let s = sign("flathand,extfingeru,between,extfingerur,orirelative,palml");
    let PerHand::Both(ext) = &parts(&s).extended else {
        panic!()
    };
    assert_eq!(
        letters(ext.between.as_ref().unwrap().second.direction()),
        "ur"
    );
    assert!(ext.relative.is_some());
}

#[test]
fn palm_between_etc_relative() {
    let s = sign("flathand,extfingeru,palml,between,palmul,orirelative");
    let PerHand::Both(palm) = &parts(&s).palm else {
        panic!()
    };
    assert_eq!(letters(palm.between.as_ref().unwrap().second.value), "ul");
    assert!(palm.relative.is_some());
    let s = sign("flathand,extfingeru,palml,etc");
    let PerHand::Both(palm) = &parts(&s).palm else {
        panic!()
    };
    assert!(palm.etc.is_some());
}

#[test]
fn split_values_per_hand() {
    let s = sign("symmlr,parbegin,flathand,plus,fist,parend,extfingero,palml");
    assert!(matches!(hand_config(&s).shape, PerHand::Split(_)));
    let s = sign("symmpar,flathand,parbegin,extfingero,plus,extfingeru,parend,palml");
    assert!(matches!(parts(&s).extended, PerHand::Split(_)));
    let s = sign("symmpar,flathand,extfingero,parbegin,palml,plus,palmr,parend");
    assert!(matches!(parts(&s).palm, PerHand::Split(_)));
    let s = sign("symmlr,flathand,parbegin,extfingero,palml,plus,extfingeru,palmd,parend");
    assert!(matches!(
        hand_config(&s).orientation,
        Some(PerHandOrientation::Split(_))
    ));
    let s = sign("parbegin,flathand,extfingero,palml,plus,fist,extfingeru,palmd,parend,chest");
    assert!(matches!(
        s.config.posture,
        Posture::Hands {
            hands: Hands::Split(_),
            ..
        }
    ));
    assert!(s.is_two_handed());
}

#[test]
fn body_sites_with_sides_parts_and_contact() {
    let s = sign("flathand,extfingeru,palml,lrat,cheek,touch");
    let b = body(&s);
    let Site::Body(level) = &b.site else { panic!() };
    assert_eq!(level.side_before.unwrap().value, Side::At);
    assert_eq!(level.site.value, BodySite::Cheek);
    assert!(matches!(
        b.contact,
        Some(Contact::Simple(Leaf {
            value: ContactKind::Touch,
            ..
        }))
    ));
    let s = sign("flathand,extfingeru,palml,cheek,lrbeside");
    let Site::Body(level) = &body(&s).site else {
        panic!()
    };
    assert_eq!(level.side_after.unwrap().value, Side::Beside);
    let s = sign("finger2,extfingeru,palml,lips,doublehooked,touch");
    let Site::Body(level) = &body(&s).site else {
        panic!()
    };
    assert_eq!(level.part.unwrap().value, SitePart::Lower);
    let s = sign("flathand,extfingeru,palml,chin,between,neck,behind,close");
    assert!(body(&s).between.is_some() && body(&s).behind.is_some());
}

#[test]
fn arm_neutral_and_hand_locations() {
    let s = sign("flathand,extfingeru,palml,lowerarm,handback,lrat");
    let Site::Arm(arm) = &body(&s).site else {
        panic!()
    };
    assert_eq!(arm.site.value, ArmSite::LowerArm);
    assert_eq!(arm.surface.unwrap().value, Surface::Dorsal);
    let s = sign("flathand,extfingero,palml,neutralspace,armextended");
    assert!(matches!(
        location(&s),
        Location2::One(l) if matches!(l.as_ref(), Location::Neutral { arm_extended: Some(_), .. })
    ));
    let s = sign("finger2,extfingeru,palml,indexfinger,fingertip,touch");
    let Location2::One(l) = location(&s) else {
        panic!()
    };
    let Location::Hand(h) = l.as_ref() else {
        panic!()
    };
    assert!(matches!(
        &h.site.site,
        HandSite::Digits { part: Some(_), .. }
    ));
}

#[test]
fn contact_of_hand_part_and_coreference() {
    let s = sign("flathand,extfingeru,palml,chest,seqbegin,touch,fingertip,indexfinger,seqend");
    assert!(matches!(body(&s).contact, Some(Contact::Of(_))));
    let s = sign("finger2,extfingero,palml,chest,moveo,thumb,coreftag,movei,thumb,corefref");
    assert!(motion(&s.actions[0]).tag.is_some());
    let target = s.actions[1].target.as_ref().unwrap();
    assert!(
        matches!(&target.location, Location2::One(l) if matches!(l.as_ref(), Location::CorefRef(_)))
    );
}

#[test]
fn constellations_and_split_locations() {
    let s =
        sign("symmlr,flathand,extfingero,palml,parbegin,fingertip,plus,palm,parend,touch,chest");
    let Location2::Constellation(c) = location(&s) else {
        panic!()
    };
    assert!(c.sites.is_some() && c.place.is_some());
    let s = sign("symmlr,flathand,extfingero,palml,touch");
    assert!(matches!(location(&s), Location2::Constellation(_)));
    let s = sign("symmlr,flathand,extfingero,palml,parbegin,chest,plus,stomach,parend");
    assert!(matches!(location(&s), Location2::Split(_)));
    let s = sign("parbegin,flathand,extfingero,palml,chest,plus,stomach,parend,moveo");
    assert!(matches!(s.config.posture, Posture::HandWithLocations(_)));
}

#[test]
fn straight_movements_with_modifiers() {
    let s = sign("flathand,extfingero,palml,chest,moveo,between,moveu,smallmod,arcu,arcl,largemod");
    let MotionKind::Straight(st) = &motion(&s.actions[0]).kind else {
        panic!()
    };
    assert!(st.between.is_some() && st.size.is_some());
    assert!(matches!(&st.path, Some(PathShape::Arc { arcs, size: Some(_) }) if arcs.len() == 2));
    let s = sign(
        "flathand,extfingero,palml,chest,mover,largemod,zigzag,smallmod,ellipseh,decreasing,smallmod",
    );
    let MotionKind::Straight(st) = &motion(&s.actions[0]).kind else {
        panic!()
    };
    assert!(matches!(
        &st.path,
        Some(PathShape::Zigzag {
            ellipse: Some(_),
            size_change: Some(_),
            ..
        })
    ));
}

#[test]
fn circles_with_clock_positions() {
    let s = sign(
        "finger2,extfingeru,palml,circlel,largemod,clocku,clockfull,clockd,ellipsev,smallmod,increasing",
    );
    let MotionKind::Circle(c) = &motion(&s.actions[0]).kind else {
        panic!()
    };
    let r = c.revolutions.as_ref().unwrap();
    assert_eq!(letters(r.start.unwrap().value), "u");
    assert_eq!(r.full.len(), 1);
    assert_eq!(letters(r.end.unwrap().value), "d");
    assert!(c.ellipse.is_some() && c.size_change.is_some());
    sign("finger2,extfingeru,palml,circlel,between,circleul,clockfull,clockfull");
}

#[test]
fn other_movements() {
    let s = sign("finger2,extfingeru,palml,movecross,smallmod,nodding,largemod,fingerplay");
    assert!(matches!(
        motion(&s.actions[0]).kind,
        MotionKind::Cross { .. }
    ));
    assert!(matches!(
        motion(&s.actions[1]).kind,
        MotionKind::Wrist { size: Some(_), .. }
    ));
    assert!(matches!(
        motion(&s.actions[2]).kind,
        MotionKind::FingerPlay { .. }
    ));
    let s = sign("finger2345,extfingeru,palml,seqbegin,indexfinger,middlefinger,fingerplay,seqend");
    assert!(
        matches!(&motion(&s.actions[0]).kind, MotionKind::FingerPlay { digits, .. } if digits.len() == 2)
    );
}

#[test]
fn replacement_with_shape_and_orientation() {
    let s = sign(
        "flathand,extfingero,palml,chest,replace,decreasing,fist,thumbacrossmod,extfingeru,palmr",
    );
    let MotionKind::Replacement(r) = &motion(&s.actions[0]).kind else {
        panic!()
    };
    assert!(r.size_change.is_some() && r.shape.is_some());
    assert!(matches!(
        &r.orientation,
        Some(ReplacementOrientation::Both(_))
    ));
    let s = sign("symmlr,flathand,extfingero,palml,replace,parbegin,palmu,plus,nomotion,parend");
    let MotionKind::Replacement(r) = &motion(&s.actions[0]).kind else {
        panic!()
    };
    let Some(ReplacementOrientation::Split(split)) = &r.orientation else {
        panic!()
    };
    assert!(split.nondominant.is_none() && split.nondominant_unchanged.is_some());
}

#[test]
fn brushing_and_manner() {
    let s = sign(
        "flathand,extfingero,palml,chin,moved,seqbegin,brushing,chest,seqend,fast,tense,largemod",
    );
    let m = motion(&s.actions[0]);
    assert!(m.brushing.is_some());
    assert_eq!(m.manner.len(), 2);
    assert!(m.manner_large.is_some());
}

#[test]
fn action_groups() {
    let s = sign(
        "flathand,extfingero,palml,parbegin,moveo,circlel,parend,seqbegin,moveo,movel,seqend,fusionbegin,moveo,movel,fusionend",
    );
    assert!(matches!(&s.actions[0].kind, ActionKind::Simultaneous(g) if g.actions.len() == 2));
    assert!(matches!(&s.actions[1].kind, ActionKind::Sequential(_)));
    assert!(matches!(&s.actions[2].kind, ActionKind::Fusion(_)));
}

#[test]
fn split_actions_in_two_handed_signs() {
    let s = sign("symmlr,flathand,extfingero,palml,parbegin,moveo,plus,nomotion,parend");
    let ActionKind::Split(split) = &s.actions[0].kind else {
        panic!()
    };
    assert_eq!(split.dominant.len(), 1);
    assert!(matches!(
        motion(&split.nondominant[0]).kind,
        MotionKind::NoMotion(_)
    ));
}

#[test]
fn movement_targets() {
    let s = sign("finger2,extfingero,palml,chest,moveu,chin,touch");
    assert!(s.actions[0].target.is_some());
    let s = sign("finger2,extfingero,palml,chest,moveu,chin,largemod");
    assert!(s.actions[0].target.as_ref().unwrap().large.is_some());
    // hamnosys_example.txt #9: a contact alone after the movement is a hand constellation.
    let s = sign(
        "finger23,thumbacrossmod,extfingeru,palml,lips,lrat,close,moveo,smallmod,fast,touch,repeatfromstart",
    );
    assert!(matches!(
        s.actions[0].target.as_ref().unwrap().location,
        Location2::Constellation(_)
    ));
}

#[test]
fn nonmanual_units() {
    let s = sign(
        "seqbegin,shoulders,moveu,seqend,flathand,extfingero,palml,seqbegin,head,movel,seqend",
    );
    assert_eq!(s.config.nonmanual.len(), 1);
    assert!(matches!(s.actions[0].kind, ActionKind::NonManual(_)));
}

#[test]
fn repetitions() {
    let rep = |names: &str| {
        let s = sign(&format!("flathand,extfingero,palml,moveo,{names}"));
        s.actions[0].repetition.clone().unwrap()
    };
    assert!(matches!(
        rep("repeatfromstart").kind,
        Some(RepetitionKind::Simple { second: None, .. })
    ));
    assert!(matches!(
        rep("repeatfromstartseveral,etc").kind,
        Some(RepetitionKind::Simple { etc: Some(_), .. })
    ));
    assert!(matches!(
        rep("repeatfromstart,repeatreverse").kind,
        Some(RepetitionKind::Simple {
            second: Some(_),
            ..
        })
    ));
    assert!(matches!(
        rep("seqbegin,repeatcontinueseveral,mover,smallmod,seqend").kind,
        Some(RepetitionKind::BaseShift { .. })
    ));
    assert!(matches!(
        rep("seqbegin,repeatfromstartseveral,etc,ellipseh,seqend").kind,
        Some(RepetitionKind::Random { .. })
    ));
    assert_eq!(
        rep("repeatfromstart,alternatingmotion").alternating.len(),
        1
    );
    let only = rep("alternatingmotion,alternatingmotion");
    assert!(only.kind.is_none() && only.alternating.len() == 2);
    assert!(rep("repeatcontinue,decreasing").size_change.is_some());
}

#[test]
fn compounds_joined_by_plus() {
    let parsed = accepted("flathand,extfingero,palml,chest,plus,fist,extfingeru,palml,chin");
    assert_eq!(parsed.signs.len(), 2);
    assert_eq!(parsed.joins.len(), 1);
    assert_eq!(parsed.joins[0].start, 4);
    assert_eq!(parsed.signs[1].span.start, 5);
}

#[test]
fn meta_symbols_are_kept_with_warnings() {
    let parsed = accepted("version40,flathand,extfingero,palml,chest,fullstop");
    assert_eq!(parsed.extra.len(), 2);
    assert_eq!(parsed.diagnostics.len(), 2);
    assert!(parsed.diagnostics.iter().all(|d| !d.is_error()));
    let parsed = accepted("mime,flathand,extfingero,palml,chest");
    assert!(parsed.diagnostics[0].message.contains("mimed"));
}

#[test]
fn every_node_span_lies_inside_its_sign() {
    let s = sign(
        "symmlr,flathand,extfingero,palml,chest,parbegin,moveo,plus,movei,parend,repeatfromstart",
    );
    assert_eq!(s.span.start, 0);
    assert_eq!(s.span.end, 11);
    assert_eq!(s.config.span.start, 1);
    assert_eq!(s.actions[0].span.start, 5);
    assert_eq!(s.actions[0].repetition.as_ref().unwrap().span.start, 10);
}

#[test]
fn realistic_dictionary_signs() {
    for names in [
        "symmlr,flathand,extfingerul,palmdl,shoulders,parbegin,movedr,replace,palmd,parend",
        "finger2,thumboutmod,extfingeruo,palml,chin,touch,moveo",
        "ceeall,extfingeror,palml,chest,lrbeside,close,moveu,arcl",
        "flathand,between,finger2345,extfingero,palml,shoulders,lrat,armextended",
        "pinch12open,extfingeruo,palml,chin,parbegin,moveo,replace,pinch12,parend,repeatfromstart",
        "symmlr,flathand,extfingero,palmd,parbegin,fingertip,plus,fingertip,parend,touch,chest,moveo",
        "finger2,extfingeru,palml,forehead,touch,movedo,smallmod,repeatfromstartseveral",
        "nondominant,flathand,extfingero,palmu,circleo,clockul,clockfull",
        "fist,thumboutmod,extfingerul,palmdl,shouldertop,lrat,touch,seqbegin,movedr,moveur,seqend",
        "parbegin,flathand,extfingerol,palml,plus,flathand,extfingeror,palmr,parend,parbegin,fingertip,plus,palm,parend,touch",
        "symmlr,finger2,extfingeruo,palmdl,shoulders,parbegin,moveo,plus,movei,parend,repeatreverse",
        "flathand,extfingero,palmu,neutralspace,moveo,fast",
        "symmpar,alternatingmotion,flathand,extfingero,palmd,stomach,movedo,smallmod,repeatcontinueseveral",
        "finger23spread,extfingeru,palmdr,eyes,lrbeside,close,moveo,arcu,replace,finger23,fingerhookmod",
        "nomotion,finger2,extfingero,palml,lips,doublebent,touch,movei,smallmod",
    ] {
        notation_support::accepted(names);
    }
}
