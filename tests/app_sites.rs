//! Interaction tests of site calibration in the editor, driven through egui_kittest on the
//! built-in avatars: pick an avatar, find and select a site (the preview's highlight), edit and
//! nudge it, undo, revert, save as a new avatar, and the unsaved-edits question.

use egui::{Key, Modifiers, ViewportEvent, ViewportId};
use egui_kittest::Harness;
use egui_kittest::kittest::{NodeT, Queryable};
use glam::Vec3;
use signloom::app::{EditorApp, EditorOptions, Session, WINDOW_SIZE};
use signloom::avatar::{self, AvatarLibrary, AvatarSource};

/// The editor with the sites panel open and only the built-in avatars in its library.
fn editor() -> Harness<'static, EditorApp> {
    let mut harness = Harness::builder()
        .with_size(WINDOW_SIZE)
        .build_eframe(|cc| {
            let mut app = EditorApp::new(&cc.egui_ctx, Session::new(), EditorOptions::default())
                .with_avatar_library(AvatarLibrary::default());
            app.show_sites_panel(true);
            app
        });
    harness.run();
    harness
}

/// Clicks the widget labelled `label`, taking the pointer away first so that the tooltip of
/// the previously clicked button (the nudge buttons have one) is gone and does not catch the
/// click.
fn click(harness: &mut Harness<'_, EditorApp>, label: &str) {
    harness.remove_cursor();
    harness.run();
    harness.get_by_label(label).click();
    harness.run();
}

/// Finds `site` with the panel's search and selects it in the list.
fn select_site(harness: &mut Harness<'_, EditorApp>, site: &str) {
    click(harness, "Find site");
    harness.get_by_label("Find site").type_text(site);
    harness.run();
    click(harness, site);
}

fn offset_of(harness: &Harness<'_, EditorApp>, site: &str) -> Vec3 {
    harness
        .state()
        .current_avatar()
        .site(site)
        .expect("a site of the avatar")
        .offset
}

#[test]
fn selecting_a_site_in_the_list_highlights_it() {
    let mut harness = editor();
    assert_eq!(harness.state().current_avatar().highlighted_site(), None);
    select_site(&mut harness, "nose");
    assert_eq!(
        harness.state().current_avatar().highlighted_site(),
        Some("nose")
    );
    assert!(harness.query_by_label("Site nose").is_some());
    // Searching by parent joint lists the sites that joint carries.
    harness.get_by_label("Find site").focus();
    harness.key_press_modifiers(Modifiers::COMMAND, Key::A);
    harness
        .get_by_label("Find site")
        .type_text("r_carpal_distal_interphalangeal_2");
    harness.run();
    click(&mut harness, "r_digit2_tip");
    assert_eq!(
        harness.state().current_avatar().highlighted_site(),
        Some("r_digit2_tip")
    );
    assert!(harness.query_by_label("nose").is_none());
}

#[test]
fn nudging_a_site_moves_it_bumps_the_revision_and_revert_restores_it() {
    let mut harness = editor();
    select_site(&mut harness, "chin");
    let before = offset_of(&harness, "chin");
    let revision = harness.state().current_avatar().revision();
    click(&mut harness, "nudge z +5 mm");
    click(&mut harness, "nudge x −1 mm");
    let moved = offset_of(&harness, "chin") - before;
    assert!(
        (moved - Vec3::new(-0.001, 0.0, 0.005)).length() < 1e-6,
        "{moved}"
    );
    let current = harness.state().current_avatar();
    assert!(current.revision() >= revision + 2);
    assert!(current.is_modified() && current.is_site_modified("chin"));
    assert!(
        harness.query_by_label("chin *").is_some(),
        "the list marks the edited site"
    );
    click(&mut harness, "Revert site");
    assert_eq!(offset_of(&harness, "chin"), before);
    assert!(!harness.state().current_avatar().is_modified());
}

#[test]
fn ctrl_z_in_the_sites_panel_undoes_the_site_edit_not_the_sign() {
    let mut harness = editor();
    click(&mut harness, "Palette");
    click(&mut harness, "hamflathand");
    click(&mut harness, "Sites");
    select_site(&mut harness, "nose");
    let before = offset_of(&harness, "nose");
    click(&mut harness, "nudge y +1 mm");
    assert_ne!(offset_of(&harness, "nose"), before);
    harness.key_press_modifiers(Modifiers::COMMAND, Key::Z);
    harness.run();
    assert_eq!(offset_of(&harness, "nose"), before);
    assert_eq!(
        harness.state().session().current().text().chars().count(),
        1
    );
    click(&mut harness, "Redo");
    assert_ne!(offset_of(&harness, "nose"), before);
}

#[test]
fn changing_the_parent_joint_keeps_the_site_in_place() {
    let mut harness = editor();
    select_site(&mut harness, "nose");
    let skeleton = harness.state().current_avatar().avatar().skeleton.clone();
    let rest = |harness: &Harness<'_, EditorApp>| {
        harness
            .state()
            .current_avatar()
            .site("nose")
            .unwrap()
            .rest_position(&skeleton)
    };
    let before = rest(&harness);
    click(&mut harness, "Parent joint");
    click(&mut harness, "vc2");
    let site = harness
        .state()
        .current_avatar()
        .site("nose")
        .unwrap()
        .clone();
    assert_eq!(skeleton.get(site.parent).name, "vc2");
    assert!((rest(&harness) - before).length() < 1e-6);
}

#[test]
fn save_as_new_avatar_writes_a_file_that_loads_back_equal() {
    let directory = tempfile::tempdir().unwrap();
    let path = directory.path().join("my-signer.toml");
    let mut harness = editor();
    select_site(&mut harness, "r_digit2_tip");
    click(&mut harness, "nudge x +5 mm");
    harness.state_mut().save_avatar_as(&path);
    harness.run();
    let current = harness.state().current_avatar();
    assert!(!current.is_modified());
    assert_eq!(current.source(), &AvatarSource::File(path.clone()));
    let loaded = avatar::load(&path).expect("the saved avatar loads");
    assert!(loaded.warnings.is_empty(), "{:?}", loaded.warnings);
    assert_eq!(&loaded.avatar, current.avatar());
    assert_eq!(loaded.avatar.name, "my-signer");
    assert_eq!(
        avatar::to_toml(&loaded.avatar),
        std::fs::read_to_string(&path).unwrap()
    );
    // A file avatar saves in place, from the panel's button.
    click(&mut harness, "nudge y −5 mm");
    click(&mut harness, "Save avatar");
    let again = avatar::load(&path).unwrap().avatar;
    assert_eq!(&again, harness.state().current_avatar().avatar());
}

#[test]
fn a_built_in_avatar_offers_save_as_instead_of_overwriting() {
    let mut harness = editor();
    select_site(&mut harness, "chin");
    click(&mut harness, "nudge z +1 mm");
    assert!(
        harness
            .get_by_label("Save avatar")
            .accesskit_node()
            .is_disabled(),
        "Save is disabled for a built-in avatar"
    );
    assert!(
        !harness
            .get_by_label("Save as new avatar…")
            .accesskit_node()
            .is_disabled()
    );
}

#[test]
fn a_broken_avatar_file_gives_a_located_error_and_keeps_the_previous_avatar() {
    let directory = tempfile::tempdir().unwrap();
    let path = directory.path().join("broken.toml");
    let text = avatar::to_toml(&avatar::default_avatar());
    let broken = text.replacen("forearm = ", "forearm = \"long\" # ", 1);
    std::fs::write(&path, &broken).unwrap();
    let line = broken
        .lines()
        .position(|l| l.starts_with("forearm"))
        .unwrap()
        + 1;
    let mut harness = editor();
    select_site(&mut harness, "chin");
    click(&mut harness, "nudge z +1 mm");
    harness
        .state_mut()
        .request_avatar(AvatarSource::File(path.clone()));
    harness.run();
    // The calibration is unsaved: the editor asks first.
    click(&mut harness, "Discard");
    let located = format!("{}:{line}:", path.display());
    let problem = harness
        .state()
        .sites_panel()
        .problem()
        .expect("the loading error is shown")
        .to_owned();
    assert!(problem.starts_with(&located), "{problem}");
    assert_eq!(
        harness.query_all_by_label(&problem).count(),
        2,
        "shown in the status bar and in the sites panel"
    );
    let current = harness.state().current_avatar();
    assert_eq!(current.avatar().name, "default");
    assert!(current.is_site_modified("chin"), "the edits are kept too");
}

#[test]
fn the_picker_switches_avatars_and_asks_before_discarding_edits() {
    let mut harness = editor();
    click(&mut harness, "Current avatar");
    click(&mut harness, "compact");
    assert_eq!(harness.state().current_avatar().avatar().name, "compact");
    let compact_height = harness
        .state()
        .current_avatar()
        .avatar()
        .measurements
        .height;
    select_site(&mut harness, "chin");
    click(&mut harness, "nudge z +1 mm");
    click(&mut harness, "Current avatar");
    click(&mut harness, "default");
    assert!(harness.query_by_label("Unsaved changes").is_some());
    click(&mut harness, "Cancel");
    let current = harness.state().current_avatar();
    assert_eq!(current.avatar().measurements.height, compact_height);
    assert!(current.is_modified());
    click(&mut harness, "Current avatar");
    click(&mut harness, "default");
    click(&mut harness, "Discard");
    let current = harness.state().current_avatar();
    assert_eq!(current.avatar().name, "default");
    assert!(!current.is_modified());
    assert_eq!(current.highlighted_site(), Some("chin"));
}

#[test]
fn quitting_with_unsaved_site_edits_asks_first() {
    let mut harness = editor();
    select_site(&mut harness, "chin");
    click(&mut harness, "nudge z +1 mm");
    harness
        .input_mut()
        .viewports
        .entry(ViewportId::ROOT)
        .or_default()
        .events
        .push(ViewportEvent::Close);
    harness.run();
    assert!(
        harness
            .query_by_label_contains("discard the unsaved site edits of avatar default")
            .is_some()
    );
}

/// A file dropped on the window.
#[derive(Debug)]
struct Dropped(std::path::PathBuf);

impl egui::DroppedFile for Dropped {
    fn path(&self) -> &std::path::Path {
        &self.0
    }

    fn bytes(&self) -> Result<Vec<u8>, String> {
        std::fs::read(&self.0).map_err(|e| e.to_string())
    }
}

#[test]
fn dropping_an_avatar_file_on_the_window_switches_to_it() {
    let directory = tempfile::tempdir().unwrap();
    let path = directory.path().join("dropped.toml");
    let compact = avatar::load_source(&AvatarSource::BuiltIn("compact"))
        .unwrap()
        .avatar;
    avatar::save(&compact, &path).unwrap();
    let mut harness = editor();
    harness
        .input_mut()
        .dropped_files
        .push(std::sync::Arc::new(Dropped(path.clone())));
    harness.run();
    let current = harness.state().current_avatar();
    assert_eq!(current.source(), &AvatarSource::File(path));
    assert_eq!(current.avatar(), &compact);
    assert_eq!(
        harness.state().session().signs().len(),
        1,
        "not opened as signs"
    );
}

#[test]
fn typing_an_offset_and_a_tilt_edits_the_site() {
    let mut harness = editor();
    select_site(&mut harness, "chin");
    let revision = harness.state().current_avatar().revision();
    harness
        .get_by_label("offset y (mm)")
        .set_value_accesskit(-90.0);
    harness.run();
    harness.get_by_label("tilt").set_value_accesskit(-30.0);
    harness.run();
    let current = harness.state().current_avatar();
    let site = current.site("chin").unwrap();
    assert!((site.offset.y - -0.090).abs() < 1e-6, "{}", site.offset);
    assert!((site.normal.y - (-30f32).to_radians().sin()).abs() < 1e-5);
    assert!((site.normal.length() - 1.0).abs() < 1e-6);
    assert!(current.revision() >= revision + 2);
}

/// The index fingertip touching the nose: `finger2` hand pointing at the signer, palm down,
/// at the nose, touching.
const TOUCH_NOSE: &str = "hamfinger2,hamextfingeri,hampalmd,hamnose,hamtouch";

/// Where the synthesis puts the right index fingertip of [`TOUCH_NOSE`] on `avatar`.
fn touch_nose_fingertip(avatar: &signloom::avatar::Avatar) -> Vec3 {
    use signloom::synth::{Side, place::Placer};
    let text = signloom::notation::names::from_names(TOUCH_NOSE).text;
    let parsed = signloom::notation::parse(&text);
    assert!(parsed.is_ok(), "{:?}", parsed.diagnostics);
    let spec = signloom::phonology::lower_parsed("NOSE", &parsed).0;
    let manual = spec.manual.as_ref().expect("a manual part");
    let mut placer = Placer::new(avatar, Side::Right).expect("the avatar's arms");
    let resolved = placer.resolve(avatar, None, &manual.posture, &manual.flags);
    assert!(resolved.dominant.label.contains("digit2_tip"));
    let mut pose = signloom::avatar::Pose::rest(&avatar.skeleton);
    let warnings = placer.write_pose(avatar, &resolved, &mut pose);
    assert!(warnings.is_empty(), "{warnings:?}");
    let world = avatar.skeleton.forward_kinematics(&pose);
    world.point(resolved.dominant.hand_joint, resolved.dominant.hand_offset)
}

#[test]
fn moving_the_nose_site_moves_the_fingertip_of_a_touch_nose_posture() {
    for name in ["default", "compact"] {
        let mut harness = editor();
        if name != "default" {
            click(&mut harness, "Current avatar");
            click(&mut harness, name);
        }
        let before = touch_nose_fingertip(harness.state().current_avatar().avatar());
        select_site(&mut harness, "nose");
        click(&mut harness, "nudge z +5 mm");
        click(&mut harness, "nudge y −5 mm");
        click(&mut harness, "nudge x +1 mm");
        let edited = harness.state().current_avatar().avatar();
        let nose = edited.site("nose").unwrap().rest_position(&edited.skeleton);
        let after = touch_nose_fingertip(edited);
        let moved = after - before;
        // The skull base is at rest in this posture, so its frame is the world's.
        assert!(
            (moved - Vec3::new(0.001, -0.005, 0.005)).length() < 1e-3,
            "{name}: the fingertip moved {moved} m"
        );
        assert!(
            after.distance(nose) < 1e-3,
            "{name}: the fingertip is on the moved nose"
        );
    }
}

#[test]
fn arrow_keys_nudge_the_selected_site_while_the_panel_is_active() {
    let mut harness = editor();
    select_site(&mut harness, "chin");
    let before = offset_of(&harness, "chin");
    harness.key_press(Key::ArrowRight);
    harness.key_press_modifiers(Modifiers::SHIFT, Key::ArrowUp);
    harness.key_press(Key::PageDown);
    harness.run();
    let moved = offset_of(&harness, "chin") - before;
    assert!(
        (moved - Vec3::new(0.001, 0.005, -0.001)).length() < 1e-6,
        "{moved}"
    );
    // Each key press is its own undo step.
    harness.key_press_modifiers(Modifiers::COMMAND, Key::Z);
    harness.run();
    let moved = offset_of(&harness, "chin") - before;
    assert!(
        (moved - Vec3::new(0.001, 0.005, 0.0)).length() < 1e-6,
        "{moved}"
    );
    // Typing in the search box moves its caret, not the site.
    click(&mut harness, "Find site");
    let typed = offset_of(&harness, "chin");
    harness.key_press(Key::ArrowLeft);
    harness.run();
    assert_eq!(offset_of(&harness, "chin"), typed);
}

#[test]
fn a_parent_joint_too_far_from_the_site_is_refused_with_the_reason() {
    let mut harness = editor();
    select_site(&mut harness, "headtop");
    let before = harness
        .state()
        .current_avatar()
        .site("headtop")
        .unwrap()
        .clone();
    click(&mut harness, "Parent joint");
    click(&mut harness, "humanoid_root");
    let problem = harness
        .state()
        .sites_panel()
        .problem()
        .expect("the refusal is shown")
        .to_owned();
    assert!(
        problem.contains("headtop") && problem.contains("humanoid_root"),
        "{problem}"
    );
    assert!(harness.query_by_label(&problem).is_some());
    let current = harness.state().current_avatar();
    assert_eq!(current.site("headtop"), Some(&before));
    assert!(!current.is_modified());
    // The next edit that succeeds clears it.
    click(&mut harness, "nudge z +1 mm");
    assert_eq!(harness.state().sites_panel().problem(), None);
}

/// The preview's nose target of the performed [`TOUCH_NOSE`] sign: where the target is, and
/// where the notated hand part (the index fingertip) is at the target's time.
fn performed_touch(harness: &Harness<'_, EditorApp>) -> (Vec3, Vec3) {
    let app = harness.state();
    let avatar = app.current_avatar().avatar();
    let animation = app.preview().performance().animation();
    let target = animation
        .targets
        .iter()
        .find(|target| target.label.contains("nose"))
        .expect("a nose target");
    let world = avatar
        .skeleton
        .forward_kinematics(&animation.sample(target.time));
    (
        target.position,
        world.point(target.hand_joint, target.hand_offset),
    )
}

#[test]
fn editing_the_nose_site_changes_the_pose_the_preview_performs() {
    let session = Session::from_text(&format!("NOSE\t{TOUCH_NOSE}\n"), None);
    let mut harness = Harness::builder()
        .with_size(WINDOW_SIZE)
        .build_eframe(|cc| {
            let mut app = EditorApp::new(&cc.egui_ctx, session, EditorOptions::default())
                .with_avatar_library(AvatarLibrary::default());
            app.show_sites_panel(true);
            app
        });
    harness.run();
    let (target_before, tip_before) = performed_touch(&harness);
    select_site(&mut harness, "nose");
    click(&mut harness, "nudge z +5 mm");
    let (target_after, tip_after) = performed_touch(&harness);
    let forward = Vec3::new(0.0, 0.0, 0.005);
    assert!(
        (target_after - target_before - forward).length() < 1e-4,
        "the performed target follows the nose: {}",
        target_after - target_before
    );
    // The performer is re-run with the edited avatar: the pose at the target changes. How
    // closely the fingertip follows is the performer's accuracy, checked on the placer in
    // `moving_the_nose_site_moves_the_fingertip_of_a_touch_nose_posture`.
    assert!(
        tip_after.distance(tip_before) > 1e-3,
        "the performed pose changes: the fingertip moved {}",
        tip_after - tip_before
    );
}
