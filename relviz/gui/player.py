"""Time in the window: the proper-time range the slider offers, and a player that moves the scene.

The player runs on the wall clock, so a motion takes the same time however fast frames are drawn;
``advance(seconds)`` is the same step without the clock (tests call it).
"""

from __future__ import annotations

import functools
import time
from collections.abc import Callable

from PySide6.QtCore import QObject, QTimer, Signal

from relviz.gui.model import SceneModel
from relviz.teaching.lessons import Animation
from relviz.physics.orbits import proper_time_span
from relviz.scene import Scene, SceneError

TICK_MS = 15
SECONDS_PER_SPAN = 30.0  # at speed 1×, playing the whole τ range takes this long


def tau_span(scene: Scene) -> tuple[float, float] | None:
    """The τ range of the time slider (orbits.proper_time_span), or None where τ changes nothing
    (static or uniform motion)."""
    trajectory = scene.trajectory()
    return None if trajectory is None else _span_of(trajectory)


_span_of = functools.lru_cache(maxsize=16)(proper_time_span)


class Player(QObject):
    """Plays one thing at a time: observer.tau advancing at a rate, or a lesson step's animation."""

    playing_changed = Signal(bool)

    def __init__(self, model: SceneModel, parent: QObject | None = None):
        super().__init__(parent)
        self.model = model
        self._timer = QTimer(self)
        self._timer.setInterval(TICK_MS)  # not interval=: see MainWindow._message_timer
        self._timer.timeout.connect(self._tick)
        self._step: Callable[[float], bool] | None = None
        self._last = 0.0

    @property
    def playing(self) -> bool:
        return self._step is not None

    def play_tau(self, rate: float) -> None:
        """Advance observer.tau by ``rate`` per second to the end of the slider's range (from its
        start if already there)."""
        span = tau_span(self.model.scene)
        if span is None:
            return
        low, high = span
        if rate >= 0 and self.model.scene.observer.tau >= high:
            self._set_or_stop({"observer.tau": low})
        elif rate < 0 and self.model.scene.observer.tau <= low:
            self._set_or_stop({"observer.tau": high})

        def step(seconds: float) -> bool:
            tau = min(max(self.model.scene.observer.tau + rate * seconds, low), high)
            return self._set_or_stop({"observer.tau": tau}) and low < tau < high

        self._start(step)

    def play_animation(self, animation: Animation) -> None:
        """Play an animation from its start: its key moves linearly over its seconds."""
        elapsed = 0.0
        self._set_or_stop({animation.key: animation.value_at(0.0)})

        def step(seconds: float) -> bool:
            nonlocal elapsed
            elapsed += seconds
            return self._set_or_stop({animation.key: animation.value_at(elapsed)}) \
                and elapsed < animation.seconds

        self._start(step)

    def pause(self) -> None:
        if self._step is not None:
            self._step = None
            self._timer.stop()
            self.playing_changed.emit(False)

    def advance(self, seconds: float) -> None:
        """Move what is playing forward by ``seconds``; stop at its end."""
        if self._step is not None and not self._step(seconds):
            self.pause()

    def _start(self, step: Callable[[float], bool]) -> None:
        was_playing = self.playing
        self._step = step
        self._last = time.perf_counter()
        self._timer.start()
        if not was_playing:
            self.playing_changed.emit(True)

    def _tick(self) -> None:
        now = time.perf_counter()
        seconds, self._last = now - self._last, now
        self.advance(seconds)

    def _set_or_stop(self, changes) -> bool:
        try:
            self.model.update(changes)
        except SceneError:
            return False  # announced by the model; the player stops
        return True

