// Black-body colour per unit bolometric flux, mirroring relviz.colour.BlackbodyTable.rgb_at, and the
// display transform of linear light, mirroring relviz.render.numpy_renderer.encode_display.

uniform sampler2D u_blackbody;  // RGBA32F texels: linear sRGB per unit bolometric flux, uniform in log10 T
uniform vec3 u_blackbody_range; // log10 T of the first and last texel, texel count

// relviz.colour.BlackbodyTable.rgb_at: linear interpolation in log10 T between texels, clamped
// (two texel fetches: much cheaper than a filtered float texture on a software rasteriser).
vec3 blackbody_rgb(float temperature) {
    float n = u_blackbody_range.z;
    float f = (log2(temperature) * 0.30102999566 - u_blackbody_range.x) / (u_blackbody_range.y - u_blackbody_range.x);
    float u = clamp(f * (n - 1.0), 0.0, n - 1.0001);
    int i = int(u);
    vec3 a = texelFetch(u_blackbody, ivec2(i, 0), 0).rgb;
    vec3 b = texelFetch(u_blackbody, ivec2(i + 1, 0), 0).rgb;
    vec3 rgb = mix(a, b, u - float(i));
    // beyond the hottest texel, the Rayleigh–Jeans tail ∝ T^-3 (as rgb_at)
    return f > 1.0 ? rgb * exp2(-3.0 * (f - 1.0) * (u_blackbody_range.y - u_blackbody_range.x) * 3.32192809489) : rgb;
}


vec3 srgb_encode(vec3 c) {
    return mix(12.92 * c, 1.055 * pow(c, vec3(1.0 / 2.4)) - 0.055, step(vec3(0.0031308), c));
}

// relviz.render.numpy_renderer.encode_display: exposure and gain (`scale`), negatives clipped,
// 1 − e^{−x} per channel (bright light saturates toward white), sRGB encoding.
vec3 display_encode(vec3 linear, float scale) {
    return srgb_encode(1.0 - exp(-max(linear * scale, vec3(0.0))));
}
