//! Avatar files: the shipped avatars, located errors, missing-site warnings, atomic save.

use signloom::avatar::{self, AvatarError, AvatarLibrary, AvatarSource, BUILT_IN, load_source};
use std::path::PathBuf;

fn default_text() -> &'static str {
    BUILT_IN[0].1
}

fn invalid(text: &str) -> (String, usize, String, String) {
    match avatar::parse(text, "test.toml") {
        Err(AvatarError::Invalid {
            file,
            line,
            field,
            message,
        }) => (file, line, field, message),
        Err(other) => panic!("expected a located error, got {other}"),
        Ok(_) => panic!("expected an error"),
    }
}

fn line_containing(text: &str, needle: &str) -> usize {
    text.lines()
        .position(|l| l.contains(needle))
        .expect("needle present")
        + 1
}

#[test]
fn shipped_avatars_load_without_warnings_and_differ_in_proportions() {
    assert_eq!(BUILT_IN[0].0, "default");
    let mut heights = Vec::new();
    for (name, _) in BUILT_IN {
        let loaded = load_source(&AvatarSource::BuiltIn(name)).unwrap();
        assert!(loaded.warnings.is_empty(), "{name}: {:?}", loaded.warnings);
        assert_eq!(loaded.avatar.name, name);
        heights.push(loaded.avatar.measurements);
    }
    let (adult, compact) = (heights[0], heights[1]);
    assert!(compact.height < adult.height - 0.15);
    assert!(compact.hand_length < adult.hand_length - 0.02);
    assert!(compact.hand_breadth < adult.hand_breadth);
}

#[test]
fn shipped_site_tables_are_their_measurements_derivation() {
    // The shipped files list every site; they must be what the measurements derive (to the
    // 0.1 mm the files are written with), i.e. regenerated with `signloom avatar derive`
    // whenever the derivation changes.
    for (name, _) in BUILT_IN {
        let avatar = load_source(&AvatarSource::BuiltIn(name)).unwrap().avatar;
        let derived = avatar.rederived();
        assert_eq!(avatar.sites.len(), derived.sites.len(), "{name}");
        for (file_site, fresh) in avatar.sites.iter().zip(derived.sites.iter()) {
            assert_eq!(file_site.name, fresh.name);
            assert_eq!(file_site.parent, fresh.parent, "{name}: {}", fresh.name);
            assert!(
                file_site.offset.distance(fresh.offset) < 1e-4,
                "{name}: {} offset",
                fresh.name
            );
            assert!(
                file_site.normal.distance(fresh.normal) < 1e-3,
                "{name}: {} normal",
                fresh.name
            );
        }
    }
}

#[test]
fn a_bad_parent_joint_names_file_line_site_and_joint() {
    let text = default_text().replace(
        "chin = { parent = \"skullbase\"",
        "chin = { parent = \"skul\"",
    );
    let (file, line, field, message) = invalid(&text);
    assert_eq!(file, "test.toml");
    assert_eq!(line, line_containing(&text, "chin = { parent = \"skul\""));
    assert_eq!(field, "sites.chin.parent");
    assert!(
        message.contains("site `chin`: parent joint `skul` is not a joint of this skeleton"),
        "{message}"
    );
    assert!(message.contains("did you mean `skullbase`"), "{message}");
    let shown = avatar::parse(&text, "avatars/x.toml")
        .unwrap_err()
        .to_string();
    assert!(
        shown.starts_with(&format!("avatars/x.toml:{line}: ")),
        "{shown}"
    );
}

#[test]
fn a_bad_number_names_the_measurement() {
    let text = default_text().replace("forearm = 0.2696", "forearm = \"long\"");
    let (_, line, field, message) = invalid(&text);
    assert_eq!(line, line_containing(&text, "forearm = \"long\""));
    assert_eq!(field, "measurements.forearm");
    assert!(message.contains("measurements.forearm"), "{message}");

    let text = default_text().replace("forearm = 0.2696", "forearm = -0.27");
    let (_, line, field, message) = invalid(&text);
    assert_eq!(line, line_containing(&text, "forearm = -0.27"));
    assert_eq!(field, "measurements.forearm");
    assert!(message.contains("outside the plausible range"), "{message}");

    let text = default_text().replace("height = 1.7504", "height = 175.04");
    let (_, _, field, message) = invalid(&text);
    assert_eq!(field, "measurements.height");
    assert!(message.contains("metres"), "{message}");
}

#[test]
fn a_bad_site_value_names_the_site_field() {
    let original = default_text()
        .lines()
        .find(|l| l.starts_with("nose = "))
        .unwrap();
    let broken = original.replacen("offset = [", "offset = [\"x\", ", 1);
    let text = default_text().replace(original, &broken);
    let (_, line, field, _) = invalid(&text);
    assert_eq!(line, line_containing(&text, &broken));
    assert_eq!(field, "sites.nose.offset");

    let far = original
        .replacen("offset = [", "offset = [3.0, ", 1)
        .replacen(", ", ",", 0);
    let far = regex_free_three(&far);
    let text = default_text().replace(original, &far);
    let (_, line, field, message) = invalid(&text);
    assert_eq!(line, line_containing(&text, &far));
    assert_eq!(field, "sites.nose.offset");
    assert!(message.contains("site `nose`"), "{message}");
}

/// Replaces a site line's offset by one 3 m away (keeping three components).
fn regex_free_three(line: &str) -> String {
    let start = line.find("offset = [").unwrap() + "offset = [".len();
    let end = start + line[start..].find(']').unwrap();
    format!("{}3.0, 0.0, 0.0{}", &line[..start], &line[end..])
}

#[test]
fn an_unknown_field_is_an_error_not_ignored() {
    let text = default_text().replace("forearm = 0.2696", "forearm = 0.2696\nforarm = 0.3");
    let (_, line, field, message) = invalid(&text);
    assert_eq!(line, line_containing(&text, "forarm"));
    assert_eq!(field, "measurements.forarm");
    assert!(message.contains("unknown field `forarm`"), "{message}");

    let text = default_text().replace(
        "normal = [0.0, 1.0, 0.0] }",
        "normal = [0.0, 1.0, 0.0], size = 2 }",
    );
    let (_, _, field, message) = invalid(&text);
    assert!(
        field.starts_with("sites.") && field.ends_with(".size"),
        "{field}"
    );
    assert!(message.contains("unknown field `size`"), "{message}");
}

#[test]
fn a_missing_site_is_derived_with_a_warning() {
    let text: String = default_text()
        .lines()
        .filter(|l| !l.starts_with("chin_left_at = ") && !l.starts_with("r_digit2_tip = "))
        .map(|l| format!("{l}\n"))
        .collect();
    let loaded = avatar::parse(&text, "partial.toml").unwrap();
    let messages: Vec<String> = loaded.warnings.iter().map(|w| w.to_string()).collect();
    assert_eq!(messages.len(), 2, "{messages:?}");
    assert_eq!(
        messages[0],
        "partial.toml: warning: site `chin_left_at` is missing; using the default derived from the measurements"
    );
    assert!(messages[1].contains("`r_digit2_tip` is missing"));
    let full = avatar::parse(default_text(), "full.toml").unwrap().avatar;
    let site = loaded
        .avatar
        .site("chin_left_at")
        .expect("derived default present");
    assert!(
        site.offset
            .distance(full.site("chin_left_at").unwrap().offset)
            < 1e-4
    );
}

#[test]
fn a_file_with_measurements_only_gets_every_site_derived_and_reported() {
    let text = "name = \"bare\"\n[measurements]\nheight = 1.8\nshoulder_width = 0.41\ntorso_depth = 0.25\nupper_arm = 0.31\nforearm = 0.28\nhand_length = 0.2\nhand_breadth = 0.08\nhead_width = 0.16\nhead_height = 0.235\nhead_depth = 0.2\n";
    let loaded = avatar::parse(text, "bare.toml").unwrap();
    assert_eq!(loaded.warnings.len(), loaded.avatar.sites.len());
    assert!(loaded.avatar.sites.len() >= 300);
}

#[test]
fn a_custom_site_is_kept_and_a_likely_typo_is_flagged() {
    let text = format!(
        "{}moustache = {{ parent = \"skullbase\", offset = [0.0, -0.04, 0.09], normal = [0.0, 0.0, 1.0] }}\nchin_lef_at = {{ parent = \"skullbase\", offset = [0.02, -0.08, 0.05], normal = [0.0, 0.0, 1.0] }}\n",
        default_text()
    );
    let loaded = avatar::parse(&text, "custom.toml").unwrap();
    assert!(loaded.avatar.site("moustache").is_some());
    assert!(loaded.avatar.site("chin_lef_at").is_some());
    assert_eq!(loaded.warnings.len(), 1, "{:?}", loaded.warnings);
    assert!(
        loaded.warnings[0]
            .message
            .contains("did you mean `chin_left_at`")
    );
    assert_eq!(
        loaded.warnings[0].line,
        Some(line_containing(&text, "chin_lef_at"))
    );
}

#[test]
fn save_is_atomic_and_round_trips() {
    let directory = tempfile::tempdir().unwrap();
    let path = directory.path().join("calibrated.toml");
    let mut avatar = avatar::parse(default_text(), "default").unwrap().avatar;
    // Calibrate one site by hand, as the editor will.
    let mut sites: Vec<avatar::Site> = avatar.sites.iter().cloned().collect();
    sites[0].offset.z += 0.0123;
    avatar.sites = avatar::SiteTable::new(sites);
    avatar.name = "calibrated \"quoted\"".into();
    std::fs::write(&path, "old contents").unwrap();
    avatar::save(&avatar, &path).unwrap();
    let again = avatar::load(&path).unwrap();
    assert!(again.warnings.is_empty(), "{:?}", again.warnings);
    assert_eq!(again.avatar, avatar, "load(save(a)) == a");
    // Saving again writes the very same bytes.
    let first = std::fs::read_to_string(&path).unwrap();
    avatar::save(&again.avatar, &path).unwrap();
    assert_eq!(std::fs::read_to_string(&path).unwrap(), first);
    // No temporary file is left behind.
    let names: Vec<PathBuf> = std::fs::read_dir(directory.path())
        .unwrap()
        .map(|e| e.unwrap().path())
        .collect();
    assert_eq!(names, vec![path.clone()]);
    // Writing into a missing directory fails with the path in the message, and leaves nothing.
    let nowhere = directory.path().join("missing").join("x.toml");
    let error = avatar::save(&avatar, &nowhere).unwrap_err().to_string();
    assert!(
        error.contains("x.toml") && error.contains("cannot write"),
        "{error}"
    );
}

#[test]
fn names_and_paths_resolve_through_the_library() {
    let directory = tempfile::tempdir().unwrap();
    let library = AvatarLibrary {
        directories: vec![directory.path().to_path_buf()],
    };
    assert_eq!(
        library.resolve(None).unwrap(),
        AvatarSource::BuiltIn("default")
    );
    assert_eq!(
        library.resolve(Some("compact")).unwrap(),
        AvatarSource::BuiltIn("compact")
    );
    // A user's file of the same name wins over the built-in one.
    let mine = directory.path().join("compact.toml");
    std::fs::write(&mine, BUILT_IN[1].1).unwrap();
    assert_eq!(
        library.resolve(Some("compact")).unwrap(),
        AvatarSource::File(mine)
    );
    assert_eq!(
        library.resolve(Some("elsewhere/me.toml")).unwrap(),
        AvatarSource::File(PathBuf::from("elsewhere/me.toml"))
    );
    let error = library.resolve(Some("nobody")).unwrap_err().to_string();
    assert!(
        error.contains("no avatar named `nobody`") && error.contains("compact, default"),
        "{error}"
    );
    let error = library
        .load(Some("elsewhere/me.toml"))
        .unwrap_err()
        .to_string();
    assert!(
        error.contains("elsewhere/me.toml") && error.contains("cannot read"),
        "{error}"
    );
}

mod robustness {
    use proptest::prelude::*;
    use signloom::avatar::{self, BUILT_IN};

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(64))]

        /// Whatever a hand edit does to an avatar file, loading gives an avatar or a located
        /// error — never a panic.
        #[test]
        fn any_edit_loads_or_gives_a_located_error(cut in 0usize..20_000, insert in "[ -~\n]{0,12}") {
            let text = BUILT_IN[0].1;
            let cut = text.char_indices().map(|(i, _)| i).find(|&i| i >= cut.min(text.len() - 1)).unwrap_or(0);
            let mut end = (cut + insert.len()).min(text.len());
            while !text.is_char_boundary(end) {
                end += 1;
            }
            let edited = format!("{}{}{}", &text[..cut], insert, &text[end..]);
            match avatar::parse(&edited, "edited.toml") {
                Ok(loaded) => prop_assert!(loaded.avatar.sites.len() >= 300),
                Err(avatar::AvatarError::Invalid { line, file, .. }) => {
                    prop_assert_eq!(file, "edited.toml");
                    prop_assert!(line >= 1 && line <= edited.lines().count() + 1);
                }
                Err(other) => prop_assert!(false, "unexpected error kind: {}", other),
            }
        }
    }
}
