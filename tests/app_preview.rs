//! The live preview driven through egui_kittest (no rendering): the transport moves the
//! playhead, an edit re-synthesizes at once, an error keeps the last animation and says so,
//! a synthesis warning's click moves the playhead, and another panel can make the preview
//! play a sequence of signs.

use egui::Key;
use egui_kittest::Harness;
use egui_kittest::kittest::Queryable;
use signloom::app::preview::{Freshness, PreviewSource};
use signloom::app::{EditorApp, EditorOptions, Session, WINDOW_SIZE};
use signloom::phonology::SignSpec;

/// A sign with a movement: flat hand, fingers up, palm left, at the chest, moving out.
const MOVING: &str = "MOVING\thamflathand,hamextfingeru,hampalml,hamchest,hammoveo\n";
/// The same sign with its orientation relative to the movement, which the performer does
/// not perform (it says so, on the `hamorirelative` symbol, at the posture's time).
const RELATIVE: &str =
    "RELATIVE\thamflathand,hamextfingeru,hamorirelative,hampalml,hamchest,hammoveo\n";

fn editor(text: &str) -> Harness<'static, EditorApp> {
    let session = Session::from_text(text, None);
    let mut harness = Harness::builder()
        .with_size(WINDOW_SIZE)
        .build_eframe(move |cc| EditorApp::new(&cc.egui_ctx, session, EditorOptions::default()));
    harness.run();
    harness
}

fn playhead(harness: &Harness<'_, EditorApp>) -> f32 {
    harness.state().preview().transport().time()
}

fn duration(harness: &Harness<'_, EditorApp>) -> f32 {
    harness
        .state()
        .preview()
        .performance()
        .animation()
        .duration()
}

/// Where the right index fingertip is when the sign's last movement ends (before the hands
/// go back to rest).
fn final_fingertip(harness: &Harness<'_, EditorApp>) -> glam::Vec3 {
    let app = harness.state();
    let avatar = app.current_avatar().avatar();
    let animation = app.preview().performance().animation();
    let end = animation.signs.last().expect("the sign is timed").end;
    let world = avatar.skeleton.forward_kinematics(&animation.sample(end));
    let tip = avatar
        .skeleton
        .end_sites()
        .iter()
        .position(|s| s.name == "r_carpal_distal_phalanx_2_tip")
        .unwrap();
    world.end_sites[tip]
}

fn click(harness: &mut Harness<'_, EditorApp>, label: &str) {
    harness.get_by_label(label).click();
    harness.run();
}

#[test]
fn the_transport_steps_plays_pauses_and_scrubs_the_playhead() {
    let mut harness = editor(MOVING);
    assert!(duration(&harness) > 0.3, "the sign is performed");
    let fps = harness.state().preview().performance().animation().fps();
    assert_eq!(playhead(&harness), 0.0);
    click(&mut harness, "Frame >|");
    assert!((playhead(&harness) - 1.0 / fps).abs() < 1e-5);
    click(&mut harness, "|< Frame");
    assert_eq!(playhead(&harness), 0.0);

    harness.get_by_label("Play").click();
    harness.run_steps(10);
    assert!(harness.state().preview().transport().is_playing());
    let played = playhead(&harness);
    assert!(
        played > 0.05,
        "ten frames of playing moved the playhead to {played}"
    );
    harness.get_by_label("Pause").click();
    harness.run();
    let paused = playhead(&harness);
    harness.run_steps(5);
    assert_eq!(playhead(&harness), paused, "paused means still");

    // A click three quarters along the timeline puts the playhead there.
    let timeline = harness.get_by_label("Timeline").rect();
    let at = egui::pos2(
        timeline.left() + 0.75 * timeline.width(),
        timeline.center().y,
    );
    harness.hover_at(at);
    harness.drag_at(at);
    harness.drop_at(at);
    harness.run();
    let expected = 0.75 * duration(&harness);
    assert!(
        (playhead(&harness) - expected).abs() < 0.05,
        "{} vs {expected}",
        playhead(&harness)
    );
}

#[test]
fn space_plays_and_pauses_once_the_notation_field_is_left() {
    let mut harness = editor(MOVING);
    // In the notation field Space belongs to typing: nothing plays.
    harness.key_press(Key::Space);
    harness.run();
    assert!(!harness.state().preview().transport().is_playing());
    click(&mut harness, "3D preview");
    harness.key_press(Key::Space);
    harness.run_steps(3);
    assert!(harness.state().preview().transport().is_playing());
    harness.key_press(Key::Space);
    harness.run();
    assert!(!harness.state().preview().transport().is_playing());
}

#[test]
fn an_edit_re_synthesizes_at_once_and_an_error_keeps_the_last_animation() {
    let mut harness = editor("STILL\thamflathand,hamextfingeru,hampalml,hamchest\n");
    let still = (duration(&harness), final_fingertip(&harness));
    assert_eq!(
        harness.state().preview().performance().freshness(),
        Freshness::Current
    );
    // Typing a movement at the end of the sign: the animation changes in the same frame.
    // (The movement symbols are further down the palette than the window shows.)
    harness.get_by_label("hammoveo").click_accesskit();
    harness.run();
    let moved = (duration(&harness), final_fingertip(&harness));
    assert!(
        moved.0 > still.0 + 0.1 || moved.1.distance(still.1) > 0.05,
        "{still:?} -> {moved:?}"
    );
    assert!(
        moved.1.z > still.1.z + 0.05,
        "the hand ends further out: {moved:?}"
    );
    // A handshape after the movement makes the sign unperformable: the last animation stays,
    // with a note.
    let generation = harness.state().preview().performance().generation();
    click(&mut harness, "hamflathand");
    assert_eq!(
        harness
            .state()
            .session()
            .current()
            .analysis()
            .count(signloom::notation::Severity::Error),
        1
    );
    assert!(matches!(
        harness.state().preview().performance().freshness(),
        Freshness::Stale(1)
    ));
    assert_eq!(
        harness.state().preview().performance().generation(),
        generation
    );
    assert!(
        harness
            .query_by_label_contains("showing the last version that could be performed")
            .is_some()
    );
}

#[test]
fn another_panel_can_play_a_sequence_of_signs() {
    let mut harness = editor(MOVING);
    let spec = |text: &str| {
        let parsed = signloom::notation::parse(&signloom::notation::names::from_names(text).text);
        signloom::phonology::lower::lower_parsed("", &parsed).0
    };
    let sequence: Vec<(String, SignSpec)> = vec![
        (
            "ONE".into(),
            spec("hamflathand,hamextfingeru,hampalml,hamchest,hammoveo"),
        ),
        (
            "TWO".into(),
            spec("hamfist,hamextfingeru,hampalml,hamshoulders"),
        ),
    ];
    harness
        .state_mut()
        .set_preview_source(PreviewSource::Sequence(sequence));
    harness.run_steps(2);
    let animation = harness.state().preview().performance().animation();
    let glosses: Vec<&str> = animation.signs.iter().map(|s| s.gloss.as_str()).collect();
    assert_eq!(glosses, ["ONE", "TWO"]);
    assert!(animation.signs[1].start >= animation.signs[0].end);
    assert!(
        harness
            .query_by_label_contains("Playing a sequence of 2 signs")
            .is_some()
    );
}

#[test]
fn hovering_a_site_dot_names_the_site() {
    let mut harness = editor(MOVING);
    harness.state_mut().preview_overlays_mut().sites = true;
    harness.run();
    let view = harness.get_by_label("3D preview").rect();
    let camera = harness
        .state()
        .preview()
        .camera()
        .expect("the view was shown");
    let nose = {
        let app = harness.state();
        let avatar = app.current_avatar().avatar();
        let world = avatar
            .skeleton
            .forward_kinematics(&app.preview().performance().animation().sample(0.0));
        avatar.site("nose").unwrap().world(&world).0
    };
    let ndc = camera
        .view_projection(view.width() / view.height())
        .project_point3(nose);
    let at = egui::pos2(
        view.left() + (ndc.x + 1.0) * 0.5 * view.width(),
        view.top() + (1.0 - ndc.y) * 0.5 * view.height(),
    );
    harness.hover_at(at);
    harness.run();
    let hovered = harness.state().preview().hovered_site().map(str::to_owned);
    assert!(
        hovered
            .as_deref()
            .is_some_and(|name| name.starts_with("nose")),
        "{hovered:?}"
    );
    // Away from the body, no site.
    harness.hover_at(view.left_top() + egui::vec2(5.0, 5.0));
    harness.run();
    assert_eq!(harness.state().preview().hovered_site(), None);
}

#[test]
fn clicking_a_synthesis_warning_moves_the_playhead_to_it_and_selects_its_symbols() {
    let mut harness = editor(RELATIVE);
    let warning = harness
        .state()
        .preview()
        .performance()
        .animation()
        .warnings
        .iter()
        .find(|w| w.time.is_some_and(|t| t > 0.0) && w.span.is_some())
        .cloned()
        .expect("the relative orientation is reported at a time, on its symbol");
    let label = format!("{}: {}", warning.kind.as_str(), warning.message);
    harness
        .query_by(|node| node.label().is_some_and(|l| l.ends_with(&label)))
        .expect("the warning is listed")
        .click();
    harness.run();
    assert!((playhead(&harness) - warning.time.unwrap()).abs() < 1e-5);
    assert!(!harness.state().preview().transport().is_playing());
    let span = warning.span.unwrap();
    let selection = harness.state().session().current().selection().symbols();
    assert_eq!(selection, span.start..span.end);
}
