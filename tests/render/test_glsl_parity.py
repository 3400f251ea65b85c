"""Each GLSL function that mirrors numpy, evaluated on the GPU (llvmpipe here) and in numpy on the
same inputs (STYLE.md: one formula, one source, and a test that holds the twins together)."""

import moderngl
import numpy as np
import pytest

from types import SimpleNamespace

from relviz.physics.optics import EFFECTS, LocalObserver, _look_angle, tangential_unit, trace
from relviz.physics.rays import OTHER_SKY, SKY, WHITE_HOLE, critical_look_angles, ray_constants, ray_origin
from relviz.physics.spacetime import aberrate
from relviz.physics.table import EDGE_DISTANCE, LINEAR_SCALE, DeflectionTable, edge_variable
from relviz.render.context import NoOpenGLError, standalone_context
from relviz.render.glsl import GLSLProfile, shader_library, shader_source
from relviz.render.passes import table_texels
from relviz.resources import resource_path

HARNESS = """
{header}
{include}
uniform sampler2D u_in;
uniform sampler2D u_table;
uniform vec4 u_params;
out vec4 result;
void main() {{
    vec4 a = texelFetch(u_in, ivec2(gl_FragCoord.x, 0), 0);
    vec4 b = texelFetch(u_in, ivec2(gl_FragCoord.x, 1), 0);
    {body}
}}
"""


def _fullscreen_vertex(header):
    return header + "\n" + resource_path("shaders", "fullscreen.glsl").read_text(encoding="utf-8")


@pytest.fixture(scope="module")
def gpu_context():
    try:
        ctx = standalone_context()
    except NoOpenGLError as error:
        pytest.skip(str(error))
    yield ctx
    ctx.release()


@pytest.fixture
def gpu(gpu_context):
    """The harness's context, current for the test (other tests' renderers make theirs current)."""
    with gpu_context:
        yield gpu_context


def evaluate(ctx, body, a, b=None, table=None, params=(0, 0, 0, 0), defines="", colour=None):
    """Run `body` (GLSL writing `result`) on columns a[i], b[i] (vec4 each); returns (N, 4) float32."""
    n = len(a)
    inputs = np.zeros((2, n, 4), dtype="f4")
    inputs[0, :, : a.shape[1]] = a
    if b is not None:
        inputs[1, :, : b.shape[1]] = b
    physics = (f"#define EDGE_DISTANCE {EDGE_DISTANCE!r}\n#define LINEAR_SCALE {LINEAR_SCALE!r}\n"
               + shader_library("physics.glsl") + shader_library("colour.glsl") + shader_library("checker.glsl"))
    header = "\n".join(GLSLProfile.of(ctx).header())
    program = ctx.program(vertex_shader=_fullscreen_vertex(header),
                          fragment_shader=HARNESS.format(header=header, include=defines + physics, body=body))
    texture = ctx.texture((n, 2), 4, inputs.tobytes(), dtype="f4")
    texture.filter = (moderngl.NEAREST, moderngl.NEAREST)
    texture.use(0)
    program["u_in"] = 0
    if table is not None:
        table.use(1)
        program["u_table"] = 1
    if "u_params" in program:
        program["u_params"] = params
    if colour is not None:
        colour[0].use(2)
        program["u_blackbody"] = 2
        program["u_blackbody_range"] = colour[1]
    out = ctx.texture((n, 1), 4, dtype="f4")
    fbo = ctx.framebuffer(color_attachments=[out])
    fbo.use()
    ctx.vertex_array(program, []).render(moderngl.TRIANGLES, vertices=3)
    return np.frombuffer(out.read(), dtype="f4").reshape(n, 4)


def unit(v):
    return v / np.linalg.norm(v, axis=-1, keepdims=True)


def test_aberrate(gpu):
    rng = np.random.default_rng(1)
    n = unit(rng.normal(size=(256, 3)))
    v = 0.8 * unit(np.array([0.3, -0.2, 0.9]))
    speed = np.linalg.norm(v)
    gamma = 1 / np.sqrt(1 - speed**2)
    out = evaluate(gpu, "float d; vec3 m = aberrate(a.xyz, u_params.xyz, b.x, b.y, b.z, d); result = vec4(m, d);",
                   n, np.tile([speed, gamma, 1 / (gamma**2 * (1 + speed))], (256, 1)), params=(*unit(v), 0.0))
    expected, doppler = aberrate(n, v)
    assert out[:, :3] == pytest.approx(expected, abs=2e-6)
    assert out[:, 3] == pytest.approx(doppler, rel=2e-6)


def test_look_angle_and_edge_variable(gpu):
    rng = np.random.default_rng(2)
    n = unit(rng.normal(size=(256, 3)))
    eps = 10 ** rng.uniform(-10, 0.4, 256)
    out = evaluate(gpu, f"result = vec4(look_angle(a.xyz), edge_variable(b.x, {LINEAR_SCALE!r}), 0.0, 0.0);",
                   n, eps[:, None])
    assert out[:, 0] == pytest.approx(_look_angle(n), abs=4e-6)
    assert out[:, 1] == pytest.approx(edge_variable(eps), rel=2e-6)


@pytest.mark.parametrize("r", [30.0, 2.5, 1.0])
def test_ray_origin(gpu, r):
    psi = np.linspace(0.0, np.pi, 512)
    psi_a, psi_b = critical_look_angles(r)
    edges = np.array([psi_a, psi_b])
    psi = psi[np.nanmin(np.abs(psi[:, None] - edges[None]), axis=1) > 1e-5]  # float32 ties at the edges
    for maximal, extension in ((1, "maximal"), (0, "collapse")):
        offsets = np.stack([psi - psi_a, psi - np.nan_to_num(psi_b, nan=10.0)], -1)  # δ_e − δ = ψ − ψ_e
        out = evaluate(gpu, f"result = vec4(float(ray_origin(u_params.x, a.xy, {maximal})));",
                       offsets, params=(r, 0.0, 0.0, 0.0))
        assert (out[:, 0].astype(int) == ray_origin(r, psi, extension)).all()


def branch_texture(ctx, table, row):
    """The renderer's table texture (relviz.render.passes.table_texels), one row filled."""
    data = table_texels(table)
    data[1 - row] = 0.0
    texture = ctx.texture((table.samples, 2), 4, data.tobytes(), dtype="f4")
    texture.filter = (moderngl.NEAREST, moderngl.NEAREST)
    return texture


def as_float_triple(x):
    """x (float64) as three float32 whose sum is x: a double through the harness's float inputs."""
    x = np.asarray(x, dtype=float)
    hi = x.astype("f4")
    mid = (x - hi).astype("f4")
    return np.stack([hi, mid, (x - hi - mid).astype("f4")], axis=-1)


DOUBLE_ERROR = "result = vec4(float({call} - (double(b.x) + double(b.y) + double(b.z))), 0.0, 0.0, 0.0);"


def double_errors(gpu, call, inputs, expected, defines="", table=None):
    """{call} (a double expression of a, b) evaluated in GLSL less `expected` (float64), in double."""
    if not GLSLProfile.of(gpu).fp64:
        pytest.skip("this OpenGL has no double precision")
    error = evaluate(gpu, DOUBLE_ERROR.format(call=call), inputs, as_float_triple(expected), table, defines=defines)
    return error[:, 0]


def test_double_atan2_log_sin_cos_are_numpys(gpu):
    """The deep zooms' transcendental functions in double (physics.glsl: atan2_d, log_d, sin_cos_d)
    within a few units in the last place of numpy's: the hole's direction from (y, x) down to
    y/x = 1e-15 and both signs, ε from the table's 1e-12 edge to π, φ∞ to order-9 images (30 rad)."""
    rng = np.random.default_rng(11)
    y = (10 ** rng.uniform(-15, 0.5, 512) * rng.choice([-1, 1], 512)).astype("f4").astype(float)
    x = (rng.uniform(-1.5, 1.5, 512)).astype("f4").astype(float)
    expected = np.arctan2(y, x)
    error = double_errors(gpu, "atan2_d(double(a.x), double(a.y))", np.column_stack([y, x]), expected)
    assert np.all(np.abs(error) <= 4 * np.spacing(np.abs(expected)))
    eps = (10 ** rng.uniform(-13, 0.5, 512)).astype("f4").astype(float)
    error = double_errors(gpu, "log_d(double(a.x))", eps[:, None], np.log(eps))
    assert np.all(np.abs(error) <= 4 * np.spacing(np.abs(np.log(eps))) + 4 * np.spacing(1.0))
    phi = rng.uniform(-1.0, 30.0, 512).astype("f4").astype(float)
    for component, twin in ((0, np.sin), (1, np.cos)):
        error = double_errors(gpu, f"sin_cos_d(double(a.x))[{component}]", phi[:, None], twin(phi))
        assert np.all(np.abs(error) <= 4 * np.spacing(1.0))


@pytest.mark.parametrize("r", [30.0, 3.0 + 1e-6, 1.0])
def test_double_branch_azimuth_is_the_tables_interpolant(gpu, r):
    """branch_azimuth_d (the deep zooms' φ∞) against Branch.hermite in float64 at ε from 1e-12 to the
    branch's width: within 1e-13 rad (the texels' float pairs carry φ∞ to 2⁻⁴⁸ relative)."""
    table = DeflectionTable.build(r)
    for row, branch in enumerate(table.branches):
        texture = branch_texture(gpu, table, row)
        eps = (10 ** np.random.default_rng(row).uniform(-12, np.log10(branch.width), 256)).astype("f4").astype(float)
        values = (branch.side, branch.x[0], branch.x[1] - branch.x[0], abs(branch.far_end - branch.edge))
        dvec4 = "dvec4(" + ", ".join(f"{float(v)!r}lf" for v in values) + ")"
        call = (f"branch_azimuth_d(u_table, {row}, double(a.x) * {float(branch.side)!r}lf, {dvec4}, "
                f"{table.samples}, slope)")
        phi = branch.hermite(edge_variable(eps))[0]
        error = double_errors(gpu, call, eps[:, None], phi, defines="float slope;\n", table=texture)
        assert np.all(np.abs(error) < 1e-13)


@pytest.mark.parametrize("r", [30.0, 1.0])
def test_hermite_lookup_is_the_tables_interpolant(gpu, r):
    table = DeflectionTable.build(r)
    for row, branch in enumerate(table.branches):
        texture = branch_texture(gpu, table, row)
        x = np.random.default_rng(row).uniform(branch.x[0], branch.x[-1], 256)
        dx = branch.x[1] - branch.x[0]
        out = evaluate(gpu, f"result = vec4(hermite_lookup(u_table, {row}, a.x, u_params.x, u_params.y, "
                            f"{table.samples}), 0.0, 0.0);", x[:, None], table=texture,
                       params=(float(branch.x[0]), float(dx), 0.0, 0.0))
        phi, slope = branch.hermite(x)
        assert out[:, 0] == pytest.approx(phi, abs=5e-6 * np.abs(phi).max())
        assert out[:, 1] == pytest.approx(slope, rel=1e-4, abs=1e-5)


def test_sources_assemble_with_includes_and_line_directives():
    source = shader_source("sky.glsl", "FRAGMENT", {"SUPERSAMPLE": 2, "LENSING": True}, GLSLProfile(450, True, True))
    assert source.startswith("#version 450 core\n#define HAS_FP64\n#define DFDX dFdxFine\n#define DFDY dFdyFine\n"
                             "#define FRAGMENT_SHADER")
    assert "#define LENSING\n" in source and "#define SUPERSAMPLE 2" in source
    assert "int ray_origin(" in source and '#include' not in source
    assert "#line 1 2" in source and "#line 1 3" in source  # physics.glsl, colour.glsl: one number each


def test_blackbody_rgb(gpu):
    from relviz.colour import load_blackbody_table

    table = load_blackbody_table()
    rgba = np.zeros((len(table.rgb), 4), dtype="f4")
    rgba[:, :3] = table.rgb
    texture = gpu.texture((len(rgba), 1), 4, rgba.tobytes(), dtype="f4")
    temperature = 10 ** np.random.default_rng(4).uniform(0.5, 10.0, 256)  # beyond 1e9 K: the T⁻³ tail
    bounds = (float(table.log10_t[0]), float(table.log10_t[-1]), float(len(rgba)))
    out = evaluate(gpu, "result = vec4(blackbody_rgb(a.x), 0.0);", temperature[:, None], colour=(texture, bounds))
    expected = table.rgb_at(temperature)
    assert out[:, :3] == pytest.approx(expected, rel=1e-4, abs=1e-6 * np.abs(expected).max())


def test_display_encode(gpu):
    """The display transform (colour.glsl, the frame's last step): exposure × gain, negatives
    clipped, 1 − e^−x, sRGB — numpy_renderer.encode_display, 8-bit rounding aside."""
    from relviz.render.numpy_renderer import encode_display
    from relviz.render.sky_style import STYLE

    rng = np.random.default_rng(11)
    linear = 10 ** rng.uniform(-6, 2, (512, 3)) * rng.choice([-1.0, 1.0, 1.0, 1.0], (512, 3))
    exposure = 0.7
    scale = np.full((512, 1), exposure * STYLE.display_gain)
    out = evaluate(gpu, "result = vec4(display_encode(a.rgb, a.w), 1.0);", np.hstack([linear, scale]))
    expected = encode_display(linear, exposure).astype(int)
    got = np.round(out[:, :3] * 255.0).astype(int)
    assert np.abs(got - expected).max() <= 1 and (got == expected).mean() > 0.98
    assert len(np.unique(expected)) > 100  # the whole range, dark to saturated


def test_ray_energy(gpu):
    """E = 1 + √(2/r) cos ψ, rays.ray_constants' first constant, across r (inside the horizon too) and ψ."""
    rng = np.random.default_rng(5)
    r = 10 ** rng.uniform(-2, 3, 256)
    psi = rng.uniform(0, np.pi, 256)
    out = evaluate(gpu, "result = vec4(ray_energy(a.x, a.y));", np.stack([r, psi], -1))
    energy = ray_constants(r, psi)[0]
    assert out[:, 0] == pytest.approx(energy, rel=1e-5, abs=2e-6 * np.abs(energy).max())


def test_effects_frame_and_kinematic_ratios(gpu):
    """ω_E/ω_P for the static frame moving at u_E e_r in P (aberrate(n_P, −u_E)), and with aberration
    off ω_E/ω_obs = 1/(γ_w (1 + n_E·w)) (trace's one_plus_z_kin)."""
    rng = np.random.default_rng(6)
    n = unit(rng.normal(size=(256, 3)))
    observer = LocalObserver(6.0, np.array([0.3, 0.4, -0.2]))
    u = observer.effects_frame_velocity
    speed, gamma = u[0], 1 / np.sqrt(1 - u[0] ** 2)
    w = ", ".join(repr(float(x)) for x in observer.velocity_in_effects_frame)
    gamma_w = float(observer.gamma_in_effects_frame)
    out = evaluate(gpu, "result = vec4(effects_frame_ratio(u_params, a.xyz), "
                        f"kinematic_ratio(a.xyz, vec3({w}), {gamma_w!r}), 0.0, 0.0);",
                   n, params=(speed, gamma, 1 / (gamma**2 * (1 + speed)), 0.0))
    assert out[:, 0] == pytest.approx(aberrate(n, -u)[1], rel=2e-6)
    no_aberration = SimpleNamespace(**{name: name != "aberration" for name in EFFECTS})
    assert out[:, 1] == pytest.approx(trace(observer, n, no_aberration).one_plus_z_kin, rel=2e-6)


def test_sky_direction_and_tangential_unit(gpu):
    """cos φ∞ e_r + sin φ∞ t̂ (trace's sky direction, for an observer at rest in P: n_P = n), and t̂ = e_t
    for a radial ray."""
    rng = np.random.default_rng(7)
    n = unit(rng.normal(size=(256, 3)))
    n[0] = (1.0, 0.0, 0.0)  # radial outward: looking straight away from the hole
    rays = trace(LocalObserver(10.0), n, None, "collapse", DeflectionTable.build(10.0))
    sky = rays.origin == SKY
    out = evaluate(gpu, "result = vec4(sky_direction(b.x, a.xyz), 0.0);", n[sky], rays.phi_inf[sky, None])
    assert out[:, :3] == pytest.approx(rays.sky_direction[sky], abs=2e-6)
    t = evaluate(gpu, "result = vec4(tangential_unit(a.xyz), 0.0);", n)
    assert t[:, :3] == pytest.approx(tangential_unit(n), abs=2e-6)


@pytest.mark.parametrize("r", [10.0, 1.0])
def test_branch_azimuth_and_lens_factor_are_the_tables_lookup(gpu, r):
    """φ∞, |dφ∞/dψ| and the lens factor f = sin ψ/(|sin φ∞| |dφ∞/dψ|) from an edge offset ψ − ψ_e, as
    DeflectionTable.lookup gives them, from the far end of each branch down to below EDGE_DISTANCE
    (clamped there), on the axis too."""
    table = DeflectionTable.build(r)
    for row, branch in enumerate(table.branches):
        texture = branch_texture(gpu, table, row)
        far = abs(branch.far_end - branch.edge)
        eps = np.concatenate([10 ** np.random.default_rng(row).uniform(-9, np.log10(far), 250), [far, 1e-14]])
        psi = branch.edge + branch.side * eps
        params = (float(branch.side), float(branch.x[0]), float(branch.x[1] - branch.x[0]), float(far))
        out = evaluate(gpu, f"vec2 phi = branch_azimuth(u_table, {row}, a.x, u_params, {table.samples}); "
                            "result = vec4(phi, lens_factor(a.y, phi.x, phi.y), 0.0);",
                       np.stack([psi - branch.edge, np.abs(np.sin(psi))], -1), table=texture, params=params)
        phi, f = table.lookup(psi, np.full(psi.shape, branch.origin))
        assert out[:, 0] == pytest.approx(phi, rel=2e-5)
        assert out[:, 1] == pytest.approx(np.abs(branch.dphi_dpsi(np.where(eps < EDGE_DISTANCE,
                                                                          branch.edge + branch.side * EDGE_DISTANCE,
                                                                          psi))), rel=1e-4)
        moderate = f < 1e3  # away from Einstein rings, where f is capped
        assert out[moderate, 2] == pytest.approx(f[moderate], rel=1e-3)


@pytest.mark.parametrize("r,extension", [(6.0, "collapse"), (1.0, "maximal")])
def test_gravitational_shift(gpu, r, extension):
    """1 + z_grav = |E| ω_P/ω_E, and ω_P/ω_E for white-hole light (trace's one_plus_z_grav)."""
    rng = np.random.default_rng(8)
    n = unit(rng.normal(size=(512, 3)))
    observer = LocalObserver(r, np.array([0.2, -0.5, 0.1]))
    rays = trace(observer, n, None, extension, DeflectionTable.build(r))
    n_p, _ = aberrate(n, observer.velocity)
    omega = aberrate(n_p, -observer.effects_frame_velocity)[1]
    energy = ray_constants(r, rays.psi)[0]
    seen = np.isin(rays.origin, (SKY, OTHER_SKY, WHITE_HOLE))
    assert (rays.origin == WHITE_HOLE).any() == (extension == "maximal")
    out = evaluate(gpu, "result = vec4(gravitational_shift(a.x, a.y, int(a.z)));",
                   np.stack([energy, omega, rays.origin], -1)[seen])
    assert out[:, 0] == pytest.approx(rays.one_plus_z_grav[seen], rel=1e-5)


def test_checker_coordinates_and_filtered_checker(gpu):
    """The checkerboard's pattern coordinates (longitude, latitude in squares) and its box-filtered
    coverage of the even squares, as relviz.render.numpy_renderer computes them."""
    from relviz.render.numpy_renderer import checker_coordinates, filtered_checker

    rng = np.random.default_rng(9)
    d = unit(rng.normal(size=(256, 3)))
    width = 10 ** rng.uniform(-3, 0.5, (256, 2))
    out = evaluate(gpu, "vec2 p = checker_coordinates(a.xyz, 5.0); result = vec4(p, filtered_checker(p, b.xy), 0.0);",
                   d, width)
    p = checker_coordinates(d, 5.0)
    assert out[:, :2] == pytest.approx(p, abs=2e-4)  # degrees / 5 from float32 atan and asin
    assert out[:, 2] == pytest.approx(filtered_checker(p, width), abs=2e-3)
