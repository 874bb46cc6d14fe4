//! BVH export, read back: a small BVH reader (written from the format, not from the writer)
//! rebuilds every joint's world position from the file's OFFSETs and Euler channels, and they
//! must match the animation's own forward kinematics within 0.1 mm on both avatars. The file's
//! layout is checked against what Blender's importer expects line by line.

mod animation_support;

use animation_support::{Reach, avatars, fingers_up, reach, through_keys};
use glam::{DQuat, DVec3, Quat, Vec3};
use signloom::avatar::{Avatar, Pose};
use signloom::export::{BVH_UNITS_PER_METRE, write_bvh};
use signloom::synth::{Animation, Side};

/// 0.1 mm, the brief's round-trip tolerance.
const ROUND_TRIP_TOLERANCE_M: f64 = 1e-4;

struct BvhJoint {
    name: String,
    parent: Option<usize>,
    offset: DVec3,
    channels: Vec<String>,
    end_site: Option<DVec3>,
}

struct Bvh {
    joints: Vec<BvhJoint>,
    frame_time: f64,
    frames: Vec<Vec<f64>>,
}

/// Reads a BVH file, checking the line layout Blender's importer relies on (`{` on its own
/// line after ROOT/JOINT/End Site, then OFFSET, then CHANNELS).
fn read_bvh(text: &str) -> Bvh {
    let lines: Vec<Vec<&str>> = text
        .lines()
        .map(|l| l.split_whitespace().collect::<Vec<_>>())
        .filter(|l| !l.is_empty())
        .collect();
    assert_eq!(lines[0], ["HIERARCHY"]);
    let mut joints: Vec<BvhJoint> = Vec::new();
    let mut stack: Vec<Option<usize>> = Vec::new();
    let mut i = 1;
    let number = |s: &str| s.parse::<f64>().unwrap_or_else(|_| panic!("number: {s}"));
    let vector = |l: &[&str]| DVec3::new(number(l[1]), number(l[2]), number(l[3]));
    loop {
        let line = &lines[i];
        match line[0] {
            "ROOT" | "JOINT" => {
                assert_eq!(line.len(), 2, "one name without spaces: {line:?}");
                assert_eq!(line[0] == "ROOT", joints.is_empty(), "one ROOT, first");
                assert_eq!(lines[i + 1], ["{"]);
                assert_eq!(lines[i + 2][0], "OFFSET");
                assert_eq!(lines[i + 3][0], "CHANNELS");
                let count: usize = lines[i + 3][1].parse().unwrap();
                let channels: Vec<String> =
                    lines[i + 3][2..].iter().map(|s| s.to_string()).collect();
                assert_eq!(channels.len(), count);
                joints.push(BvhJoint {
                    name: line[1].to_string(),
                    parent: stack.last().copied().flatten(),
                    offset: vector(&lines[i + 2]),
                    channels,
                    end_site: None,
                });
                stack.push(Some(joints.len() - 1));
                i += 4;
            }
            "End" => {
                assert_eq!(line[1], "Site");
                assert_eq!(lines[i + 1], ["{"]);
                assert_eq!(lines[i + 2][0], "OFFSET");
                assert_eq!(lines[i + 3], ["}"]);
                let owner = stack
                    .last()
                    .copied()
                    .flatten()
                    .expect("End Site in a joint");
                assert!(joints[owner].end_site.is_none(), "one End Site per joint");
                joints[owner].end_site = Some(vector(&lines[i + 2]));
                i += 4;
            }
            "}" => {
                stack.pop();
                i += 1;
            }
            "MOTION" => break,
            other => panic!("unexpected line starting with {other}"),
        }
    }
    assert!(stack.is_empty(), "braces balance");
    assert_eq!(lines[i + 1][0], "Frames:");
    let frame_count: usize = lines[i + 1][1].parse().unwrap();
    assert_eq!(&lines[i + 2][..2], ["Frame", "Time:"]);
    let frame_time = number(lines[i + 2][2]);
    let channel_count: usize = joints.iter().map(|j| j.channels.len()).sum();
    let frames: Vec<Vec<f64>> = lines[i + 3..]
        .iter()
        .map(|l| {
            assert_eq!(l.len(), channel_count, "one value per channel");
            l.iter().map(|s| number(s)).collect()
        })
        .collect();
    assert_eq!(frames.len(), frame_count);
    Bvh {
        joints,
        frame_time,
        frames,
    }
}

/// World positions (m) of every joint, then of every End Site, for frame `frame`.
fn bvh_positions(bvh: &Bvh, frame: usize) -> (Vec<DVec3>, Vec<Option<DVec3>>) {
    let values = &bvh.frames[frame];
    let mut cursor = 0;
    let mut positions: Vec<DVec3> = Vec::new();
    let mut orientations: Vec<DQuat> = Vec::new();
    let mut ends = Vec::new();
    for joint in &bvh.joints {
        let mut translation = joint.offset;
        let mut rotation = DQuat::IDENTITY;
        for channel in &joint.channels {
            let v = values[cursor];
            cursor += 1;
            match channel.as_str() {
                "Xposition" => translation.x = v,
                "Yposition" => translation.y = v,
                "Zposition" => translation.z = v,
                // Channels listed A B C give R = R_A·R_B·R_C.
                "Xrotation" => rotation *= DQuat::from_rotation_x(v.to_radians()),
                "Yrotation" => rotation *= DQuat::from_rotation_y(v.to_radians()),
                "Zrotation" => rotation *= DQuat::from_rotation_z(v.to_radians()),
                other => panic!("unknown channel {other}"),
            }
        }
        let (position, orientation) = match joint.parent {
            None => (translation, rotation),
            Some(p) => (
                positions[p] + orientations[p] * translation,
                orientations[p] * rotation,
            ),
        };
        positions.push(position);
        orientations.push(orientation);
        ends.push(joint.end_site.map(|e| position + orientation * e));
    }
    let scale = 1.0 / BVH_UNITS_PER_METRE;
    (
        positions.into_iter().map(|p| p * scale).collect(),
        ends.into_iter().map(|e| e.map(|e| e * scale)).collect(),
    )
}

/// Rest → right fingertip on the nose while the left hand goes to the chest and the trunk
/// bends and turns a little and the whole body steps forward; the right elbow flexes past
/// 90° on the way (the Euler singularity of Z-X-Y channels).
fn signing(avatar: &Avatar, fps: f32) -> Animation {
    let rest = Pose::rest(&avatar.skeleton);
    let mut bowed = rest.clone();
    bowed.set_rotation(
        avatar.skeleton.joint("vl3").unwrap(),
        Quat::from_rotation_x(0.1) * Quat::from_rotation_y(0.15),
    );
    bowed.set_rotation(
        avatar.skeleton.joint("skullbase").unwrap(),
        Quat::from_rotation_y(-0.2),
    );
    bowed.root_position += Vec3::new(0.02, 0.0, 0.05);
    let (nose, _) = reach(
        avatar,
        &bowed,
        &Reach {
            side: Side::Right,
            site: "nose",
            gap: 0.0,
            hand_rotation: fingers_up(Side::Right),
            time: 0.6,
            wanted: 0.0,
        },
    );
    let (both, _) = reach(
        avatar,
        &nose,
        &Reach {
            side: Side::Left,
            site: "chest",
            gap: 0.03,
            hand_rotation: Quat::from_rotation_z(2.0) * Quat::from_rotation_y(-0.6),
            time: 1.0,
            wanted: 0.03,
        },
    );
    through_keys(&[(0.0, rest), (0.6, nose), (1.0, both), (1.3, bowed)], fps)
}

#[test]
fn the_bvh_rebuilds_every_joint_and_tip_within_a_tenth_of_a_millimetre() {
    for avatar in avatars() {
        let animation = signing(&avatar, 30.0);
        let text = write_bvh(&animation, &avatar.skeleton);
        let bvh = read_bvh(&text);
        assert!((bvh.frame_time - 1.0 / 30.0).abs() < 1e-6);
        assert_eq!(bvh.frames.len(), animation.frames().len());
        assert_eq!(bvh.joints.len(), avatar.skeleton.joints().len());
        assert_eq!(
            bvh.joints[0].channels[..3],
            ["Xposition", "Yposition", "Zposition"]
        );
        for joint in &bvh.joints {
            let mut rotations: Vec<&str> = joint
                .channels
                .iter()
                .rev()
                .take(3)
                .map(|c| c.as_str())
                .collect();
            rotations.sort();
            assert_eq!(
                rotations,
                ["Xrotation", "Yrotation", "Zrotation"],
                "{}",
                joint.name
            );
        }
        // The trunk keeps the customary order.
        assert_eq!(
            bvh.joints[0].channels[3..],
            ["Zrotation", "Xrotation", "Yrotation"]
        );
        let mut worst = 0.0_f64;
        for (frame, pose) in animation.frames().iter().enumerate() {
            let world = avatar.skeleton.forward_kinematics(pose);
            let (positions, ends) = bvh_positions(&bvh, frame);
            for (joint, position) in bvh.joints.iter().zip(&positions) {
                let id = avatar.skeleton.joint(&joint.name).expect("an avatar joint");
                worst = worst.max(position.distance(world.positions[id.0].as_dvec3()));
            }
            for (site, position) in avatar.skeleton.end_sites().iter().zip(&world.end_sites) {
                let owner = bvh
                    .joints
                    .iter()
                    .position(|j| j.name == avatar.skeleton.get(site.parent).name)
                    .unwrap();
                let rebuilt = ends[owner].expect("fingertips and skull tip are End Sites");
                worst = worst.max(rebuilt.distance(position.as_dvec3()));
            }
        }
        assert!(
            worst < ROUND_TRIP_TOLERANCE_M,
            "{}: worst joint {:.4} mm off",
            avatar.name,
            worst * 1e3
        );
    }
}

#[test]
fn every_leaf_has_an_end_site_and_channel_curves_do_not_flip() {
    let avatar = &avatars()[0];
    let animation = signing(avatar, 60.0);
    let bvh = read_bvh(&write_bvh(&animation, &avatar.skeleton));
    for (k, joint) in bvh.joints.iter().enumerate() {
        let has_children = bvh.joints.iter().any(|j| j.parent == Some(k));
        assert_eq!(joint.end_site.is_some(), !has_children, "{}", joint.name);
    }
    // At 60 fps no joint of this motion turns more than a few degrees between frames, so a
    // jump of tens of degrees in a channel would be an Euler flip (bad for interpolation).
    for pair in bvh.frames.windows(2) {
        for (channel, (a, b)) in pair[0].iter().zip(&pair[1]).enumerate().skip(3) {
            let joint = &bvh.joints[(channel - 3) / 3].name;
            assert!((a - b).abs() < 20.0, "{joint} channel {channel}: {a} → {b}");
        }
    }
    // The right elbow does flex past 90°, where Z-X-Y channels are singular.
    let elbow = avatar.skeleton.joint("r_elbow").unwrap();
    let max_flexion = animation
        .frames()
        .iter()
        .map(|p| p.rotation(elbow).angle_between(Quat::IDENTITY))
        .fold(0.0, f32::max);
    assert!(
        max_flexion > 90f32.to_radians(),
        "{}",
        max_flexion.to_degrees()
    );
}
