//! Test helpers for the performer: signs from gestural SiGML text, the built-in avatars,
//! and measurements on the animation with the avatar's own forward kinematics.

#![allow(dead_code)]

use glam::Vec3;
use signloom::avatar::{Avatar, AvatarLibrary, JointId};
use signloom::phonology::SignSpec;
use signloom::sigml::gestural::read_sign;
use signloom::sigml::{Item, SignBody, read};
use signloom::synth::Animation;

/// The two built-in avatars.
pub fn avatars() -> Vec<Avatar> {
    let library = AvatarLibrary::standard();
    ["default", "compact"]
        .iter()
        .map(|name| library.load(Some(name)).expect("built-in avatar").1.avatar)
        .collect()
}

/// The gestural signs of a SiGML document.
pub fn gestural(text: &str) -> Vec<SignSpec> {
    let document = read(text).expect("well-formed SiGML");
    document
        .items
        .iter()
        .filter_map(|item| match item {
            Item::Sign(sign) => match &sign.body {
                SignBody::Gestural(element) => Some(read_sign(element).0),
                _ => None,
            },
            _ => None,
        })
        .collect()
}

/// One gestural sign whose `sign_manual` content is `manual` (flags as attributes).
pub fn sign(flags: &str, manual: &str) -> SignSpec {
    let text = format!(
        "<sigml><hamgestural_sign gloss=\"TEST\"><sign_manual {flags}>{manual}</sign_manual></hamgestural_sign></sigml>"
    );
    gestural(&text).remove(0)
}

/// World positions of `joint` + `offset` over every frame.
pub fn path(avatar: &Avatar, animation: &Animation, joint: JointId, offset: Vec3) -> Vec<Vec3> {
    animation
        .frames()
        .iter()
        .map(|pose| {
            avatar
                .skeleton
                .forward_kinematics(pose)
                .point(joint, offset)
        })
        .collect()
}

/// Where `avatar`'s joints are, by name, in the frame of `animation` nearest `time` (world,
/// by the avatar's own forward kinematics).
pub fn joints_at<'a>(
    avatar: &'a Avatar,
    animation: &Animation,
    time: f32,
) -> impl Fn(&str) -> Vec3 + 'a {
    let pose = &animation.frames()[animation.nearest_frame(time)];
    let world = avatar.skeleton.forward_kinematics(pose);
    move |name| world.point(joint(avatar, name), Vec3::ZERO)
}

/// The joint called `name`.
pub fn joint(avatar: &Avatar, name: &str) -> JointId {
    avatar.skeleton.joint(name).expect("joint")
}

/// The end site `name` as (parent joint, offset).
pub fn end_site(avatar: &Avatar, name: &str) -> (JointId, Vec3) {
    let site = avatar
        .skeleton
        .end_sites()
        .iter()
        .find(|s| s.name == name)
        .expect("end site");
    (site.parent, site.offset)
}

/// A sign from HamNoSys symbol names ("finger2,extfingeru,palml,nose,touch"), lowered with
/// the notation spans.
pub fn hamnosys(names: &str) -> signloom::synth::perform::SignInput {
    let converted = signloom::notation::names::from_names(names);
    assert!(
        converted
            .diagnostics
            .iter()
            .all(|d| d.severity != signloom::notation::Severity::Error),
        "{names}: {:?}",
        converted.diagnostics
    );
    let parsed = signloom::notation::parse(&converted.text);
    assert!(parsed.is_ok(), "{names}: {:?}", parsed.diagnostics);
    let (spec, _, spans) = signloom::phonology::lower_parsed_located("TEST", &parsed);
    signloom::synth::perform::SignInput { spec, spans }
}

/// The signs of the NGT corpus file for `gloss` (tests/corpora/ngt-gestural/GLOSS.sigml).
pub fn ngt(gloss: &str) -> Vec<signloom::synth::perform::SignInput> {
    let path = std::path::PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("tests/corpora/ngt-gestural")
        .join(format!("{gloss}.sigml"));
    let text = std::fs::read_to_string(&path).expect("NGT corpus file");
    gestural(&text)
        .into_iter()
        .map(signloom::synth::perform::SignInput::unlocated)
        .collect()
}

/// Every sign of the NGT corpus (tests/corpora/ngt-gestural), in file-name order.
pub fn ngt_all() -> Vec<signloom::synth::perform::SignInput> {
    let dir =
        std::path::PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("tests/corpora/ngt-gestural");
    let mut files: Vec<std::path::PathBuf> = std::fs::read_dir(dir)
        .expect("corpus directory")
        .map(|entry| entry.expect("entry").path())
        .filter(|path| path.extension().is_some_and(|ext| ext == "sigml"))
        .collect();
    files.sort();
    files
        .iter()
        .flat_map(|path| gestural(&std::fs::read_to_string(path).expect("readable")))
        .map(signloom::synth::perform::SignInput::unlocated)
        .collect()
}

/// A sign from HamNoSys symbol names, lowered to its `SignSpec` alone (for the placer).
pub fn spec(names: &str) -> SignSpec {
    hamnosys(names).spec
}

/// Options without ambient motion (exact positions).
pub fn still() -> signloom::synth::perform::PerformOptions {
    signloom::synth::perform::PerformOptions {
        ambient: false,
        ..Default::default()
    }
}

/// `sign` performed on `avatar` with [`still`] options, by a fresh performer.
pub fn performed(avatar: &Avatar, sign: &signloom::synth::perform::SignInput) -> Animation {
    let mut performer = signloom::synth::perform::Performer::new(avatar).expect("built-in avatar");
    performer.perform(std::slice::from_ref(sign), &still())
}

/// The first value of `animation` that is not finite (a frame's root, a joint rotation that
/// is not a finite unit quaternion, a target mark), said as where it is; `None` when all are.
pub fn non_finite(animation: &Animation) -> Option<String> {
    for (i, pose) in animation.frames().iter().enumerate() {
        if !pose.root_position.is_finite() {
            return Some(format!("frame {i}: root {}", pose.root_position));
        }
        if let Some(q) = pose
            .rotations()
            .iter()
            .find(|q| !q.is_finite() || (q.length() - 1.0).abs() >= 1e-3)
        {
            return Some(format!("frame {i}: {q}"));
        }
    }
    animation
        .targets
        .iter()
        .find(|m| !m.position.is_finite() || !m.time.is_finite())
        .map(|m| format!("mark {m:?}"))
}

/// The score (the performance laid out in time, not animated) of the sign `names` on
/// `avatar`, still, its postures placed for a right-handed signer.
pub fn scored(avatar: &Avatar, names: &str) -> signloom::synth::perform::Score {
    let performer = signloom::synth::perform::Performer::new(avatar).unwrap();
    let mut placer =
        signloom::synth::place::Placer::new(avatar, signloom::synth::Side::Right).unwrap();
    let mut source = signloom::synth::perform::PlacerSource {
        placer: &mut placer,
        avatar,
        previous: None,
    };
    performer.score(&mut source, &[hamnosys(names)], &still())
}
