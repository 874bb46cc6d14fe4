// Lit, depth-tested procedural meshes, one instance per shape (see mesh.rs for how
// `unit` and `segment` make spheres, capsules and rounded boxes).

struct VertexIn {
    @location(0) unit: vec3<f32>,
    @location(1) segment: vec3<f32>,
    @location(2) model_0: vec4<f32>,
    @location(3) model_1: vec4<f32>,
    @location(4) model_2: vec4<f32>,
    @location(5) model_3: vec4<f32>,
    @location(6) normal_0: vec4<f32>,
    @location(7) normal_1: vec4<f32>,
    @location(8) normal_2: vec4<f32>,
    // rgb: linear albedo; a: 1 for flat shading, 0 for smooth.
    @location(9) albedo: vec4<f32>,
    // xyz: how far the octants are pulled apart, in the instance's local units;
    // w: scale of the +y half (the far cap of a tapered capsule), 1 otherwise.
    @location(10) extension: vec4<f32>,
};

struct VertexOut {
    @builtin(position) clip: vec4<f32>,
    @location(0) world: vec3<f32>,
    @location(1) normal: vec3<f32>,
    @location(2) albedo: vec3<f32>,
    @location(3) flat_shading: f32,
};

@vertex
fn vs_main(in: VertexIn) -> VertexOut {
    let model = mat4x4<f32>(in.model_0, in.model_1, in.model_2, in.model_3);
    let normal_matrix = mat3x3<f32>(in.normal_0.xyz, in.normal_1.xyz, in.normal_2.xyz);
    let cap_scale = select(1.0, in.extension.w, in.segment.y > 0.0);
    let local = in.unit * cap_scale + in.segment * in.extension.xyz;
    let world = model * vec4<f32>(local, 1.0);
    var out: VertexOut;
    out.clip = frame.view_proj * world;
    out.world = world.xyz;
    // The unit-sphere direction is the exact normal of the caps and of a cylinder; on a
    // cone it is off by the taper angle (≈ 3° on a forearm), too little to see.
    out.normal = normal_matrix * in.unit;
    out.albedo = in.albedo.rgb;
    out.flat_shading = in.albedo.a;
    return out;
}

@fragment
fn fs_main(in: VertexOut) -> @location(0) vec4<f32> {
    let to_eye = normalize(frame.eye.xyz - in.world);
    // Framebuffer y grows downwards, so dpdy × dpdx points out of the surface.
    var faceted = normalize(cross(dpdy(in.world), dpdx(in.world)));
    if dot(faceted, to_eye) < 0.0 {
        faceted = -faceted;
    }
    let n = select(normalize(in.normal), faceted, in.flat_shading > 0.5);

    // Hemisphere ambient: sky from above, ground bounce from below.
    let ambient = mix(frame.ground_ambient.rgb, frame.sky_ambient.rgb, 0.5 + 0.5 * n.y);
    let key = frame.key_radiance.rgb * max(dot(n, frame.key_direction.xyz), 0.0);
    let wrap = frame.specular.z;
    let fill = frame.fill_radiance.rgb * max((dot(n, frame.fill_direction.xyz) + wrap) / (1.0 + wrap), 0.0);
    let half_vector = normalize(frame.key_direction.xyz + to_eye);
    let highlight = frame.specular.x * pow(max(dot(n, half_vector), 0.0), frame.specular.y)
        * step(0.0, dot(n, frame.key_direction.xyz));
    let linear = in.albedo * (ambient + key + fill) + frame.key_radiance.rgb * highlight;
    return vec4<f32>(encode_srgb(linear), 1.0);
}
