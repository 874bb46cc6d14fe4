//! The H-Anim 2.0 (ISO/IEC 19774-1:2019) LOA-2 upper-body hierarchy with the default
//! humanoid's joint centres: the fixed structure every avatar shares and the proportions the
//! measurements scale.
//!
//! Centres are metres in the default pose (standing, arms down, palms towards the thighs,
//! thumbs forward), +Y up, facing +Z, +X the humanoid's left. They are transcribed from the
//! H-Anim working group's default values (see `tests/corpora/hanim2-default/`), with the one
//! known erratum corrected (right little-finger DIP, below).

/// How a joint's offset from its parent is scaled by the measurements (see
/// [`super::Measurements`]). Each H-Anim segment belongs to exactly one class.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Scaling {
    /// Spine, neck, pelvis, clavicle and scapula: x by shoulder width, y by the trunk's
    /// vertical factor (from height), z by torso depth.
    Trunk,
    /// Shoulder → elbow: stretched to exactly the upper-arm length.
    UpperArm,
    /// Elbow → wrist: stretched to exactly the forearm length.
    Forearm,
    /// Palm and fingers: along the hand (y) by hand length, across (x, z) by hand breadth.
    Hand,
    /// Thumb beyond its carpometacarpal joint: uniformly by hand length.
    Thumb,
    /// Skull base → top of the head: per axis by head width, height and depth.
    Head,
}

/// One joint of the default humanoid.
#[derive(Clone, Copy, Debug)]
pub struct JointSpec {
    /// H-Anim 2.0 joint name.
    pub name: &'static str,
    /// H-Anim name of the segment the joint moves.
    pub segment: &'static str,
    /// Parent joint (None for `humanoid_root`). Parents precede children in [`JOINTS`].
    pub parent: Option<&'static str>,
    /// Default centre (m).
    pub centre: [f32; 3],
    /// Which measurement scales the offset from the parent.
    pub scaling: Scaling,
}

/// An end-effector site (`_tip`) of the default humanoid.
#[derive(Clone, Copy, Debug)]
pub struct EndSiteSpec {
    /// H-Anim site name.
    pub name: &'static str,
    /// Joint whose segment carries the site.
    pub parent: &'static str,
    /// Default position (m); `None` for the little-finger tips, which the sources do not give
    /// (derived from the ring finger's proportions, see [`little_tip_offset`]).
    pub centre: Option<[f32; 3]>,
    /// Which measurement scales the offset from the parent.
    pub scaling: Scaling,
}

const fn j(
    name: &'static str,
    segment: &'static str,
    parent: Option<&'static str>,
    centre: [f32; 3],
    scaling: Scaling,
) -> JointSpec {
    JointSpec {
        name,
        segment,
        parent,
        centre,
        scaling,
    }
}

use Scaling::{Forearm, Hand, Head, Thumb, Trunk, UpperArm};

/// The LOA-2 upper-body joints (legs are not modelled: signing does not use them), parents
/// first. 11 trunk/neck joints and 24 per arm (clavicle, scapula, shoulder, elbow, wrist and
/// the 19 finger joints).
pub const JOINTS: [JointSpec; 59] = [
    j("humanoid_root", "sacrum", None, [0.0, 0.824, 0.0277], Trunk),
    j(
        "sacroiliac",
        "pelvis",
        Some("humanoid_root"),
        [0.0, 0.9149, 0.0016],
        Trunk,
    ),
    j(
        "vl5",
        "l5",
        Some("humanoid_root"),
        [0.0028, 1.0568, -0.0776],
        Trunk,
    ),
    j("vl3", "l3", Some("vl5"), [0.0041, 1.1276, -0.0796], Trunk),
    j("vl1", "l1", Some("vl3"), [0.0048, 1.1912, -0.0805], Trunk),
    j("vt10", "t10", Some("vl1"), [0.0056, 1.2848, -0.0822], Trunk),
    j("vt6", "t6", Some("vt10"), [0.0059, 1.3866, -0.08], Trunk),
    j("vt1", "t1", Some("vt6"), [0.0065, 1.4951, -0.0387], Trunk),
    j("vc4", "c4", Some("vt1"), [0.0066, 1.5662, -0.0084], Trunk),
    j("vc2", "c2", Some("vc4"), [0.0066, 1.5928, -0.0103], Trunk),
    j(
        "skullbase",
        "skull",
        Some("vc2"),
        [0.0044, 1.6209, 0.0236],
        Trunk,
    ),
    // Left arm.
    j(
        "l_sternoclavicular",
        "l_clavicle",
        Some("vt1"),
        [0.082, 1.4488, -0.0353],
        Trunk,
    ),
    j(
        "l_acromioclavicular",
        "l_scapula",
        Some("l_sternoclavicular"),
        [0.0962, 1.4269, -0.0424],
        Trunk,
    ),
    j(
        "l_shoulder",
        "l_upperarm",
        Some("l_acromioclavicular"),
        [0.2029, 1.4376, -0.0387],
        Trunk,
    ),
    j(
        "l_elbow",
        "l_forearm",
        Some("l_shoulder"),
        [0.2014, 1.1357, -0.0682],
        UpperArm,
    ),
    j(
        "l_radiocarpal",
        "l_carpal",
        Some("l_elbow"),
        [0.1984, 0.8663, -0.0583],
        Forearm,
    ),
    j(
        "l_carpometacarpal_1",
        "l_metacarpal_1",
        Some("l_radiocarpal"),
        [0.1924, 0.8472, -0.0534],
        Hand,
    ),
    j(
        "l_metacarpophalangeal_1",
        "l_carpal_proximal_phalanx_1",
        Some("l_carpometacarpal_1"),
        [0.1951, 0.8226, 0.0246],
        Thumb,
    ),
    j(
        "l_carpal_interphalangeal_1",
        "l_carpal_distal_phalanx_1",
        Some("l_metacarpophalangeal_1"),
        [0.1955, 0.8159, 0.0464],
        Thumb,
    ),
    j(
        "l_carpometacarpal_2",
        "l_metacarpal_2",
        Some("l_radiocarpal"),
        [0.1983, 0.8024, -0.028],
        Hand,
    ),
    j(
        "l_metacarpophalangeal_2",
        "l_carpal_proximal_phalanx_2",
        Some("l_carpometacarpal_2"),
        [0.1983, 0.7815, -0.028],
        Hand,
    ),
    j(
        "l_carpal_proximal_interphalangeal_2",
        "l_carpal_middle_phalanx_2",
        Some("l_metacarpophalangeal_2"),
        [0.2017, 0.7363, -0.0248],
        Hand,
    ),
    j(
        "l_carpal_distal_interphalangeal_2",
        "l_carpal_distal_phalanx_2",
        Some("l_carpal_proximal_interphalangeal_2"),
        [0.2028, 0.7139, -0.0236],
        Hand,
    ),
    j(
        "l_carpometacarpal_3",
        "l_metacarpal_3",
        Some("l_radiocarpal"),
        [0.1987, 0.8029, -0.053],
        Hand,
    ),
    j(
        "l_metacarpophalangeal_3",
        "l_carpal_proximal_phalanx_3",
        Some("l_carpometacarpal_3"),
        [0.1987, 0.7818, -0.053],
        Hand,
    ),
    j(
        "l_carpal_proximal_interphalangeal_3",
        "l_carpal_middle_phalanx_3",
        Some("l_metacarpophalangeal_3"),
        [0.2013, 0.7273, -0.0503],
        Hand,
    ),
    j(
        "l_carpal_distal_interphalangeal_3",
        "l_carpal_distal_phalanx_3",
        Some("l_carpal_proximal_interphalangeal_3"),
        [0.2026, 0.7011, -0.0494],
        Hand,
    ),
    j(
        "l_carpometacarpal_4",
        "l_metacarpal_4",
        Some("l_radiocarpal"),
        [0.1956, 0.8019, -0.0794],
        Hand,
    ),
    j(
        "l_metacarpophalangeal_4",
        "l_carpal_proximal_phalanx_4",
        Some("l_carpometacarpal_4"),
        [0.1956, 0.7815, -0.0794],
        Hand,
    ),
    j(
        "l_carpal_proximal_interphalangeal_4",
        "l_carpal_middle_phalanx_4",
        Some("l_metacarpophalangeal_4"),
        [0.1973, 0.7287, -0.0777],
        Hand,
    ),
    j(
        "l_carpal_distal_interphalangeal_4",
        "l_carpal_distal_phalanx_4",
        Some("l_carpal_proximal_interphalangeal_4"),
        [0.1983, 0.7045, -0.0767],
        Hand,
    ),
    j(
        "l_carpometacarpal_5",
        "l_metacarpal_5",
        Some("l_radiocarpal"),
        [0.1925, 0.8066, -0.1036],
        Hand,
    ),
    j(
        "l_metacarpophalangeal_5",
        "l_carpal_proximal_phalanx_5",
        Some("l_carpometacarpal_5"),
        [0.1925, 0.7866, -0.1036],
        Hand,
    ),
    j(
        "l_carpal_proximal_interphalangeal_5",
        "l_carpal_middle_phalanx_5",
        Some("l_metacarpophalangeal_5"),
        [0.1938, 0.7452, -0.1024],
        Hand,
    ),
    j(
        "l_carpal_distal_interphalangeal_5",
        "l_carpal_distal_phalanx_5",
        Some("l_carpal_proximal_interphalangeal_5"),
        [0.1948, 0.7277, -0.1017],
        Hand,
    ),
    // Right arm.
    j(
        "r_sternoclavicular",
        "r_clavicle",
        Some("vt1"),
        [-0.0694, 1.46, -0.033],
        Trunk,
    ),
    j(
        "r_acromioclavicular",
        "r_scapula",
        Some("r_sternoclavicular"),
        [-0.0836, 1.4281, -0.0401],
        Trunk,
    ),
    j(
        "r_shoulder",
        "r_upperarm",
        Some("r_acromioclavicular"),
        [-0.1907, 1.4407, -0.0325],
        Trunk,
    ),
    j(
        "r_elbow",
        "r_forearm",
        Some("r_shoulder"),
        [-0.1949, 1.1388, -0.062],
        UpperArm,
    ),
    j(
        "r_radiocarpal",
        "r_carpal",
        Some("r_elbow"),
        [-0.1959, 0.8694, -0.0521],
        Forearm,
    ),
    j(
        "r_carpometacarpal_1",
        "r_metacarpal_1",
        Some("r_radiocarpal"),
        [-0.1899, 0.8502, -0.0473],
        Hand,
    ),
    j(
        "r_metacarpophalangeal_1",
        "r_carpal_proximal_phalanx_1",
        Some("r_carpometacarpal_1"),
        [-0.1874, 0.8256, 0.0306],
        Thumb,
    ),
    j(
        "r_carpal_interphalangeal_1",
        "r_carpal_distal_phalanx_1",
        Some("r_metacarpophalangeal_1"),
        [-0.1864, 0.819, 0.0506],
        Thumb,
    ),
    j(
        "r_carpometacarpal_2",
        "r_metacarpal_2",
        Some("r_radiocarpal"),
        [-0.1961, 0.8055, -0.0218],
        Hand,
    ),
    j(
        "r_metacarpophalangeal_2",
        "r_carpal_proximal_phalanx_2",
        Some("r_carpometacarpal_2"),
        [-0.1961, 0.7846, -0.0218],
        Hand,
    ),
    j(
        "r_carpal_proximal_interphalangeal_2",
        "r_carpal_middle_phalanx_2",
        Some("r_metacarpophalangeal_2"),
        [-0.1954, 0.7393, -0.0185],
        Hand,
    ),
    j(
        "r_carpal_distal_interphalangeal_2",
        "r_carpal_distal_phalanx_2",
        Some("r_carpal_proximal_interphalangeal_2"),
        [-0.1945, 0.7169, -0.0173],
        Hand,
    ),
    j(
        "r_carpometacarpal_3",
        "r_metacarpal_3",
        Some("r_radiocarpal"),
        [-0.1972, 0.806, -0.0468],
        Hand,
    ),
    j(
        "r_metacarpophalangeal_3",
        "r_carpal_proximal_phalanx_3",
        Some("r_carpometacarpal_3"),
        [-0.1972, 0.7849, -0.0468],
        Hand,
    ),
    j(
        "r_carpal_proximal_interphalangeal_3",
        "r_carpal_middle_phalanx_3",
        Some("r_metacarpophalangeal_3"),
        [-0.195, 0.7304, -0.0441],
        Hand,
    ),
    j(
        "r_carpal_distal_interphalangeal_3",
        "r_carpal_distal_phalanx_3",
        Some("r_carpal_proximal_interphalangeal_3"),
        [-0.1939, 0.7042, -0.0432],
        Hand,
    ),
    j(
        "r_carpometacarpal_4",
        "r_metacarpal_4",
        Some("r_radiocarpal"),
        [-0.1951, 0.8049, -0.0732],
        Hand,
    ),
    j(
        "r_metacarpophalangeal_4",
        "r_carpal_proximal_phalanx_4",
        Some("r_carpometacarpal_4"),
        [-0.1951, 0.7845, -0.0732],
        Hand,
    ),
    j(
        "r_carpal_proximal_interphalangeal_4",
        "r_carpal_middle_phalanx_4",
        Some("r_metacarpophalangeal_4"),
        [-0.192, 0.7318, -0.0716],
        Hand,
    ),
    j(
        "r_carpal_distal_interphalangeal_4",
        "r_carpal_distal_phalanx_4",
        Some("r_carpal_proximal_interphalangeal_4"),
        [-0.1908, 0.7077, -0.0706],
        Hand,
    ),
    j(
        "r_carpometacarpal_5",
        "r_metacarpal_5",
        Some("r_radiocarpal"),
        [-0.1926, 0.8096, -0.0975],
        Hand,
    ),
    j(
        "r_metacarpophalangeal_5",
        "r_carpal_proximal_phalanx_5",
        Some("r_carpometacarpal_5"),
        [-0.1926, 0.7896, -0.0975],
        Hand,
    ),
    j(
        "r_carpal_proximal_interphalangeal_5",
        "r_carpal_middle_phalanx_5",
        Some("r_metacarpophalangeal_5"),
        [-0.1902, 0.7483, -0.0963],
        Hand,
    ),
    // Erratum: the source gives y = 0.754, above this joint's own PIP (0.7483). The left
    // hand's PIP→DIP drop (0.0175 m) puts it at 0.7308.
    j(
        "r_carpal_distal_interphalangeal_5",
        "r_carpal_distal_phalanx_5",
        Some("r_carpal_proximal_interphalangeal_5"),
        [-0.1908, RIGHT_LITTLE_DIP_Y, -0.096],
        Hand,
    ),
];

/// Corrected height of `r_carpal_distal_interphalangeal_5` (see the erratum in [`JOINTS`]).
pub const RIGHT_LITTLE_DIP_Y: f32 = 0.7308;

const fn tip(
    name: &'static str,
    parent: &'static str,
    centre: Option<[f32; 3]>,
    scaling: Scaling,
) -> EndSiteSpec {
    EndSiteSpec {
        name,
        parent,
        centre,
        scaling,
    }
}

/// End-effector sites: the top of the head and the ten fingertips. The sources give the left
/// thumb, index, middle and ring tips; the right tips are their mirror images relative to
/// the last joint, and the little-finger tips follow the ring finger's proportions.
pub const END_SITES: [EndSiteSpec; 11] = [
    tip(
        "skull_tip",
        "skullbase",
        Some([0.005, 1.7504, 0.0055]),
        Head,
    ),
    tip(
        "l_carpal_distal_phalanx_1_tip",
        "l_carpal_interphalangeal_1",
        Some([0.1982, 0.8061, 0.0759]),
        Thumb,
    ),
    tip(
        "l_carpal_distal_phalanx_2_tip",
        "l_carpal_distal_interphalangeal_2",
        Some([0.2089, 0.6858, -0.0245]),
        Hand,
    ),
    tip(
        "l_carpal_distal_phalanx_3_tip",
        "l_carpal_distal_interphalangeal_3",
        Some([0.208, 0.6731, -0.0491]),
        Hand,
    ),
    tip(
        "l_carpal_distal_phalanx_4_tip",
        "l_carpal_distal_interphalangeal_4",
        Some([0.2035, 0.675, -0.0756]),
        Hand,
    ),
    tip(
        "l_carpal_distal_phalanx_5_tip",
        "l_carpal_distal_interphalangeal_5",
        None,
        Hand,
    ),
    tip(
        "r_carpal_distal_phalanx_1_tip",
        "r_carpal_interphalangeal_1",
        None,
        Thumb,
    ),
    tip(
        "r_carpal_distal_phalanx_2_tip",
        "r_carpal_distal_interphalangeal_2",
        None,
        Hand,
    ),
    tip(
        "r_carpal_distal_phalanx_3_tip",
        "r_carpal_distal_interphalangeal_3",
        None,
        Hand,
    ),
    tip(
        "r_carpal_distal_phalanx_4_tip",
        "r_carpal_distal_interphalangeal_4",
        None,
        Hand,
    ),
    tip(
        "r_carpal_distal_phalanx_5_tip",
        "r_carpal_distal_interphalangeal_5",
        None,
        Hand,
    ),
];

/// The spec of the joint called `name`.
pub fn joint_spec(name: &str) -> Option<&'static JointSpec> {
    JOINTS.iter().find(|spec| spec.name == name)
}

fn centre_of(name: &str) -> glam::Vec3 {
    let spec = joint_spec(name).unwrap_or_else(|| panic!("H-Anim table names `{name}`"));
    glam::Vec3::from(spec.centre)
}

/// Default offset of a fingertip from its last joint. Left thumb to ring come from the
/// sources; right tips mirror the left ones (x negated); the little-finger distal phalanx is
/// the middle phalanx times the ring finger's distal/middle ratio, along the middle
/// phalanx's direction.
pub fn default_tip_offset(spec: &EndSiteSpec) -> glam::Vec3 {
    if let Some(centre) = spec.centre {
        return glam::Vec3::from(centre) - centre_of(spec.parent);
    }
    let left_name = format!("l_{}", &spec.name[2..]);
    let left = END_SITES
        .iter()
        .find(|s| s.name == left_name)
        .expect("every right tip has a left counterpart");
    let left_offset = match left.centre {
        Some(_) => default_tip_offset(left),
        None => little_tip_offset("l"),
    };
    if spec.name.starts_with("r_") {
        if spec.name.ends_with("_5_tip") {
            little_tip_offset("r")
        } else {
            left_offset * glam::Vec3::new(-1.0, 1.0, 1.0)
        }
    } else {
        left_offset
    }
}

/// The little-finger tip offset for one side (`"l"` or `"r"`), from that side's own little
/// middle phalanx and the left ring finger's distal/middle length ratio (≈ 1.24).
pub fn little_tip_offset(side: &str) -> glam::Vec3 {
    let ring_tip = glam::Vec3::from([0.2035, 0.675, -0.0756]);
    let ring_dip = centre_of("l_carpal_distal_interphalangeal_4");
    let ring_pip = centre_of("l_carpal_proximal_interphalangeal_4");
    let ratio = (ring_tip - ring_dip).length() / (ring_dip - ring_pip).length();
    let dip = centre_of(&format!("{side}_carpal_distal_interphalangeal_5"));
    let pip = centre_of(&format!("{side}_carpal_proximal_interphalangeal_5"));
    (dip - pip) * ratio
}
