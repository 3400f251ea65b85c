// What the two peers (relviz/render/peers.py) share, and relviz's own sky pass does its own way: a
// pixel's direction (relviz's projections: STEREOGRAPHIC or rectilinear), the observer's Lorentz
// transformation to the static frame, and
// the output, the sky direction and 1 + z of the pixel (0 where no sky is seen), as
// relviz.render.gl.Renderer.sky_directions reads them back. Their methods differ only in how they
// find the escape angle φ∞ of the ray leaving the static observer at look angle ψ from e_r.
// Units M = 1; local axes (e_r, e_t, e_n).

#include "physics.glsl"

uniform mat3 u_camera;         // camera (right, up, forward) → observer's local axes
uniform mat3 u_to_sky;         // local axes → sky
uniform vec2 u_size;           // image size in pixels
uniform float u_plane_scale;   // image-plane units per pixel
uniform mat4 u_to_static;      // the Lorentz transformation of a 4-vector (t, x, y, z) from the observer's
                               // frame to the static frame E (peers.to_static: one product in float64)
uniform float u_r;
uniform float u_lapse;         // √(1 − 2/r), from float64 (float32 would cancel near the horizon)

out vec4 frag_color;

// The direction n_E in the static frame of the light seen at this fragment, and ω_E/ω_obs: the
// photon's 4-momentum (1, −n) carried to E by one float32 Lorentz transformation, as both peers'
// renderers move their cameras (relviz's own pass goes through the free-fall frame P).
vec3 static_direction(out float kin) {
    vec2 ab = (gl_FragCoord.xy - 0.5 * u_size) * u_plane_scale;
    float rho2 = dot(ab, ab);
#ifdef STEREOGRAPHIC
    vec3 n = u_camera * (vec3(2.0 * ab, 1.0 - rho2) / (1.0 + rho2));
#else
    vec3 n = u_camera * normalize(vec3(ab, 1.0));
#endif
    vec4 k = u_to_static * vec4(1.0, -n);
    kin = k.x;
    return normalize(-k.yzw);
}

// The pixel's result: the sky direction at escape angle φ from e_r in the plane of e_r and n, and
// 1 + z = √(1 − 2/r) ω_E/ω_obs; escaped false: the ray came from the horizon.
void write_ray(bool escaped, float phi, vec3 n, float kin) {
    frag_color = escaped ? vec4(u_to_sky * sky_direction(phi, n), u_lapse * kin) : vec4(0.0);
}
