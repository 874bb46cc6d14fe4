//! Handshapes on real hand geometry: contacts are made, shapes look like their glyphs.
#![allow(clippy::needless_range_loop)] // finger i of the tips array is finger i-1 of the geometry

use glam::Vec3;
use signloom::phonology::{
    BEND_NAMES, BendCode, CeeOpening, Digits, FingerPart, HandConfig, Handshape as BaseForm,
    ThumbBetween, ThumbCode,
};
use signloom::synth::Side;
use signloom::synth::handshape::digits::{finger_part_point, thumb_part_point};
use signloom::synth::handshape::{
    BASE_FORMS, HandGeometry, HandPose, HandshapeSpec, solve_handshape,
};

fn bend(name: &str) -> BendCode {
    BendCode::parse(name, BEND_NAMES).unwrap()
}

const OUT: ThumbCode = ThumbCode::from_units([4, 0]);
const HALF_OUT: ThumbCode = ThumbCode::from_units([2, 0]);
const ACROSS: ThumbCode = ThumbCode::from_units([2, 4]);
const OPPOSED: ThumbCode = ThumbCode::from_units([4, 4]);
const ALONGSIDE: ThumbCode = ThumbCode::from_units([0, 0]);

fn pose(spec: HandshapeSpec, g: &HandGeometry) -> HandPose {
    solve_handshape(&spec, g).expect("valid handshape")
}

/// A smaller hand with a relatively long thumb: the contact must follow the geometry.
fn other_hand() -> HandGeometry {
    let mut g = HandGeometry::hanim_default();
    let s = 0.85;
    g.thumb.cmc *= s;
    g.thumb.mcp *= s;
    g.thumb.ip = g.thumb.mcp + (g.thumb.ip * s - g.thumb.mcp) * 1.15;
    g.thumb.tip = g.thumb.ip + (g.thumb.tip * s - g.thumb.ip) * 1.15;
    for f in &mut g.fingers {
        f.cmc *= s;
        f.mcp *= s;
        f.pip *= s;
        f.dip *= s;
        f.tip *= s;
    }
    g
}

#[test]
fn pinches_bring_thumb_tip_to_finger_tip_within_a_millimetre() {
    for g in [HandGeometry::hanim_default(), other_hand()] {
        for base in [BaseForm::Pinch12, BaseForm::Pinch12Open] {
            let p = pose(HandshapeSpec::base(base), &g);
            let tips = p.tips(&g, Side::Right);
            let d = tips[0].distance(tips[1]);
            assert!(d < 1e-3, "{base:?}: thumb–index {:.2} mm", d * 1e3);
            assert!(p.contact_residual.unwrap() < 1e-3);
        }
        let p = pose(HandshapeSpec::base(BaseForm::PinchAll), &g);
        let tips = p.tips(&g, Side::Left);
        let bunch = (tips[1] + tips[2]) * 0.5;
        assert!(
            tips[0].distance(bunch) < 1e-3,
            "pinchall residual {:?}, {:?}",
            p.contact_residual,
            p
        );
        // Index and middle touch the thumb; ring and little gather behind them (the little
        // finger, shortest, within 65 mm; closed it would be > 100 mm away).
        assert!(tips[1].distance(tips[0]) < 0.015 && tips[2].distance(tips[0]) < 0.015);
        for t in &tips[3..] {
            assert!(
                t.distance(tips[0]) < 0.065,
                "pinchall tip {:.1} mm away",
                t.distance(tips[0]) * 1e3
            );
        }
    }
}

#[test]
fn cee_shapes_open_by_the_notated_gap() {
    let g = HandGeometry::hanim_default();
    let mut gaps = Vec::new();
    for opening in [Some(CeeOpening::Tight), None, Some(CeeOpening::Slack)] {
        let mut spec = HandshapeSpec::base(BaseForm::Cee12);
        spec.cee_opening = opening;
        let tips = pose(spec, &g).tips(&g, Side::Right);
        gaps.push(tips[0].distance(tips[1]));
    }
    assert!(
        (gaps[0] - 0.025).abs() < 1e-3
            && (gaps[1] - 0.045).abs() < 1e-3
            && (gaps[2] - 0.070).abs() < 1e-3,
        "{gaps:?}"
    );
    // The index of a cee is curved, not straight: its tip is palmar of its knuckle.
    let p = pose(HandshapeSpec::base(BaseForm::CeeAll), &g);
    assert!(p.fingers.iter().all(|f| f.mcp > 0.1 && f.pip > 0.1));
}

#[test]
fn extended_and_closed_fingers_are_where_the_glyph_puts_them() {
    let g = HandGeometry::hanim_default();
    let flat = pose(HandshapeSpec::base(BaseForm::Flat), &g).tips(&g, Side::Right);
    for i in 1..5 {
        assert!(
            flat[i].distance(g.fingers[i - 1].tip) < 1e-4,
            "flat finger {} is not straight",
            i + 1
        );
    }
    let fist = pose(HandshapeSpec::base(BaseForm::Fist), &g).tips(&g, Side::Right);
    for i in 1..5 {
        // Closed: the tip comes back to within the palm's length of the wrist, on the palm side.
        assert!(
            fist[i].length() < 0.10 && fist[i].x > 0.01,
            "fist finger {}: {:?}",
            i + 1,
            fist[i]
        );
    }
    // The fist's thumb lies across the closed fingers, in front of them but touching.
    let thumb_gap = (fist[0] - (fist[1] + fist[2]) * 0.5).x;
    // (The closed fingers' middle phalanges lie ≈ 50 mm in front of the knuckles.)
    assert!(
        fist[0].x > 0.04 && fist[0].x < 0.09,
        "fist thumb at {:?}",
        fist[0]
    );
    assert!(
        thumb_gap > -0.03,
        "fist thumb sinks into the fingers: {thumb_gap}"
    );
    let two = pose(HandshapeSpec::base(BaseForm::Finger2), &g).tips(&g, Side::Right);
    assert!(two[1].length() > 0.17 && two[2].length() < 0.10);
    let v = pose(HandshapeSpec::base(BaseForm::Finger23Spread), &g).tips(&g, Side::Right);
    let together = pose(HandshapeSpec::base(BaseForm::Finger23), &g).tips(&g, Side::Right);
    assert!(v[1].distance(v[2]) > together[1].distance(together[2]) + 0.015);
}

#[test]
fn bending_codes_bend_the_joints_they_name() {
    let g = HandGeometry::hanim_default();
    let with = |code: &str| {
        let mut s = HandshapeSpec::base(BaseForm::Flat);
        s.bend = Some(bend(code));
        pose(s, &g)
    };
    // bent = 400: only the knuckle, fully — the finger points out of the palm.
    let bent = with("bent");
    let f = &bent.fingers[0];
    assert!((f.mcp.to_degrees() - 90.0).abs() < 1e-3 && f.pip == 0.0 && f.dip == 0.0);
    let tips = bent.tips(&g, Side::Right);
    let dir = (tips[1] - g.fingers[0].mcp).normalize();
    assert!(
        dir.angle_between(Vec3::X) < 12f32.to_radians(),
        "bent index points {dir}"
    );
    // hooked = 044: knuckle straight, both end joints fully bent.
    let hooked = with("hooked").fingers[1];
    assert!(hooked.mcp == 0.0 && (hooked.pip.to_degrees() - 100.0).abs() < 1e-3);
    // round = 222 sits between straight and dblhooked at every joint.
    let round = with("round").fingers[2];
    let dbl = with("dblhooked").fingers[2];
    assert!(round.mcp > 0.0 && round.mcp < dbl.mcp && round.pip < dbl.pip && round.dip < dbl.dip);
    // A per-finger bend overrides the main bend for that finger only.
    let mut s = HandshapeSpec::base(BaseForm::Flat);
    s.bend = Some(bend("bent"));
    s.digit_bends[2] = Some(BendCode::from_units([0, 0, 0]));
    let p = pose(s, &g);
    assert!(p.fingers[1].mcp == 0.0 && p.fingers[0].mcp > 1.5);
}

#[test]
fn thumb_positions_move_the_thumb_tip() {
    let g = HandGeometry::hanim_default();
    let tip = |t: ThumbCode| {
        let mut s = HandshapeSpec::base(BaseForm::Flat);
        s.thumb = Some(t);
        pose(s, &g).tips(&g, Side::Right)[0]
    };
    let out = tip(OUT);
    let across = tip(ACROSS);
    let opposed = tip(OPPOSED);
    let alongside = tip(ALONGSIDE);
    // Out sticks furthest to the thumb side; across reaches furthest toward the little finger;
    // opposed stands furthest in front of the palm.
    assert!(out.z > alongside.z && out.z > across.z && out.z > opposed.z);
    assert!(across.z < alongside.z && across.z < out.z);
    assert!(opposed.x > out.x && opposed.x > alongside.x);
}

/// Every thumb position the combination tests try: none, the named ones, and a fractional
/// code as the NGT lexicon writes them.
fn thumb_positions() -> [Option<ThumbCode>; 7] {
    [
        None,
        Some(OUT),
        Some(ACROSS),
        Some(OPPOSED),
        Some(HALF_OUT),
        Some(ALONGSIDE),
        Some(ThumbCode::parse("1.53", &[]).unwrap()),
    ]
}

/// Every bending the combination tests try, by gestural name, and a per-joint code.
const BENDINGS: [Option<&str>; 8] = [
    None,
    Some("bent"),
    Some("round"),
    Some("hooked"),
    Some("dblbent"),
    Some("dblhooked"),
    Some("halfbent"),
    Some("0.50.50.5"),
];

#[test]
fn every_combination_is_finite_mirrored_and_within_finger_limits() {
    let g = HandGeometry::hanim_default();
    let thumbs = thumb_positions();
    let bends = BENDINGS;
    let mut count = 0;
    for base in BASE_FORMS {
        for thumb in thumbs {
            for bend in bends {
                let mut s = HandshapeSpec::base(base);
                s.thumb = thumb;
                s.bend = bend.map(|b| BendCode::parse(b, BEND_NAMES).unwrap());
                let p = pose(s, &g);
                let right = p.tips(&g, Side::Right);
                let left = p.tips(&g, Side::Left);
                for (r, l) in right.iter().zip(left.iter()) {
                    assert!(r.is_finite());
                    assert_eq!(*l, Vec3::new(-r.x, r.y, r.z));
                }
                for f in &p.fingers {
                    assert!(
                        f.mcp <= 90f32.to_radians() + 1e-4 && f.pip <= 100f32.to_radians() + 1e-4
                    );
                }
                assert!(
                    p.joint_rotations(Side::Left)
                        .iter()
                        .all(|q| q.is_finite() && q.is_normalized())
                );
                count += 1;
            }
        }
    }
    assert_eq!(count, 12 * 7 * 8);
}

#[test]
fn bad_values_are_refused() {
    let g = HandGeometry::hanim_default();
    let mut s = HandshapeSpec::base(BaseForm::Flat);
    s.splay = Some(3.0);
    assert!(solve_handshape(&s, &g).is_err());
    assert!(solve_handshape(&HandshapeSpec::base(BaseForm::Nondominant), &g).is_err());
    let mut broken = g;
    broken.fingers[0].tip = broken.fingers[0].dip;
    assert!(solve_handshape(&HandshapeSpec::base(BaseForm::Fist), &broken).is_err());
}

/// Every base form with every thumb position, bending and spread the tables know stays
/// inside the avatar's own joint limits (`JointLimits::excess`, the measure the metrics
/// report), on both built-in avatars and both hands: the tables and the avatar read the
/// angles about the same axes, and no row asks for more than the anatomy allows.
#[test]
fn every_combination_stays_within_the_avatars_joint_limits() {
    use signloom::avatar::AvatarLibrary;
    use signloom::synth::handshape::DIGIT_JOINTS;
    use signloom::synth::rig::hand_geometry;
    // 1°: a table rounded to whole degrees; the metrics warn from 2°.
    let tolerance = 1f32.to_radians();
    let library = AvatarLibrary::standard();
    let thumbs = thumb_positions();
    let bends = BENDINGS;
    let mut worst = (0.0f32, String::new());
    for name in ["default", "compact"] {
        let avatar = library.load(Some(name)).expect("built-in avatar").1.avatar;
        for side in [Side::Left, Side::Right] {
            let g = hand_geometry(&avatar, side).unwrap();
            for base in BASE_FORMS
                .into_iter()
                .filter(|b| *b != BaseForm::Nondominant)
            {
                for thumb in thumbs {
                    for bend_name in bends {
                        for splay in [None, Some(1.0)] {
                            let mut s = HandshapeSpec::base(base);
                            s.thumb = thumb;
                            s.bend = bend_name.map(bend);
                            s.splay = splay;
                            let p = pose(s, &g);
                            for (joint, q) in DIGIT_JOINTS.iter().zip(p.joint_rotations(side)) {
                                let id = avatar
                                    .skeleton
                                    .joint(&format!("{}{joint}", side.prefix()))
                                    .unwrap();
                                let excess = avatar.skeleton.get(id).limits.excess(q);
                                if excess > worst.0 {
                                    worst = (
                                        excess,
                                        format!(
                                            "{name} {side:?} {base:?} {thumb:?} {bend_name:?} {splay:?} {joint}"
                                        ),
                                    );
                                }
                            }
                        }
                    }
                }
            }
        }
    }
    assert!(
        worst.0 <= tolerance,
        "{:.1}° past the limits: {}",
        worst.0.to_degrees(),
        worst.1
    );
}

/// A request as a gestural `handconfig` gives it.
fn from_config(edit: impl FnOnce(&mut HandConfig)) -> HandshapeSpec {
    let mut config = HandConfig::default();
    edit(&mut config);
    HandshapeSpec::from_config(&config).expect("a handshape")
}

fn digits(text: &str) -> Option<Digits> {
    Some(Digits::parse(text).unwrap())
}

#[test]
fn a_thumb_contact_touches_the_part_of_the_finger_it_names() {
    // NGT F (the thumb on the curled index's nail), OK's first shape (thumb tip to the
    // closed middle finger's tip, in the palm: the smaller hand's thumb gets within 3 mm),
    // IETS (the index tip on the thumb's pad). Name, request, finger, its part, the thumb's
    // part, how near (m).
    let cases = [
        (
            "F",
            from_config(|c| {
                c.handshape = Some(BaseForm::Pinch12Open);
                c.contact_pair = digits("12");
                c.contact_kind = Some(FingerPart::Nail);
            }),
            0,
            FingerPart::Nail,
            FingerPart::Tip,
            1e-3,
        ),
        (
            "OK",
            from_config(|c| {
                c.handshape = Some(BaseForm::Finger2);
                c.main_bend = Some(bend("round"));
                c.thumb_pos = Some(OPPOSED);
                c.contact_pair = digits("31");
                c.contact_kind = Some(FingerPart::Tip);
            }),
            1,
            FingerPart::Tip,
            FingerPart::Tip,
            3e-3,
        ),
        (
            "IETS",
            from_config(|c| {
                c.handshape = Some(BaseForm::Pinch12);
                c.thumb_contact = Some(FingerPart::Pad);
            }),
            0,
            FingerPart::Tip,
            FingerPart::Pad,
            1e-3,
        ),
    ];
    for g in [HandGeometry::hanim_default(), other_hand()] {
        for (name, spec, finger, part, thumb_part, near) in &cases {
            let p = pose(spec.clone(), &g);
            let on_finger = finger_part_point(&g, *finger, &p.fingers[*finger], *part);
            let on_thumb = thumb_part_point(&g, &p.thumb, *thumb_part);
            let d = on_thumb.distance(on_finger);
            assert!(d < *near, "{name}: {:.2} mm apart", d * 1e3);
            assert!((p.contact_residual.unwrap() - d).abs() < 1e-4, "{name}");
        }
    }
    // The parts are where their names say: the pad in front of the nail.
    let g = HandGeometry::hanim_default();
    let straight = pose(HandshapeSpec::base(BaseForm::Flat), &g);
    let nail = finger_part_point(&g, 0, &straight.fingers[0], FingerPart::Nail);
    let pad = finger_part_point(&g, 0, &straight.fingers[0], FingerPart::Pad);
    assert!(
        pad.x - nail.x > 0.012,
        "pad {pad} is palmar of the nail {nail}"
    );
}

#[test]
fn a_thumb_that_cannot_reach_its_contact_gets_as_near_as_it_goes_and_says_how_near() {
    // NGT K: the thumb at the middle joint of a middle finger bent at the knuckle. The
    // H-Anim thumb (an 8 cm metacarpal, its MCP and IP at their limits) does not quite get
    // there; the middle finger bends less (as a signer's does) to meet it.
    let k = from_config(|c| {
        c.handshape = Some(BaseForm::Finger23Spread);
        c.digit_bends[2] = Some(bend("bent"));
        c.contact_pair = digits("13");
        c.contact_kind = Some(FingerPart::MidJoint);
    });
    let g = HandGeometry::hanim_default();
    let p = pose(k, &g);
    let on_finger = finger_part_point(&g, 1, &p.fingers[1], FingerPart::MidJoint);
    let d = p.tips(&g, Side::Right)[0].distance(on_finger);
    assert!(d < 4e-3, "K: {:.1} mm apart", d * 1e3);
    assert!(
        (p.contact_residual.unwrap() - d).abs() < 1e-4,
        "the residual says the gap"
    );
    let mcp = p.fingers[1].mcp.to_degrees();
    assert!(
        (60.0..=90.0).contains(&mcp),
        "the middle finger still bent: {mcp:.0}°"
    );
    assert!(p.fingers[0].mcp.abs() < 1e-6, "the index straight");
}

#[test]
fn a_pinch_of_the_notated_fingers_meets_them_and_leaves_the_others_as_the_base_form() {
    let g = HandGeometry::hanim_default();
    // NGT P: the thumb and middle finger meet, index, ring and little stand as in the
    // open pinch.
    let p = pose(
        from_config(|c| {
            c.handshape = Some(BaseForm::Pinch12Open);
            c.special_fingers = digits("3");
        }),
        &g,
    );
    let tips = p.tips(&g, Side::Right);
    assert!(tips[0].distance(tips[2]) < 1e-3);
    for i in [0, 2, 3] {
        assert!(
            p.fingers[i].mcp.abs() < 1e-6 && p.fingers[i].pip.abs() < 1e-6,
            "{i}"
        );
    }
    // NGT INJECTIE: thumb, index and middle together, the other two closed as in pinch12.
    let p = pose(
        from_config(|c| {
            c.handshape = Some(BaseForm::Pinch12);
            c.special_fingers = digits("23");
            c.exempted_digits = digits("23");
            c.main_bend = Some(bend("bent"));
        }),
        &g,
    );
    let tips = p.tips(&g, Side::Right);
    assert!(tips[0].distance((tips[1] + tips[2]) * 0.5) < 1e-3);
    assert!(p.fingers[2].mcp > 80f32.to_radians() && p.fingers[3].mcp > 80f32.to_radians());
    // NGT HOE: the thumb opposed to the ring finger (`opposedfinger`).
    let p = pose(
        from_config(|c| {
            c.handshape = Some(BaseForm::Pinch12Open);
            c.special_fingers = digits("4");
            c.opposed_finger = digits("4");
        }),
        &g,
    );
    // The ring finger leans toward the thumb; the thumb's cone stops it 5 mm short on this
    // hand (it met the index, 4 cm away, before opposed fingers were read).
    let tips = p.tips(&g, Side::Right);
    assert!(
        tips[0].distance(tips[3]) < 6e-3,
        "{:.1} mm",
        tips[0].distance(tips[3]) * 1e3
    );
    assert!(tips[0].distance(tips[1]) > 0.03, "the index stands free");
}

#[test]
fn the_main_bend_of_a_pinch_shapes_the_fingers_that_meet_the_thumb() {
    for g in [HandGeometry::hanim_default(), other_hand()] {
        // The flat O: all four straight, bent at the knuckles, their tips at the thumb.
        let mut flat_o = HandshapeSpec::base(BaseForm::PinchAll);
        flat_o.bend = Some(bend("bent"));
        let p = pose(flat_o, &g);
        for f in &p.fingers {
            assert!(f.mcp > 20f32.to_radians() && f.pip.abs() < 1e-6 && f.dip.abs() < 1e-6);
        }
        assert!(p.contact_residual.unwrap() < 1e-3);
        // The open pinch bent: the index straight to the thumb, the others straight up.
        let mut open = HandshapeSpec::base(BaseForm::Pinch12Open);
        open.bend = Some(bend("bent"));
        let p = pose(open, &g);
        assert!(p.fingers[0].pip.abs() < 1e-6 && p.fingers[0].mcp > 20f32.to_radians());
        for f in &p.fingers[1..] {
            assert!(f.mcp.abs() < 1e-6 && f.pip.abs() < 1e-6);
        }
        // NGT D: the fingers meeting the thumb are exempted from the double bend, which
        // then bends no finger (the index stands straight).
        let d = pose(
            from_config(|c| {
                c.handshape = Some(BaseForm::Pinch12Open);
                c.special_fingers = digits("345");
                c.exempted_digits = digits("345");
                c.main_bend = Some(bend("dblbent"));
            }),
            &g,
        );
        assert!(d.fingers[0].mcp.abs() < 1e-6 && d.fingers[0].pip.abs() < 1e-6);
        assert!(d.contact_residual.unwrap() < 1e-3);
    }
}

#[test]
fn exempted_fingers_keep_the_base_form_under_the_main_bend() {
    let g = HandGeometry::hanim_default();
    let p = pose(
        from_config(|c| {
            c.handshape = Some(BaseForm::Flat);
            c.main_bend = Some(bend("bent"));
            c.exempted_digits = digits("12");
        }),
        &g,
    );
    assert!(p.fingers[0].mcp.abs() < 1e-6, "the index is exempted");
    for f in &p.fingers[1..] {
        assert!((f.mcp - 90f32.to_radians()).abs() < 1e-4);
    }
}

#[test]
fn crossed_fingers_cross_and_the_first_lies_on_the_second_s_nail() {
    for g in [HandGeometry::hanim_default(), other_hand()] {
        // NGT R: index and middle extended, crossed, the thumb across.
        let plain = |c: &mut HandConfig| {
            c.handshape = Some(BaseForm::Finger23);
            c.thumb_pos = Some(ACROSS);
        };
        let apart = pose(from_config(plain), &g).tips(&g, Side::Right);
        let crossed = pose(
            from_config(|c| {
                plain(c);
                c.contact_pair = digits("23");
                c.contact_kind = Some(FingerPart::Nail);
            }),
            &g,
        );
        let tips = crossed.tips(&g, Side::Right);
        assert!(
            apart[1].z > apart[2].z,
            "the index is radial of the middle finger"
        );
        assert!(
            tips[1].z < tips[2].z,
            "crossed, the index tip is ulnar of the middle tip"
        );
        assert!(tips[1].x < tips[2].x - 0.01, "and on its back (dorsal)");
        let dorsal = tips[2].x - tips[1].x;
        assert!(dorsal < 0.03, "still touching: {:.1} mm", dorsal * 1e3);
    }
}

#[test]
fn an_enclosed_thumb_lies_across_the_palm_under_the_fingers() {
    let g = HandGeometry::hanim_default();
    // NGT E: the fingers hooked over a thumb laid across the palm.
    let e = pose(
        from_config(|c| {
            c.handshape = Some(BaseForm::Flat);
            c.main_bend = Some(bend("dblhooked"));
            c.thumb_pos = Some(ACROSS);
            c.thumb_enclosed = true;
        }),
        &g,
    );
    let across = pose(
        from_config(|c| {
            c.handshape = Some(BaseForm::Flat);
            c.main_bend = Some(bend("dblhooked"));
            c.thumb_pos = Some(ACROSS);
        }),
        &g,
    );
    // The H-Anim thumb cannot fold its tip onto its own palm (§ the solver's note); it lies
    // as near the knuckles of the middle and ring fingers as it goes, further across the
    // hand than a thumb merely across.
    let tip = e.tips(&g, Side::Right)[0];
    let across_tip = across.tips(&g, Side::Right)[0];
    let knuckles = g.fingers[1].mcp.lerp(g.fingers[2].mcp, 0.5);
    assert!(
        tip.z < across_tip.z - 0.005,
        "further across: {tip} / {across_tip}"
    );
    assert!(tip.distance(knuckles) < across_tip.distance(knuckles));
    assert!(
        tip.z < g.fingers[0].mcp.z && tip.z > g.fingers[3].mcp.z,
        "within the hand"
    );
}

#[test]
fn a_thumb_between_two_fingers_pokes_out_between_their_middle_joints() {
    // The fig hand: a fist, the thumb between index and middle finger (HamNoSys `FINGER
    // hambetween FINGER` after the thumb). The H-Anim thumb gets within 2 cm of the point
    // between the two front knuckles, and says how far it stayed.
    for g in [HandGeometry::hanim_default(), other_hand()] {
        let fig = |between: &str| {
            pose(
                from_config(|c| {
                    c.handshape = Some(BaseForm::Fist);
                    c.thumb_between = Some(ThumbBetween::parse(between).unwrap());
                }),
                &g,
            )
        };
        let across = pose(HandshapeSpec::base(BaseForm::Fist), &g);
        for (between, a, b) in [("23", 0, 1), ("34", 1, 2)] {
            let p = fig(between);
            // Between the two middle joints (their radial skin points, 8 mm off the bone).
            let knuckles = |p: &HandPose| {
                let joint =
                    |i: usize| finger_part_point(&g, i, &p.fingers[i], FingerPart::MidJoint);
                joint(a).lerp(joint(b), 0.5)
            };
            let tip = p.tips(&g, Side::Right)[0];
            let d = tip.distance(knuckles(&p));
            let before = across.tips(&g, Side::Right)[0].distance(knuckles(&across));
            assert!(
                d < 0.025 && d < before - 0.01,
                "{between}: {:.1} mm (across {:.1})",
                d * 1e3,
                before * 1e3
            );
            assert!(p.contact_residual.is_some());
        }
        assert!(fig("34").tips(&g, Side::Right)[0].z < fig("23").tips(&g, Side::Right)[0].z);
    }
}

/// Every digit contact (each pair of digits with each part), on every base form with and
/// without a bend, every one-finger pinch of each finger, and a thumb between each pair of
/// fingers: finite, mirrored, and inside the avatar's own joint limits on both avatars.
#[test]
fn every_digit_contact_and_pinch_partner_stays_finite_and_within_the_limits() {
    use signloom::avatar::AvatarLibrary;
    use signloom::synth::handshape::{DIGIT_JOINTS, DigitContact};
    use signloom::synth::rig::hand_geometry;
    let tolerance = 1f32.to_radians();
    let parts = [
        FingerPart::Tip,
        FingerPart::Nail,
        FingerPart::Pad,
        FingerPart::MidJoint,
        FingerPart::Base,
        FingerPart::Side,
    ];
    let mut specs = Vec::new();
    for base in BASE_FORMS {
        for bend_name in [None, Some("dblhooked")] {
            for first in 1..=5u8 {
                for second in (1..=5u8).filter(|s| *s != first) {
                    for part in parts {
                        let mut s = HandshapeSpec::base(base);
                        s.bend = bend_name.map(bend);
                        s.contacts[0] = Some(DigitContact {
                            first,
                            second,
                            part,
                        });
                        specs.push(s);
                    }
                }
            }
            for finger in 0..4 {
                let mut s = HandshapeSpec::base(base);
                s.bend = bend_name.map(bend);
                let mut partners = [false; 4];
                partners[finger] = true;
                s.opposing = Some(partners);
                s.thumb_between = Some((finger.min(2), finger.min(2) + 1));
                s.thumb_enclosed = finger == 3;
                specs.push(s);
            }
        }
    }
    let library = AvatarLibrary::standard();
    for name in ["default", "compact"] {
        let avatar = library.load(Some(name)).expect("built-in avatar").1.avatar;
        for side in [Side::Left, Side::Right] {
            let g = hand_geometry(&avatar, side).unwrap();
            for spec in &specs {
                let p = pose(spec.clone(), &g);
                assert!(p.tips(&g, side).iter().all(|t| t.is_finite()), "{spec:?}");
                for (joint, q) in DIGIT_JOINTS.iter().zip(p.joint_rotations(side)) {
                    assert!(q.is_finite() && q.is_normalized(), "{spec:?}");
                    let id = avatar
                        .skeleton
                        .joint(&format!("{}{joint}", side.prefix()))
                        .unwrap();
                    let excess = avatar.skeleton.get(id).limits.excess(q);
                    assert!(
                        excess <= tolerance,
                        "{name} {side:?} {joint} {:.1}° past its limits: {spec:?}",
                        excess.to_degrees()
                    );
                }
            }
        }
    }
}
