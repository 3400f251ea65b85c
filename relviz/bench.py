"""``relviz bench``: speed against error, reported together (SPEC §8).

Speed, side by side in one run: the yardstick (a full-screen pass doing one mipmapped texture lookup
per pixel), then a 1024×1024 frame with all effects and the stars to V = 8 and to V = 14 (the whole
catalogue), the observer falling so that the deflection table is rebuilt every frame; median frame
time and its parts, the CPU's share being everything before the GL calls; the same view on a black
background beside it with every effect off (black_background_benchmark); then lesson 09's movie
exported at 320×240, and the window's frame rate while it plays (``relviz gui --measure-fps``).
Accuracy: each way of finding the sky direction of the frame's rays — the exact elliptic
evaluation (against 40-digit quadrature), tables of several sizes, the GL shader (float32), the
naive RK4 integrator at several tolerances — compared with the exact evaluation, with its time;
the star image positions from the table inverse against exact root finding; and the same methods
(with GLSL float32 and double, and supersampling) on the hard views of relviz.bench.
"""

from __future__ import annotations

import statistics
import time
from dataclasses import dataclass
from types import SimpleNamespace

import numpy as np
from scipy.optimize import brentq

from relviz.physics import naive
from relviz.physics.camera import direction_to_pixel, pixel_to_direction
from relviz.physics.optics import AMPLIFICATION_CAP, _exact_lensing_amplification, effect_switches, trace
from relviz.physics.rays import OTHER_SKY, SKY, critical_look_angles, sky_azimuth
from relviz.physics.spacetime import CRITICAL_IMPACT_PARAMETER
from relviz.physics.table import DeflectionTable
from relviz.quadrature import mp_azimuth, mp_lens_factor
from relviz.render.peers import PEERS, PeerRenderer, cannot_express
from relviz.scene import Scene
from relviz.view import View

ARCSEC = np.degrees(1.0) * 3600.0


def bench_scene(magnitude_limit: float = 8.0) -> Scene:
    """The benchmark's view: falling from r = 20 toward the hole, the Milky Way and its stars behind."""
    return Scene.from_dict({
        "observer": {"motion": "free-fall", "r": 20.0, "longitude": 86.4, "latitude": 28.9},
        "camera": {"look": "hole", "fov": 90.0},
        "sky": {"background": "milky-way", "stars": True, "star_magnitude_limit": magnitude_limit},
        "render": {"supersample": 1},
    })


def baseline_benchmark(renderer, frames: int = 15) -> tuple[float, float]:
    """Median wall time and median CPU time of all the process's threads (ms) of the yardstick frame:
    shaders/baseline.glsl (one trilinear lookup per pixel in the Milky Way's mipmapped texture) into
    the renderer's target, then the same read-back."""
    from relviz.render.gl import read_rgb

    times, work = [], []
    with renderer.ctx:
        sr = renderer.scene_renderer
        program = sr.program("baseline.glsl", {})
        texture = sr._milky_way_texture()
        for _ in range(frames + 1):
            start, work_start = time.perf_counter(), time.process_time()
            renderer._fbo.use()
            texture.use(0)
            program["u_texture"] = 0
            sr.draw_fullscreen(program)
            read_rgb(renderer._fbo, renderer.width, renderer.height)
            times.append(1e3 * (time.perf_counter() - start))
            work.append(1e3 * (time.process_time() - work_start))
    return statistics.median(times[1:]), statistics.median(work[1:])  # the first compiles


def frame_benchmark(renderer, scene: Scene, frames: int = 15) -> dict:
    """Median frame time and its parts while the observer falls (a new r, so a new table, each frame).
    cpu_ms: everything before the GL calls — the scene change, the view (observer, axes), the table,
    the uniforms — as this thread's CPU time (on a loaded machine wall time adds others' time slices);
    work_ms: the CPU time of all the process's threads for the whole frame (a software rasteriser's
    threads included: on a shared machine the steadier measure of what a frame costs)."""
    tau_end = 0.25 * scene.trajectory().tau_max
    renderer.render(scene)  # compile the programs, load the textures and the star list
    parts = {"frame": [], "work": [], "cpu": [], "table": [], "gl": [], "readback": []}
    sprites_drawn = []
    for tau in np.linspace(0.0, tau_end, frames):
        start, cpu_start, work_start = time.perf_counter(), time.thread_time(), time.process_time()
        view = View.from_scene(scene.with_changes({"observer.tau": float(tau)}))
        view.observer, view.camera_basis, view.to_sky  # noqa: B018 - the view's CPU work, timed here
        view_ms = 1e3 * (time.thread_time() - cpu_start)
        renderer.render_view(view)
        parts["frame"].append(1e3 * (time.perf_counter() - start))
        parts["work"].append(1e3 * (time.process_time() - work_start))
        t = renderer.last_times
        parts["cpu"].append(view_ms + t.cpu_ms)
        parts["table"].append(t.table_ms)
        parts["gl"].append(t.gl_ms)
        parts["readback"].append(t.readback_ms)
        sprites_drawn.append(len(renderer.star_images(view)))  # read back, after the timing
    from relviz.render.stars import drawn_stars

    return {
        "frame_ms_median": statistics.median(parts["frame"]),
        "work_ms_median": statistics.median(parts["work"]),
        "cpu_ms": statistics.median(parts["cpu"]),
        "table_ms": statistics.median(parts["table"]),
        "gl_ms": statistics.median(parts["gl"]),
        "readback_ms": statistics.median(parts["readback"]),
        "frames": frames,
        "stars": bool(scene.sky.stars),
        "magnitude_limit": float(scene.sky.star_magnitude_limit),
        "stars_in_catalogue": len(drawn_stars(float(scene.sky.star_magnitude_limit))),
        "star_images_drawn_median": int(statistics.median(sprites_drawn)),
    }


def black_background_benchmark(renderer, frames: int = 15) -> list[dict]:
    """Frames on a black background (sky.background = "none"), which draw only what a pixel can show,
    beside the bench's view with every effect off (on black, as the issue compares, and on the Milky
    Way), the observer falling: no stars (nothing to draw), the maximal extension (the white hole's
    disc), the stars to V 8. work_ms: the CPU time of all threads for the frame (the scene change and
    its validation, the view, the draw and read-back); draw_work_ms: for render_view alone."""
    from relviz.physics.optics import EFFECTS

    plain, black = bench_scene().with_changes({"sky.stars": False}), {"sky.background": "none"}
    off = {f"effects.{effect}": False for effect in EFFECTS}
    scenes = {"black, every effect off": plain.with_changes({**black, **off}),
              "Milky Way, every effect off": plain.with_changes(off),
              "black, every effect on": plain.with_changes(black),
              "black, maximal extension (the white hole)": plain.with_changes({**black,
                                                                                "spacetime.extension": "maximal"}),
              "black, stars to V 8": bench_scene().with_changes(black)}
    rows = []
    for name, scene in scenes.items():
        renderer.render(scene)  # compile the programs, load the textures and the star list
        work, draw = [], []
        for tau in np.linspace(0.0, 0.25 * scene.trajectory().tau_max, frames):
            start = time.process_time()
            view = View.from_scene(scene.with_changes({"observer.tau": float(tau)}))
            view.observer, view.camera_basis, view.to_sky  # noqa: B018 - the view's CPU work, timed here
            drawn = time.process_time()
            renderer.render_view(view)
            work.append(1e3 * (time.process_time() - start))
            draw.append(1e3 * (time.process_time() - drawn))
        rows.append({"frame": name, "work_ms_median": statistics.median(work),
                     "draw_work_ms_median": statistics.median(draw), "frames": frames})
    return rows


def _angle_arcsec(a, b):
    """Angles between unit vectors (precise for small angles), in arcseconds."""
    return ARCSEC * angle_between(a, b)


def _stats(errors) -> dict:
    errors = np.asarray(errors, dtype=float)
    return {"max": float(np.max(errors)), "rms": float(np.sqrt(np.mean(errors**2)))}


def sky_accuracy(renderer, view: View, width: int, height: int, grid: int = 96) -> list[dict]:
    """Sky-direction errors of every method on a grid×grid sample of the frame's pixel centres."""
    scene = view.scene
    px, py = sample_pixels(width, height, (grid, grid))
    exact = trace_pixels(view, px, py, width, height)
    sky = exact.origin == SKY
    reference = exact.sky_direction[sky]
    results = []

    r = view.observer.r
    start = time.perf_counter()
    mp_errors = [abs(sky_azimuth(r, psi) - mp_azimuth(r, psi)) for psi in exact.psi[sky][:: max(1, sky.sum() // 24)]]
    results.append({"method": "exact (elliptic, float64) vs 40-digit quadrature", "setting": "",
                    "sky_arcsec": _stats(np.array(mp_errors) * ARCSEC),
                    "ms": 1e3 * (time.perf_counter() - start), "rays": len(mp_errors)})
    for samples in (64, 128, 256, 512, 1024):
        start = time.perf_counter()
        table = DeflectionTable.build(r, samples)
        build_ms = 1e3 * (time.perf_counter() - start)
        start = time.perf_counter()
        rays = trace_pixels(view, px, py, width, height, table)
        lookup_ms = 1e3 * (time.perf_counter() - start)
        results.append({"method": "table (numpy, Hermite)", "setting": f"{samples} samples",
                        "sky_arcsec": _stats(_angle_arcsec(rays.sky_direction[sky], reference)),
                        "ms": build_ms, "lookup_ms_per_mray": lookup_ms * 1e6 / px.size,
                        "rays": int(sky.sum())})
    start = time.perf_counter()
    gl_sky = renderer.sky_directions(view)
    gl_ms = 1e3 * (time.perf_counter() - start)
    sampled = gl_sky[py.astype(int), px.astype(int)]
    both = sky & (np.linalg.norm(sampled, axis=-1) > 0.5)
    sampled = sampled / np.maximum(np.linalg.norm(sampled, axis=-1, keepdims=True), 1e-30)
    gl_errors = _angle_arcsec(sampled[both], exact.sky_direction[both] @ view.to_sky.T)
    # the same error seen on the screen: a sky error δφ∞ is a look-angle error δφ∞/|dφ∞/dψ|
    slope = np.abs(view.table.branch(SKY).dphi_dpsi(exact.psi[both]))
    pixel_arcsec = ARCSEC * np.radians(scene.camera.fov) / width
    results.append({"method": "GL shader (float32, llvmpipe)", "setting": f"{view.table.samples} samples",
                    "sky_arcsec": _stats(gl_errors), "screen_px": _stats(gl_errors / slope / pixel_arcsec),
                    "ms": gl_ms, "rays": int(both.sum()),
                    "origin_disagreements": int((sky != (np.linalg.norm(gl_sky[py.astype(int), px.astype(int)],
                                                                        axis=-1) > 0.5)).sum())})
    psis = exact.psi[sky][:: max(1, sky.sum() // 40)]
    phis = exact.phi_inf[sky][:: max(1, sky.sum() // 40)]
    for tol in (1e-6, 1e-8, 1e-10):
        start = time.perf_counter()
        rays = naive.trace_rays(r, psis, tol=tol)
        ms = 1e3 * (time.perf_counter() - start)
        errors = np.abs(np.array([ray.phi_inf for ray in rays]) - phis) * ARCSEC
        results.append({"method": "naive RK4 (paper §III)", "setting": f"tol {tol:g}", "sky_arcsec": _stats(errors),
                        "ms": ms, "ms_per_ray": ms / len(psis), "rays": len(psis)})
    return results


def star_accuracy(view: View, width: int, height: int, sample: int = 60) -> dict:
    """Star image positions from the table inverse against exact root finding of φ∞(ψ) = target."""
    table = view.table
    branch = table.branch(SKY)
    r = view.observer.r
    errors = []
    for k in range(2):
        targets = np.linspace(0.2, np.pi - 0.2, sample // 2) + k * np.pi
        psi_table = branch.look_angles(targets)
        psi_exact = np.array([brentq(lambda p, t=t: sky_azimuth(r, p) - t, 1e-9, branch.edge - 1e-13, xtol=1e-15)
                              for t in targets])
        c = view.scene.camera
        (xa, ya), (xb, yb) = [
            direction_to_pixel(np.stack([np.cos(p), np.sin(p), 0 * p], -1) @ view.camera_basis, width, height,
                               c.fov, c.projection)[:2] for p in (psi_table, psi_exact)]
        errors.extend(np.hypot(xa - xb, ya - yb))
    return {"method": "star images: table inverse vs exact roots", "setting": "orders 0–1",
            "position_px": _stats(errors)}


def table_benchmark(radii=(1000.0, 30.0, 6.0, 3.0, 2.5, 2.0001, 2.0, 1.0, 1e-3), repeats: int = 7) -> list[dict]:
    """Build time of the table of each r and its largest error against the exact φ∞, over look
    angles spread on every branch up to 10⁻⁶ rad from its edge (issue 2: ≤ 5 ms, ≤ 1e-7 rad)."""
    rng = np.random.default_rng(0)
    rows = []
    for r in radii:
        times = []
        for _ in range(repeats):
            start = time.perf_counter()
            table = DeflectionTable.build(r)
            times.append(1e3 * (time.perf_counter() - start))
        worst = 0.0
        for branch in table.branches:
            span = abs(branch.far_end - branch.edge)
            eps = np.concatenate([10 ** rng.uniform(-6, np.log10(span), 3000), rng.uniform(1e-6, span, 3000)])
            psi = branch.edge + branch.side * eps
            worst = max(worst, float(np.max(np.abs(branch.phi_inf(psi) - sky_azimuth(r, psi)))))
        rows.append({"r": r, "samples": table.samples, "branches": len(table.branches),
                     "build_ms_median": statistics.median(times), "max_error_rad": worst})
    return rows


MOVIE_LESSON, MOVIE_SIZE = "09_radial_plunge", (320, 240)  # issue 9: ≥ 15 frames per second here
WINDOW_LESSON, WINDOW_STEP = "09_radial_plunge", 4
WINDOW_TIMEOUT_S = 600.0  # a window that has not reported its frame rate by then is stopped


def movie_benchmark(lesson_name: str = MOVIE_LESSON, size: tuple[int, int] = MOVIE_SIZE) -> dict:
    """The lesson's movie exported as ``relviz lesson NAME --movie`` does it (one renderer and its
    tables for all frames, ffmpeg encoding in its own process beside the rendering): frames written
    per second, and how many distinct frames were rendered (a held frame is rendered once); where
    the export fails (no ffmpeg, a full disk), why not, so that the rest of the bench stands."""
    import io
    import tempfile
    from pathlib import Path

    from relviz.teaching.lessons import load_lesson
    from relviz.movie import DEFAULT_FPS, HOLD_SECONDS, export_lesson, step_schedule

    lesson = load_lesson(lesson_name)
    try:
        with tempfile.TemporaryDirectory() as folder:
            written, seconds = export_lesson(lesson, size=size, movie=Path(folder) / "bench.mp4", stream=io.StringIO())
    except (RuntimeError, OSError) as error:
        return {"lesson": lesson_name, "skipped": str(error)}
    rendered = sum(len(step_schedule(step, DEFAULT_FPS, HOLD_SECONDS)) for step in lesson.steps)
    return {"lesson": lesson_name, "size": f"{size[0]}x{size[1]}", "frames_written": written,
            "frames_rendered": rendered, "seconds": seconds, "frames_per_second": written / seconds}


def window_benchmark(frames: int = 60, full_resolution: bool = True) -> dict:
    """``relviz gui --measure-fps`` in its own process: the window's frame rate while a lesson step
    plays in an 800×600 view, as its report line says (``full_resolution``: at 100 % resolution,
    else as shipped, the preview lowering it where frames take longer than its budget); where no
    display can show a window, why not."""
    import os
    import platform
    import subprocess
    import sys

    if platform.system() == "Linux" and not (os.environ.get("DISPLAY") or os.environ.get("WAYLAND_DISPLAY")):
        return {"skipped": "no display to open the window on (run the bench under xvfb-run or on a desktop)"}
    command = [sys.executable, "-m", "relviz", "gui", "--lesson", WINDOW_LESSON, "--step", str(WINDOW_STEP),
               "--measure-fps", str(frames)] + ["--full-resolution"] * full_resolution
    try:
        done = subprocess.run(command, capture_output=True, text=True, timeout=WINDOW_TIMEOUT_S)
    except subprocess.TimeoutExpired:  # stopped by run(); the rest of the bench stands
        return {"skipped": f"the window did not report its frame rate within {WINDOW_TIMEOUT_S:g} s"}
    lines = [line for line in done.stdout.splitlines() if "fps" in line]
    if done.returncode != 0 or not lines:
        return {"skipped": (done.stderr.strip().splitlines() or [f"exit status {done.returncode}"])[-1]}
    return {"command": " ".join(["relviz"] + command[3:]), "report": lines[-1]}


def run_bench(width: int = 1024, height: int = 1024, frames: int = 15) -> dict:
    from relviz.render.gl import Renderer

    scene = bench_scene()
    with Renderer(width, height) as renderer:
        baseline = baseline_benchmark(renderer, frames)
        scenes = [bench_scene(8.0).with_changes({"sky.stars": False}), bench_scene(8.0), bench_scene(14.0)]
        result = {"size": f"{width}x{height}", "baseline_ms_median": baseline[0],
                  "baseline_work_ms_median": baseline[1],
                  "frames": [frame_benchmark(renderer, s, frames) for s in scenes]}
        result["black_background"] = black_background_benchmark(renderer, frames)
        view = View.from_scene(scene)
        result["accuracy"] = sky_accuracy(renderer, view, width, height) + [star_accuracy(view, width, height)]
        result["renderer"] = renderer.device
    with Renderer(*WINDOW) as window_renderer:
        result["hard_views"] = hard_view_benchmark(window_renderer)
    result["tables"] = table_benchmark()
    result["movie"] = movie_benchmark()
    result["window"] = [window_benchmark(full_resolution=True), window_benchmark(full_resolution=False)]
    return result


def format_bench(result: dict) -> str:
    baseline, baseline_work = result["baseline_ms_median"], result["baseline_work_ms_median"]
    lines = [f"frames {result['size']} on {result['renderer']}, falling (table rebuilt every frame), all "
             f"effects, Milky Way, 1 sample per pixel; medians in ms, ratios to the yardstick of this run "
             f"(work: the CPU time of all threads, the rasteriser's too):",
             f"  one mipmapped lookup per pixel (yardstick)   frame {baseline:.1f}   work {baseline_work:.1f}"]
    for row in result["frames"]:
        what = (f"stars to V {row['magnitude_limit']:g} ({row['stars_in_catalogue']} stars, "
                f"{row['star_images_drawn_median']} images)" if row["stars"] else "no stars (the sky pass alone)")
        lines.append(f"  {what}   frame {row['frame_ms_median']:.1f} "
                     f"({row['frame_ms_median'] / baseline:.2f}x)   work {row['work_ms_median']:.1f} "
                     f"({row['work_ms_median'] / baseline_work:.2f}x)   cpu {row['cpu_ms']:.2f} (table "
                     f"{row['table_ms']:.2f})   gl {row['gl_ms']:.1f}   readback {row['readback_ms']:.1f}")
    v8, v14 = result["frames"][-2:]
    lines.append(f"  V {v14['magnitude_limit']:g} / V {v8['magnitude_limit']:g} frame: "
                 f"{v14['frame_ms_median'] / v8['frame_ms_median']:.2f}x, work "
                 f"{v14['work_ms_median'] / v8['work_ms_median']:.2f}x")
    black = result.get("black_background")
    if black:
        off, off_draw = black[0]["work_ms_median"], black[0]["draw_work_ms_median"]
        lines.append("black background (sky.background = none), falling; work in ms and × the first row's "
                     f"({black[0]['frame']}):")
        lines += [f"  {row['frame']:<42} frame work {row['work_ms_median']:.1f} ({row['work_ms_median'] / off:.2f}x)"
                  f"   draw work {row['draw_work_ms_median']:.1f} ({row['draw_work_ms_median'] / off_draw:.2f}x)"
                  for row in black]
    movie = result.get("movie")
    if movie and "skipped" in movie:
        lines.append(f"  movie of {movie['lesson']}: not measured: {movie['skipped']}")
    elif movie:
        lines.append(f"  movie of {movie['lesson']} at {movie['size']}: {movie['frames_written']} frames "
                     f"({movie['frames_rendered']} rendered, the others held) in {movie['seconds']:.1f} s, "
                     f"{movie['frames_per_second']:.1f} frames/s")
    for window, how in zip(result.get("window", []), ("at full resolution", "as shipped (adaptive preview)")):
        lines.append(f"  window, {how}: {window.get('report') or 'not measured: ' + window['skipped']}")
    lines.append("accuracy (sky directions in arcsec; star positions in pixels):")
    for row in result["accuracy"]:
        err = row.get("sky_arcsec") or row.get("position_px")
        unit = "arcsec" if "sky_arcsec" in row else "px"
        extra = "".join(f"  {k} {v:.3g}" for k, v in row.items()
                        if k in ("ms", "ms_per_ray", "lookup_ms_per_mray"))
        screen = f"  (on screen: max {row['screen_px']['max']:.2g} px)" if "screen_px" in row else ""
        lines.append(f"  {row['method']:<50} {row['setting']:<12} max {err['max']:.3g} {unit}  "
                     f"rms {err['rms']:.3g} {unit}{extra}{screen}")
    if "hard_views" in result:
        lines.append(format_hard_views(result["hard_views"]))
    lines.append("deflection tables (512 samples), error up to 1e-6 rad from the edges, against the exact φ∞:")
    for row in result.get("tables", []):
        lines.append(f"  r = {row['r']:<8g} build {row['build_ms_median']:.2f} ms   "
                     f"max error {row['max_error_rad']:.2g} rad"
                     f"   ({row['branches']} branch{'es' if row['branches'] > 1 else ''})")
    return "\n".join(lines)


# -- the hard views (issue 16) ---------------------------------------------------------------

WINDOW = (800, 600)
GRID = (16, 12)  # the CPU methods' sample of pixel centres, besides the HARDEST of the frame
HARDEST = 8  # the frame's pixels nearest an edge, and those of the highest image order, sampled too
TABLE_SAMPLES = (64, 128, 256, 512, 1024)
NAIVE_TOLERANCES = (1e-6, 1e-8, 1e-10)
NAIVE_RAYS = 12  # per view (the integrator takes milliseconds per ray): half of them the hardest
QUADRATURE_DIGITS = 30  # the quadrature that checks the exact φ∞ on every sampled sky ray
QUADRATURE_F_RAYS = 4  # and f on this many of them (three quadratures each)
TIMING_REPEATS = 3  # the GL passes' time: the median of this many
SUPERSAMPLES = (1, 2, 3)  # against SUPERSAMPLE_REFERENCE, the largest the scene allows
SUPERSAMPLE_REFERENCE = 4
_EDGE_ALPHA_30 = float(np.degrees(np.arcsin(CRITICAL_IMPACT_PARAMETER * np.sqrt(1 - 2 / 30.0) / 30.0)))

HARD_VIEWS = {
    "static r = 3 + 1e-6 across": dict(observer={"motion": "static", "r": 3.0 + 1e-6},
                                       camera={"look": "forward", "fov": 30.0}),
    "static r = 3 - 1e-6 across": dict(observer={"motion": "static", "r": 3.0 - 1e-6},
                                       camera={"look": "forward", "fov": 30.0}),
    "free fall r = 1.5 sideways": dict(observer={"motion": "free-fall", "r": 1.5}, spacetime={"extension": "maximal"},
                                       camera={"look": "right", "fov": 200.0}),
    "free fall r = 0.5 sideways": dict(observer={"motion": "free-fall", "r": 0.5}, spacetime={"extension": "maximal"},
                                       camera={"look": "right", "fov": 200.0}),
    "region III, r = 1.5 at the hole": dict(observer={"motion": "free-fall", "r": 1.5},
                                            spacetime={"extension": "maximal"}, camera={"look": "hole", "fov": 60.0}),
    "static r = 2 + 1e-6 away, fov 1°": dict(observer={"motion": "static", "r": 2.0 + 1e-6},
                                             camera={"look": "away", "fov": 1.0}),
    "static r = 30, 1° on the edge": dict(observer={"motion": "static", "r": 30.0},
                                          camera={"look": "hole", "pitch": _EDGE_ALPHA_30, "fov": 1.0}),
}
"""The hard views (scene tables); tests/render/test_hard_views.py holds the shader to the numpy reference on them."""


@dataclass(frozen=True)
class EdgeAim:
    """A view turned (its yaw solved for, looking away) so that the pixel at aim_pixel sees the ray ``eps`` rad
    (look angle in the free-fall frame P) inside an edge on its sky's side: edge "a", our sky's
    silhouette (ψ_a − eps), or "b", region III's inside the horizon (ψ_b + eps)."""

    scene: dict
    edge: str
    eps: float


def aim_pixel(width: int, height: int) -> tuple[float, float]:
    """The pixel centre an EdgeAim aims: the one right of and below the image's centre."""
    return width // 2 + 0.5, height // 2 + 0.5


_GEODESIC_150 = {"motion": "geodesic", "r": 50.0, "energy": 150.0, "direction": "in"}
ORDINARY_VIEW = "ordinary: the bench's view (free fall at r = 20, 90°)"
HARDER_VIEWS = {  # issue 23: the hard views made hard
    ORDINARY_VIEW: lambda: bench_scene().with_changes({"sky.stars": False}),
    "static r = 30, 1e-9 from the edge, 0.01°": EdgeAim(
        dict(observer={"motion": "static", "r": 30.0}, camera={"fov": 0.01}), "a", 1e-9),
    "static r = 30, 1e-12 from the edge, 0.001°": EdgeAim(
        dict(observer={"motion": "static", "r": 30.0}, camera={"fov": 0.001}), "a", 1e-12),
    "static r = 3 + 1e-6, 1e-9 from the edge, 0.01°": EdgeAim(
        dict(observer={"motion": "static", "r": 3.0 + 1e-6}, camera={"fov": 0.01}), "a", 1e-9),
    "static r = 3 - 1e-6, 1e-12 from the edge, 0.001°": EdgeAim(
        dict(observer={"motion": "static", "r": 3.0 - 1e-6}, camera={"fov": 0.001}), "a", 1e-12),
    "free fall r = 1.5, 1e-12 from our sky's edge, 0.01°": EdgeAim(
        dict(observer={"motion": "free-fall", "r": 1.5}, spacetime={"extension": "maximal"}, camera={"fov": 0.01}),
        "a", 1e-12),
    "free fall r = 1.5, 1e-12 from region III's edge, 0.01°": EdgeAim(
        dict(observer={"motion": "free-fall", "r": 1.5}, spacetime={"extension": "maximal"}, camera={"fov": 0.01}),
        "b", 1e-12),
    "static r = 2 + 1e-6 (γ ≈ 1414), 1e-9 from the edge, 0.01°": EdgeAim(
        dict(observer={"motion": "static", "r": 2.0 + 1e-6}, camera={"fov": 0.01}), "a", 1e-9),
    "geodesic E = 150 at r = 50 in, forward 90°": dict(observer=_GEODESIC_150, camera={"look": "forward", "fov": 90.0}),
    "geodesic E = 150 at r = 50 in, forward 0.1° (the edge)": dict(observer=_GEODESIC_150,
                                                                  camera={"look": "forward", "fov": 0.1}),
    "static r = 30, 60° from the hole, 0.01°": dict(observer={"motion": "static", "r": 30.0},
                                                    camera={"look": "hole", "pitch": 60.0, "fov": 0.01}),
    "free fall r = 1000 away, pitch and yaw 2.5°, 3°": dict(observer={"motion": "free-fall", "r": 1000.0},
                                                          camera={"look": "away", "pitch": 2.5, "yaw": 2.5,
                                                                  "fov": 3.0}),
    "free fall r = 1000 away, pitch and yaw 2.5°, 0.05°": dict(observer={"motion": "free-fall", "r": 1000.0},
                                                             camera={"look": "away", "pitch": 2.5, "yaw": 2.5,
                                                                     "fov": 0.05}),
}
"""Views of issue 23: the ordinary view, rays within 1e-9 and 1e-12 rad of each edge (orders ≥ 3 at
r = 3 ± 1e-6), a fast observer whose rays cross the edge, deep zooms looking away from any edge."""


def bench_views() -> list[str]:
    return list(HARD_VIEWS) + list(HARDER_VIEWS)


def hard_view(name: str) -> View:
    if name in HARD_VIEWS:
        return View.from_scene(Scene.from_dict(HARD_VIEWS[name]))
    entry = HARDER_VIEWS[name]
    if callable(entry):
        return View.from_scene(entry())
    return View.from_scene(aimed_scene(entry) if isinstance(entry, EdgeAim) else Scene.from_dict(entry))


def aimed_scene(aim: EdgeAim) -> Scene:
    """The aim's scene looking away, its yaw solved (brentq on [0°, 180°], where the aim pixel's ψ
    grows from 0 to π) so that the pixel at aim_pixel sees the target look angle, to a few ulp of the
    yaw (the reached distance to the edge is measured and reported: nearest_sky_edge_rad)."""
    base = Scene.from_dict(aim.scene).with_changes({"camera.look": "away", "camera.pitch": 0.0})
    psi_a, psi_b = critical_look_angles(View.from_scene(base).observer.r)
    target = psi_a - aim.eps if aim.edge == "a" else psi_b + aim.eps

    def miss(yaw):
        view = View.from_scene(base.with_changes({"camera.yaw": float(yaw)}))
        return float(trace_pixels(view, *aim_pixel(*WINDOW), *WINDOW, effects=_phi_only(view)).psi) - target

    yaw = brentq(miss, 0.0, 180.0, xtol=1e-15, rtol=8.9e-16, maxiter=200)
    return base.with_changes({"camera.yaw": float(yaw)})


def edge_distance(r: float, psi):
    """Each look angle's distance (rad, in P) to the nearest edge: ψ_a, and ψ_b inside the horizon."""
    psi_a, psi_b = critical_look_angles(r)
    distance = np.abs(np.asarray(psi) - psi_a)
    return np.minimum(distance, np.abs(np.asarray(psi) - psi_b)) if r < 2.0 else distance


def sample_pixels(width: int, height: int, grid=GRID):
    """Pixel centres (px, py) of a grid[0] × grid[1] sample spread over the frame."""
    cols = np.floor((np.arange(grid[0]) + 0.5) * width / grid[0]) + 0.5
    rows = np.floor((np.arange(grid[1]) + 0.5) * height / grid[1]) + 0.5
    return np.meshgrid(cols, rows)


def every_pixel(width: int, height: int):
    """Every pixel centre (px, py), rows top first."""
    py, px = np.mgrid[0:height, 0:width] + 0.5
    return px, py


def trace_pixels(view: View, px, py, width: int, height: int, table=None, effects=None):
    """optics.trace of the rays through continuous pixel coordinates (all effects on by default)."""
    camera = view.scene.camera
    n_obs = pixel_to_direction(px, py, width, height, camera.fov, camera.projection) @ view.camera_basis.T
    return trace(view.observer, n_obs, view.scene.effects if effects is None else effects,
                 view.scene.spacetime.extension, table)


def angle_between(a, b):
    """Angles between unit vectors (last axis), precise when small."""
    return np.arctan2(np.linalg.norm(np.cross(a, b), axis=-1), np.sum(a * b, axis=-1))


def _phi_only(view: View):
    """The view's switches without the amplification (φ∞, origin and 1 + z: no five-point f)."""
    return SimpleNamespace(**{**effect_switches(view.scene.effects), "amplification": False})


def sky_change_per_pixel(view: View, px, py, width: int, height: int, table=None, step=1e-4):
    """|∇ sky direction| (rad per pixel) from central steps of `step` px (short enough not to wrap
    near an edge, where φ∞ changes by radians per pixel; an array: one per pixel)."""
    no_f = _phi_only(view)
    parts = []
    for dx, dy in ((step, 0.0), (0.0, step)):
        plus = trace_pixels(view, px + dx, py + dy, width, height, table, no_f).sky_direction @ view.to_sky.T
        minus = trace_pixels(view, px - dx, py - dy, width, height, table, no_f).sky_direction @ view.to_sky.T
        parts.append(angle_between(plus, minus) / (2 * step))
    return np.hypot(*parts)


def _steps_inside_edges(view: View, psi) -> np.ndarray:
    """Per pixel of a frame: 1e-4 px, or a quarter of the pixel's distance to the nearest edge (in px,
    from the frame's change of ψ per pixel) where that is less, so that no step crosses an edge."""
    rows, cols = np.gradient(psi)
    per_pixel = np.maximum(np.hypot(rows, cols), 1e-300)
    return np.clip(0.25 * edge_distance(view.observer.r, psi) / per_pixel, 1e-9, 1e-4)


def _from_sky(origin):
    return (origin == SKY) | (origin == OTHER_SKY)


def compare_rays(reference, rays, per_pixel, to_sky) -> dict:
    """Errors of `rays` against the reference rays (same directions): see the module."""
    both = _from_sky(reference.origin) & _from_sky(rays.origin)
    position = angle_between(rays.sky_direction[both] @ to_sky.T, reference.sky_direction[both] @ to_sky.T)
    z_ok = np.isfinite(reference.one_plus_z) & np.isfinite(rays.one_plus_z)
    f_ok = both & (reference.amplification < AMPLIFICATION_CAP) & (rays.amplification < AMPLIFICATION_CAP)
    f_error = np.abs(rays.amplification[f_ok] / reference.amplification[f_ok] - 1.0)
    sin_phi = np.abs(np.sin(reference.phi_inf[f_ok]))
    return {
        "origin_differs": int(np.count_nonzero(reference.origin != rays.origin)),
        "phi_rad": float(np.max(np.abs(rays.phi_inf[both] - reference.phi_inf[both]), initial=0.0)),
        "position_px": float(np.max(position / per_pixel[both], initial=0.0)),
        "one_plus_z_rel": float(np.max(np.abs(rays.one_plus_z[z_ok] / reference.one_plus_z[z_ok] - 1.0),
                                       initial=0.0)),
        "f_rel": float(np.max(f_error, initial=0.0)),
        "f_ring_coefficient": float(np.max(f_error * sin_phi, initial=0.0)),  # f error ≈ c/|sin φ∞|
    }


def _timed(function, repeats=3):
    """(result, median wall time in ms) of function()."""
    times, result = [], None
    for _ in range(repeats):
        start = time.perf_counter()
        result = function()
        times.append(1e3 * (time.perf_counter() - start))
    return result, statistics.median(times)


def _worst(rows: list[dict]) -> dict:
    """The largest of each error over the views, the summed origin mismatches, the median cost."""
    keys = [k for k in rows[0] if k not in ("view", "origin_differs", "ms_per_mray", "ms", "build_ms")]
    worst = {k: max(row[k] for row in rows) for k in keys}
    if "origin_differs" in rows[0]:
        worst["origin_differs"] = sum(row["origin_differs"] for row in rows)
    for cost in ("ms_per_mray", "ms", "build_ms"):
        if cost in rows[0]:
            worst[cost] = statistics.median(row[cost] for row in rows)
    return worst


def quadrature_check(view: View, reference) -> dict:
    """The reference's own φ∞ against QUADRATURE_DIGITS-digit quadrature on every sky ray of the
    sample, its f on the QUADRATURE_F_RAYS of them nearest an edge that f's quadrature can reach."""
    r = view.observer.r
    sky = np.flatnonzero(_from_sky(reference.origin).ravel())
    psi = reference.psi.ravel()[sky]
    phi = np.array([mp_azimuth(r, p, QUADRATURE_DIGITS) for p in psi])
    # f's quadrature differentiates φ∞ by a central step of 10^(−digits/3) rad: on rays at least
    # 10⁴ steps from an edge (its error ~ (step/distance)² < 1e-8), the nearest of them first
    distance = edge_distance(r, psi)
    clear = np.flatnonzero(distance > 1e4 * 10.0 ** -(QUADRATURE_DIGITS // 3))
    f_psi = psi[clear[np.argsort(distance[clear], kind="stable")][:QUADRATURE_F_RAYS]]
    f = np.array([mp_lens_factor(r, p, QUADRATURE_DIGITS) for p in f_psi])
    got_f = _exact_lensing_amplification(r, f_psi, sky_azimuth(r, f_psi))
    error = np.abs(reference.phi_inf.ravel()[sky] - phi)
    return {"phi_rad": float(np.max(error, initial=0.0)),
            "phi_in_conditioning": float(np.max(error / phi_conditioning(r, psi), initial=0.0)),
            "f_rel": float(np.max(np.abs(got_f / f - 1.0), initial=0.0)), "rays": int(len(psi)),
            "f_rays": int(len(f_psi))}


def phi_conditioning(r: float, psi) -> np.ndarray:
    """What the rounding of the inputs alone moves φ∞ by: |dφ∞/dψ| (ulp(ψ) + |dψ_e/dr| ulp(r)) +
    ulp(φ∞), with the slope from central steps of a tenth of the distance to the edge (at most 1e-6
    and a tenth of the distance to the axes) and dψ_e/dr that of the nearest edge. Near an edge
    φ∞ ≈ −ln(distance): the float64 evaluation's error there is this times a few."""
    psi = np.asarray(psi, dtype=float)
    distance = edge_distance(r, psi)
    h = np.minimum.reduce([0.1 * distance, np.full_like(psi, 1e-6), 0.1 * psi, 0.1 * (np.pi - psi)])
    slope = np.abs(sky_azimuth(r, psi + h) - sky_azimuth(r, psi - h)) / (2.0 * h)
    dr = 1e-7 * r
    edges = (np.array(critical_look_angles(r + dr)) - np.array(critical_look_angles(r - dr))) / (2.0 * dr)
    psi_a, psi_b = critical_look_angles(r)
    nearer_b = (r < 2.0) & (np.abs(psi - psi_b) < np.abs(psi - psi_a))
    moves = np.where(nearer_b, abs(edges[1]), abs(edges[0]))
    return slope * (np.spacing(psi) + moves * np.spacing(r)) + np.spacing(np.abs(sky_azimuth(r, psi)))


def _sample(frame, view: View, width: int, height: int):
    """The CPU methods' pixel centres: the HARDEST nearest an edge and of the highest order first, then
    the GRID (1-D arrays px, py)."""
    gx, gy = sample_pixels(width, height)
    from_sky = _from_sky(frame.origin)
    distance = np.where(np.isfinite(frame.psi), edge_distance(view.observer.r, frame.psi), np.inf).ravel()
    order = np.where(from_sky, frame.image_order, -1).ravel()
    picks = list(np.argsort(distance, kind="stable")[:HARDEST]) + list(np.argsort(-order, kind="stable")[:HARDEST])
    picks += list((gy.astype(int) * width + gx.astype(int)).ravel())
    picks = list(dict.fromkeys(int(i) for i in picks))  # in order, once each
    rows, cols = np.divmod(np.array(picks), width)
    return cols + 0.5, rows + 0.5


def view_benchmark(name: str, renderer=None, peer_renderer=None) -> dict:
    """All methods on one view (see hard_view_benchmark); renderer: a GL Renderer of WINDOW size, or None."""
    view = hard_view(name)
    width, height = WINDOW
    fx, fy = every_pixel(width, height)
    frame, frame_ms = _timed(lambda: trace_pixels(view, fx, fy, width, height, effects=_phi_only(view)), 1)
    frame_scale = sky_change_per_pixel(view, fx, fy, width, height, step=_steps_inside_edges(view, frame.psi))
    from_sky = _from_sky(frame.origin)
    distance = edge_distance(view.observer.r, frame.psi)
    px, py = _sample(frame, view, width, height)
    reference, exact_ms = _timed(lambda: trace_pixels(view, px, py, width, height), 1)
    index = (py.astype(int), px.astype(int))
    per_pixel = frame_scale[index]
    rays_count = px.size
    out = {"view": name, "r": view.observer.r, "rays": rays_count, "pixels": width * height,
           "nearest_edge_rad": float(np.min(distance[np.isfinite(distance)], initial=np.inf)),
           "nearest_sky_edge_rad": float(np.min(distance[from_sky], initial=np.inf)),
           "max_order": int(np.max(np.where(from_sky, frame.image_order, -1), initial=-1)),
           "exact": {"ms_per_mray": exact_ms / rays_count * 1e6, **quadrature_check(view, reference)}}
    out["tables"] = []
    for samples in TABLE_SAMPLES:
        table, build_ms = _timed(lambda samples=samples: DeflectionTable.build(view.observer.r, samples))
        rays, lookup_ms = _timed(lambda table=table: trace_pixels(view, px, py, width, height, table))
        out["tables"].append({"samples": samples, "build_ms": build_ms, "ms_per_mray": lookup_ms / rays_count * 1e6,
                              **compare_rays(reference, rays, per_pixel, view.to_sky)})
    out["naive"] = naive_benchmark(view, reference, per_pixel)
    if renderer is not None:
        out["gl"] = gl_benchmark(renderer, view, frame, frame_scale)
        out["gl_chosen"] = chosen_precision(renderer, view)
        if name in HARD_VIEWS:
            out["supersampling"] = supersampling_benchmark(renderer, view)
        out["peers"] = peer_benchmark(peer_renderer or PeerRenderer(renderer), view, frame, frame_scale)
    return out


def naive_benchmark(view: View, reference, per_pixel) -> list[dict]:
    """The paper's RK4 integrator on NAIVE_RAYS rays of the sample (half of them its hardest, then
    spread over the grid): origin, φ∞ and position errors."""
    hardest = min(NAIVE_RAYS // 2, reference.psi.size)
    picks = np.unique(np.concatenate([np.arange(hardest), np.linspace(
        hardest, reference.psi.size - 1, NAIVE_RAYS - hardest).astype(int)]))
    psi = reference.psi.ravel()[picks]
    origin = reference.origin.ravel()[picks]
    phi = reference.phi_inf.ravel()[picks]
    scale = per_pixel.ravel()[picks]
    rows = []
    for tol in NAIVE_TOLERANCES:
        start = time.perf_counter()
        rays = naive.trace_rays(view.observer.r, psi, extension=view.scene.spacetime.extension, tol=tol)
        ms = 1e3 * (time.perf_counter() - start)
        got_origin = np.array([ray.origin for ray in rays])
        got_phi = np.array([ray.phi_inf for ray in rays])
        both = _from_sky(origin) & _from_sky(got_origin)
        error = np.abs(got_phi[both] - phi[both])
        rows.append({"tol": tol, "rays": len(psi), "ms_per_mray": ms / len(psi) * 1e6,
                     "origin_differs": int(np.count_nonzero(got_origin != origin)),
                     "phi_rad": float(np.max(error, initial=0.0)),
                     "position_px": float(np.max(error / scale[both], initial=0.0))})
    return rows


def frame_errors(directions, frame, frame_scale, to_sky, one_plus_z=None) -> dict:
    """A GL method's errors on every pixel against the exact frame: the pixels whose origin (a sky or
    none) differs, the worst sky position (px) and, given its 1 + z, the worst relative 1 + z."""
    from_sky = _from_sky(frame.origin)
    gl_sky = np.linalg.norm(directions, axis=-1) > 0.5
    both = from_sky & gl_sky
    error = angle_between(directions[both], (frame.sky_direction @ to_sky.T)[both]) / frame_scale[both]
    out = {"origin_differs": int(np.count_nonzero(gl_sky != from_sky)), "sky_pixels": int(both.sum()),
           "position_px": float(np.max(error, initial=0.0))}
    if one_plus_z is not None:
        out["one_plus_z_rel"] = float(np.max(np.abs(one_plus_z[both] / frame.one_plus_z[both] - 1.0), initial=0.0))
    return out


def gl_benchmark(renderer, view: View, frame, frame_scale) -> list[dict]:
    """The shader's sky directions on every pixel of the window, float32 and double, against the frame."""
    rows = []
    for precise in (False, True):
        renderer.sky_directions(view, precise)  # compile the program first
        directions, ms = _timed(lambda precise=precise: renderer.sky_directions(view, precise), TIMING_REPEATS)
        rows.append({"precision": "double" if precise else "float32", "ms": ms,
                     "ms_per_mray": ms / frame.psi.size * 1e6,
                     **frame_errors(directions, frame, frame_scale, view.to_sky)})
    return rows


def peer_benchmark(peer_renderer, view: View, frame, frame_scale) -> list[dict]:
    """Each peer (relviz.render.peers.PEERS) on every pixel of the window against the same frame, or
    why it cannot draw the view."""
    why = cannot_express(view)
    rows = []
    for peer in PEERS:
        if why is not None:
            rows.append({"peer": peer.name, "setting": peer.setting, "cannot": why})
            continue
        peer_renderer.sky_directions(view, peer)  # compile, and the texture built and uploaded once
        result, ms = _timed(lambda peer=peer: peer_renderer.sky_directions(view, peer), TIMING_REPEATS)
        rows.append({"peer": peer.name, "setting": peer.setting, "ms": ms, "ms_per_mray": ms / frame.psi.size * 1e6,
                     **frame_errors(result[..., :3], frame, frame_scale, view.to_sky, result[..., 3])})
    return rows


def supersampling_benchmark(renderer, view: View) -> list[dict]:
    """Frame time of S × S samples per pixel and the image's rms difference from 4 × 4 (/255)."""
    scene = view.scene.with_changes({"sky.stars": False})
    reference = renderer.render(scene.with_changes({"render.supersample": SUPERSAMPLE_REFERENCE})).astype(float)
    rows = []
    for s in SUPERSAMPLES:
        image, ms = _timed(lambda s=s: renderer.render(scene.with_changes({"render.supersample": s})))
        rows.append({"supersample": s, "ms": ms,
                     "image_rms": float(np.sqrt(np.mean((image.astype(float) - reference) ** 2)) / 255.0)})
    return rows


def hard_view_benchmark(renderer=None) -> dict:
    """Every hard view, and each method's worst over them: speed against error where the physics is
    hardest (issues 16 and 23).

    The views (bench_views: HARD_VIEWS and HARDER_VIEWS: the ordinary view; next to the photon sphere;
    inside the horizon; region III's sky; γ ≈ 1400; zooms on the edges with a pixel 1e-9 or 1e-12 rad
    from each; a fast geodesic whose view crosses the edge; deep zooms looking away), in the window's
    800 × 600 view. **The reference is the exact evaluation** (elliptic φ∞, five-point f,
    ``optics.trace`` without a table) of every pixel centre. The GL methods — relviz's shader in
    float32 and double (``Renderer.sky_directions(view, precise)``), the peers
    (relviz.render.peers) — are compared with it on every pixel; the CPU methods (tables, the naive
    integrator) on a sample: the frame's HARDEST pixels nearest an edge and of the highest image
    order, and a GRID; the exact φ∞ itself against QUADRATURE_DIGITS-digit quadrature
    (``relviz.quadrature``) on every sky ray of that sample. Errors: φ∞ (rad), the sky position in
    pixels (the sky direction's angle to the reference over the reference's change of sky direction
    per pixel, from steps of 1e-4 px or a quarter of the distance to the edge), 1 + z and f
    (relative; f where it is below the cap), and the count of rays whose origin (sky, other sky, white
    hole, horizon; GL: a sky or none) differs. The tables' f error grows as c/|sin φ∞| toward the
    Einstein rings; c is reported. Supersampling: the rendered image of HARD_VIEWS against 4 × 4
    samples per pixel (rms of the 8-bit sRGB values, /255).

    ``python -m relviz.bench [--json FILE] [--plot PNG]`` runs these views alone and draws
    docs/images/bench_hard_views.png (error against cost per method, the peers among them).
    """
    peer_renderer = PeerRenderer(renderer) if renderer is not None else None
    views = [view_benchmark(name, renderer, peer_renderer) for name in bench_views()]
    hard = [v for v in views if v["view"] != ORDINARY_VIEW]
    summary = {"exact vs quadrature": {"phi_rad": max(v["exact"]["phi_rad"] for v in views),
                                       "phi_in_conditioning": max(v["exact"]["phi_in_conditioning"] for v in views),
                                       "f_rel": max(v["exact"]["f_rel"] for v in views),
                                       "ms_per_mray": statistics.median(v["exact"]["ms_per_mray"] for v in views)}}
    for i, samples in enumerate(TABLE_SAMPLES):
        summary[f"table {samples}"] = _worst([dict(v["tables"][i], view=v["view"]) for v in views])
    for i, tol in enumerate(NAIVE_TOLERANCES):
        summary[f"naive RK4 tol {tol:g}"] = _worst([dict(v["naive"][i], view=v["view"]) for v in views])
    peers = {}
    if renderer is not None:
        for i, precision in enumerate(("float32", "double")):
            summary[f"GLSL {precision}"] = _worst([dict(v["gl"][i], view=v["view"]) for v in views])
        for i, s in enumerate(SUPERSAMPLES):
            summary[f"supersample {s}x{s}"] = _worst([dict(v["supersampling"][i], view=v["view"])
                                                     for v in views if "supersampling" in v])
        peers = peer_summary(views, hard)
    out = {"window": f"{WINDOW[0]}x{WINDOW[1]}", "grid": f"{GRID[0]}x{GRID[1]}", "hardest": HARDEST,
           "views": views, "summary": summary, "peers": peers}
    if peers:
        out["relviz_place"] = relviz_place(views, hard)
    return out


def chosen_precision(renderer, view: View) -> str:
    """Which of the GL rows the renderer draws the view in (relviz.render.precision's choice): the
    precision whose directions its own pass reproduces bit for bit."""
    drawn = renderer.sky_directions(view)
    return "double" if np.array_equal(drawn, renderer.sky_directions(view, True)) else "float32"


RELVIZ_AS_DRAWN = "relviz GLSL (as drawn)"


def _gl_methods(views: list[dict]) -> dict:
    """Per GL method, its (view, row) pairs: relviz's float32 and double, relviz as it draws each view
    (the precision it chooses), each peer."""
    methods = {f"relviz GLSL {precision}": [(v, v["gl"][i]) for v in views]
               for i, precision in enumerate(("float32", "double"))}
    methods[RELVIZ_AS_DRAWN] = [(v, dict(v["gl"][v["gl_chosen"] == "double"], chosen=v["gl_chosen"])) for v in views]
    for i, peer in enumerate(PEERS):
        methods[f"{peer.name} {peer.setting}"] = [(v, v["peers"][i]) for v in views]
    return methods


def peer_summary(views: list[dict], hard: list[dict]) -> dict:
    """Per GL method (relviz's float32, double and as drawn, each peer): its row on the ordinary view,
    its worst over the hard views it can draw (worst_view: where its position error is largest), and
    the views it cannot draw, with why."""
    out = {}
    hard_names = {v["view"] for v in hard}
    for method, pairs in _gl_methods(views).items():
        strip = ("peer", "setting", "precision", "chosen")
        ordinary = next((row for v, row in pairs if v["view"] == ORDINARY_VIEW), None)
        drawn = [dict({k: x for k, x in row.items() if k not in strip}, view=v["view"])
                 for v, row in pairs if v["view"] in hard_names and "cannot" not in row]
        entry = {"ordinary": {k: x for k, x in ordinary.items() if k not in strip} if ordinary else None,
                 "hard": _worst(drawn) if drawn else None, "hard_views_drawn": len(drawn),
                 "cannot": [f"{v['view']}: {row['cannot']}" for v, row in pairs if "cannot" in row]}
        if drawn:
            entry["hard"]["worst_view"] = max(drawn, key=lambda row: row["position_px"])["view"]
        out[method] = entry
    return out


def relviz_place(views: list[dict], hard: list[dict]) -> dict:
    """relviz (as drawn) among the peers, as ratios measured in the run, peer ÷ relviz, on the ordinary
    view and over the hard views the peer can draw: the frame time's ratio (median over the views), the
    position error's ratio per view (its median, and on how many views relviz's error is the
    smaller; views where either has no pixel from a sky in common with the reference are left out),
    and both's wrong-origin pixels summed."""
    methods = _gl_methods(views)
    ours = {v["view"]: row for v, row in methods[RELVIZ_AS_DRAWN]}
    hard_names = {v["view"] for v in hard}
    out = {}
    for method, pairs in methods.items():
        if method.startswith("relviz"):
            continue
        row = {}
        for part, keep in (("ordinary", lambda name: name == ORDINARY_VIEW), ("hard", hard_names.__contains__)):
            both = [(theirs, ours[v["view"]]) for v, theirs in pairs if keep(v["view"]) and "cannot" not in theirs]
            if not both:
                continue
            placed = [(t["position_px"], o["position_px"]) for t, o in both
                      if t.get("sky_pixels", 1) and o.get("sky_pixels", 1)]
            ratios = [t / max(o, 1e-12) for t, o in placed]
            row[part] = {"views": len(both), "ms_ratio": statistics.median(t["ms"] / o["ms"] for t, o in both),
                         "position_ratio_median": statistics.median(ratios) if ratios else None,
                         "relviz_smaller_error": sum(o < t for t, o in placed), "views_compared": len(placed),
                         "origin_differs": [sum(t["origin_differs"] for t, _ in both),
                                            sum(o["origin_differs"] for _, o in both)]}
        out[method] = row
    return out


def format_hard_views(result: dict) -> str:
    """The summary table (each method's cost and its worst errors over the views), the views' own
    hardness, and the peers' table (format_peers)."""
    sample = result["views"][0]["rays"] if result["views"] else 0
    lines = [f"hard views ({len(result['views'])}, in the {result['window']} window; worst over the views). "
             f"Reference: the exact evaluation of every pixel centre. GL rows: every pixel "
             f"({result['views'][0]['pixels'] if result['views'] else 0} per view); tables, naive RK4: a sample of "
             f"≈{sample} pixel centres per view (the {result['hardest']} nearest an edge, the {result['hardest']} "
             f"of the highest image order, a {result['grid']} grid); the exact φ∞ against "
             f"{QUADRATURE_DIGITS}-digit quadrature on every sky ray of that sample (first row)",
             f"  {'method':<24} {'cost':>32} {'φ∞ rad':>9} {'pos px':>9} {'1+z rel':>9} {'f rel':>9} "
             f"{'f·|sin φ∞|':>10} {'origin≠':>7}"]

    def cell(row, key, width=9):
        return f"{row[key]:>{width}.2g}" if key in row else f"{'—':>{width}}"

    for method, row in result["summary"].items():
        cost = (f"{row['ms']:.0f} ms/frame" if "ms" in row and "ms_per_mray" not in row else
                f"{row['ms_per_mray']:.3g} ms/Mray")
        if "build_ms" in row:
            cost += f", build {row['build_ms']:.1f} ms"
        extra = f"  image rms {row['image_rms']:.2g}" if "image_rms" in row else ""
        origins = f"{row['origin_differs']:>7d}" if "origin_differs" in row else f"{'—':>7}"  # a count, whole
        lines.append(f"  {method:<24} {cost:>32} {cell(row, 'phi_rad')} {cell(row, 'position_px')} "
                     f"{cell(row, 'one_plus_z_rel')} {cell(row, 'f_rel')} {cell(row, 'f_ring_coefficient', 10)} "
                     f"{origins}{extra}")
    lines.append("  the views: nearest sky ray to an edge (rad, in P), highest image order seen, the exact path's "
                 "φ∞ against quadrature on every sampled sky ray (rad; × what the rounding of r and ψ moves φ∞ by)")
    for v in result["views"]:
        lines.append(f"    {v['view']:<62} edge {v['nearest_sky_edge_rad']:8.2g}  order {v['max_order']:2d}  "
                     f"quadrature {v['exact']['phi_rad']:.1g} rad ({v['exact']['phi_in_conditioning']:.2g} × the "
                     f"inputs' rounding) on {v['exact']['rays']}")
    if result.get("peers"):
        lines.append(format_peers(result))
    return "\n".join(lines)


def _peer_cell(row: dict) -> str:
    if "cannot" in row:
        return "cannot: " + row["cannot"].split(":")[0]  # the reason's short form
    position = f"{row['position_px']:.2g} px" if row.get("sky_pixels", 1) else "no sky px"
    return f"{position} / {row['origin_differs']}"


def _ratio(value) -> str:
    return "—" if value is None else f"{value:.3g}"


def format_peers(result: dict) -> str:
    """The peers' table: every GL method on the ordinary view and its worst over the hard views it can
    draw (frame time, position px, wrong-origin pixels, 1 + z), per view, and relviz's place as ratios."""
    peers = result["peers"]
    lines = [f"peers beside relviz: every pixel of the {result['window']} window, the same GL, the same exact "
             f"reference; ms: median of {TIMING_REPEATS} passes with read-back; hard: worst over the hard views the "
             "method can draw (ms: their median)",
             f"  {'method':<44} {'ordinary: ms':>12} {'pos px':>8} {'origin≠':>7} {'1+z rel':>8} | "
             f"{'hard: views':>11} {'ms':>6} {'pos px':>8} {'origin≠':>7} {'1+z rel':>8}  cannot draw"]

    def part(row, width):
        if not row:
            return " " * width
        z = f"{row['one_plus_z_rel']:>8.1g}" if "one_plus_z_rel" in row else f"{'—':>8}"
        return f"{row['ms']:>{width - 26}.0f} {row['position_px']:>8.2g} {row['origin_differs']:>7d} {z}"

    for method, entry in peers.items():
        count = len(entry["cannot"])
        cannot = f"{count} view{'s' * (count > 1)}" if count else "—"
        lines.append(f"  {method:<44} {part(entry['ordinary'], 39)} | {entry['hard_views_drawn']:>11d} "
                     f"{part(entry['hard'], 32)}  {cannot}")
    reasons = sorted({why.split(": ", 1)[1] for entry in peers.values() for why in entry["cannot"]})
    for why in reasons:
        lines.append(f"    cannot draw: {why}")
    lines.append("  per view (position px / wrong-origin pixels):")
    methods = list(_gl_methods(result["views"]))
    short = {m: m.replace("per-pixel integrator (oseiskar)", "integrator").replace(
        "deflection texture (Bruneton)", "texture").replace("relviz GLSL ", "relviz ") for m in methods}
    lines.append(f"    {'view':<40} " + " ".join(f"{short[m][:26]:>26}" for m in methods))
    for v in result["views"]:
        cells = [_peer_cell(pairs[0][1]) for pairs in _gl_methods([v]).values()]
        lines.append(f"    {v['view'][:40]:<40} " + " ".join(f"{c[:26]:>26}" for c in cells))
    place = result.get("relviz_place", {})
    if place:
        lines.append("  relviz's place (as drawn), ratios in this run, peer ÷ relviz (medians over the views; "
                     "origin≠: peer's, relviz's):")
        for method, row in place.items():
            text = "; ".join(f"{part} ({p['views']} view{'s' * (p['views'] > 1)}): time {p['ms_ratio']:.2f}×, "
                             f"position error {_ratio(p['position_ratio_median'])}× (relviz's smaller on "
                             f"{p['relviz_smaller_error']} of {p['views_compared']}), "
                             f"origin≠ {p['origin_differs'][0]} vs {p['origin_differs'][1]}"
                             for part, p in row.items())
            lines.append(f"    {method}: {text}")
    return "\n".join(lines)


def plot_hard_views(result: dict, path) -> None:
    """docs/images/bench_hard_views.png: position error (px) against cost (ms per 10⁶ rays), one series
    per method family: the CPU methods' worst over the views; the GL methods (relviz's shader, the
    peers) on every pixel, filled: the median over the hard views each can draw, with a bar up to
    their worst; hollow: the ordinary view."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    families = {"table": [], "naive RK4": []}  # the exact row has no position: its line below
    for method, row in result["summary"].items():
        family = next((f for f in families if method.startswith(f)), None)
        if family is not None and "position_px" in row:
            families[family].append((row["ms_per_mray"], max(row["position_px"], 1e-9), method))
    gl = {"relviz GLSL": [], "per-pixel integrator (oseiskar)": [], "deflection texture (Bruneton)": []}
    for method, entry in result.get("peers", {}).items():
        family = next(f for f in gl if method.startswith(f))
        gl[family].append((method, entry))
    exact = result["summary"]["exact vs quadrature"]
    figure, axes = plt.subplots(figsize=(8, 5.2), dpi=110)
    colours = iter(plt.rcParams["axes.prop_cycle"].by_key()["color"])
    for family, points in families.items():
        colour = next(colours)
        if points:
            x, y, labels = zip(*points)
            axes.plot(x, y, "o-", color=colour, label=f"{family} (numpy, sampled rays)")
            for xi, yi, label in points:
                axes.annotate(label.replace(family, "").strip() or label, (xi, yi), fontsize=7,
                              xytext=(3, 3), textcoords="offset points")
    per_view = _gl_methods(result["views"]) if result.get("peers") else {}
    hard = {v["view"] for v in result["views"] if v["view"] != ORDINARY_VIEW}
    for family, methods in gl.items():
        colour = next(colours)
        methods = [(method, entry) for method, entry in methods if not method.endswith("(as drawn)")]
        medians = []
        for method, entry in methods:
            if entry.get("hard"):
                errors = [row["position_px"] for v, row in per_view[method]
                          if v["view"] in hard and "cannot" not in row and row.get("sky_pixels", 1)]
                medians.append((entry["hard"]["ms_per_mray"], max(statistics.median(errors), 1e-9),
                                max(entry["hard"]["position_px"], 1e-9), method.replace(family, "").strip()))
        if medians:
            x, y, worst, labels = zip(*medians)
            axes.errorbar(x, y, yerr=[[0] * len(y), [w - m for w, m in zip(worst, y)]], fmt="s-", color=colour,
                          capsize=3, lw=1, label=f"{family} (GL, every pixel)")
            for xi, yi, label in zip(x, y, labels):
                axes.annotate(label, (xi, yi), fontsize=7, xytext=(4, 3), textcoords="offset points", color=colour)
        ordinary = [(entry["ordinary"]["ms_per_mray"], max(entry["ordinary"]["position_px"], 1e-9))
                    for _, entry in methods if entry.get("ordinary") and "ms_per_mray" in entry["ordinary"]]
        if ordinary:
            axes.plot(*zip(*ordinary), "s:", color=colour, mfc="none")
    axes.axvline(exact["ms_per_mray"], color="grey", ls="--", lw=0.8)
    axes.text(exact["ms_per_mray"], 0.03, " exact (the reference)", fontsize=7, rotation=90,
              transform=axes.get_xaxis_transform())
    axes.axhline(0.05, color="grey", ls=":", lw=0.8)
    axes.text(0.01, 0.05, "0.05 px", fontsize=7, transform=axes.get_yaxis_transform(), va="bottom")
    axes.set_xscale("log")
    axes.set_yscale("log")
    axes.set_xlabel(f"cost (ms per 10⁶ rays; GL: the {result['window']} pass with read-back, this machine's GL)")
    axes.set_ylabel(f"sky position error (px at {result['window']})")
    axes.set_title("relviz bench: error against cost. GL: filled, the median over the hard views a method can "
                   "draw,\nits bar up to the worst of them; hollow, the ordinary view", fontsize=9)
    axes.legend(fontsize=7, loc="upper right")
    axes.grid(True, which="both", lw=0.3)
    figure.tight_layout()
    figure.savefig(path)
    plt.close(figure)


def hard_views_main(argv=None) -> int:
    """``python -m relviz.bench [--json FILE] [--plot PNG]``: the hard views alone (see hard_view_benchmark).
    The outputs are checked before the run (minutes) and written atomically (relviz.outputs); a
    failure is one line."""
    import argparse
    import json
    import sys
    from pathlib import Path

    from relviz.outputs import PNG, atomic_file, check_output
    from relviz.render.gl import Renderer

    parser = argparse.ArgumentParser(prog="python -m relviz.bench", description="the hard views of relviz bench, alone")
    parser.add_argument("--json", help="write the result here (.json)")
    parser.add_argument("--plot", help="draw the error-against-cost plot (PNG) here")
    parser.add_argument("--from-json", help="no run: print and plot the result an earlier --json wrote")
    args = parser.parse_args(argv)
    try:
        json_path = check_output(args.json, (".json",), "json") if args.json is not None else None
        plot_path = check_output(args.plot, PNG, "plot") if args.plot is not None else None
    except ValueError as error:
        print(f"{parser.prog}: error: {error}", file=sys.stderr)
        return 2
    if args.from_json is not None:
        try:
            result = json.loads(Path(args.from_json).read_text(encoding="utf-8"))
        except (OSError, ValueError) as error:
            print(f"{parser.prog}: error: from-json: {error}", file=sys.stderr)
            return 2
    else:
        with Renderer(*WINDOW) as renderer:
            result = hard_view_benchmark(renderer)
    print(format_hard_views(result))
    try:
        if json_path is not None:
            with atomic_file(json_path) as temporary:
                temporary.write_text(json.dumps(result, indent=2), encoding="utf-8")
        if plot_path is not None:
            with atomic_file(plot_path) as temporary:
                plot_hard_views(result, temporary)
    except OSError as error:
        print(f"{parser.prog}: error: {error}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    raise SystemExit(hard_views_main())
