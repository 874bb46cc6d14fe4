//! Looks at the avatars: renders each shipped avatar's rest pose with its sites and the
//! neutral-space grid to PNGs (orthographic views of the procedural body) in the test's
//! temporary directory, and checks that every on-body site lands on the drawn body.

use glam::{Vec2, Vec3};
use image::{Rgb, RgbImage};
use signloom::avatar::{Avatar, AvatarSource, BUILT_IN, Shape, load_source};

/// Pixels per metre for the whole-body views and the close-ups.
const BODY_SCALE: f32 = 700.0;
const CLOSE_UP_SCALE: f32 = 2500.0;
/// A site may project this many pixels off the silhouette (its dot's radius) and still be
/// on the body.
const SILHOUETTE_SLACK_PX: i32 = 2;

/// An orthographic view: `right` and `up` are world directions of the image axes, `towards`
/// points from the body to the viewer.
struct View {
    name: &'static str,
    centre: Vec3,
    right: Vec3,
    up: Vec3,
    towards: Vec3,
    scale: f32,
    size: (u32, u32),
}

impl View {
    fn project(&self, p: Vec3) -> Vec2 {
        let d = p - self.centre;
        Vec2::new(
            self.size.0 as f32 / 2.0 + d.dot(self.right) * self.scale,
            self.size.1 as f32 / 2.0 - d.dot(self.up) * self.scale,
        )
    }

    fn unproject(&self, px: f32, py: f32) -> (f32, f32) {
        (
            (px - self.size.0 as f32 / 2.0) / self.scale,
            (self.size.1 as f32 / 2.0 - py) / self.scale,
        )
    }
}

fn part_colour(name: &str) -> [f32; 3] {
    if name.contains("digit") || name.ends_with("palm") {
        [0.85, 0.62, 0.50]
    } else if name.contains("arm") {
        [0.45, 0.55, 0.75]
    } else if matches!(name, "chest" | "abdomen" | "pelvis") {
        [0.40, 0.48, 0.65]
    } else {
        [0.90, 0.72, 0.60]
    }
}

/// Draws the body; returns the image and a mask of body pixels.
fn draw(avatar: &Avatar, view: &View) -> (RgbImage, Vec<bool>) {
    let (w, h) = view.size;
    let mut image = RgbImage::from_pixel(w, h, Rgb([250, 250, 250]));
    let mut depth = vec![f32::NEG_INFINITY; (w * h) as usize];
    for part in avatar.geometry.parts() {
        let shape = avatar.geometry.rest_shape(part);
        let colour = part_colour(&part.name);
        let (x0, y0, x1, y1) = screen_bounds(&shape, view);
        for py in y0..y1 {
            for px in x0..x1 {
                let (u, v) = view.unproject(px as f32 + 0.5, py as f32 + 0.5);
                let Some((z, shade)) = hit(&shape, view, u, v) else {
                    continue;
                };
                let index = (py * w + px) as usize;
                if z > depth[index] {
                    depth[index] = z;
                    let c = colour.map(|c| ((0.35 + 0.65 * shade) * c * 255.0) as u8);
                    image.put_pixel(px, py, Rgb(c));
                }
            }
        }
    }
    let mask = depth.iter().map(|d| d.is_finite()).collect();
    (image, mask)
}

/// The pixel rectangle a shape can cover (its bounding box, projected).
fn screen_bounds(shape: &Shape, view: &View) -> (u32, u32, u32, u32) {
    let (low, high) = match *shape {
        Shape::Ellipsoid { centre, radii } => (centre - radii, centre + radii),
        Shape::Capsule {
            a,
            b,
            radius_a,
            radius_b,
        } => {
            let r = Vec3::splat(radius_a.max(radius_b));
            (a.min(b) - r, a.max(b) + r)
        }
        Shape::Box {
            centre,
            half_extents,
        } => (centre - half_extents, centre + half_extents),
    };
    let (mut min, mut max) = (Vec2::splat(f32::INFINITY), Vec2::splat(f32::NEG_INFINITY));
    for corner in 0..8 {
        let pick = |bit: usize, axis: usize| {
            if corner & bit == 0 {
                low[axis]
            } else {
                high[axis]
            }
        };
        let p = view.project(Vec3::new(pick(1, 0), pick(2, 1), pick(4, 2)));
        min = min.min(p);
        max = max.max(p);
    }
    let clamp = |v: f32, limit: u32| (v.max(0.0) as u32).min(limit);
    (
        clamp(min.x, view.size.0),
        clamp(min.y, view.size.1),
        clamp(max.x + 1.0, view.size.0),
        clamp(max.y + 1.0, view.size.1),
    )
}

/// Where the view ray through image coordinates (u, v) (metres from the view centre) first
/// meets `shape`: its depth towards the viewer and a shading factor.
fn hit(shape: &Shape, view: &View, u: f32, v: f32) -> Option<(f32, f32)> {
    let origin = view.centre + view.right * u + view.up * v;
    let depth_of = |p: Vec3| (p - view.centre).dot(view.towards);
    match *shape {
        Shape::Ellipsoid { centre, radii } => {
            // Axis-aligned ellipsoid, ray along −towards: solve in scaled space.
            let o = (origin - centre) / radii;
            let d = -view.towards / radii;
            let (a, b, c) = (d.dot(d), 2.0 * o.dot(d), o.dot(o) - 1.0);
            let disc = b * b - 4.0 * a * c;
            (disc >= 0.0).then(|| {
                let t = (-b - disc.sqrt()) / (2.0 * a);
                let p = origin - view.towards * t;
                let n = ((p - centre) / (radii * radii)).normalize();
                (depth_of(p), n.dot(view.towards).max(0.0))
            })
        }
        Shape::Capsule {
            a,
            b,
            radius_a,
            radius_b,
        } => {
            // Distance from the ray to the capsule's axis in the image plane.
            let flat = |p: Vec3| {
                Vec2::new(
                    (p - view.centre).dot(view.right),
                    (p - view.centre).dot(view.up),
                )
            };
            let (fa, fb, q) = (flat(a), flat(b), Vec2::new(u, v));
            let axis = fb - fa;
            let t = ((q - fa).dot(axis) / axis.length_squared().max(1e-12)).clamp(0.0, 1.0);
            let radius = radius_a + (radius_b - radius_a) * t;
            let distance = (q - (fa + axis * t)).length();
            (distance <= radius).then(|| {
                let bulge = (1.0 - (distance / radius).powi(2)).sqrt();
                let centre_depth = depth_of(a + (b - a) * t);
                (centre_depth + bulge * radius, bulge)
            })
        }
        Shape::Box {
            centre,
            half_extents,
        } => {
            let d = origin - centre;
            let inside = (0..3).all(|i| {
                let axis = Vec3::AXES[i];
                view.towards.dot(axis).abs() > 0.5 || d.dot(axis).abs() <= half_extents[i]
            });
            inside.then(|| (depth_of(centre) + view.towards.abs().dot(half_extents), 0.8))
        }
    }
}

fn dot(image: &mut RgbImage, at: Vec2, colour: [u8; 3], radius: i32) {
    for dy in -radius..=radius {
        for dx in -radius..=radius {
            let (x, y) = (at.x as i32 + dx, at.y as i32 + dy);
            if dx * dx + dy * dy <= radius * radius
                && x >= 0
                && y >= 0
                && (x as u32) < image.width()
                && (y as u32) < image.height()
            {
                image.put_pixel(x as u32, y as u32, Rgb(colour));
            }
        }
    }
}

fn views(avatar: &Avatar) -> Vec<View> {
    let skeleton = &avatar.skeleton;
    let centre = |name: &str| skeleton.get(skeleton.joint(name).unwrap()).rest_centre;
    let body_centre = Vec3::new(0.0, (avatar.measurements.height + 0.6) / 2.0, 0.0);
    let head = centre("skullbase") + Vec3::new(0.0, 0.02, 0.0);
    let hand = centre("r_metacarpophalangeal_3");
    vec![
        View {
            name: "front",
            centre: body_centre,
            right: Vec3::X,
            up: Vec3::Y,
            towards: Vec3::Z,
            scale: BODY_SCALE,
            size: (700, 900),
        },
        View {
            name: "left-side",
            centre: body_centre,
            right: Vec3::NEG_Z,
            up: Vec3::Y,
            towards: Vec3::X,
            scale: BODY_SCALE,
            size: (500, 900),
        },
        View {
            name: "face",
            centre: head,
            right: Vec3::X,
            up: Vec3::Y,
            towards: Vec3::Z,
            scale: CLOSE_UP_SCALE,
            size: (600, 700),
        },
        View {
            name: "right-hand-back",
            centre: hand,
            right: Vec3::Z,
            up: Vec3::Y,
            towards: Vec3::NEG_X,
            scale: CLOSE_UP_SCALE,
            size: (600, 700),
        },
    ]
}

#[test]
fn rest_pose_pictures_show_every_site_on_the_body() {
    let directory = std::path::Path::new(env!("CARGO_TARGET_TMPDIR")).join("avatar-pictures");
    std::fs::create_dir_all(&directory).unwrap();
    for (name, _) in BUILT_IN {
        let avatar = load_source(&AvatarSource::BuiltIn(name)).unwrap().avatar;
        for view in views(&avatar) {
            let (mut image, mask) = draw(&avatar, &view);
            let (w, h) = view.size;
            let mut checked = 0;
            for site in avatar.sites.iter() {
                let position = site.rest_position(&avatar.skeleton);
                // Only sites facing the viewer and not hidden behind nearer body parts.
                if site.normal.dot(view.towards) < 0.3 {
                    continue;
                }
                let at = view.project(position);
                let beside = site.name.contains("beside");
                let colour = if beside {
                    [40, 90, 230]
                } else if site.name.starts_with("l_") || site.name.starts_with("r_") {
                    [20, 160, 60]
                } else {
                    [220, 30, 30]
                };
                if !beside && !site.name.contains("teeth") && !site.name.contains("tongue") {
                    let (x, y) = (at.x as i32, at.y as i32);
                    if x >= 0 && y >= 0 && (x as u32) < w && (y as u32) < h {
                        let near_body = (-SILHOUETTE_SLACK_PX..=SILHOUETTE_SLACK_PX).any(|dy| {
                            (-SILHOUETTE_SLACK_PX..=SILHOUETTE_SLACK_PX).any(|dx| {
                                let (px, py) = (x + dx, y + dy);
                                px >= 0
                                    && py >= 0
                                    && (px as u32) < w
                                    && (py as u32) < h
                                    && mask[(py as u32 * w + px as u32) as usize]
                            })
                        });
                        assert!(
                            near_body,
                            "{name} {}: site {} at {at:?} is off the drawn body",
                            view.name, site.name
                        );
                        checked += 1;
                    }
                }
                dot(
                    &mut image,
                    at,
                    colour,
                    if view.scale > 1000.0 { 3 } else { 2 },
                );
            }
            if view.scale < 1000.0 {
                for point in avatar.neutral_space.points() {
                    dot(&mut image, view.project(point.position), [230, 170, 0], 2);
                }
            }
            assert!(
                checked > 20,
                "{name} {}: only {checked} sites visible",
                view.name
            );
            image
                .save(directory.join(format!("{name}-{}.png", view.name)))
                .unwrap();
        }
    }
}
