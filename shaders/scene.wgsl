// Lit, shadowed instanced meshes. Colours are linear; the target is sRGB (or the shader
// encodes when params.y = 1).
struct Globals {
    view_proj: mat4x4<f32>,
    light_view_proj: mat4x4<f32>,
    // xyz: direction the key light travels (world), w: shadow strength
    key_dir: vec4<f32>,
    // xyz: direction of the fill light, w: fill strength
    fill_dir: vec4<f32>,
    // x: ambient, y: encode sRGB in the shader, z: shadow texel size, w: unused
    params: vec4<f32>,
    eye: vec4<f32>,
};

@group(0) @binding(0) var<uniform> g: Globals;
@group(0) @binding(1) var shadow_map: texture_depth_2d;
@group(0) @binding(2) var shadow_sampler: sampler_comparison;

struct VIn {
    @location(0) pos: vec3<f32>,
    @location(1) normal: vec3<f32>,
    @location(2) m0: vec4<f32>,
    @location(3) m1: vec4<f32>,
    @location(4) m2: vec4<f32>,
    @location(5) m3: vec4<f32>,
    @location(6) color: vec4<f32>,
};

struct VOut {
    @builtin(position) clip: vec4<f32>,
    @location(0) normal: vec3<f32>,
    @location(1) color: vec4<f32>,
    @location(2) world: vec3<f32>,
    @location(3) light_clip: vec4<f32>,
};

@vertex
fn vs_main(v: VIn) -> VOut {
    let model = mat4x4<f32>(v.m0, v.m1, v.m2, v.m3);
    let world = model * vec4<f32>(v.pos, 1.0);
    var o: VOut;
    o.clip = g.view_proj * world;
    // Non-uniform scales: transform the normal by the inverse scale (columns are axis * scale).
    let sx = dot(v.m0.xyz, v.m0.xyz);
    let sy = dot(v.m1.xyz, v.m1.xyz);
    let sz = dot(v.m2.xyz, v.m2.xyz);
    o.normal = v.m0.xyz * (v.normal.x / max(sx, 1e-20)) + v.m1.xyz * (v.normal.y / max(sy, 1e-20)) + v.m2.xyz * (v.normal.z / max(sz, 1e-20));
    o.color = v.color;
    o.world = world.xyz;
    o.light_clip = g.light_view_proj * world;
    return o;
}

fn shadow_factor(light_clip: vec4<f32>) -> f32 {
    let ndc = light_clip.xyz / light_clip.w;
    let uv = vec2<f32>(ndc.x * 0.5 + 0.5, 0.5 - ndc.y * 0.5);
    if (uv.x < 0.0 || uv.x > 1.0 || uv.y < 0.0 || uv.y > 1.0 || ndc.z > 1.0) {
        return 1.0;
    }
    let texel = g.params.z;
    var lit = 0.0;
    for (var dx = -1; dx <= 1; dx++) {
        for (var dy = -1; dy <= 1; dy++) {
            let o = vec2<f32>(f32(dx), f32(dy)) * texel;
            lit += textureSampleCompareLevel(shadow_map, shadow_sampler, uv + o, ndc.z - 0.002);
        }
    }
    return lit / 9.0;
}

@fragment
fn fs_main(i: VOut) -> @location(0) vec4<f32> {
    var n = normalize(i.normal);
    let view = normalize(g.eye.xyz - i.world);
    if (dot(n, view) < 0.0) {
        n = -n;
    }
    let key = normalize(-g.key_dir.xyz);
    let fill = normalize(-g.fill_dir.xyz);
    let shadow = mix(1.0, shadow_factor(i.light_clip), g.key_dir.w);
    let diffuse = max(dot(n, key), 0.0) * shadow + g.fill_dir.w * max(dot(n, fill), 0.0);
    let half_vec = normalize(key + view);
    let spec = pow(max(dot(n, half_vec), 0.0), 48.0) * 0.25 * shadow;
    let ambient = g.params.x;
    var c = i.color.rgb * (ambient + (1.0 - ambient) * diffuse) + vec3<f32>(spec);
    if (g.params.y > 0.5) {
        c = srgb_from_linear(c);
    }
    return vec4<f32>(c, i.color.a);
}

fn srgb_from_linear(c: vec3<f32>) -> vec3<f32> {
    let lo = c * 12.92;
    let hi = 1.055 * pow(c, vec3<f32>(1.0 / 2.4)) - 0.055;
    return select(hi, lo, c <= vec3<f32>(0.0031308));
}
