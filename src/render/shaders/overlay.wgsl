// Overlay dots and segments of constant on-screen size, drawn after the meshes, with
// smooth (alpha-blended) edges.

// Extra pixels around each quad so the smooth edge is not cut off.
const EDGE_PX: f32 = 1.0;

// The six corners of a quad as two triangles.
fn quad_corner(index: u32) -> vec2<f32> {
    var corners = array<vec2<f32>, 6>(
        vec2<f32>(-1.0, -1.0), vec2<f32>(1.0, -1.0), vec2<f32>(1.0, 1.0),
        vec2<f32>(-1.0, -1.0), vec2<f32>(1.0, 1.0), vec2<f32>(-1.0, 1.0),
    );
    return corners[index];
}

// Moves a world point towards the eye so marks lying on a surface are not half hidden by it.
fn pulled(world: vec3<f32>) -> vec3<f32> {
    let to_eye = frame.eye.xyz - world;
    let distance = length(to_eye);
    return world + to_eye / max(distance, 1e-6) * min(frame.viewport.z, 0.5 * distance);
}

// Clip-space offset for a pixel offset at a clip-space point.
fn pixel_offset(pixels: vec2<f32>, w: f32) -> vec4<f32> {
    return vec4<f32>(pixels * 2.0 / frame.viewport.xy * w, 0.0, 0.0);
}

const OUTSIDE: vec4<f32> = vec4<f32>(2.0, 2.0, 2.0, 1.0);

struct PointIn {
    @location(0) position_diameter: vec4<f32>,
    // rgb: linear colour; a: opacity.
    @location(1) colour: vec4<f32>,
};

struct MarkOut {
    @builtin(position) clip: vec4<f32>,
    @location(0) colour: vec4<f32>,
    // Points: offset from the centre in pixels. Lines: x unused, y across in pixels.
    @location(1) offset_px: vec2<f32>,
    @location(2) radius_px: f32,
};

@vertex
fn vs_point(@builtin(vertex_index) vertex: u32, in: PointIn) -> MarkOut {
    var out: MarkOut;
    let radius = 0.5 * in.position_diameter.w;
    let corner = quad_corner(vertex) * (radius + EDGE_PX);
    let centre = frame.view_proj * vec4<f32>(pulled(in.position_diameter.xyz), 1.0);
    out.clip = select(OUTSIDE, centre + pixel_offset(corner, centre.w), centre.z >= 0.0);
    out.colour = in.colour;
    out.offset_px = corner;
    out.radius_px = radius;
    return out;
}

@fragment
fn fs_point(in: MarkOut) -> @location(0) vec4<f32> {
    let distance = length(in.offset_px);
    let coverage = clamp(in.radius_px - distance + 0.5, 0.0, 1.0);
    // A darker rim (about 1.5 px) keeps a dot readable on skin of the same hue.
    let rim = smoothstep(in.radius_px - 2.0, in.radius_px - 1.0, distance);
    let linear = mix(in.colour.rgb, in.colour.rgb * 0.25, rim * step(4.0, in.radius_px));
    return vec4<f32>(encode_srgb(linear), in.colour.a * coverage);
}

struct LineIn {
    @location(0) from_width: vec4<f32>,
    @location(1) to: vec4<f32>,
    @location(2) colour: vec4<f32>,
};

@vertex
fn vs_line(@builtin(vertex_index) vertex: u32, in: LineIn) -> MarkOut {
    var out: MarkOut;
    out.colour = in.colour;
    var a = frame.view_proj * vec4<f32>(pulled(in.from_width.xyz), 1.0);
    var b = frame.view_proj * vec4<f32>(pulled(in.to.xyz), 1.0);
    // Clip the segment to the near plane (z ≥ 0 in wgpu clip space).
    if a.z < 0.0 && b.z < 0.0 {
        out.clip = OUTSIDE;
        return out;
    }
    if a.z < 0.0 {
        a = mix(a, b, a.z / (a.z - b.z));
    } else if b.z < 0.0 {
        b = mix(b, a, b.z / (b.z - a.z));
    }
    let half_width = 0.5 * in.from_width.w;
    let screen_a = a.xy / a.w * 0.5 * frame.viewport.xy;
    let screen_b = b.xy / b.w * 0.5 * frame.viewport.xy;
    let along = screen_b - screen_a;
    let direction = select(vec2<f32>(1.0, 0.0), normalize(along), length(along) > 1e-6);
    let across = vec2<f32>(-direction.y, direction.x);
    let corner = quad_corner(vertex);
    let at_end = corner.x > 0.0;
    let end = select(a, b, at_end);
    let reach = half_width + EDGE_PX;
    // Square caps: each end is extended by the half width along the segment.
    let pixels = across * corner.y * reach + direction * select(-reach, reach, at_end);
    out.clip = end + pixel_offset(pixels, end.w);
    out.offset_px = vec2<f32>(0.0, corner.y * reach);
    out.radius_px = half_width;
    return out;
}

@fragment
fn fs_line(in: MarkOut) -> @location(0) vec4<f32> {
    let coverage = clamp(in.radius_px - abs(in.offset_px.y) + 0.5, 0.0, 1.0);
    return vec4<f32>(encode_srgb(in.colour.rgb), in.colour.a * coverage);
}
