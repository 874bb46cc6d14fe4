//! One test per HamNoSys → gestural mapping rule (hamnosys-spec.md §3.5), on the gestural
//! SiGML the lowering writes: this is the output compared with UEA's converter.

use signloom::notation::{Diagnostic, names, parse};
use signloom::phonology::lower_parsed;
use signloom::sigml::gestural::write_document;

/// Parses a name list, lowers it and writes it as gestural SiGML; also returns the
/// lowering's remarks.
fn lowered(list: &str) -> (String, Vec<Diagnostic>) {
    let text = names::from_names(list);
    assert!(
        text.diagnostics.is_empty(),
        "{list}: {:?}",
        text.diagnostics
    );
    let parsed = parse(&text.text);
    assert!(parsed.is_ok(), "{list}: {:?}", parsed.diagnostics);
    let (sign, remarks) = lower_parsed("TEST", &parsed);
    (write_document([&sign]), remarks)
}

fn gestural(list: &str) -> String {
    let (xml, remarks) = lowered(list);
    assert!(remarks.is_empty(), "{list}: {remarks:?}");
    xml
}

fn assert_has(xml: &str, fragment: &str) {
    assert!(xml.contains(fragment), "expected {fragment} in\n{xml}");
}

const FLAT_UP: &str = "hamflathand,hamextfingeru,hampalml";

#[test]
fn symmetry_operators_set_the_sign_flags() {
    assert_has(
        &gestural(&format!("hamsymmlr,{FLAT_UP}")),
        r#"<sign_manual both_hands="true" lr_symm="true">"#,
    );
    assert_has(
        &gestural(&format!("hamsymmpar,{FLAT_UP}")),
        r#"<sign_manual both_hands="true">"#,
    );
    assert_has(
        &gestural(&format!("hamsymmpar,hamfingerstraightmod,{FLAT_UP}")),
        r#"<sign_manual both_hands="true" oi_symm="true">"#,
    );
    assert_has(
        &gestural(&format!("hamsymmlr,hamlargemod,{FLAT_UP}")),
        r#"<sign_manual both_hands="true" lr_symm="true" ud_symm="true">"#,
    );
    assert_has(
        &gestural(&format!(
            "hamsymmlr,hamalternatingmotion,hamnonipsi,{FLAT_UP},hammoveu"
        )),
        r#"<sign_manual both_hands="true" lr_symm="true" outofphase="true" realspace="true">"#,
    );
    assert_has(
        &gestural(&format!("hamnondominant,{FLAT_UP}")),
        r#"<sign_manual nondominant="true">"#,
    );
    assert_has(&gestural(FLAT_UP), "<sign_manual>");
}

#[test]
fn the_posture_is_written_as_shape_then_direction_then_palm() {
    let xml = gestural(FLAT_UP);
    assert_has(
        &xml,
        "<handconfig handshape=\"flat\"/>\n      <handconfig extfidir=\"u\"/>\n      <handconfig palmor=\"l\"/>",
    );
    // A two-symbol corner direction is one of the 26 directions.
    assert_has(
        &gestural("hamfinger2,hamextfingerol,hamextfingeruo,hampalmd"),
        r#"<handconfig extfidir="uol"/>"#,
    );
}

#[test]
fn bending_symbols_map_to_the_named_joint_codes() {
    for (symbol, code) in [
        ("hamfingerstraightmod", "bent"),
        ("hamfingerbendmod", "round"),
        ("hamfingerhookmod", "hooked"),
        ("hamdoublebent", "dblbent"),
        ("hamdoublehooked", "dblhooked"),
    ] {
        assert_has(
            &gestural(&format!("hamflathand,{symbol},hamextfingeru,hampalml")),
            &format!(r#"<handconfig handshape="flat" mainbend="{code}"/>"#),
        );
    }
    // A bending for one digit goes to bendN (thumb = 1).
    assert_has(
        &gestural("hamfinger2345,hampinky,hamfingerhookmod,hamextfingeru,hampalml"),
        r#"<handconfig handshape="finger2345" bend5="hooked"/>"#,
    );
}

#[test]
fn thumb_modifiers_map_to_thumb_positions_or_cee_openings() {
    for (symbol, position) in [
        ("hamthumboutmod", "out"),
        ("hamthumbacrossmod", "across"),
        ("hamthumbopenmod", "opposed"),
    ] {
        assert_has(
            &gestural(&format!("hamfist,{symbol},hamextfingeru,hampalml")),
            &format!(r#"<handconfig handshape="fist" thumbpos="{position}"/>"#),
        );
    }
    assert_has(
        &gestural("hamcee12,hamthumbacrossmod,hamextfingeru,hampalml"),
        r#"<handconfig handshape="cee12" ceeopening="tight"/>"#,
    );
    assert_has(
        &gestural("hamceeall,hamthumbopenmod,hamextfingeru,hampalml"),
        r#"<handconfig handshape="ceeall" ceeopening="slack"/>"#,
    );
    assert_has(
        &gestural("hamceeopen,hamextfingeru,hampalml"),
        r#"<handconfig handshape="cee12open"/>"#,
    );
}

#[test]
fn between_gives_second_values() {
    assert_has(
        &gestural("hamflathand,hambetween,hamfist,hamthumboutmod,hamextfingeru,hampalml"),
        r#"<handconfig handshape="flat" second_handshape="fist" second_thumbpos="out"/>"#,
    );
    assert_has(
        &gestural("hamflathand,hamextfingeru,hambetween,hamextfingeruo,hampalml"),
        r#"<handconfig extfidir="u" second_extfidir="uo"/>"#,
    );
    assert_has(
        &gestural("hamflathand,hamextfingeru,hampalml,hambetween,hampalmdl"),
        r#"<handconfig palmor="l" second_palmor="dl"/>"#,
    );
    assert_has(
        &gestural(&format!("{FLAT_UP},hamchest,hambetween,hamstomach")),
        r#"<location_bodyarm location="chest" second_location="stomach"/>"#,
    );
    assert_has(
        &gestural(&format!("{FLAT_UP},hammoveu,hambetween,hammoveuo")),
        r#"<directedmotion direction="u" second_direction="uo"/>"#,
    );
}

#[test]
fn finger_specifications_map_to_their_attributes() {
    assert_has(
        &gestural("hamfist,hamindexfinger,hammiddlefinger,hamextfingeru,hampalml"),
        r#"specialfingers="23""#,
    );
    assert_has(
        &gestural("hamfinger2,hamthumb,hamfingertip,hamindexfinger,hamextfingeru,hampalml"),
        r#"contactpair="12" contactkind="tip""#,
    );
}

#[test]
fn sides_come_from_where_the_side_symbol_is_written() {
    assert_has(
        &gestural(&format!("{FLAT_UP},hamlrat,hamchest")),
        r#"<location_bodyarm location="chest" side="left_at"/>"#,
    );
    assert_has(
        &gestural(&format!("{FLAT_UP},hamchest,hamlrbeside,hamtouch")),
        r#"<location_bodyarm location="chest" side="right_beside" contact="touch"/>"#,
    );
}

#[test]
fn splits_become_split_elements() {
    let xml = gestural(
        "hamparbegin,hamflathand,hamplus,hamfist,hamparend,hamparbegin,hamextfingeru,hampalml,hamplus,hamextfingerol,hampalmd,hamparend",
    );
    assert_has(&xml, r#"<sign_manual both_hands="true">"#);
    assert_has(
        &xml,
        "<split_handconfig>\n        <handconfig handshape=\"flat\"/>\n        <handconfig handshape=\"fist\"/>\n      </split_handconfig>",
    );
    assert_has(&xml, r#"<handconfig extfidir="ol" palmor="d"/>"#);
    let xml = gestural(&format!(
        "hamsymmlr,{FLAT_UP},hamparbegin,hamchest,hamplus,hamstomach,hamparend"
    ));
    assert_has(
        &xml,
        "<split_location>\n        <location_bodyarm location=\"chest\"/>\n        <location_bodyarm location=\"stomach\"/>",
    );
    let xml = gestural(&format!(
        "hamsymmlr,{FLAT_UP},hamparbegin,hammoveu,hamplus,hammoved,hamparend"
    ));
    assert_has(
        &xml,
        "<split_motion>\n        <directedmotion direction=\"u\"/>\n        <directedmotion direction=\"d\"/>",
    );
}

#[test]
fn targets_become_target_motions() {
    let xml = gestural(&format!("{FLAT_UP},hamchest,hammoveu,hamchin"));
    assert_has(
        &xml,
        "<tgt_motion>\n        <directedmotion direction=\"u\"/>\n        <location_bodyarm location=\"chin\"/>\n      </tgt_motion>",
    );
    let xml = gestural("hamfist,hamextfingeru,hampalml,hamreplace,hamflathand");
    assert_has(
        &xml,
        "<tgt_motion>\n        <changeposture/>\n        <handconfig handshape=\"flat\"/>\n      </tgt_motion>",
    );
    let xml = gestural("hamfist,hamextfingeru,hampalml,hamreplace,hamextfingero,hampalmd");
    assert_has(&xml, r#"<handconfig extfidir="o" palmor="d"/>"#);
}

#[test]
fn repetition_symbols_map_to_repetition_kinds() {
    for (symbol, kind) in [
        ("hamrepeatfromstart", "fromstart"),
        ("hamrepeatfromstartseveral", "fromstart_several"),
        ("hamrepeatcontinue", "continue"),
        ("hamrepeatcontinueseveral", "continue_several"),
        ("hamrepeatreverse", "reverse"),
    ] {
        assert_has(
            &gestural(&format!("{FLAT_UP},hammoveu,{symbol}")),
            &format!(
                "<rpt_motion repetition=\"{kind}\">\n        <directedmotion direction=\"u\"/>"
            ),
        );
    }
    assert_has(
        &gestural(&format!(
            "{FLAT_UP},hammoveu,hamseqbegin,hamrepeatfromstart,hammover,hamsmallmod,hamseqend"
        )),
        r#"<rpt_motion repetition="fromstart" repetition_baseshift="r" baseshift_size="small">"#,
    );
    assert_has(
        &gestural(&format!(
            "hamsymmlr,{FLAT_UP},hammoveu,hamrepeatfromstartseveral,hamalternatingmotion"
        )),
        r#"<rpt_motion repetition="fromstart_several" alternating="true">"#,
    );
}

#[test]
fn clock_positions_give_circle_start_end_and_extra_turns() {
    assert_has(
        &gestural(&format!(
            "{FLAT_UP},hamcirclei,hamclockul,hamclockfull,hamclockd"
        )),
        r#"<circularmotion axis="i" start="ul" end="d" clockplus="true"/>"#,
    );
    assert_has(
        &gestural(&format!("{FLAT_UP},hamcircleo,hamclockfull,hamclockfull")),
        r#"<circularmotion axis="o" clockplus="true" second_clockplus="true"/>"#,
    );
}

#[test]
fn size_modifiers_map_to_small_and_big() {
    assert_has(
        &gestural(&format!("{FLAT_UP},hammoveu,hamsmallmod")),
        r#"<directedmotion direction="u" size="small"/>"#,
    );
    assert_has(
        &gestural(&format!("{FLAT_UP},hamcircleo,hamlargemod")),
        r#"<circularmotion axis="o" size="big"/>"#,
    );
    assert_has(
        &gestural(&format!("{FLAT_UP},hammoveo,hamarcu,hamsmallmod")),
        r#"<directedmotion direction="o" curve="u" curve_size="small"/>"#,
    );
    assert_has(
        &gestural(&format!("{FLAT_UP},hammoveo,hamwavy,hamlargemod")),
        r#"<directedmotion direction="o" zigzag_style="wavy" zigzag_size="big"/>"#,
    );
}

#[test]
fn manner_symbols_set_manner_flags() {
    assert_has(
        &gestural(&format!("{FLAT_UP},hammoveo,hamfast")),
        r#"<directedmotion direction="o" fast="true"/>"#,
    );
    assert_has(
        &gestural(&format!(
            "{FLAT_UP},hamparbegin,hammoveo,hammoveu,hamparend"
        )),
        "<par_motion>",
    );
}

#[test]
fn what_gestural_sigml_cannot_say_is_reported_on_its_symbols() {
    let (_, remarks) = lowered(&format!("{FLAT_UP},hammovecross,hamsmallmod"));
    assert_eq!(remarks.len(), 1, "{remarks:?}");
    assert_eq!(remarks[0].span.start, 4);
    assert!(remarks[0].message.contains("size"));
}
