// Peer (a), oseiskar/black-hole's method re-implemented from its description: every pixel integrates
// the photon orbit equation u'' + u = 3u² (u = 1/r, ' = d/dφ) in the orbit's plane with a fixed
// number of steps STEPS spread over MAX_TURNS turns, from the observer's u and
// u' = −u √(1 − 2u) cot ψ (ψ: the look angle from e_r in the static frame) — here by leapfrog
// (kick–drift–kick, second order); the ray has escaped where u crosses 0 (φ∞: that root, linearly
// between the two steps) and fallen where u ≥ 1/2; a ray still bound after the last step leaves
// along its tangent, φ∞ = φ + atan2(u, −u').

#if defined VERTEX_SHADER
#include "fullscreen.glsl"

#elif defined FRAGMENT_SHADER
#include "peer_common.glsl"

float acceleration(float u) {
    return u * (3.0 * u - 1.0);  // u'' = 3u² − u
}

void main() {
    float kin;
    vec3 n = static_direction(kin);
    float u = 1.0 / u_r;
    float across = length(n.yz);
    if (across < 1e-7) {  // radial: out to the sky, or in
        write_ray(n.x > 0.0, 0.0, n, kin);
        return;
    }
    float du = -u * u_lapse * n.x / across;  // u_lapse = √(1 − 2u)
    float h = MAX_TURNS * 2.0 * PI / float(STEPS);
    float phi = 0.0;
    float a = acceleration(u);
    for (int i = 0; i < STEPS; ++i) {
        float half_du = du + 0.5 * h * a;
        float next = u + h * half_du;
        if (next <= 0.0) {
            write_ray(true, phi + h * u / (u - next), n, kin);
            return;
        }
        if (next >= 0.5) {
            write_ray(false, 0.0, n, kin);
            return;
        }
        u = next;
        a = acceleration(u);
        du = half_du + 0.5 * h * a;
        phi += h;
    }
    write_ray(true, phi + atan(u, -du), n, kin);
}
#endif
