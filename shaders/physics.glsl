// The per-ray physics of relviz, mirroring numpy functions of the same names
// (tests/render/test_glsl_parity.py evaluates both on the same inputs).
// Units M = 1; local axes (e_r, e_t, e_n); directions point to where light seems to come from.

// Needs the #defines EDGE_DISTANCE and LINEAR_SCALE (relviz.physics.table; relviz.render.gl.sky_defines).

#include "constants.glsl"

// relviz.physics.spacetime.aberrate: direction in the frame the observer moves in (velocity
// v_hat·speed), and ω_F/ω_obs = γ (1 − v·n), with 1 − |v| passed exactly from double precision;
// n_F ∝ γ(n·v̂ − |v|) v̂ + n_⊥ from d = n ∓ v̂ as there. Defined for float and (PRECISE_DIRECTIONS)
// double: it needs no transcendental function.
#define DEFINE_ABERRATE(REAL, VEC)                                                                   \
VEC aberrate(VEC n, VEC v_hat, REAL speed, REAL gamma, REAL one_minus_speed, out REAL doppler) {     \
    REAL along = dot(n, v_hat);                                                                     \
    VEC d = n - v_hat;                                                                              \
    REAL one_minus_vn = one_minus_speed + speed * REAL(0.5) * dot(d, d);                            \
    doppler = gamma * one_minus_vn;                                                                 \
    bool ahead = along >= REAL(0.0);                                                                \
    if (!ahead) d = n + v_hat;                                                                      \
    REAL half_dd = REAL(0.5) * dot(d, d);                                                           \
    VEC across = d + (ahead ? half_dd : -half_dd) * v_hat;                                          \
    return normalize(across + gamma * (ahead ? one_minus_speed - half_dd : along - speed) * v_hat); \
}
DEFINE_ABERRATE(float, vec3)
#ifdef HAS_FP64  // GL 4.0 or ARB_gpu_shader_fp64 (GLSLProfile in relviz/render/gl.py)
DEFINE_ABERRATE(double, dvec3)

// Double precision has no transcendental functions in GLSL: the deep zooms' chain (PRECISE_DIRECTIONS)
// takes these, each within a few units in the last place of its numpy twin (np.arctan2, np.log,
// np.sin and np.cos; tests/render/test_glsl_parity.py), from +, −, ×, / and sqrt alone.
const double PI_D = 3.14159265358979323846lf;
const double HALF_PI_HI = 1.57079632673412561417lf;  // π/2 to 33 bits: k · HALF_PI_HI is exact
const double HALF_PI_LO = 6.07710050650619224932e-11lf;  // π/2 − HALF_PI_HI
const double LN2_D = 0.693147180559945309417lf;

// np.arctan2: reduced to t = min/max ∈ [0, 1], halved three times by atan t = 2 atan(t/(1 + √(1 + t²)))
// (t ≤ tan(π/32)), then its series to t¹⁹ (the next term < 1e-18).
double atan2_d(double y, double x) {
    double ax = abs(x), ay = abs(y);
    double t = max(ax, ay) > 0.0lf ? min(ax, ay) / max(ax, ay) : 0.0lf;
    for (int i = 0; i < 3; ++i) t = t / (1.0lf + sqrt(1.0lf + t * t));
    double t2 = t * t, series = 0.0lf;
    for (int k = 19; k >= 1; k -= 2) series = 1.0lf / double(k) - t2 * series;
    double angle = 8.0lf * t * series;
    if (ay > ax) angle = 0.5lf * PI_D - angle;
    if (x < 0.0lf) angle = PI_D - angle;
    return y < 0.0lf ? -angle : angle;
}

// np.log of a positive normal double: x = m 2^e with m ∈ [√½, √2) read from its bits, ln m = 2 atanh s,
// s = (m − 1)/(m + 1) (|s| ≤ 0.172), by its series to s²⁵ (the next term < 1e-19).
double log_d(double x) {
    uvec2 bits = unpackDouble2x32(x);
    int e = int((bits.y >> 20) & 0x7ffu) - 1023;
    double m = packDouble2x32(uvec2(bits.x, (bits.y & 0x000fffffu) | 0x3ff00000u));
    if (m > 1.41421356237309504880lf) {
        m *= 0.5lf;
        e += 1;
    }
    double s = (m - 1.0lf) / (m + 1.0lf), s2 = s * s, series = 0.0lf;
    for (int k = 25; k >= 1; k -= 2) series = 1.0lf / double(k) + s2 * series;
    return double(e) * LN2_D + 2.0lf * s * series;
}

// (np.sin, np.cos): a = k π/2 + u, |u| ≤ π/4 (Cody–Waite, exact for |a| < 2²⁰), Taylor to u¹⁹ and u¹⁸
// (the next terms < 1e-19), then the quadrant.
dvec2 sin_cos_d(double a) {
    double k = round(a / (0.5lf * PI_D));
    double u = (a - k * HALF_PI_HI) - k * HALF_PI_LO, u2 = u * u;
    double s = 0.0lf, c = 0.0lf;
    for (int n = 10; n >= 1; --n) {
        s = 1.0lf - u2 * s / double((2 * n + 1) * (2 * n));
        c = 1.0lf - u2 * c / double((2 * n) * (2 * n - 1));
    }
    s *= u;
    int quadrant = int(k - 4.0lf * floor(0.25lf * k));
    dvec2 sc = quadrant == 0 ? dvec2(s, c) : quadrant == 1 ? dvec2(c, -s) : quadrant == 2 ? dvec2(-s, -c)
                                                                                       : dvec2(-c, s);
    return sc;
}
#endif

// relviz.physics.optics._look_angle: angle from e_r, precise near 0 and π.
float look_angle(vec3 n) {
    return atan(length(n.yz), n.x);
}

// relviz.physics.table.edge_variable: x = −ln ε − ε/ε0.
float edge_variable(float eps, float linear_scale) {
    return -log(eps) - eps / linear_scale;
}

// relviz.physics.rays.ray_origin, from the look direction's offsets to the two edges measured from
// the hole direction, δ_a − δ and δ_b − δ (δ = π − ψ): our sky below the edge ψ_a (δ > δ_a), region
// III's above ψ_b inside the horizon (δ < δ_b), the past horizon between (maximal != 0: white hole and
// region III; else the collapsed star).
int ray_origin(float r, vec2 edge_offsets, int maximal) {
    if (edge_offsets.x < 0.0) return SKY;
    if (r < 2.0 && edge_offsets.y > 0.0) return maximal != 0 ? OTHER_SKY : HORIZON;
    return maximal != 0 ? WHITE_HOLE : HORIZON;
}

// relviz.physics.table.Branch.hermite: cubic Hermite interpolation of (φ∞, dφ∞/dx) stored at the
// nodes x0 + i dx of a 1-D float texture (texel i = (φ, dφ/dx)). Returns (φ∞, dφ∞/dx).
vec2 hermite_lookup(sampler2D table, int row, float x, float x0, float dx, int n) {
    float u = clamp((x - x0) / dx, 0.0, float(n - 1) - 1e-4);
    int i = int(floor(u));
    float t = u - float(i);
    vec2 a = texelFetch(table, ivec2(i, row), 0).xy;
    vec2 b = texelFetch(table, ivec2(i + 1, row), 0).xy;
    float t2 = t * t, t3 = t2 * t;
    float h00 = 2.0 * t3 - 3.0 * t2 + 1.0, h10 = t3 - 2.0 * t2 + t;
    float h01 = -2.0 * t3 + 3.0 * t2, h11 = t3 - t2;
    float phi = h00 * a.x + h10 * dx * a.y + h01 * b.x + h11 * dx * b.y;
    float slope = ((6.0 * t2 - 6.0 * t) * (a.x - b.x)) / dx
                + (3.0 * t2 - 4.0 * t + 1.0) * a.y + (3.0 * t2 - 2.0 * t) * b.y;
    return vec2(phi, slope);
}

// relviz.physics.rays.ray_constants, its E: energy per unit frequency of the ray the free-fall
// reference observer at r sees at look angle ψ, E = ω_∞/ω_P = 1 + √(2/r) cos ψ.
float ray_energy(float r, float psi) {
    return 1.0 + sqrt(2.0 / r) * cos(psi);
}

// relviz.physics.spacetime.aberrate(n_P, −u_E), its ratio: the effects frame E moves at u_E = speed e_r
// in P (boost = speed, γ, 1 − speed, 0), so light from n_P has ω_E/ω_P = γ_E (1 + u_E n_P·e_r).
float effects_frame_ratio(vec4 boost, vec3 n_p) {
    return boost.y * (1.0 + boost.x * n_p.x);
}

// relviz.physics.optics.trace with aberration off: ω_E/ω_obs = 1/(γ_w (1 + n_E·w)) for light from
// n_E, w the observer's velocity in E.
float kinematic_ratio(vec3 n_e, vec3 w, float gamma_w) {
    return 1.0 / (gamma_w * (1.0 + dot(n_e, w)));
}

// relviz.physics.optics.tangential_unit: n's component orthogonal to e_r, normalised (e_t if none).
vec3 tangential_unit(vec3 n) {
    vec3 t = vec3(0.0, n.yz);
    float tl = length(t);
    return tl > 0.0 ? t / tl : vec3(0.0, 1.0, 0.0);
}

// relviz.physics.optics.trace: the direction on the sky's sphere at azimuth φ∞ from e_r, in the plane
// of e_r and the ray n: cos φ∞ e_r + sin φ∞ t̂.
vec3 sky_direction(float phi, vec3 n) {
    return cos(phi) * vec3(1.0, 0.0, 0.0) + sin(phi) * tangential_unit(n);
}

// relviz.physics.table.DeflectionTable.lookup on one branch (EDGE_DISTANCE, LINEAR_SCALE: #defines
// from relviz.physics.table): φ∞ and |dφ∞/dψ| of the ray at offset ψ − ψ_e (= δ_e − δ) from the
// branch's edge, branch = (side, x0, dx, |far end − edge|). ε = side (ψ − ψ_e), clamped to the
// table's range (a branch narrower than EDGE_DISTANCE: to its width; its table's edge_limit is
// below float32's reach); dφ∞/dψ = dφ∞/dx · (1/ε + 1/ε0).
vec2 branch_azimuth(sampler2D table, int row, float edge_offset, vec4 branch, int n) {
    float eps = clamp(branch.x * edge_offset, min(EDGE_DISTANCE, branch.w), branch.w);
    vec2 lookup = hermite_lookup(table, row, edge_variable(eps, LINEAR_SCALE), branch.y, branch.z, n);
    return vec2(lookup.x, abs(lookup.y * (1.0 / eps + 1.0 / LINEAR_SCALE)));
}

#ifdef HAS_FP64
// branch_azimuth in double precision (deep zooms): the table's texels carry φ∞ and dφ∞/dx as float
// pairs (hi, slope hi, lo, slope lo: relviz.render.passes table_texels), branch = (side, x0, dx,
// |far end − edge|) in double, and the Hermite interpolant is relviz.physics.table.Branch.hermite's.
// Returns φ∞ (double) and |dφ∞/dψ| (float: it scales the light, not positions).
double branch_azimuth_d(sampler2D table, int row, double edge_offset, dvec4 branch, int n, out float dphi_dpsi) {
    double eps = clamp(branch.x * edge_offset, min(double(EDGE_DISTANCE), branch.w), branch.w);
    double x = -log_d(eps) - eps / double(LINEAR_SCALE);
    double u = clamp((x - branch.y) / branch.z, 0.0lf, double(n - 1) - 1e-9lf);
    int i = int(floor(u));
    double t = u - double(i);
    vec4 a = texelFetch(table, ivec2(i, row), 0), b = texelFetch(table, ivec2(i + 1, row), 0);
    double phi_a = double(a.x) + double(a.z), phi_b = double(b.x) + double(b.z);
    double slope_a = (double(a.y) + double(a.w)) * branch.z, slope_b = (double(b.y) + double(b.w)) * branch.z;
    double c2 = 3.0lf * (phi_b - phi_a) - 2.0lf * slope_a - slope_b, c3 = 2.0lf * (phi_a - phi_b) + slope_a + slope_b;
    double slope = (slope_a + t * (2.0lf * c2 + 3.0lf * t * c3)) / branch.z;
    dphi_dpsi = float(abs(slope * (1.0lf / eps + 1.0lf / double(LINEAR_SCALE))));
    return phi_a + t * (slope_a + t * (c2 + t * c3));
}
#endif

// relviz.physics.table.DeflectionTable.lookup, its f: the lens factor dΩ_P/dΩ_sky =
// sin ψ / (|sin φ∞| |dφ∞/dψ|), tending to 1/(dφ∞/dψ)² on the axis (sin ψ → 0).
float lens_factor(float sin_psi, float phi, float dphi_dpsi) {
    return sin_psi < 1e-6 ? 1.0 / (dphi_dpsi * dphi_dpsi) : sin_psi / (abs(sin(phi)) * dphi_dpsi);
}

// relviz.physics.optics.trace: 1 + z_grav = ω_∞/ω_E = |E| ω_P/ω_E; white-hole light is a black body
// in the reference frame P, so it has no gravitational part, only ω_P/ω_E.
float gravitational_shift(float energy, float omega_e_over_p, int origin) {
    return origin == WHITE_HOLE ? 1.0 / omega_e_over_p : abs(energy) / omega_e_over_p;
}
