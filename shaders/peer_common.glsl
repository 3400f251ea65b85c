// What the two peers (relviz/render/peers.py) share, and relviz's own sky pass does its own way: a
// pixel's direction (relviz's projections: STEREOGRAPHIC or rectilinear), the observer's Lorentz transformation to the static frame, and
// the output, the sky direction and 1 + z of the pixel (0 where no sky is seen), as
// relviz.render.gl.Renderer.sky_directions reads them back. Their methods differ only in how they
// find the escape angle φ∞ of the ray leaving the static observer at look angle ψ from e_r.
// Units M = 1; local axes (e_r, e_t, e_n).

#include "physics.glsl"

uniform mat3 u_camera;         // camera (right, up, forward) → observer's local axes
uniform mat3 u_to_sky;         // local axes → sky
uniform vec2 u_size;           // image size in pixels
uniform float u_plane_scale;   // image-plane units per pixel
uniform vec3 u_observer_direction;  // the observer's velocity in the free-fall frame P: direction
uniform vec4 u_observer_boost;      // ... and boost (speed, γ, 1 − speed, 0)
uniform vec4 u_static_boost;        // the static frame's velocity along e_r in P, as a boost
uniform float u_r;

out vec4 frag_color;

// The direction n_E in the static frame of the light seen at this fragment, and ω_E/ω_obs.
vec3 static_direction(out float kin) {
    vec2 ab = (gl_FragCoord.xy - 0.5 * u_size) * u_plane_scale;
    float rho2 = dot(ab, ab);
#ifdef STEREOGRAPHIC
    vec3 n = u_camera * (vec3(2.0 * ab, 1.0 - rho2) / (1.0 + rho2));
#else
    vec3 n = u_camera * normalize(vec3(ab, 1.0));
#endif
    float to_p = 1.0, to_e = 1.0;
    if (u_observer_boost.x > 0.0)
        n = aberrate(n, u_observer_direction, u_observer_boost.x, u_observer_boost.y, u_observer_boost.z, to_p);
    n = aberrate(n, vec3(-1.0, 0.0, 0.0), u_static_boost.x, u_static_boost.y, u_static_boost.z, to_e);
    kin = to_p * to_e;
    return n;
}

// The pixel's result: the sky direction at escape angle φ from e_r in the plane of e_r and n, and
// 1 + z = √(1 − 2/r) ω_E/ω_obs; escaped false: the ray came from the horizon.
void write_ray(bool escaped, float phi, vec3 n, float kin) {
    frag_color = escaped ? vec4(u_to_sky * sky_direction(phi, n), sqrt(1.0 - 2.0 / u_r) * kin) : vec4(0.0);
}
