//! Procedural meshes built once and instanced per shape: one generator makes the sphere,
//! the capsule and the rounded box.
//!
//! The generator tessellates a cube-sphere split into its eight octants. Every vertex
//! carries its direction on the unit sphere (which is also its smooth normal) and the sign
//! of its octant along each axis. The vertex shader places it at
//! `unit + segment * extension` (the +y half optionally scaled, for a tapered capsule):
//! with extension 0 that is a sphere (scaled by the instance
//! into an ellipsoid); pulling the two hemispheres apart along y gives a capsule; pulling
//! all octants apart gives a rounded box. The strips between octants are flat faces with
//! the right constant normal; for a plain sphere they collapse to zero area.

use bytemuck::{Pod, Zeroable};

/// One vertex of a procedural mesh.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, Pod, Zeroable)]
pub struct MeshVertex {
    /// Point on the unit sphere; also the smooth normal.
    pub unit: [f32; 3],
    /// Octant sign (−1 or +1) along each axis.
    pub segment: [f32; 3],
}

/// Triangles of a procedural mesh, counter-clockwise seen from outside.
#[derive(Clone, Debug, PartialEq)]
pub struct MeshData {
    /// Vertices.
    pub vertices: Vec<MeshVertex>,
    /// Three indices per triangle.
    pub indices: Vec<u32>,
}

/// Quads per cube-face quarter edge of the ellipsoid mesh: 8 gives ≈ 5.6° between
/// vertices (a chord error of 0.5 ‰ of the radius), smooth on a head that fills a
/// 1280×800 image; 10 looked the same and cost lavapipe a fifth more time per frame.
pub const ELLIPSOID_DIVISIONS: u32 = 8;
/// Quads per quarter edge of the capsule mesh: 4 (≈ 11°, a chord error of 0.5 % of the
/// radius, 0.05 mm on a finger) is round enough for arm and finger segments, which are small
/// on screen and instanced dozens of times.
pub const CAPSULE_DIVISIONS: u32 = 4;
/// Quads per quarter edge of the rounded box mesh: only the rounded edges are curved, 4
/// (≈ 11°) keeps the palm's edges smooth.
pub const ROUNDED_BOX_DIVISIONS: u32 = 4;

/// Builds the octant-split cube-sphere with `divisions` quads along each quarter of a
/// cube-face edge (each face is a (2·divisions + 1)² grid of quads including the seams).
pub fn octant_sphere(divisions: u32) -> MeshData {
    let divisions = divisions.max(1);
    let per_side = 2 * divisions + 2;
    let mut vertices = Vec::with_capacity((6 * per_side * per_side) as usize);
    let mut indices = Vec::new();
    // Parameter along a face edge: the first half runs −1..0 in the negative octant, the
    // second 0..1 in the positive one, so the seam at 0 is present twice.
    let parameter = |i: u32| -> (f32, f32) {
        if i <= divisions {
            (-1.0 + i as f32 / divisions as f32, -1.0)
        } else {
            ((i - divisions - 1) as f32 / divisions as f32, 1.0)
        }
    };
    for normal_axis in 0..3 {
        for side in [-1.0f32, 1.0] {
            // (u, v, n) is right-handed for side +1; swap u and v for side −1 so that
            // every face is counter-clockwise seen from outside.
            let (mut u_axis, mut v_axis) = ((normal_axis + 1) % 3, (normal_axis + 2) % 3);
            if side < 0.0 {
                std::mem::swap(&mut u_axis, &mut v_axis);
            }
            let first = vertices.len() as u32;
            for j in 0..per_side {
                for i in 0..per_side {
                    let (u, u_sign) = parameter(i);
                    let (v, v_sign) = parameter(j);
                    // tan() spreads the cube-face grid evenly over the sphere's angles.
                    let mut cube = [0.0f32; 3];
                    cube[normal_axis] = side;
                    cube[u_axis] = (u * std::f32::consts::FRAC_PI_4).tan();
                    cube[v_axis] = (v * std::f32::consts::FRAC_PI_4).tan();
                    let unit = glam::Vec3::from(cube).normalize();
                    let mut segment = [0.0f32; 3];
                    segment[normal_axis] = side;
                    segment[u_axis] = u_sign;
                    segment[v_axis] = v_sign;
                    vertices.push(MeshVertex {
                        unit: unit.into(),
                        segment,
                    });
                }
            }
            for j in 0..per_side - 1 {
                for i in 0..per_side - 1 {
                    let corner = first + j * per_side + i;
                    let (a, b, c, d) =
                        (corner, corner + 1, corner + per_side + 1, corner + per_side);
                    indices.extend_from_slice(&[a, b, c, a, c, d]);
                }
            }
        }
    }
    MeshData { vertices, indices }
}

#[cfg(test)]
mod tests {
    use super::*;
    use glam::Vec3;

    fn place(vertex: &MeshVertex, extension: Vec3) -> Vec3 {
        Vec3::from(vertex.unit) + Vec3::from(vertex.segment) * extension
    }

    #[test]
    fn every_vertex_is_on_the_unit_sphere_in_its_octant() {
        let mesh = octant_sphere(4);
        for v in &mesh.vertices {
            let unit = Vec3::from(v.unit);
            assert!((unit.length() - 1.0).abs() < 1e-5);
            for axis in 0..3 {
                // A vertex never lies strictly on the far side of its octant.
                assert!(unit[axis] * v.segment[axis] >= -1e-6, "{v:?}");
            }
        }
    }

    #[test]
    fn triangles_face_outwards_for_every_extension() {
        let mesh = octant_sphere(3);
        for extension in [
            Vec3::ZERO,
            Vec3::new(0.0, 2.0, 0.0),
            Vec3::new(0.5, 1.0, 3.0),
        ] {
            let mut area_outwards = 0.0;
            for tri in mesh.indices.chunks(3) {
                let [a, b, c] =
                    [0, 1, 2].map(|k| place(&mesh.vertices[tri[k] as usize], extension));
                let normal = (b - a).cross(c - a);
                let centre = (a + b + c) / 3.0;
                // Each triangle faces away from the centre of the (convex) shape.
                assert!(normal.dot(centre) >= -1e-6, "{extension}: {a} {b} {c}");
                area_outwards += normal.length() * 0.5;
            }
            assert!(area_outwards > 0.0);
        }
    }

    #[test]
    fn the_mesh_is_closed() {
        // Closed surface: the signed volume equals that of the shape (unit sphere here),
        // which fails if any face or seam is missing.
        let mesh = octant_sphere(ELLIPSOID_DIVISIONS);
        let extension = Vec3::new(0.0, 1.5, 0.0);
        let volume: f32 = mesh
            .indices
            .chunks(3)
            .map(|tri| {
                let [a, b, c] =
                    [0, 1, 2].map(|k| place(&mesh.vertices[tri[k] as usize], extension));
                a.dot(b.cross(c)) / 6.0
            })
            .sum();
        // Capsule of radius 1 and cylinder length 3: 4/3·π + π·3.
        let expected = 4.0 / 3.0 * std::f32::consts::PI + std::f32::consts::PI * 3.0;
        assert!(
            (volume - expected).abs() / expected < 0.01,
            "{volume} vs {expected}"
        );
    }
}
