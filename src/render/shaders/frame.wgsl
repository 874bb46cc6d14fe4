// Per-frame values shared by every pipeline (matches `instances::FrameUniform`).
struct Frame {
    view_proj: mat4x4<f32>,
    eye: vec4<f32>,
    // Directions towards the lights, world space, unit length.
    key_direction: vec4<f32>,
    key_radiance: vec4<f32>,
    fill_direction: vec4<f32>,
    fill_radiance: vec4<f32>,
    sky_ambient: vec4<f32>,
    ground_ambient: vec4<f32>,
    // x: specular strength, y: shininess exponent, z: fill light wrap.
    specular: vec4<f32>,
    // x, y: target size in pixels; z: overlay pull towards the eye in metres.
    viewport: vec4<f32>,
};

@group(0) @binding(0) var<uniform> frame: Frame;

// Linear light to sRGB encoding (IEC 61966-2-1). The target is Rgba8Unorm, so the encoded
// bytes are what egui (which composites in gamma space) and a PNG expect.
fn encode_srgb(linear: vec3<f32>) -> vec3<f32> {
    let c = clamp(linear, vec3<f32>(0.0), vec3<f32>(1.0));
    let low = c * 12.92;
    let high = 1.055 * pow(c, vec3<f32>(1.0 / 2.4)) - 0.055;
    return select(high, low, c <= vec3<f32>(0.0031308));
}
