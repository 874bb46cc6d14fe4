//! Each kind of error a transcriber makes: where it is reported, what the message says, what
//! would have fitted, and that one error does not hide the next.

mod notation_support;

use notation_support::{ham, rejected};
use signloom::notation::{Span, parse, print};

fn errors(parsed: &signloom::notation::Parsed) -> Vec<&signloom::notation::Diagnostic> {
    parsed.diagnostics.iter().filter(|d| d.is_error()).collect()
}

#[test]
fn empty_sign() {
    let parsed = parse("");
    assert_eq!(errors(&parsed).len(), 1);
    assert_eq!(parsed.diagnostics[0].span, Span::new(0, 0));
    assert!(parsed.diagnostics[0].message.contains("empty"));
    let parsed = parse(" ");
    assert!(errors(&parsed).iter().any(|d| d.message.contains("empty")));
}

#[test]
fn empty_sign_after_plus() {
    let parsed = rejected("flathand,extfingero,palml,chest,plus");
    let e = errors(&parsed);
    assert_eq!(e.len(), 1);
    assert!(e[0].message.contains("after `hamplus` is empty"));
    assert_eq!(parsed.signs.len(), 1);
}

#[test]
fn character_that_is_not_hamnosys() {
    let mut text = ham("flathand,extfingero,palml");
    text.push('A');
    text.push_str(&ham("chest,moveo"));
    let parsed = parse(&text);
    let e = errors(&parsed);
    assert_eq!(e.len(), 1, "{e:?}");
    assert_eq!(e[0].span, Span::at(3));
    assert!(e[0].message.contains("U+0041"));
    // The rest of the sign is still read, and nothing is lost.
    assert_eq!(parsed.signs[0].actions.len(), 1);
    assert_eq!(print(&parsed), text);
}

#[test]
fn palm_orientation_missing_after_extended_finger_direction() {
    let parsed = rejected("flathand,extfingero,chest,moveo");
    let e = errors(&parsed);
    assert_eq!(e[0].span, Span::at(2));
    assert!(
        e[0].message
            .contains("a palm orientation must follow the extended-finger direction")
    );
    assert!(e[0].expected.iter().any(|x| x == "a palm orientation"));
}

#[test]
fn bending_written_twice() {
    let parsed =
        rejected("finger2345,doublebent,doublebent,thumboutmod,extfingeru,palml,cheek,movedo");
    let e = errors(&parsed);
    assert_eq!(e.len(), 1);
    assert_eq!(e[0].span, Span::at(2));
    assert!(e[0].message.contains("given twice"), "{}", e[0].message);
}

#[test]
fn extended_finger_directions_that_are_no_corner() {
    let parsed = rejected("fist,extfingeru,extfingeru,palml,cheek,movedo");
    let e = errors(&parsed);
    assert_eq!(e[0].span, Span::at(2));
    assert!(e[0].message.contains("cube corner"));
}

#[test]
fn bracket_not_closed() {
    let parsed = rejected("symmpar,parbegin,pinch12open,extfingeru,palml,cheek,movedo");
    let e = errors(&parsed);
    assert_eq!(e[0].span, Span::at(6));
    assert!(
        e[0].message
            .contains("`hamparbegin` (symbol 2) is not closed"),
        "{}",
        e[0].message
    );
}

#[test]
fn hand_contact_after_body_site() {
    let parsed = rejected("fist,extfingeru,palml,head,interlock");
    let e = errors(&parsed);
    assert_eq!(e[0].span, Span::at(4));
    assert!(e[0].message.contains("between the two hands"));
}

#[test]
fn sign_starting_without_handshape() {
    let parsed = rejected("alternatingmotion,ceeopen,extfingeru,palml,cheek,movedo");
    let e = errors(&parsed);
    assert_eq!(e[0].span, Span::at(0));
    assert!(e[0].message.contains("a sign starts with its handshape"));
}

#[test]
fn third_repetition_symbol() {
    let parsed =
        rejected("flathand,extfingero,palml,moveo,repeatfromstart,repeatfromstart,repeatfromstart");
    let e = errors(&parsed);
    assert_eq!(e.len(), 1);
    assert_eq!(e[0].span, Span::at(6));
    assert!(e[0].message.contains("at most two"));
}

#[test]
fn space_inside_a_sign_is_an_error_but_between_signs_a_warning() {
    let text = format!(
        "{} {}",
        ham("flathand,extfingero,palml"),
        ham("chest,moveo")
    );
    let parsed = parse(&text);
    let e = errors(&parsed);
    assert_eq!(e.len(), 1);
    assert_eq!(e[0].span, Span::at(3));
    assert!(e[0].message.contains("inside a sign"));
    assert_eq!(print(&parsed), text);
    let text = format!("{} ", ham("flathand,extfingero,palml,chest"));
    let parsed = parse(&text);
    assert!(parsed.is_ok());
    assert_eq!(print(&parsed), text);
}

#[test]
fn alternatives_are_flagged_and_the_first_one_is_checked() {
    let text = ham("flathand,extfingero,palml,chest,altbegin,moveo,metaalt,movei,altend");
    let parsed = parse(&text);
    let e = errors(&parsed);
    assert_eq!(e.len(), 1);
    assert_eq!(e[0].span, Span::new(4, 9));
    assert!(e[0].message.contains("alternatives"));
    assert_eq!(parsed.signs[0].actions.len(), 1);
    assert_eq!(parsed.extra.len(), 4);
}

#[test]
fn obsolete_wrist_orientation() {
    let parsed = rejected("flathand,extfingero,wristtoback,chest");
    let e = errors(&parsed);
    assert!(
        e.iter()
            .any(|d| d.span == Span::at(2) && d.message.contains("obsolete"))
    );
}

#[test]
fn between_without_second_movement() {
    let parsed = rejected("flathand,extfingero,palml,chest,moveo,between,chin");
    let e = errors(&parsed);
    assert_eq!(e[0].span, Span::at(6));
    assert!(e[0].message.contains("second direction"));
}

#[test]
fn two_errors_are_both_reported() {
    let parsed = rejected(
        "flathand,extfingero,palml,chest,moveo,between,chin,movel,repeatfromstart,repeatfromstart,repeatfromstart",
    );
    let spans: Vec<Span> = errors(&parsed).iter().map(|d| d.span).collect();
    assert_eq!(spans, [Span::at(6), Span::at(10)]);
}

#[test]
fn error_in_configuration_and_in_movement_are_both_reported() {
    let parsed = rejected("flathand,extfingero,chest,moveo,between,chin");
    let spans: Vec<Span> = errors(&parsed).iter().map(|d| d.span).collect();
    assert_eq!(spans, [Span::at(2), Span::at(5)]);
}

#[test]
fn error_in_first_sign_does_not_hide_the_second() {
    let parsed = rejected("fist,extfingeru,plus,extfingeru,palml,cheek,movedo");
    let spans: Vec<Span> = errors(&parsed).iter().map(|d| d.span).collect();
    assert_eq!(spans, [Span::at(2), Span::at(3)]);
}

#[test]
fn stray_closing_bracket() {
    let parsed = rejected("flathand,extfingero,palml,chest,moveo,parend,movei");
    let e = errors(&parsed);
    assert_eq!(e.len(), 1);
    assert_eq!(e[0].span, Span::at(5));
    assert_eq!(parsed.signs[0].actions.len(), 2);
}

#[test]
fn deeply_nested_brackets_are_an_error_not_a_crash() {
    let mut text = ham("flathand,extfingero,palml");
    text.extend(std::iter::repeat_n('\u{E0E2}', 10_000));
    text.push_str(&ham("moveo"));
    text.extend(std::iter::repeat_n('\u{E0E3}', 10_000));
    let parsed = parse(&text);
    assert!(errors(&parsed).iter().any(|d| d.message.contains("nested")));
    assert_eq!(print(&parsed), text);
}

#[test]
fn orientation_both_inside_and_after_split_hands() {
    // hearai test_source.txt NDomThumb2-0.
    let parsed = rejected(
        "parbegin,finger2,thumbacrossmod,plus,flathand,fingerstraightmod,between,fist,extfingerr,palmd,parend,extfingerr,palmd,cheek,movedo",
    );
    let e = errors(&parsed);
    assert_eq!(e[0].span, Span::at(11));
    assert!(
        e[0].message.contains("inside the brackets"),
        "{}",
        e[0].message
    );
}

#[test]
fn obsolete_crossing_movement_is_accepted_with_a_warning() {
    let parsed = parse(&ham("finger2,extfingeru,palml,movex"));
    assert!(parsed.is_ok());
    assert_eq!(parsed.diagnostics.len(), 1);
    assert_eq!(parsed.diagnostics[0].span, Span::at(3));
    assert!(parsed.diagnostics[0].message.contains("obsolete"));
}

/// The text shown to a transcriber names each alternative once: those the message already
/// spells out are not repeated in brackets, and a construct that another rule describes more
/// fully at the same point ("a handshape" beside "a handshape (or a symmetry operator, …)")
/// is not listed twice.
#[test]
fn alternatives_are_named_once() {
    let parsed = rejected("flathand,extfingero,palmd,chest,touch,touch");
    let e = errors(&parsed);
    assert!(
        e[0].message
            .contains("expected `hamnomotion` or a movement")
    );
    assert_eq!(e[0].expected, ["`hamnomotion`", "a movement"]);
    assert_eq!(e[0].text(), e[0].message, "the message lists them already");

    let parsed = rejected("flathand,extfingero,repeatfromstart");
    let e = errors(&parsed);
    assert!(e[0].message.contains("a palm orientation must follow"));
    let text = e[0].text();
    assert!(
        text.ends_with("(expected `hambetween`, `hamorirelative`)"),
        "{text}"
    );

    let parsed = rejected("extfingeru,palmd,chest");
    let e = errors(&parsed);
    let handshapes = e[0]
        .expected
        .iter()
        .filter(|x| x.starts_with("a handshape"));
    assert_eq!(handshapes.count(), 1, "{:?}", e[0].expected);
    assert_eq!(
        e[0].text().matches("a handshape").count(),
        1,
        "{}",
        e[0].text()
    );
}
