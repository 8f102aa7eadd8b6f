// Copies the 3D view's resolved texture into egui's render pass, one texel per pixel:
// no filtering and no blending, which on a software rasteriser costs a fraction of egui's
// textured, blended image quad.

@group(0) @binding(0) var view_texture: texture_2d<f32>;

struct VertexOutput {
    @builtin(position) position: vec4<f32>,
    @location(0) uv: vec2<f32>,
};

// One triangle that covers the viewport egui sets to the callback's rectangle.
@vertex
fn vs_main(@builtin(vertex_index) index: u32) -> VertexOutput {
    let uv = vec2<f32>(f32((index << 1u) & 2u), f32(index & 2u));
    var out: VertexOutput;
    out.position = vec4<f32>(uv.x * 2.0 - 1.0, 1.0 - uv.y * 2.0, 0.0, 1.0);
    out.uv = uv;
    return out;
}

@fragment
fn fs_main(in: VertexOutput) -> @location(0) vec4<f32> {
    let size = vec2<f32>(textureDimensions(view_texture));
    let texel = vec2<i32>(min(in.uv * size, size - vec2<f32>(1.0)));
    return textureLoad(view_texture, texel, 0);
}
