// Star images as Gaussian sprites, added to the linear-light sky (SPEC §5; paper section V).
// Vertex stage: one catalogue star (J2000 direction, bolometric flux 10^(−0.4 m_bol), temperature)
// for the image order u_order — the GLSL twin of relviz.render.stars.star_sprites: φ★ → φ∞ = kπ ± φ★
// → ψ by the table's inverse → n_P → the observer's sky by the inverse aberration → the pixel, then
// 1 + z and f as relviz.physics.optics.trace finds them along that ray, the flux
// F = 10^(−0.4 m_bol) f (1 + z)^−4, T★/(1 + z), and the blob's width (blob_sigma). Each kept image
// is one GL point whose square holds its 3σ circle, added to the sky's linear light in a target
// padded by u_pad pixels on every side so that an image centred just off the screen still reaches
// it (GL drops a point whose centre is outside the viewport); images too faint or off the screen
// get v_keep = 0 and a position outside the clip volume. Fragment stage: the blob,
// flux · exp(−d²/2σ²) / (2πσ²). Captured by transform feedback (no fragment stage), the vertex
// outputs are the images themselves (tests, bench). GIVEN_IMAGES: the vertex stage takes images
// already found (views narrower than 1°, where float32 would misplace them by ~0.1 px).
// Switch #defines as in the sky program (ABERRATION, DOPPLER, INTENSITY, GRAVITATIONAL_SHIFT,
// AMPLIFICATION, FLAT, STEREOGRAPHIC), LENSED where a deflection table bends the rays.

#if defined VERTEX_SHADER
uniform vec2 u_size;
uniform float u_pad;           // the linear target's margin (pixels) on every side

flat out vec2 v_center;   // pixels from the top-left corner
flat out vec3 v_flux;     // linear sRGB, integrated over the blob
flat out float v_sigma;
out float v_one_plus_z;
out float v_amplification;
out float v_keep;

// The image as one GL point in the padded target, its square holding the 3σ circle.
void place_point(vec2 pixel, float sigma) {
    vec2 target_size = u_size + 2.0 * u_pad;
    gl_Position = vec4(2.0 * (vec2(pixel.x, u_size.y - pixel.y) + u_pad) / target_size - 1.0, 0.0, 1.0);
    gl_PointSize = 2.0 * (SPRITE_RADIUS_SIGMAS * sigma + 0.01);
}

#ifdef GIVEN_IMAGES  // images found in float64 by relviz.render.stars.star_sprites (views below 1°)
in vec2 in_center;
in vec3 in_light;
in float in_sigma;

void main() {
    v_center = in_center;
    v_flux = in_light;
    v_sigma = in_sigma;
    v_one_plus_z = v_amplification = 0.0;
    v_keep = 1.0;
    place_point(in_center, in_sigma);
}

#else
#include "physics.glsl"
#include "colour.glsl"
#include "images.glsl"

in vec3 in_direction;
in float in_flux;
in float in_temperature;

uniform int u_order;
uniform mat3 u_from_sky;       // sky → observer's local axes
uniform mat3 u_camera;         // camera (right, up, forward) → local axes
uniform float u_plane_scale;   // image-plane units per pixel
uniform vec3 u_seen_direction; // the inverse aberration n_obs = aberrate(n_P, −v): direction of −v ...
uniform vec4 u_seen_boost;     // ... and its boost (speed, γ, 1 − speed, 0)
uniform vec4 u_effects_frame_boost;  // u_E = speed e_r in P
uniform vec3 u_observer_velocity_in_effects;
uniform float u_observer_gamma_in_effects;
uniform float u_r;
uniform sampler2D u_table;     // the deflection table (row 0: our sky)
uniform vec4 u_branch0;
uniform int u_table_n;
uniform float u_edge;          // ψ_a, the edge of our sky's branch
uniform sampler2D u_inverse;   // ln ε on a uniform grid of φ∞
uniform vec4 u_inverse_grid;
uniform vec2 u_log_eps_range;
uniform float u_star_gain;     // STAR_GAIN
uniform float u_faintest;      // FAINTEST / exposure
uniform float u_display_scale; // exposure · display gain

void drop() {
    v_keep = 0.0;
    v_center = vec2(0.0);
    v_flux = vec3(0.0);
    v_sigma = v_one_plus_z = v_amplification = 0.0;
    gl_Position = vec4(2.0, 2.0, 2.0, 1.0);  // outside the clip volume: no fragment
    gl_PointSize = 1.0;
}

// The order-u_order image of a star at `local` in the free-fall frame P: its direction n_P, look
// angle ψ and distance ε to the branch's edge (relviz.physics.images); false where it has none.
bool image_in_free_fall_frame(vec3 local, out vec3 n_p, out float psi, out float eps) {
    eps = 0.0;
#ifdef LENSED
    float phi_star = look_angle(local);
    float target = image_azimuth(phi_star, u_order);
    eps = edge_offset_of_azimuth(target, u_inverse, u_inverse_grid, u_log_eps_range, u_table, u_branch0,
                                 u_table_n);
    if (eps < 0.0) return false;
    psi = u_edge + u_branch0.x * eps;
    vec3 across = tangential_unit(local) * ((u_order & 1) == 0 ? 1.0 : -1.0);
    n_p = vec3(cos(psi), 0.0, 0.0) + sin(psi) * across;
#else
    float unused;  // straight lines: the star's direction in the effects frame E is its image
    vec4 e = u_effects_frame_boost;
    n_p = e.x > 0.0 ? aberrate(local, vec3(1.0, 0.0, 0.0), e.x, e.y, e.z, unused) : local;
    psi = look_angle(n_p);
#endif
    return true;
}

// relviz.physics.camera.direction_to_pixel: false behind the camera or off the screen's margin.
bool pixel_of(vec3 n_obs, out vec2 pixel) {
    vec3 d = n_obs * u_camera;
#ifdef STEREOGRAPHIC
    float denominator = 1.0 + d.z;
#else
    float denominator = d.z;
#endif
    if (!(denominator > 1e-12)) return false;
    pixel = vec2(0.5 * u_size.x + d.x / denominator / u_plane_scale,
                 0.5 * u_size.y - d.y / denominator / u_plane_scale);
    return !(any(lessThan(pixel, vec2(-OFF_SCREEN_MARGIN))) || any(greaterThan(pixel, u_size + OFF_SCREEN_MARGIN)));
}

// relviz.physics.optics.trace along n_obs: 1 + z and the amplification f of the image.
void shift_and_amplification(vec3 n_p, vec3 n_obs, float omega_obs_over_p, float psi, float eps,
                             out float one_plus_z, out float amplification) {
    float omega_e_over_p = effects_frame_ratio(u_effects_frame_boost, n_p);
#ifdef ABERRATION
    float kin = omega_e_over_p / omega_obs_over_p;  // ω_E/ω_P · ω_P/ω_obs
    float solid_angle_kin = kin * kin;
#else
    float kin = kinematic_ratio(n_obs, u_observer_velocity_in_effects, u_observer_gamma_in_effects);
    float solid_angle_kin = 1.0;
#endif
#ifdef FLAT
    float energy = 1.0;
#else
    float energy = ray_energy(u_r, psi);
#endif
#ifdef LENSED
    vec2 h = hermite_lookup(u_table, 0, edge_variable(eps, LINEAR_SCALE), u_branch0.y, u_branch0.z, u_table_n);
    float lens = lens_factor(sin(psi), h.x, abs(h.y * (1.0 / eps + 1.0 / LINEAR_SCALE)))
                 / (omega_e_over_p * omega_e_over_p);
#else
    float lens = 1.0;
#endif
    one_plus_z = 1.0;
#ifdef GRAVITATIONAL_SHIFT
    one_plus_z *= gravitational_shift(energy, omega_e_over_p, SKY);
#endif
#ifdef DOPPLER
    one_plus_z *= kin;
#endif
#ifdef AMPLIFICATION
    amplification = min(solid_angle_kin * lens, AMPLIFICATION_CAP);
#else
    amplification = 1.0;
#endif
}

void main() {
    vec3 n_p;
    float psi, eps;
    if (!image_in_free_fall_frame(u_from_sky * in_direction, n_p, psi, eps)) { drop(); return; }
    vec4 s = u_seen_boost;
    float omega_obs_over_p = 1.0;
    vec3 n_obs = s.x > 0.0 ? aberrate(n_p, u_seen_direction, s.x, s.y, s.z, omega_obs_over_p) : n_p;
    vec2 pixel;
    if (!pixel_of(n_obs, pixel)) { drop(); return; }
    float one_plus_z, amplification;
    shift_and_amplification(n_p, n_obs, omega_obs_over_p, psi, eps, one_plus_z, amplification);
    float flux = in_flux * amplification;
#ifdef INTENSITY
    float z2 = one_plus_z * one_plus_z;
    flux /= z2 * z2;
#endif
    float temperature = in_temperature / one_plus_z;
    if (!(u_star_gain * flux > u_faintest) || isinf(flux) || !(temperature > 0.0) || isinf(temperature)) {
        drop();
        return;
    }
    v_center = pixel;
    v_flux = u_star_gain * flux * blackbody_rgb(temperature);
    v_sigma = blob_sigma((v_flux.r + v_flux.g + v_flux.b) / 3.0 * u_display_scale);
    v_one_plus_z = one_plus_z;
    v_amplification = amplification;
    v_keep = 1.0;
    place_point(pixel, v_sigma);
}
#endif

#elif defined FRAGMENT_SHADER
#include "constants.glsl"
flat in vec2 v_center;
flat in vec3 v_flux;
flat in float v_sigma;
uniform vec2 u_size;
uniform float u_pad;
out vec4 frag_color;
void main() {
    // relviz.render.stars.splat_stars: flux · exp(−d²/2σ²) / (2πσ²), cut at SPRITE_RADIUS_SIGMAS
    vec2 d = gl_FragCoord.xy - (vec2(v_center.x, u_size.y - v_center.y) + u_pad);
    float q = dot(d, d) / (v_sigma * v_sigma);
    if (q > SPRITE_RADIUS_SIGMAS * SPRITE_RADIUS_SIGMAS) discard;
    frag_color = vec4(v_flux * exp(-0.5 * q) / (2.0 * PI * v_sigma * v_sigma), 0.0);
}
#endif
