// The sky, per pixel: viewing direction → aberration → look angle → table → sky → shift → colour,
// through the display transform (colour.glsl: display_encode) into the frame; LINEAR_OUTPUT writes
// the linear light instead (a float target, where the stars are added before shaders/display.glsl),
// OUTPUT_SKY_DIRECTION each pixel centre's sky direction (less an anchor), for accuracy checks.
// The GLSL twin of relviz.render.numpy_renderer.sky_radiance; switches and styles arrive as #defines
// (ABERRATION, DOPPLER, INTENSITY, LENSING, GRAVITATIONAL_SHIFT, AMPLIFICATION_MAP, FLAT, MAXIMAL,
// BACKGROUND_*, STEREOGRAPHIC, SUPERSAMPLE and the SkyStyle constants).
// sample_radiance = trace_ray (the frames) → land (origin, table, sky direction) → emission (the
// background) → observed_light (shifts, intensity, amplification); the formulas they call live in
// physics.glsl, each beside the name of its numpy twin and held to it by tests/render/test_glsl_parity.py.

#if defined VERTEX_SHADER
#include "fullscreen.glsl"

#elif defined FRAGMENT_SHADER
#include "physics.glsl"
#include "colour.glsl"
#include "checker.glsl"

uniform mat3 u_camera;      // camera (right, up, forward) → observer's local axes
uniform mat3 u_to_sky;      // local axes → sky
uniform vec2 u_size;        // image size in pixels
uniform vec2 u_origin;      // the image's corner in the target (its padding when the stars follow)
uniform float u_plane_scale;  // image-plane units per pixel

// boosts as (speed, γ, 1 − speed, 0), 1 − speed from γ in double precision
uniform vec3 u_observer_direction;  // the observer's velocity relative to the free-fall frame P: direction
uniform vec4 u_observer_boost;      // ... and boost
uniform vec4 u_effects_frame_boost;  // the effects frame E's velocity u_E along e_r in P (static observer)
uniform vec3 u_observer_velocity_in_effects;  // w, the observer's velocity in E (for aberration off)
uniform float u_observer_gamma_in_effects;

uniform float u_r;
uniform vec2 u_edges;       // π − ψ_a, π − ψ_b: the edges as angles from the hole direction
#ifdef PRECISE_DIRECTIONS   // the direction chain in double precision (relviz.render.precision)
uniform dmat3 u_camera_d;
uniform double u_plane_scale_d;
uniform dvec3 u_observer_direction_d;
uniform dvec4 u_observer_boost_d;
uniform dvec4 u_effects_frame_boost_d;
uniform dvec2 u_edges_d;
uniform dvec4 u_branch0_d;
uniform dvec4 u_branch1_d;
uniform dmat3 u_to_sky_d;
uniform dvec3 u_sky_anchor_d;
#endif
uniform vec3 u_sky_anchor;  // OUTPUT_SKY_DIRECTION writes the sky direction less this (float32 keeps the difference)
uniform sampler2D u_table;  // rows: our sky, region III's sky; texels (φ∞, dφ∞/dx)
uniform vec4 u_branch0;     // side, x0, dx, |far end − edge| (see branch_azimuth)
uniform vec4 u_branch1;
uniform int u_table_n;

uniform float u_sky_temperature;
uniform float u_cap_intensity;
uniform float u_white_hole_temperature;
uniform sampler2D u_milky_way;  // (T, I) per texel, equirectangular, row 0 = north
uniform float u_display_scale;  // exposure × display gain

out vec4 frag_color;

#ifdef MAXIMAL
const int MAXIMAL_EXTENSION = 1;
#else
const int MAXIMAL_EXTENSION = 0;
#endif

// relviz.render.numpy_renderer.pixel_quad_widths: footprint of p from fine quad derivatives, seam unwrapped.
vec2 quad_width(vec2 p, float square_deg) {
    float period = 360.0 / square_deg;
    vec2 dx = DFDX(p), dy = DFDY(p);
    dx.x = mod(dx.x + 0.5 * period, period) - 0.5 * period;
    dy.x = mod(dy.x + 0.5 * period, period) - 0.5 * period;
    return abs(dx) + abs(dy);
}

#ifdef PRECISE_DIRECTIONS
// filtered_checker of a double sky direction (the deep zooms): p = checker_coordinates in double
// = k + q, k the nearest integers (the squares' corners), so that the edges at q = 0 keep their place
// to ~1e-16 rad (p itself in float32, ulp 4e-6 squares at p ≈ 36, moves them by pixels, and its
// footprint and filter lose everything to rounding). Where the footprint w is under a quarter square
// the box filter of the square wave about the edge at q = 0 is exactly (−1)^k clamp(2q/w, −1, 1) per
// axis, w from q's derivatives (its jumps at the half squares unwrapped); wider, filtered_checker's.
float checker_coverage_d(dvec3 d, double square_deg, out double latitude_deg) {
    const double DEGREES = 180.0lf / PI_D;
    latitude_deg = DEGREES * atan2_d(d.z, length(d.xy));
    dvec2 p = dvec2(DEGREES * atan2_d(d.y, d.x), latitude_deg) / square_deg;
    dvec2 k = floor(p + 0.5lf);
    vec2 q = vec2(p - k), dx = DFDX(q), dy = DFDY(q);
    vec2 fine = abs(dx - round(dx)) + abs(dy - round(dy));
    vec2 wide = max(quad_width(vec2(p), float(square_deg)), vec2(1e-6)), pf = vec2(p), h = 0.5 * wide;
    vec2 filtered = 2.0 * (abs(fract((pf - h) * 0.5) - 0.5) - abs(fract((pf + h) * 0.5) - 0.5)) / wide;
    vec2 sign_k = vec2(1.0lf - 2.0lf * mod(k, 2.0lf));
    vec2 edge = sign_k * clamp(q / (0.5 * max(fine, vec2(1e-6))), -1.0, 1.0);  // filtered_checker's floor on w
    vec2 i = mix(filtered, edge, lessThan(wide, vec2(0.25)));
    return 0.5 + 0.5 * i.x * i.y;
}
#endif

vec3 pixel_direction(vec2 pixel) {
    // relviz.physics.camera.pixel_to_direction (pixel measured from the top-left corner)
    vec2 ab = vec2(pixel.x - 0.5 * u_size.x, 0.5 * u_size.y - pixel.y) * u_plane_scale;
    float rho2 = dot(ab, ab);
#ifdef STEREOGRAPHIC
    return vec3(2.0 * ab, 1.0 - rho2) / (1.0 + rho2);
#else
    return normalize(vec3(ab, 1.0));
#endif
}

#ifdef PRECISE_DIRECTIONS
// pixel_direction in double precision
dvec3 pixel_direction_d(vec2 pixel) {
    dvec2 ab = dvec2(double(pixel.x) - 0.5lf * double(u_size.x), 0.5lf * double(u_size.y) - double(pixel.y))
               * u_plane_scale_d;
    double rho2 = dot(ab, ab);
#ifdef STEREOGRAPHIC
    return dvec3(2.0lf * ab, 1.0lf - rho2) / (1.0lf + rho2);
#else
    return normalize(dvec3(ab, 1.0lf));
#endif
}
#endif

// A ray followed from the observer to the free-fall frame P (relviz.physics.optics.trace).
struct Ray {
    vec3 n_p;               // direction in P, where the deflection table lives
    vec3 n_e;               // direction in the effects frame E (the sky itself without lensing)
    float psi;              // look angle in P
    float delta;            // π − ψ, computed on its own (float32 precision near the edges, ψ > π/2)
    vec2 edge_offsets;      // δ_a − δ, δ_b − δ
    float omega_e_over_p;   // ω_E/ω_P
    float kin;              // ω_E/ω_obs: the kinematic part 1 + z_kin
#ifdef PRECISE_DIRECTIONS
    dvec3 n_p_d, n_e_d;     // n_p, n_e and the edge offsets in double precision
    dvec2 edge_offsets_d;
#endif
};

// The viewing direction through the frames: observer → P → E with aberration on; with it off the
// observer's directions are taken as E's, and P's follow from them.
Ray trace_ray(vec2 pixel) {
    Ray ray;
    float ratio = 1.0;  // ω_P/ω_obs (aberration on) or ω_P/ω_E (off)
#ifdef PRECISE_DIRECTIONS
    dvec3 n_obs = u_camera_d * pixel_direction_d(pixel);
    dvec4 v = u_observer_boost_d, u = u_effects_frame_boost_d;
    double ratio_d = 1.0lf, unused;
#ifdef ABERRATION
    ray.n_p_d = v.x > 0.0lf ? aberrate(n_obs, u_observer_direction_d, v.x, v.y, v.z, ratio_d) : n_obs;
    ray.n_e_d = u.x > 0.0lf ? aberrate(ray.n_p_d, dvec3(-1.0lf, 0.0lf, 0.0lf), u.x, u.y, u.z, unused) : ray.n_p_d;
#else
    ray.n_e_d = n_obs;
    ray.n_p_d = u.x > 0.0lf ? aberrate(n_obs, dvec3(1.0lf, 0.0lf, 0.0lf), u.x, u.y, u.z, ratio_d) : n_obs;
#endif
    double delta = atan2_d(length(ray.n_p_d.yz), -ray.n_p_d.x);
    ray.edge_offsets_d = u_edges_d - delta;
    ray.n_p = vec3(ray.n_p_d);
    ray.n_e = vec3(ray.n_e_d);
    ratio = float(ratio_d);
    ray.delta = float(delta);
    ray.psi = float(PI_D - delta);
    ray.edge_offsets = vec2(ray.edge_offsets_d);
#else
    vec3 n_obs = u_camera * pixel_direction(pixel);
    vec4 v = u_observer_boost, u = u_effects_frame_boost;
    float unused;
#ifdef ABERRATION
    ray.n_p = v.x > 0.0 ? aberrate(n_obs, u_observer_direction, v.x, v.y, v.z, ratio) : n_obs;
    ray.n_e = u.x > 0.0 ? aberrate(ray.n_p, vec3(-1.0, 0.0, 0.0), u.x, u.y, u.z, unused) : ray.n_p;
#else
    ray.n_e = n_obs;
    ray.n_p = u.x > 0.0 ? aberrate(n_obs, vec3(1.0, 0.0, 0.0), u.x, u.y, u.z, ratio) : n_obs;
#endif
    ray.psi = look_angle(ray.n_p);
    ray.delta = atan(length(ray.n_p.yz), -ray.n_p.x);
    ray.edge_offsets = u_edges - ray.delta;
#endif
#ifdef ABERRATION
    ray.omega_e_over_p = effects_frame_ratio(u_effects_frame_boost, ray.n_p);
    ray.kin = ray.omega_e_over_p * ratio;
#else
    ray.omega_e_over_p = 1.0 / ratio;
    ray.kin = kinematic_ratio(ray.n_e, u_observer_velocity_in_effects, u_observer_gamma_in_effects);
#endif
    return ray;
}

// Where the ray comes from and its direction there; lens = dΩ_E/dΩ_sky (relviz.physics.optics.trace).
struct Landing {
    int origin;   // SKY, OTHER_SKY, WHITE_HOLE, HORIZON
    vec3 sky;     // direction on that sky's sphere (off the skies: any smooth field, for the footprint)
    float lens;
#ifdef PRECISE_DIRECTIONS
    dvec3 sky_d;  // sky in double precision
#endif
};

Landing land(Ray ray) {
#if defined LENSING && !defined FLAT
    Landing hit;
    hit.origin = ray_origin(u_r, ray.edge_offsets, MAXIMAL_EXTENSION);
    hit.lens = 1.0;
    hit.sky = ray.n_p;
#ifdef PRECISE_DIRECTIONS
    hit.sky_d = ray.n_p_d;
#endif
    if (hit.origin == SKY || hit.origin == OTHER_SKY) {
        bool ours = hit.origin == SKY;
#ifdef PRECISE_DIRECTIONS
        float dphi_dpsi;
        double phi = branch_azimuth_d(u_table, ours ? 0 : 1, ours ? ray.edge_offsets_d.x : ray.edge_offsets_d.y,
                                      ours ? u_branch0_d : u_branch1_d, u_table_n, dphi_dpsi);
        dvec3 n = ray.n_p_d, across = length(n.yz) > 0.0lf ? dvec3(0.0lf, n.yz) / length(n.yz)
                                                          : dvec3(0.0lf, 1.0lf, 0.0lf);
        dvec2 sc = sin_cos_d(phi);
        hit.sky_d = sc.y * dvec3(1.0lf, 0.0lf, 0.0lf) + sc.x * across;  // sky_direction in double
        hit.sky = vec3(hit.sky_d);
        vec2 azimuth = vec2(float(phi), dphi_dpsi);
#else
        vec2 azimuth = branch_azimuth(u_table, ours ? 0 : 1, ours ? ray.edge_offsets.x : ray.edge_offsets.y,
                                      ours ? u_branch0 : u_branch1, u_table_n);
        hit.sky = sky_direction(azimuth.x, ray.n_p);
#endif
        hit.lens = lens_factor(sin(ray.delta), azimuth.x, azimuth.y) / (ray.omega_e_over_p * ray.omega_e_over_p);
    }
    return hit;
#elif defined PRECISE_DIRECTIONS
    return Landing(SKY, ray.n_e, 1.0, ray.n_e_d);
#else
    return Landing(SKY, ray.n_e, 1.0);
#endif
}

// relviz.render.numpy_renderer.background_emission: (T, I) of what the ray lands on (sky direction `world`).
// PRECISE_DIRECTIONS: the checkerboards from the double direction world_d (checker_coverage_d).
#ifdef PRECISE_DIRECTIONS
vec2 emission(int origin, vec3 world, dvec3 world_d) {
#else
vec2 emission(int origin, vec3 world) {
#endif
    if (origin == SKY) {
#if defined BACKGROUND_CHECKERBOARD
#ifdef PRECISE_DIRECTIONS
        double latitude;
        float intensity = 1.0 + (LIGHT_TO_DARK - 1.0) * checker_coverage_d(world_d, double(SQUARE_DEG), latitude);
        bool cap = abs(latitude) > double(90.0 - CAP_RADIUS_DEG);  // the red polar caps
#else
        vec2 p = checker_coordinates(world, SQUARE_DEG);
        float intensity = 1.0 + (LIGHT_TO_DARK - 1.0) * filtered_checker(p, quad_width(p, SQUARE_DEG));
        bool cap = abs(p.y * SQUARE_DEG) > 90.0 - CAP_RADIUS_DEG;  // the red polar caps
#endif
        return cap ? vec2(CAP_TEMPERATURE, u_cap_intensity) : vec2(u_sky_temperature, intensity);
#elif defined BACKGROUND_UNIFORM
        return vec2(u_sky_temperature, 1.0);
#elif defined BACKGROUND_MILKY_WAY
        // relviz.catalog.equirect_uv; the colatitude acos z as atan(|xy|, z) (float32 acos is coarse)
        vec2 uv = vec2(fract(atan(world.y, world.x) / (2.0 * PI)), atan(length(world.xy), world.z) / PI);
        vec2 du = DFDX(uv), dv = DFDY(uv);
        du.x -= round(du.x);
        dv.x -= round(dv.x);
        return textureGrad(u_milky_way, uv, du, dv).xy;
#endif
    } else if (origin == OTHER_SKY) {
#ifdef PRECISE_DIRECTIONS
        double latitude;
        float coverage = checker_coverage_d(world_d, double(OTHER_SQUARE_DEG), latitude);
#else
        vec2 p = checker_coordinates(world, OTHER_SQUARE_DEG);
        float coverage = filtered_checker(p, quad_width(p, OTHER_SQUARE_DEG));
#endif
        return vec2(OTHER_TEMPERATURE, 1.0 + (LIGHT_TO_DARK - 1.0) * coverage);
    } else if (origin == WHITE_HOLE) {
        // relviz.render.sky_style.SkyStyle.white_hole_intensity: a black body, radiance ∝ T⁴
        return vec2(u_white_hole_temperature, LIGHT_TO_DARK * pow(u_white_hole_temperature / u_sky_temperature, 4.0));
    }
    return vec2(u_sky_temperature, 0.0);
}

// relviz.render.numpy_renderer.sky_radiance: the observer sees T/(1 + z) and I (1 + z)^−4 (intensity on), times
// the amplification f in the map, 1 + z = (1 + z_grav)(1 + z_kin) with each part only when switched on.
vec3 observed_light(Ray ray, Landing hit, vec2 emitted) {
#if defined FLAT
    float energy = 1.0;
#else
    float energy = ray_energy(u_r, ray.psi);
#endif
    float one_plus_z = 1.0;
#ifdef GRAVITATIONAL_SHIFT
    one_plus_z *= gravitational_shift(energy, ray.omega_e_over_p, hit.origin);
#endif
#ifdef DOPPLER
    one_plus_z *= ray.kin;
#endif
    float observed_t = emitted.x / one_plus_z;
    float intensity = emitted.y;
#ifdef INTENSITY
    float z2 = one_plus_z * one_plus_z;
    intensity /= z2 * z2;
#endif
#ifdef AMPLIFICATION_MAP
    float amplification = hit.lens;  // dΩ_obs/dΩ_sky = (ω_E/ω_obs)² dΩ_E/dΩ_sky with aberration on
#ifdef ABERRATION
    amplification *= ray.kin * ray.kin;
#endif
    intensity *= min(amplification, AMPLIFICATION_CAP);
#endif
    bool dark = hit.origin == HORIZON || !(intensity > 0.0) || isinf(intensity) || isnan(observed_t)
                || isinf(observed_t) || !(observed_t > 0.0);
    return dark ? vec3(0.0) : intensity * blackbody_rgb(observed_t);
}

#ifdef OUTPUT_SKY_DIRECTION
// For accuracy checks, at the pixel centre: the sky direction less u_sky_anchor (float32 keeps the
// difference to the precision of the chain), and 1 where the ray comes from a sky (else all 0).
vec4 sky_offset(vec2 pixel) {
    Landing hit = land(trace_ray(pixel));
    if (hit.origin != SKY && hit.origin != OTHER_SKY) return vec4(0.0);
#ifdef PRECISE_DIRECTIONS
    return vec4(vec3(u_to_sky_d * hit.sky_d - u_sky_anchor_d), 1.0);
#else
    return vec4(u_to_sky * hit.sky - u_sky_anchor, 1.0);
#endif
}
#endif

vec3 sample_radiance(vec2 pixel) {
    Ray ray = trace_ray(pixel);
    Landing hit = land(ray);
#ifdef PRECISE_DIRECTIONS
    return observed_light(ray, hit, emission(hit.origin, u_to_sky * hit.sky, u_to_sky_d * hit.sky_d));
#else
    return observed_light(ray, hit, emission(hit.origin, u_to_sky * hit.sky));
#endif
}

void main() {
    vec2 fragment = gl_FragCoord.xy - u_origin;
    vec2 corner = vec2(fragment.x - 0.5, u_size.y - fragment.y - 0.5);  // top-left of this pixel
#ifdef OUTPUT_SKY_DIRECTION
    frag_color = sky_offset(corner + 0.5);
#else
    vec3 total = vec3(0.0);
    for (int j = 0; j < SUPERSAMPLE; ++j) {
        for (int i = 0; i < SUPERSAMPLE; ++i) {
            vec2 offset = (vec2(float(i), float(j)) + 0.5) / float(SUPERSAMPLE);
            total += sample_radiance(corner + offset);
        }
    }
    total /= float(SUPERSAMPLE * SUPERSAMPLE);
#ifdef LINEAR_OUTPUT
    frag_color = vec4(total, 1.0);
#else
    frag_color = vec4(display_encode(total, u_display_scale), 1.0);
#endif
#endif
}
#endif
