"""The passes that draw a View into a framebuffer of a moderngl context (offscreen or a window's).

Programs are described by data — a shader file and its #defines (sky_defines, star_defines) — and
cached by that frozen key. A frame without stars is one pass: the sky, through the display transform
(exposure, tone map, sRGB), into the target. With stars: the sky's linear light into a float target,
the star images added there (the GPU finds every image of every star from the star list and the
tables, uploaded once per magnitude limit and per radius; each image is a GL point), then the display
pass. Where the context lacks what a view needs (double precision for sub-degree zooms), the picture
is drawn with what it has and a notice (``SceneRenderer.notices``) says so.
"""

from __future__ import annotations

import time
import warnings
from collections import OrderedDict
from dataclasses import dataclass

import moderngl
import numpy as np

from relviz.colour import load_blackbody_table
from relviz.outputs import held_interrupt
from relviz.physics.camera import _plane_scale
from relviz.physics.optics import AMPLIFICATION_CAP, EFFECTS, trace
from relviz.physics.rays import OTHER_SKY, SKY
from relviz.physics.spacetime import lorentz_factor
from relviz.physics.table import EDGE_DISTANCE, LINEAR_SCALE
from relviz.render import RenderNotice
from relviz.render import stars as star_module
from relviz.render.context import check_size, size_limits
from relviz.render.glsl import GLSLProfile, shader_source
from relviz.render.precision import FOV_DEG, choose_precision
from relviz.render.sky_style import STYLE
from relviz.scene import Scene
from relviz.view import View

PROGRAM_CACHE_SIZE = 16  # compiled programs kept (one per switch combination; about 2.6 MB each on llvmpipe)
STAR_PAD = int(np.ceil(star_module.OFF_SCREEN_MARGIN)) + 1  # px around the star-light target: GL
# drops a point centred outside the viewport, and an image centred up to OFF_SCREEN_MARGIN off the
# screen still reaches into it
PRECISE_BELOW_FOV_DEG = FOV_DEG  # narrower views trace their directions in double precision (zooms on the edge)
FLOAT32_ZOOM_NOTICE = ("this OpenGL has no double precision (needs GL 4.0 or ARB_gpu_shader_fp64): "
                       f"views narrower than {PRECISE_BELOW_FOV_DEG:g}° are traced in float32 and may "
                       "misplace the silhouette's edge (docs/bench.md)")


def sky_defines(scene: Scene, fp64: bool = True, precise: bool = False) -> dict[str, object]:
    """The #defines of the sky program for a scene: one variant per combination of switches
    (``fp64``: whether the context has double precision; ``precise``: trace the directions in double,
    as relviz.render.precision.choose_precision says for the view and its size)."""
    defines: dict[str, object] = {
        "SUPERSAMPLE": int(scene.render.supersample),
        "LINEAR_SCALE": float(LINEAR_SCALE),
        "EDGE_DISTANCE": float(EDGE_DISTANCE),
        "AMPLIFICATION_CAP": float(AMPLIFICATION_CAP),
        "SQUARE_DEG": STYLE.square_deg,
        "LIGHT_TO_DARK": STYLE.light_to_dark,
        "CAP_RADIUS_DEG": STYLE.cap_radius_deg,
        "CAP_TEMPERATURE": STYLE.cap_temperature,
        "OTHER_SQUARE_DEG": STYLE.other_square_deg,
        "OTHER_TEMPERATURE": STYLE.other_temperature,
        f"BACKGROUND_{scene.sky.background.upper().replace('-', '_')}": True,
    }
    for effect in EFFECTS:  # amplification acts on the sky only through the map
        if effect != "amplification" and getattr(scene.effects, effect):
            defines[effect.upper()] = True
    if scene.render.amplification_map and scene.effects.amplification:
        defines["AMPLIFICATION_MAP"] = True
    if scene.spacetime.mass == 0:
        defines["FLAT"] = True
    if scene.spacetime.extension == "maximal":
        defines["MAXIMAL"] = True
    if scene.camera.projection == "stereographic":
        defines["STEREOGRAPHIC"] = True
    if fp64 and precise:
        defines["PRECISE_DIRECTIONS"] = True
    return defines


def sky_is_black(scene: Scene) -> bool:
    """Whether no pixel of the sky pass can be lit: a black background (sky.background = "none") where
    nothing else emits. Region III's sky and the white hole are seen in the maximal extension of a
    massive hole with lensing on only (relviz.physics.optics.trace, relviz.render.numpy_renderer.
    background_emission); every other ray lands on our black sky or on the horizon, whatever the
    other effects and the amplification map do to it."""
    shows_more = (scene.spacetime.extension == "maximal" and scene.spacetime.mass > 0 and scene.effects.lensing)
    return scene.sky.background == "none" and not shows_more


def star_defines(scene: Scene, lensed: bool) -> dict[str, object]:
    """The #defines of the star-image program (shaders/stars.glsl): the switches, the blob rule and
    LENSED where a deflection table bends the rays (View.table is not None)."""
    defines: dict[str, object] = {
        "EDGE_DISTANCE": float(EDGE_DISTANCE),
        "LINEAR_SCALE": float(LINEAR_SCALE),
        "AMPLIFICATION_CAP": float(AMPLIFICATION_CAP),
        "SIGMA_MIN": float(star_module.SIGMA_MIN),
        "KNEE_PEAK": float(star_module.KNEE_PEAK),
        "GROWTH": float(star_module.GROWTH),
        "SIGMA_MAX": float(star_module.SIGMA_MAX),
        "SPRITE_RADIUS_SIGMAS": float(star_module.SPRITE_RADIUS_SIGMAS),
        "OFF_SCREEN_MARGIN": float(star_module.OFF_SCREEN_MARGIN),
    }
    for effect in EFFECTS:
        if getattr(scene.effects, effect) and effect != "lensing":
            defines[effect.upper()] = True
    if lensed:
        defines["LENSED"] = True
    if scene.spacetime.mass == 0:
        defines["FLAT"] = True
    if scene.camera.projection == "stereographic":
        defines["STEREOGRAPHIC"] = True
    return defines


STAR_CAPTURE = ("v_center", "v_flux", "v_sigma", "v_one_plus_z", "v_amplification", "v_keep")  # 9 floats


@dataclass(frozen=True)
class FrameTimes:
    """Where a frame's time went (ms): the CPU's work before the GL calls (the table, the star list's
    upload when the magnitude limit changes, the uniforms), GL work, read-back."""

    table_ms: float = 0.0
    setup_ms: float = 0.0  # the uniforms of the sky and star programs, the image orders and their bounds
    gl_ms: float = 0.0
    cpu_ms: float = 0.0  # this thread's CPU time for the table and the setup (wall time less preemption)
    readback_ms: float = 0.0


class SceneRenderer:
    """Draws views into framebuffers of a moderngl context (offscreen or a window's)."""

    def __init__(self, ctx: moderngl.Context, profile: GLSLProfile | None = None):
        """``profile``: what the shaders may use; by default all the context offers (a smaller one,
        e.g. ``GLSLProfile()`` = bare 3.3 core, draws as a machine without the extras would)."""
        self.ctx = ctx
        self.profile = GLSLProfile.of(ctx) if profile is None else profile
        self.notices: list[str] = []  # one line each, in order, about what this context cannot draw exactly
        self._programs: OrderedDict[tuple, moderngl.Program] = OrderedDict()
        self._targets: dict[tuple, tuple] = {}
        self._vao_empty = {}
        table = load_blackbody_table()
        rgb = np.zeros((len(table.rgb), 4), dtype="f4")  # RGBA: 3-channel float textures are slow to sample
        rgb[:, :3] = table.rgb
        self._blackbody = ctx.texture((len(rgb), 1), 4, rgb.tobytes(), dtype="f4")
        self._blackbody.filter = (moderngl.NEAREST, moderngl.NEAREST)
        self._blackbody.repeat_x = self._blackbody.repeat_y = False
        self._blackbody_range = (float(table.log10_t[0]), float(table.log10_t[-1]), float(len(rgb)))
        self._table_texture = None
        self._inverse_texture = None
        self._table_key = None
        self._stars: _StarList | None = None
        self._candidates = ctx.buffer(reserve=4)  # star indices of the image orders that have a bound
        self._stars_vao = None  # ((program, buffer), vertex array, the same through the candidates)
        self._milky_way = None
        self._size_limits = size_limits(ctx)
        self.last_times = FrameTimes()

    # -- programs ------------------------------------------------------------------------------
    def program(self, name: str, defines: dict[str, object], varyings: tuple[str, ...] = ()) -> moderngl.Program:
        """The program of shaders/NAME with these defines, compiled once while it stays among the
        PROGRAM_CACHE_SIZE most recently used (the others are released). ``varyings``: the vertex
        stage alone, these outputs captured by transform feedback."""
        key = (name, tuple(sorted(defines.items())), varyings)
        if key in self._programs:
            self._programs.move_to_end(key)
            return self._programs[key]
        stage = lambda which: shader_source(name, which, defines, self.profile)  # noqa: E731
        sources = {"vertex_shader": stage("VERTEX")}
        sources.update({"varyings": list(varyings)} if varyings else {"fragment_shader": stage("FRAGMENT")})
        # moderngl's C program() calls its Python helpers (make_uniform, make_attribute, …) and stores
        # their results unchecked: a Ctrl-C, SIGTERM or SIGHUP that arrived during the compile would
        # raise KeyboardInterrupt or relviz.cli.Ended inside such a helper, and moderngl would store
        # the NULL it got back and crash (SIGSEGV). Held here, the signal is delivered once the program
        # is made (relviz.outputs.held_interrupt), and ends relviz as it does anywhere else.
        with held_interrupt():
            program = self.ctx.program(**sources)
        self._programs[key] = program
        while len(self._programs) > PROGRAM_CACHE_SIZE:
            _, evicted = self._programs.popitem(last=False)
            vao = self._vao_empty.pop(evicted, None)
            if vao is not None:
                vao.release()
            evicted.release()
        return program

    @property
    def cached_programs(self) -> int:
        """How many compiled programs the cache holds (at most PROGRAM_CACHE_SIZE)."""
        return len(self._programs)

    def draw_fullscreen(self, program: moderngl.Program) -> None:
        """One full-screen triangle through `program` (shaders/fullscreen.glsl: no vertex buffer)."""
        if program not in self._vao_empty:
            self._vao_empty[program] = self.ctx.vertex_array(program, [])
        self._vao_empty[program].render(moderngl.TRIANGLES, vertices=3)

    def _notice(self, text: str) -> None:
        if text not in self.notices:
            self.notices.append(text)
            warnings.warn(text, RenderNotice, stacklevel=3)

    def _sky_program(self, scene: Scene, precise: bool, **extra) -> moderngl.Program:
        if scene.camera.fov < PRECISE_BELOW_FOV_DEG and not self.profile.fp64:
            self._notice(FLOAT32_ZOOM_NOTICE)
        return self.program("sky.glsl", {**sky_defines(scene, self.profile.fp64, precise), **extra})

    # -- resources -----------------------------------------------------------------------------
    def linear_target(self, width: int, height: int):
        """An RGBA32F texture of this size and its framebuffer (linear light, or traced directions),
        replaced when the size changes."""
        key = ("linear", width, height)
        if key not in self._targets:
            for old in [k for k in self._targets if k[0] == "linear"]:  # one linear target at a time
                texture, framebuffer = self._targets.pop(old)
                framebuffer.release()
                texture.release()
            texture = self.ctx.texture((width, height), 4, dtype="f4")
            texture.filter = (moderngl.NEAREST, moderngl.NEAREST)
            self._targets[key] = (texture, self.ctx.framebuffer(color_attachments=[texture]))
        return self._targets[key]

    def _upload_table(self, view: View):
        """The table as a 2-row float texture of its Hermite data at the nodes (table_texels), and our
        sky's inverse grid (ln ε on a uniform grid of φ∞) as a 1-row one."""
        table = view.table
        key = None if table is None else (table.r, table.samples)
        if key == self._table_key and self._table_texture is not None:
            return
        data = table_texels(table)
        n = data.shape[1]
        if self._table_texture is None or self._table_texture.size != (n, 2):
            if self._table_texture is not None:
                self._table_texture.release()
            self._table_texture = self.ctx.texture((n, 2), 4, dtype="f4")
            self._table_texture.filter = (moderngl.NEAREST, moderngl.NEAREST)
        self._table_texture.write(data.tobytes())
        inverse = np.zeros(2, dtype="f4") if table is None else table.branch(SKY).inverse_grid[2].astype("f4")
        if self._inverse_texture is None or self._inverse_texture.size != (len(inverse), 1):
            if self._inverse_texture is not None:
                self._inverse_texture.release()
            self._inverse_texture = self.ctx.texture((len(inverse), 1), 1, dtype="f4")
            self._inverse_texture.filter = (moderngl.NEAREST, moderngl.NEAREST)
        self._inverse_texture.write(inverse.tobytes())
        self._table_key = key

    def _upload_stars(self, magnitude_limit: float) -> "_StarList":
        """The catalogue's stars to the limit as a vertex buffer (direction, flux, temperature), once
        per limit, brightest first (neighbouring shader invocations then take the same branches)."""
        if self._stars is None or self._stars.magnitude_limit != magnitude_limit:
            if self._stars is not None:
                self._stars.buffer.release()
            stars = star_module.drawn_stars(magnitude_limit)
            order = np.argsort(-stars.flux, kind="stable")
            data = np.column_stack([stars.directions, stars.flux, stars.temperature])[order].astype("f4")
            self._stars = _StarList(magnitude_limit, self.ctx.buffer(data.tobytes()), order,
                                    data[:, :3].copy(), data[:, 3].copy())
        return self._stars

    def _milky_way_texture(self):
        if self._milky_way is None:
            from relviz.render.milkyway import milky_way_texels

            texels = np.ascontiguousarray(milky_way_texels(), dtype="f4")
            h, w = texels.shape[:2]
            self._milky_way = self.ctx.texture((w, h), 2, texels.tobytes(), dtype="f4")
            self._milky_way.build_mipmaps()
            self._milky_way.filter = (moderngl.LINEAR_MIPMAP_LINEAR, moderngl.LINEAR)
            self._milky_way.repeat_x, self._milky_way.repeat_y = True, False
        return self._milky_way

    # -- drawing -------------------------------------------------------------------------------
    def draw(self, view: View, width: int, height: int, target: moderngl.Framebuffer | None = None,
             linear: bool = False) -> None:
        """Render the view into `target` (sRGB8 colour), of size width × height; with ``linear``, into
        the float target only (``linear_light`` reads it), before exposure and tone mapping.

        Without stars the sky pass draws the frame; with them it draws linear light into a float
        target STAR_PAD pixels wider on every side, the star images are added there, and the display
        pass draws the frame. Where no pixel of the sky can be lit (sky_is_black) there is no sky
        pass: the target is cleared to black, and the table is built only for the stars' images."""
        scene = view.scene
        padded = scene.sky.stars or linear  # drawn into the float target, the stars added there
        check_size(self._size_limits, width, height, STAR_PAD if padded else 0)
        black = sky_is_black(scene)
        precision = choose_precision(view, width, height)
        start, cpu_start = time.perf_counter(), time.thread_time()
        if scene.sky.stars or not black:
            _ = view.table  # built (and cached) on first use, so that table_ms is the per-frame table cost
            self._upload_table(view)
        table_done = time.perf_counter()
        sky = None if black else self._sky_program(scene, precision.sky, **({"LINEAR_OUTPUT": True} if padded else {}))
        display_scale = float(scene.render.exposure * STYLE.display_gain)
        if sky is not None:
            put = _uniform_setter(sky)
            self._set_view_uniforms(put, view, width, height)
            put("u_origin", (float(STAR_PAD), float(STAR_PAD)) if padded else (0.0, 0.0))
            put("u_display_scale", display_scale)
        star_pass = self._star_pass(view, width, height, precision.stars) if scene.sky.stars else None
        setup_done, cpu_done = time.perf_counter(), time.thread_time()
        self.ctx.disable(moderngl.BLEND)
        if padded:
            light, light_fbo = self.linear_target(width + 2 * STAR_PAD, height + 2 * STAR_PAD)
            light_fbo.use()
            if sky is None:
                light_fbo.clear(0.0, 0.0, 0.0, 1.0)
            else:
                self.ctx.viewport = (STAR_PAD, STAR_PAD, width, height)
                self.draw_fullscreen(sky)
            if star_pass is not None:
                self.ctx.viewport = (0, 0, width + 2 * STAR_PAD, height + 2 * STAR_PAD)
                self.ctx.enable(moderngl.BLEND | moderngl.PROGRAM_POINT_SIZE)
                self.ctx.blend_func = moderngl.ONE, moderngl.ONE
                star_pass(lambda vao, count, first: vao.render(moderngl.POINTS, vertices=count, first=first))
                self.ctx.disable(moderngl.BLEND)
            if not linear:
                target.use()
                display = self.program("display.glsl", {})
                light.use(0)
                display["u_linear"] = 0
                display["u_pad"] = STAR_PAD
                display["u_display_scale"] = display_scale
                self.draw_fullscreen(display)
        else:
            target.use()
            if sky is None:
                self.ctx.clear(0.0, 0.0, 0.0, 1.0)
            else:
                self.draw_fullscreen(sky)
        self.ctx.finish()
        end = time.perf_counter()
        self.last_times = FrameTimes(
            table_ms=1e3 * (table_done - start), setup_ms=1e3 * (setup_done - table_done),
            gl_ms=1e3 * (end - setup_done), cpu_ms=1e3 * (cpu_done - cpu_start))

    def linear_light(self, width: int, height: int) -> np.ndarray:
        """The (H, W, 3) linear light of the last ``draw(..., linear=True)`` of this size, top row first."""
        _, framebuffer = self.linear_target(width + 2 * STAR_PAD, height + 2 * STAR_PAD)
        data = framebuffer.read(viewport=(STAR_PAD, STAR_PAD, width, height), components=3, dtype="f4")
        return np.frombuffer(data, dtype="f4").reshape(height, width, 3)[::-1].copy()

    def sky_directions(self, view: View, width: int, height: int, precise: bool | None = None) -> np.ndarray:
        """(H, W, 3) sky directions the shader computes at pixel centres (0 where no sky is seen), in
        the precision relviz.render.precision chooses, or double/float32 as ``precise`` says. The
        shader writes each direction less an anchor, the reference's at the frame's centre, so that
        the float32 target keeps the directions to the precision of the chain."""
        texture, fbo = self.linear_target(width, height)
        fbo.use()
        self.ctx.disable(moderngl.BLEND)
        self._upload_table(view)
        if precise is None:
            precise = choose_precision(view, width, height).sky
        program = self._sky_program(view.scene, precise, SUPERSAMPLE=1, OUTPUT_SKY_DIRECTION=True)
        put = _uniform_setter(program)
        self._set_view_uniforms(put, view, width, height)
        anchor = _centre_sky_direction(view)
        put("u_sky_anchor", tuple(anchor))
        put("u_sky_anchor_d", tuple(float(x) for x in anchor))
        self.draw_fullscreen(program)
        data = np.frombuffer(texture.read(), dtype="f4").reshape(height, width, 4)[::-1].astype(float)
        return np.where(data[..., 3:] > 0.5, anchor + data[..., :3], 0.0)

    def star_images(self, view: View, width: int, height: int) -> star_module.StarSprites:
        """The star images the GPU draws, read back by transform feedback (the numpy twin is
        relviz.render.stars.star_sprites)."""
        if not view.scene.sky.stars:
            return star_module.StarSprites.empty()
        precise = choose_precision(view, width, height).stars
        if precise:
            return star_module.star_sprites(view, width, height)  # drawn as they are (_given_images_pass)
        self._upload_table(view)
        self.linear_target(width, height)[1].use()  # a bound framebuffer (none: GL_INVALID_FRAMEBUFFER_OPERATION)
        width_floats = 9
        records = []

        def capture(vao, count, first):
            out = self.ctx.buffer(reserve=4 * width_floats * count)
            vao.transform(out, moderngl.POINTS, vertices=count, first=first)
            records.append(np.frombuffer(out.read(), dtype="f4").reshape(count, width_floats).astype(float))
            out.release()

        star_pass = self._star_pass(view, width, height, False, varyings=STAR_CAPTURE)
        drawn = star_pass(capture)  # (order, the star list's vertex of each record) per draw
        kept = [np.flatnonzero(block[:, 8] > 0.5) for block in records]
        data = np.concatenate([block[k] for block, k in zip(records, kept)])
        vertex = np.concatenate([vertices[k] for (_, vertices), k in zip(drawn, kept)])
        return star_module.StarSprites(
            position=data[:, 0:2], flux=data[:, 2:5], sigma=data[:, 5],
            order=np.concatenate([np.full(len(k), order) for (order, _), k in zip(drawn, kept)]).astype(int),
            one_plus_z=data[:, 6], amplification=data[:, 7], star=self._stars.index[vertex])

    def _star_pass(self, view: View, width: int, height: int, precise: bool, varyings=()):
        """The star-image program with this frame's uniforms set; returns ``run(each)``, which calls
        ``each(vao, count, first)`` once per image order (u_order set) and returns the star list's
        vertices each call drew: all of them for order 0, for the higher orders only the stars their
        culling bound lets through (relviz.render.stars.order_candidates, the numpy reference's
        rule), found here and drawn through an index buffer, so that the vertex stage runs for a few
        thousand stars instead of the whole list. ``precise``: the images of the float64 reference
        instead (relviz.render.precision)."""
        scene = view.scene
        if precise and not varyings:
            return self._given_images_pass(view, width, height)
        observer = view.observer
        table = view.table
        program = self.program("stars.glsl", star_defines(scene, table is not None), varyings=varyings)
        stars = self._upload_stars(float(scene.sky.star_magnitude_limit))
        if self._stars_vao is None or self._stars_vao[0] != (program, stars.buffer):
            if self._stars_vao is not None:
                for vao in self._stars_vao[1:]:
                    vao.release()
            content = [(stars.buffer, "3f 1f 1f", "in_direction", "in_flux", "in_temperature")]
            self._stars_vao = ((program, stars.buffer), self.ctx.vertex_array(program, content),
                               self.ctx.vertex_array(program, content, self._candidates, index_element_size=4))
        _, every_star, candidate_stars = self._stars_vao

        put = _uniform_setter(program)
        self._set_view_uniforms(put, view, width, height)
        put("u_from_sky", tuple(view.to_sky.ravel()))  # the transpose of to_sky, column-major
        seen = star_module.seen_velocity(observer, scene.effects.aberration)
        put("u_seen_direction", tuple(-_unit_or_zero(seen)))
        put("u_seen_boost", _boost_uniform(seen))
        put("u_star_gain", float(star_module.STAR_GAIN))
        put("u_faintest", float(star_module.FAINTEST / scene.render.exposure))
        put("u_display_scale", float(scene.render.exposure * STYLE.display_gain))
        put("u_pad", float(STAR_PAD))
        orders = 0
        if table is not None:
            branch = table.branch(SKY)
            phi0, step, grid = branch.inverse_grid
            put("u_edge", float(branch.edge))
            put("u_inverse_grid", (phi0, step, float(len(grid)), float(branch.phi[-1])))
            put("u_log_eps_range", (float(np.log(branch.eps[-1])), float(np.log(branch.eps[0]))))
            self._inverse_texture.use(4)
            put("u_inverse", 4)
            orders = star_module.image_orders(view, width)
        bounds = star_module.order_bounds(view, orders)

        draws, candidates, offset = [], [], 0  # per order: (vertex array, star-list vertices, first index)
        if np.any(bounds > 0.0):
            cos_phi_star = stars.directions @ view.to_sky[:, 0].astype("f4")  # e_r on the sky
        for bound in bounds:
            if bound > 0.0:
                vertices = star_module.order_candidates(stars.flux, cos_phi_star, bound)
                draws.append((candidate_stars, vertices, offset))
                candidates.append(vertices)
                offset += len(vertices)
            else:
                draws.append((every_star, np.arange(len(stars.flux)), 0))
        if candidates:
            indices = np.concatenate(candidates).astype("i4")
            if self._candidates.size < indices.nbytes:
                self._candidates.orphan(max(indices.nbytes, 2 * self._candidates.size))
            self._candidates.write(indices.tobytes())

        def run(each):
            drawn = []
            for k, (vao, vertices, first) in enumerate(draws):
                if len(vertices):
                    put("u_order", k)
                    each(vao, len(vertices), first)
                    drawn.append((k, vertices))
            return drawn

        return run

    def _given_images_pass(self, view: View, width: int, height: int):
        """``_star_pass`` of a view narrower than PRECISE_BELOW_FOV_DEG: the images of the float64
        reference (relviz.render.stars.star_sprites; ~0.1 s at V 8) drawn as they are, since the
        GPU's float32 chain misplaces them by ~2·10⁻⁶ rad (0.1 px in Fig. 10's 0.05° panels)."""
        sprites = star_module.star_sprites(view, width, height)
        program = self.program("stars.glsl", {**star_defines(view.scene, view.table is not None), "GIVEN_IMAGES": True})
        program["u_size"] = (float(width), float(height))
        program["u_pad"] = float(STAR_PAD)
        data = np.column_stack([sprites.position, sprites.flux, sprites.sigma]).astype("f4")

        def run(each):
            if len(data):
                buffer = self.ctx.buffer(data.tobytes())
                vao = self.ctx.vertex_array(program, [(buffer, "2f 3f 1f", "in_center", "in_light", "in_sigma")])
                each(vao, len(data), 0)
                vao.release()
                buffer.release()

        return run

    def _set_view_uniforms(self, put, view: View, width: int, height: int) -> None:
        """The uniforms the sky and star programs share (``put`` sets one where the program has it)."""
        scene = view.scene
        observer = view.observer
        table = view.table
        plane_scale = _plane_scale(scene.camera.fov, scene.camera.projection) / (width / 2.0)
        direction, boost = _unit_or_zero(observer.velocity), _boost_uniform(observer.velocity, observer.gamma)
        put("u_camera", tuple(view.camera_basis.T.ravel()))  # GLSL mat3 is column-major
        put("u_camera_d", tuple(float(x) for x in view.camera_basis.T.ravel()))
        put("u_plane_scale", plane_scale)
        put("u_plane_scale_d", plane_scale)
        put("u_observer_direction", tuple(direction))
        put("u_observer_direction_d", tuple(float(x) for x in direction))
        put("u_observer_boost", boost)
        put("u_observer_boost_d", boost)
        put("u_effects_frame_boost", _boost_uniform(observer.effects_frame_velocity))
        put("u_effects_frame_boost_d", _boost_uniform(observer.effects_frame_velocity))
        w = observer.velocity_in_effects_frame
        put("u_observer_velocity_in_effects", tuple(float(x) for x in w))
        put("u_observer_gamma_in_effects", float(lorentz_factor(w)))
        put("u_to_sky", tuple(view.to_sky.T.ravel()))
        put("u_to_sky_d", tuple(float(x) for x in view.to_sky.T.ravel()))
        put("u_size", (float(width), float(height)))
        put("u_r", float(observer.r))
        if table is not None:
            branches = [table.branch(SKY), table.branch(OTHER_SKY)]
            # the shader measures the edges from the hole direction, δ_e = π − ψ_e, where float32
            # keeps its precision (the edges lie at ψ > π/2); region III's edge matters inside the
            # horizon only, where its branch exists
            edges = [float(np.pi - (b.edge if b is not None else np.pi)) for b in branches]
            put("u_edges", tuple(edges))
            put("u_edges_d", tuple(edges))
            for row, b in enumerate(branches):
                branch = (1.0, 0.0, 1.0, 1.0) if b is None else (
                    float(b.side), float(b.x[0]), float(b.x[1] - b.x[0]), float(abs(b.far_end - b.edge)))
                put(f"u_branch{row}", branch)
                put(f"u_branch{row}_d", branch)
            put("u_table_n", int(table.samples))
        self._table_texture.use(1)
        put("u_table", 1)
        self._blackbody.use(2)
        put("u_blackbody", 2)
        put("u_blackbody_range", self._blackbody_range)
        put("u_sky_temperature", float(scene.sky.temperature))
        put("u_cap_intensity", STYLE.cap_intensity(scene.sky.temperature))
        put("u_white_hole_temperature", float(scene.spacetime.white_hole_temperature))
        if scene.sky.background == "milky-way":
            self._milky_way_texture().use(3)
            put("u_milky_way", 3)


def table_texels(table) -> np.ndarray:
    """(2, samples, 4) float32 texels of the table's rows (our sky, region III's; zeros where a row has
    no branch): φ∞ and dφ∞/dx at the nodes, each as a float pair hi + lo whose sum is the double to
    2⁻⁴⁸ relative (hi, slope hi, lo, slope lo): the float32 chain reads hi alone, the double one the sums."""
    n = table.samples if table is not None else 2
    values = np.zeros((2, n, 2))
    if table is not None:
        for row, origin in enumerate((SKY, OTHER_SKY)):
            branch = table.branch(origin)
            if branch is not None:
                values[row] = np.column_stack([branch.phi, branch.slope])
    hi = values.astype("f4")
    return np.concatenate([hi, (values - hi).astype("f4")], axis=-1)


def _centre_sky_direction(view: View) -> np.ndarray:
    """The reference's sky direction (on the sky) of the ray through the frame's centre (n_P where it
    comes from no sky): the anchor the shader's accuracy output is measured from."""
    forward = view.camera_basis[:, 2]
    rays = trace(view.observer, forward, view.scene.effects, view.scene.spacetime.extension, view.table)
    return rays.sky_direction @ view.to_sky.T


@dataclass(frozen=True)
class _StarList:
    """The uploaded star list: its vertex buffer and, per vertex, its drawn_stars index, J2000
    direction and bolometric flux (float32, as the GPU has them)."""

    magnitude_limit: float
    buffer: moderngl.Buffer
    index: np.ndarray
    directions: np.ndarray
    flux: np.ndarray


def _unit_or_zero(v):
    v = np.asarray(v, dtype=float)
    n = np.linalg.norm(v)
    return v / n if n > 0 else np.zeros(3)


def _boost_uniform(v, gamma: float | None = None) -> tuple[float, float, float, float]:
    """(speed, γ, 1 − speed, 0) with 1 − speed from γ in double precision (no float32 cancellation);
    ``gamma``: v's Lorentz factor where known better than from v (LocalObserver.gamma)."""
    speed = float(np.linalg.norm(v))
    gamma = float(lorentz_factor(np.asarray(v, dtype=float))) if gamma is None else float(gamma)
    return speed, gamma, 1.0 / (gamma * gamma * (1.0 + speed)), 0.0


def _uniform_setter(program: moderngl.Program):
    """``put(name, value)``: set a uniform where ``program`` has it (the compiler drops unused ones)."""
    def put(name, value):
        if name in program:
            program[name] = value
    return put
