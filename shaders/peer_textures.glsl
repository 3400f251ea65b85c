// Peer (b), Bruneton's method (arXiv:2010.08735, §3.3 and appendix A) re-implemented from the paper:
// the deflection Δ = φ − atan2(u, u̇) of rays from infinity, precomputed once for every inverse impact
// parameter e and inverse radius u (units r_s = 1 here: u = 2/r, e² = u̇² + u²(1 − u), photon sphere
// u = 2/3, critical e² = μ = 4/27) in a 2-D float texture read with bilinear filtering at the paper's
// non-linear texture coordinates (relviz/render/peers.py:deflection_texture fills it). The ray leaving
// at coordinate angle δ from e_r (cot δ = √(1 − u) cot ψ) escapes at δ' = δ + Δ(e, u) outward, at
// δ + 2Δ(e, u_a) − Δ(e, u) inward past its apsis u_a (e² < μ), and falls otherwise. The paper's second
// texture, the inverse radius U(e, φ), finds the accretion disc, which relviz's scenes do not have.

#if defined VERTEX_SHADER
#include "fullscreen.glsl"

#elif defined FRAGMENT_SHADER
#include "peer_common.glsl"

uniform sampler2D u_deflection;  // R: Δ(e, u) at the texel centres of unit-range coordinates (x, y)

const float MU = 4.0 / 27.0;

// The paper's u_a = 1/3 + 2/3 sin(asin(2e²/μ − 1)/3), its asin as an atan (llvmpipe's float32 asin
// errs by 4e-4 rad, which a GPU's does not).
float apsis(float e2) {
    float s = 2.0 * e2 / MU - 1.0;
    return 1.0 / 3.0 + 2.0 / 3.0 * sin(atan(s, sqrt(max(1.0 - s * s, 0.0))) / 3.0);
}

float texture_x(float e2) {
    return e2 < MU ? 0.5 - sqrt(-log(1.0 - e2 / MU) / 50.0) : 0.5 + sqrt(-log(1.0 - MU / e2) / 50.0);
}

float texture_y(float e2, float u) {
    if (e2 < MU) return 1.0 - sqrt(max(1.0 - u / apsis(e2), 0.0));
    float d = u - 2.0 / 3.0;
    return (sqrt(2.0 / 3.0) + sign(d) * sqrt(abs(d))) / (sqrt(2.0 / 3.0) + sqrt(1.0 / 3.0));
}

float deflection(float x, float y) {
    vec2 n = vec2(textureSize(u_deflection, 0));
    vec2 unit = clamp(vec2(x, y), 0.0, 1.0);
    return texture(u_deflection, (0.5 + unit * (n - 1.0)) / n).r;
}

void main() {
    float kin;
    vec3 n = static_direction(kin);
    float u = 2.0 / u_r;
    float across = length(n.yz);
    float delta = atan(across, u_lapse * n.x);  // coordinate angle from e_r (u_lapse = √(1 − u))
    float du = -u * u_lapse * n.x / max(across, 1e-30);
    float e2 = du * du + u * u * (u_lapse * u_lapse);
    if (e2 < MU && u > 2.0 / 3.0) {  // inside the photon sphere and bound: falls
        write_ray(false, 0.0, n, kin);
        return;
    }
    float x = texture_x(e2);
    float turn = deflection(x, texture_y(e2, u));
    if (du > 0.0) {
        if (e2 >= MU) {
            write_ray(false, 0.0, n, kin);
            return;
        }
        turn = 2.0 * deflection(x, 1.0) - turn;
    }
    write_ray(true, delta + turn, n, kin);
}
#endif
