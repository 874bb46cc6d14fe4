//! Significant sites, the HamNoSys-location mapping and the neutral-space grid, on both
//! shipped avatars.

use glam::Vec3;
use signloom::avatar::{
    Avatar, AvatarSource, BUILT_IN, BodyLocation, Distance, Lateral, Measurements, NEUTRAL_HEIGHTS,
    Pose, Side, load_source, site_names,
};
use signloom::notation::symbols::{self, Category};

/// How much further the hand reaches when the clavicle protracts (20–25° × 0.12 m).
const CLAVICLE_REACH_M: f32 = 0.05;

fn shipped() -> Vec<Avatar> {
    BUILT_IN
        .iter()
        .map(|(name, _)| {
            let loaded = load_source(&AvatarSource::BuiltIn(name)).expect("shipped avatars load");
            assert!(loaded.warnings.is_empty(), "{name}: {:?}", loaded.warnings);
            loaded.avatar
        })
        .collect()
}

fn rest(avatar: &Avatar, site: &str) -> Vec3 {
    avatar
        .site(site)
        .unwrap_or_else(|| panic!("{} has no site {site}", avatar.name))
        .rest_position(&avatar.skeleton)
}

/// The gestural location word of a HamNoSys location symbol (`hamchin` → `chin`,
/// `hamfingertip` → `tip`).
fn location_word(symbol_name: &str) -> String {
    let word = symbol_name.trim_start_matches("ham").to_lowercase();
    word.strip_prefix("finger")
        .map(str::to_string)
        .unwrap_or(word)
}

#[test]
fn every_hamnosys_location_and_side_maps_to_a_site_on_both_avatars() {
    let sides = [
        None,
        Some("left_beside"),
        Some("left_at"),
        Some("right_at"),
        Some("right_beside"),
    ];
    let surfaces = [
        None,
        Some("palmar"),
        Some("dorsal"),
        Some("radial"),
        Some("ulnar"),
    ];
    for avatar in shipped() {
        let mut resolved = 0;
        for symbol in symbols::all() {
            let word = location_word(symbol.name);
            match symbol.category {
                Category::LocationHead | Category::LocationBody => {
                    if matches!(word.as_str(), "lrbeside" | "lrat" | "neutralspace") {
                        continue; // side modifiers; neutral space is the grid
                    }
                    for side in sides {
                        let sites = avatar.resolve_sites(Some(&word), side, None, Side::Right);
                        assert!(sites.is_ok(), "{}: {word} {side:?}: {sites:?}", avatar.name);
                        resolved += 1;
                    }
                }
                Category::LocationArm => {
                    for limb in Side::BOTH {
                        for side in surfaces {
                            if word == "elbowinside" && side.is_some_and(|s| s != "palmar") {
                                continue;
                            }
                            let sites = avatar.resolve_sites(Some(&word), side, None, limb);
                            assert!(sites.is_ok(), "{}: {word} {side:?}: {sites:?}", avatar.name);
                            resolved += 1;
                        }
                    }
                }
                Category::LocationHand => {
                    for limb in Side::BOTH {
                        let sites = avatar.resolve_sites(Some(&word), None, None, limb);
                        assert!(sites.is_ok(), "{}: {word}: {sites:?}", avatar.name);
                        resolved += 1;
                    }
                }
                Category::FingerPart if symbol.meaning.starts_with("Finger part") => {
                    for limb in Side::BOTH {
                        for digit in ["1", "2", "3", "4", "5", "23"] {
                            for side in [
                                None,
                                Some("palmar"),
                                Some("dorsal"),
                                Some("left_beside"),
                                Some("right_beside"),
                            ] {
                                if matches!(word.as_str(), "tip" | "nail" | "pad")
                                    && side.is_some_and(|s| s.ends_with("beside"))
                                {
                                    continue;
                                }
                                if word == "side" && matches!(side, Some("palmar" | "dorsal")) {
                                    continue;
                                }
                                let sites =
                                    avatar.resolve_sites(Some(&word), side, Some(digit), limb);
                                let sites = sites.unwrap_or_else(|e| {
                                    panic!("{}: {word} {digit} {side:?}: {e}", avatar.name)
                                });
                                assert_eq!(sites.len(), digit.len());
                                resolved += 1;
                            }
                        }
                    }
                }
                _ => {}
            }
        }
        assert!(resolved > 400, "{resolved} combinations checked");
        // The gestural forms the synthesis will meet (from real gestural SiGML).
        let examples = [
            (
                Some("chin"),
                Some("right_beside"),
                None,
                "chin_right_beside",
            ),
            (
                Some("shoulders"),
                Some("right_at"),
                None,
                "shoulders_right_at",
            ),
            (Some("tip"), None, Some("2"), "r_digit2_tip"),
            (Some("nail"), Some("palmar"), Some("3"), "r_digit3_pad"),
            (
                Some("midjoint"),
                Some("right_beside"),
                Some("2"),
                "r_digit2_midjoint_ulnar",
            ),
            (
                Some("midjoint"),
                Some("left_beside"),
                Some("2"),
                "r_digit2_midjoint_radial",
            ),
            (Some("wristback"), Some("palmar"), None, "r_wristpulse"),
            (Some("lowerarm"), Some("dorsal"), None, "r_lowerarm_dorsal"),
            (None, Some("dorsal"), Some("3"), "r_digit3_midjoint_dorsal"),
            (Some("ear"), None, None, "ear_right_at"),
            (Some("chest"), Some("back"), None, "chest_back"),
        ];
        for (location, side, digits, expected) in examples {
            let names = site_names(location, side, digits, Side::Right).unwrap();
            assert_eq!(names, vec![expected.to_string()]);
            assert!(avatar.site(expected).is_some());
        }
    }
}

#[test]
fn lookups_that_make_no_sense_are_errors_not_guesses() {
    for (location, side, digits) in [
        (Some("chin"), Some("palmar"), None),
        (Some("nose"), Some("back"), None),
        (Some("tip"), Some("left_beside"), Some("2")),
        (Some("tip"), None, Some("6")),
        (Some("moustache"), None, None),
        (Some("chin"), Some("sideways"), None),
        (Some("elbowinside"), Some("dorsal"), None),
    ] {
        let result = site_names(location, side, digits, Side::Right);
        assert!(
            result.is_err(),
            "{location:?} {side:?} {digits:?} gave {result:?}"
        );
    }
    let message = site_names(Some("moustache"), None, None, Side::Right)
        .unwrap_err()
        .to_string();
    assert!(message.contains("moustache"));
}

#[test]
fn there_are_several_hundred_sites_each_named_once() {
    for avatar in shipped() {
        assert!(
            avatar.sites.len() >= 300,
            "{}: {}",
            avatar.name,
            avatar.sites.len()
        );
        let mut names: Vec<&str> = avatar.sites.iter().map(|s| s.name.as_str()).collect();
        names.sort();
        let count = names.len();
        names.dedup();
        assert_eq!(names.len(), count, "duplicate site names");
    }
}

#[test]
fn sites_sit_where_a_signer_would_point() {
    let avatar = &shipped()[0];
    let y = |s: &str| rest(avatar, s).y;
    // Top to bottom down the face and body.
    let order = [
        "headtop",
        "forehead",
        "eyebrows",
        "eyes",
        "nose",
        "nostrils",
        "lips",
        "chin",
        "underchin",
        "neck",
        "shoulders",
        "chest",
        "stomach",
        "belowstomach",
    ];
    for pair in order.windows(2) {
        assert!(y(pair[0]) > y(pair[1]), "{} above {}", pair[0], pair[1]);
    }
    // Left sites are on the avatar's left (+X), beside is further out than at.
    for location in BodyLocation::ALL.iter().filter(|l| !l.is_sided()) {
        let centre = rest(avatar, &location.site_name(Lateral::Centre)).x;
        let at = rest(avatar, &location.site_name(Lateral::LeftAt)).x;
        let beside = rest(avatar, &location.site_name(Lateral::LeftBeside)).x;
        assert!(
            centre < at && at < beside,
            "{location:?}: {centre} {at} {beside}"
        );
        let at_r = rest(avatar, &location.site_name(Lateral::RightAt)).x;
        assert!(at_r < centre, "{location:?} right_at");
    }
    // Face sites are in front of the ears; the nose tip is the most forward point of the face.
    assert!(rest(avatar, "nose").z > rest(avatar, "lips").z);
    assert!(rest(avatar, "lips").z > rest(avatar, "ear_left_at").z + 0.04);
    // The H-Anim landmarks: chin near supramenton, ear near tragion, shoulder top above the
    // acromion's height, fingertip sites at the fingertips.
    assert!(rest(avatar, "chin").distance(Vec3::new(0.0061, 1.541, 0.0805)) < 0.015);
    assert!(rest(avatar, "ear_left_at").distance(Vec3::new(0.0739, 1.6348, 0.0282)) < 0.02);
    assert!((rest(avatar, "shouldertop_left_at").y - 1.476).abs() < 0.015);
    assert!(rest(avatar, "l_digit3_tip").distance(Vec3::new(0.208, 0.6731, -0.0491)) < 1e-3);
    assert!(rest(avatar, "l_digit2_tip").distance(Vec3::new(0.2089, 0.6858, -0.0245)) < 1e-3);
    // Palm faces the thigh in the rest pose; the thumb side faces forward.
    let palm = avatar.site("r_palm").unwrap();
    assert!(palm.normal.x > 0.9, "right palm faces +X (medially)");
    assert!(avatar.site("r_thumbside").unwrap().normal.z > 0.9);
    assert!(avatar.site("r_digit2_nail").unwrap().normal.x < -0.9);
}

#[test]
fn site_normals_point_out_of_the_body() {
    for avatar in shipped() {
        for site in avatar.sites.iter() {
            let position = site.rest_position(&avatar.skeleton);
            let normal = site.normal;
            assert!(
                (normal.length() - 1.0).abs() < 1e-3,
                "{}: normal not unit",
                site.name
            );
            // Teeth and tongue are inside the mouth on purpose; beside sites are in the air.
            // A step smaller than the gap between neighbouring fingers (≈ 6 mm).
            let step = 0.002;
            let (outside, _) = avatar.geometry.rest_distance(position + normal * step);
            let (inside, _) = avatar.geometry.rest_distance(position - normal * step);
            let (here, part) = avatar.geometry.rest_distance(position);
            if !site.name.contains("beside") {
                assert!(
                    outside > inside,
                    "{}: the normal points into {}",
                    site.name,
                    part.name
                );
            }
            let inside_mouth = ["teeth", "tongue"].iter().any(|w| site.name.contains(w));
            if !inside_mouth && !site.name.contains("beside") {
                assert!(
                    here.abs() < 0.006,
                    "{}: {here} m from the body surface ({})",
                    site.name,
                    part.name
                );
            }
            if site.name.contains("beside") {
                assert!(here > 0.0, "{}: beside sites are off the body", site.name);
            }
        }
    }
}

#[test]
fn sites_follow_the_measurements() {
    let base = Measurements::HANIM_DEFAULT;
    let tall = Avatar::from_measurements(
        "tall",
        "",
        Measurements {
            height: 1.95,
            ..base
        },
    );
    let default = Avatar::from_measurements("default", "", base);
    let big_head = Avatar::from_measurements(
        "head",
        "",
        Measurements {
            head_width: 0.175,
            ..base
        },
    );
    let long_arm = Avatar::from_measurements(
        "arm",
        "",
        Measurements {
            forearm: 0.32,
            ..base
        },
    );
    let at = |a: &Avatar, s: &str| rest(a, s);
    assert!(at(&tall, "chin").y > at(&default, "chin").y + 0.15);
    assert!(at(&tall, "chest").y > at(&default, "chest").y + 0.15);
    assert!(at(&big_head, "ear_left_at").x > at(&default, "ear_left_at").x + 0.008);
    assert_eq!(at(&big_head, "chest"), at(&default, "chest"));
    assert!(at(&long_arm, "r_palm").y < at(&default, "r_palm").y - 0.04);
    assert_eq!(at(&long_arm, "chin"), at(&default, "chin"));
    // Compact vs default: a shorter signer with smaller hands.
    let shipped = shipped();
    let (big, small) = (&shipped[0], &shipped[1]);
    assert!(at(small, "chin").y < at(big, "chin").y - 0.15);
    let span = |a: &Avatar| at(a, "r_digit3_tip").distance(at(a, "r_wristback"));
    assert!(span(small) < span(big) - 0.02);
}

#[test]
fn sites_move_with_the_pose() {
    let avatar = &shipped()[0];
    let skeleton = &avatar.skeleton;
    let mut pose = Pose::rest(skeleton);
    let elbow = skeleton.joint("r_elbow").unwrap();
    pose.set_rotation(
        elbow,
        glam::Quat::from_axis_angle(skeleton.get(elbow).limits.flexion_axis, 90f32.to_radians()),
    );
    let world = skeleton.forward_kinematics(&pose);
    let tip = avatar.site("r_digit2_tip").unwrap();
    let (moved, normal) = tip.world(&world);
    assert!(
        moved.z > rest(avatar, "r_digit2_tip").z + 0.3,
        "fingertip forward with the forearm"
    );
    assert!(
        normal.z > 0.9,
        "fingertip normal points forward: {normal:?}"
    );
    let chin = avatar.site("chin").unwrap();
    assert_eq!(chin.world(&world).0, rest(avatar, "chin"));
}

#[test]
fn neutral_space_grid_follows_the_seed_formulas() {
    for avatar in shipped() {
        let s = &avatar.skeleton;
        let mean = |joint: &str| {
            let c = |side: &str| {
                s.get(s.joint(&format!("{side}{joint}")).unwrap())
                    .rest_centre
            };
            (c("l_") + c("r_")) / 2.0
        };
        let shoulder = mean("shoulder");
        let (sy, ey, wy) = (shoulder.y, mean("elbow").y, mean("radiocarpal").y);
        let grid = &avatar.neutral_space;
        assert_eq!(grid.points().len(), 60);
        let expected = [sy, (sy + ey) / 2.0, ey, (ey + wy) / 2.0];
        for (height, y) in NEUTRAL_HEIGHTS.iter().zip(expected) {
            for lateral in Lateral::ALL {
                for distance in Distance::ALL {
                    let point = grid.point(*height, *lateral, distance).unwrap();
                    assert!((point.position.y - y).abs() < 1e-6, "{height:?} height");
                }
            }
        }
        let half = avatar.measurements.shoulder_width / 2.0;
        let at = |lateral| {
            grid.point(BodyLocation::Chest, lateral, Distance::Neutral)
                .unwrap()
                .position
        };
        assert!((at(Lateral::Centre).x - shoulder.x).abs() < 1e-6);
        assert!(
            (at(Lateral::LeftAt).x - (shoulder.x + half)).abs() < 1e-6,
            "left_at in front of the left shoulder"
        );
        assert!((at(Lateral::RightBeside).x - (shoulder.x - 2.0 * half)).abs() < 1e-6);
        let z = |d| {
            grid.point(BodyLocation::Chest, Lateral::Centre, d)
                .unwrap()
                .position
                .z
        };
        assert!((z(Distance::Neutral) - (shoulder.z + avatar.measurements.forearm)).abs() < 1e-6);
        assert!(
            z(Distance::Near) < z(Distance::Neutral) && z(Distance::Neutral) < z(Distance::Far)
        );
        // Near points are still in front of the body; far points are within reach.
        let chest = rest(&avatar, "chest");
        assert!(
            z(Distance::Near) > chest.z + 0.01,
            "{}: near grid point inside the chest",
            avatar.name
        );
        // Reach: the arm, plus what protracting the clavicle adds (≈ 5 cm, reference §3.3).
        let reach = avatar.measurements.upper_arm + avatar.measurements.forearm + CLAVICLE_REACH_M;
        for point in grid.points() {
            let from = if point.position.x >= shoulder.x {
                "l_shoulder"
            } else {
                "r_shoulder"
            };
            let d = point
                .position
                .distance(s.get(s.joint(from).unwrap()).rest_centre);
            assert!(d < reach, "{:?} out of reach", point);
        }
    }
    // The reference figures for the default avatar (avatars-animation.md §1.4).
    let default = &shipped()[0];
    let h = |level| {
        default
            .neutral_space
            .point(level, Lateral::Centre, Distance::Neutral)
            .unwrap()
            .position
            .y
    };
    for (level, y) in [
        (BodyLocation::Shoulders, 1.439),
        (BodyLocation::Chest, 1.288),
        (BodyLocation::Stomach, 1.137),
        (BodyLocation::BelowStomach, 1.003),
    ] {
        assert!((h(level) - y).abs() < 0.001, "{level:?}: {}", h(level));
    }
}

#[test]
fn a_longer_forearm_pushes_neutral_space_forward() {
    let base = Measurements::HANIM_DEFAULT;
    let a = Avatar::from_measurements("a", "", base);
    let b = Avatar::from_measurements(
        "b",
        "",
        Measurements {
            forearm: 0.31,
            ..base
        },
    );
    let z = |avatar: &Avatar| {
        avatar
            .neutral_space
            .point(BodyLocation::Chest, Lateral::Centre, Distance::Neutral)
            .unwrap()
            .position
            .z
    };
    assert!((z(&b) - z(&a) - 0.0404).abs() < 1e-4);
    assert!(
        b.distances.close == a.distances.close,
        "contact distances come from the hand, not the arm"
    );
    let small_hand = Avatar::from_measurements(
        "c",
        "",
        Measurements {
            hand_breadth: 0.06,
            hand_length: 0.16,
            ..base
        },
    );
    assert!(small_hand.distances.close < a.distances.close);
    assert_eq!(a.distances.touch, 0.0);
    assert!(
        a.distances.close > 0.005 && a.distances.close < 0.03,
        "close lies in the contact metric's band"
    );
}

mod any_body {
    use proptest::prelude::*;
    use signloom::avatar::{Avatar, MEASUREMENT_RANGES, Measurements};

    fn measurements() -> impl Strategy<Value = Measurements> {
        let r = |i: usize| MEASUREMENT_RANGES[i].min..MEASUREMENT_RANGES[i].max;
        (r(0), r(1), r(2), r(3), r(4), r(5), r(6), r(7), r(8), r(9)).prop_map(
            |(
                height,
                shoulder_width,
                torso_depth,
                upper_arm,
                forearm,
                hand_length,
                hand_breadth,
                head_width,
                head_height,
                head_depth,
            )| Measurements {
                height,
                shoulder_width,
                torso_depth,
                upper_arm,
                forearm,
                hand_length,
                hand_breadth,
                head_width,
                head_height,
                head_depth,
            },
        )
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(48))]

        /// Every plausible body derives a complete, finite site table with unit normals, and
        /// its grid heights keep their order.
        #[test]
        fn every_valid_body_has_finite_sites(m in measurements()) {
            prop_assume!(m.validate().is_ok());
            let avatar = Avatar::from_measurements("any", "", m);
            prop_assert!(avatar.sites.len() >= 300);
            for site in avatar.sites.iter() {
                prop_assert!(site.offset.is_finite(), "{} offset", site.name);
                prop_assert!((site.normal.length() - 1.0).abs() < 1e-3, "{} normal", site.name);
            }
            let grid = &avatar.neutral_space;
            prop_assert!(grid.shoulder_height > grid.elbow_height && grid.elbow_height > grid.wrist_height);
        }
    }
}
