"""The lesson editor (View ▸ Write a lesson): a panel that shows and edits the lesson being written
(relviz.teaching.authoring.LessonEditor) and holds no lesson of its own.

"Add this view as a step" (Ctrl+Shift+A) records the window's scene and its labels as the next step;
choosing a step shows its scene in the view. The step's words, its questions (a choice or a number)
and find-it tasks (the target clicked on the view: a star's image, a ring or an edge, judged as a
shipped lesson's tasks are), its animation of the proper time, the order of the steps; undo and redo
(Ctrl+Z, Ctrl+Shift+Z); save to a file, or a copy in the user's lesson folder (listed in the lesson
chooser under "My lessons").

Numbers are offered as placeholders, never typed: "Insert a number" lists every placeholder the
chosen step's scene defines with its value now ({ring} 23.7°), "An image's angle: click it" puts the
placeholder of the star image clicked on the view ({image.Sirius.1}) at the text's cursor, and a
number question's answer may be one of them. "Check" shows ``relviz lessons check``'s report of the
lesson as it would be saved (relviz.teaching.authoring.check_draft), as does every save."""

from __future__ import annotations

from pathlib import Path

import numpy as np
from PySide6.QtCore import QStandardPaths, Qt
from PySide6.QtGui import QAction, QKeySequence
from PySide6.QtWidgets import (
    QComboBox,
    QDialog,
    QDialogButtonBox,
    QDoubleSpinBox,
    QFileDialog,
    QFormLayout,
    QGridLayout,
    QHBoxLayout,
    QLabel,
    QLineEdit,
    QListWidget,
    QMenu,
    QPlainTextEdit,
    QPushButton,
    QSpinBox,
    QVBoxLayout,
    QWidget,
)

from relviz.gui.controls import typed_number
from relviz.render.stars import star_sprites
from relviz.resources import resource_dir
from relviz.scene import Scene
from relviz.sky.catalog import load_star_catalogue
from relviz.sky.labels import view_labels
from relviz.sky.named import sky_objects
from relviz.teaching.authoring import (
    Draft,
    LessonEditor,
    check_draft,
    file_name,
    my_lessons,
    my_lessons_folder,
    placeholder_offers,
)
from relviz.teaching.lessons import Lesson, LessonError
from relviz.teaching.placeholders import PlaceholderError, resolve
from relviz.teaching.questions import DEFAULT_TOLERANCE_PX, QuestionError, Task
from relviz.view import View

ADD_STEP_KEY = "Ctrl+Shift+A"
PICK_RADIUS_PX = DEFAULT_TOLERANCE_PX  # a click this near a star's image picks it
RING_ORDERS = (1, 2)  # the rings a click may pick: the Einstein ring, then the ring of the point behind you


def user_lessons_folder() -> Path:
    """The user's lesson folder: ``lessons`` in Qt's application data folder (~/.local/share/relviz/lessons
    on Linux, or under $XDG_DATA_HOME)."""
    return my_lessons_folder(QStandardPaths.writableLocation(QStandardPaths.StandardLocation.AppDataLocation))


def user_lessons() -> list[Path]:
    """The lesson files the user saved there ("My lessons" in the chooser)."""
    return my_lessons(user_lessons_folder())


def star_name(hip: int) -> str:
    """A star's name where the sky names it ("Sirius"), else "HIP 32349"."""
    return next((o.name for o in sky_objects().values() if o.hip == hip), f"HIP {hip}")


def pick_target(view: View, x: float, y: float, width: int, height: int) -> dict | None:
    """What a find-it task asks for at the click (x, y) of a width × height view, as the task's
    ``find``, ``star``, ``order`` and ``between``: the star image drawn nearest the click (within
    PICK_RADIUS_PX), else a ring φ∞ = kπ, else an edge between two origins of the rays; None where
    there is nothing to find. Each is accepted only if a task of it judges this click found."""
    candidates = []
    sprites = star_sprites(view, width, height)
    if len(sprites):
        distance = np.hypot(sprites.position[:, 0] - x, sprites.position[:, 1] - y)
        nearest = int(np.argmin(distance))
        if distance[nearest] <= PICK_RADIUS_PX:
            hip = load_star_catalogue().brighter_than(float(view.scene.sky.star_magnitude_limit)).hip
            candidates.append({"find": "image", "star": int(hip[sprites.star[nearest]]),
                               "order": int(sprites.order[nearest])})
    candidates += [{"find": "ring", "order": k} for k in RING_ORDERS] + [{"find": "edge"}]
    for target in candidates:
        task = Task(prompt="", hint="", explain="", **target)
        if task.judge(view, x, y, width, height).right:
            return target
    return None


def placeholder_for(target: dict) -> str:
    """The placeholder of a picked star image's angle from the view's centre (``{image.Sirius.1}``)."""
    return f"{{image.{star_name(target['star'])}.{target['order']}}}"


class AskDialog(QDialog):
    """A question's or a task's table, filled in; ``add`` takes it (or raises the QuestionError
    shown under the fields, the dialog staying open)."""

    def __init__(self, title: str, add, parent=None):
        super().__init__(parent)
        self.setWindowTitle(title)
        self.add = add
        self.form = QFormLayout(self)
        self.error = QLabel()
        self.error.setObjectName("statusError")
        self.error.setWordWrap(True)

    def finish_form(self) -> None:
        buttons = QDialogButtonBox(QDialogButtonBox.StandardButton.Ok | QDialogButtonBox.StandardButton.Cancel)
        buttons.accepted.connect(self.accept)
        buttons.rejected.connect(self.reject)
        self.form.addRow(self.error)
        self.form.addRow(buttons)

    def field(self, label: str, widget=None, text: str = ""):
        widget = widget if widget is not None else QLineEdit(text)
        self.form.addRow(label, widget)
        return widget

    def table(self) -> dict:
        raise NotImplementedError

    def accept(self) -> None:
        try:
            self.add(self.table())
        except QuestionError as error:
            self.error.setText(str(error))
            return
        super().accept()


def answer_value(text: str) -> float | str:
    """A number field's text as a number (in the window's decimal sign, or a point), or as it is (a
    placeholder such as {ring})."""
    try:
        return float(typed_number(text.strip()))
    except ValueError:
        return text.strip()


class NumberQuestionDialog(AskDialog):
    """A numeric question: prompt, answer (a number or a placeholder such as {ring}), tolerance, unit,
    explanation."""

    def __init__(self, add, parent=None, offers: list[tuple[str, str]] = ()):
        super().__init__(self.tr("Add a number question"), add, parent)
        self.prompt = self.field(self.tr("Question"))
        self.answer = self.field(self.tr("Answer (a number or a placeholder)"))
        self.offers = QComboBox()  # the step's placeholders: the answer follows the scene
        self.offers.setAccessibleName(self.tr("A number of the scene as the answer"))
        self.offers.addItem(self.tr("— or a number of the scene —"), "")
        for name, value in offers:
            self.offers.addItem(f"{name}  {value}", name)
        self.offers.activated.connect(self._offer_chosen)
        self.field(self.tr("Answer from the scene"), self.offers)
        self.tolerance = self.field(self.tr("Tolerance"))
        self.unit = self.field(self.tr("Unit"))
        self.explain = self.field(self.tr("Explanation"))
        self.finish_form()

    def _offer_chosen(self, index: int) -> None:
        name = self.offers.itemData(index)
        if name:
            self.answer.setText(name)
            if not self.unit.text().strip() and self.offers.itemText(index).endswith("°"):
                self.unit.setText("°")

    def table(self) -> dict:
        table = {"prompt": self.prompt.text(), "answer": answer_value(self.answer.text()),
                 "tolerance": answer_value(self.tolerance.text()), "explain": self.explain.text()}
        return table | ({"unit": self.unit.text().strip()} if self.unit.text().strip() else {})


class ChoiceQuestionDialog(AskDialog):
    """A multiple-choice question: prompt, the choices and their explanations one a line, the right one."""

    def __init__(self, add, parent=None):
        super().__init__(self.tr("Add a choice question"), add, parent)
        self.prompt = self.field(self.tr("Question"))
        self.choices = self.field(self.tr("Choices, one a line"), QPlainTextEdit())
        self.right = self.field(self.tr("The right choice (counted from 1)"), QSpinBox())
        self.right.setRange(1, 9)
        self.explain = self.field(self.tr("Why each is right or wrong, one a line"), QPlainTextEdit())
        self.finish_form()

    def table(self) -> dict:
        def lines(edit: QPlainTextEdit) -> list[str]:
            return [line for line in edit.toPlainText().splitlines() if line.strip()]

        return {"prompt": self.prompt.text(), "choices": lines(self.choices), "answer": self.right.value(),
                "explain": lines(self.explain)}


class TaskDialog(AskDialog):
    """A find-it task of a picked target: its prompt, hint and explanation (proposed), the tolerance."""

    def __init__(self, target: dict, add, parent=None):
        super().__init__(self.tr("Add a find-it task"), add, parent)
        self.target = target
        self.prompt = self.field(self.tr("Task"), text=self.proposed_prompt())
        self.hint = self.field(self.tr("Hint (after a wrong click)"))
        self.explain = self.field(self.tr("Explanation (once found)"))
        self.tolerance = self.field(self.tr("Tolerance (pixels)"), QSpinBox())
        self.tolerance.setRange(2, 200)
        self.tolerance.setValue(round(DEFAULT_TOLERANCE_PX))
        self.finish_form()

    def proposed_prompt(self) -> str:
        target = self.target
        if target["find"] == "image":
            return self.tr("Click on image {number} of {star}.").format(number=target["order"] + 1,
                                                                          star=star_name(target["star"]))
        if target["find"] == "ring":
            return self.tr("Click on the Einstein ring.") if target["order"] == 1 else \
                self.tr("Click on the ring of the point behind you.")
        return self.tr("Click on the edge of the silhouette.")

    def table(self) -> dict:
        table = {"prompt": self.prompt.text(), **self.target, "hint": self.hint.text(),
                 "explain": self.explain.text()}
        return table | ({"tolerance": float(self.tolerance.value())}
                        if self.tolerance.value() != DEFAULT_TOLERANCE_PX else {})


class EditorPanel(QWidget):
    """Shows the lesson being written and turns each control into one edit of it."""

    def __init__(self, window, parent=None):
        super().__init__(parent)
        self.window_ = window
        self.editor = LessonEditor()
        self.editor.listeners.append(lambda _draft: self.refresh())
        self.path: Path | None = None  # where the lesson was last saved
        self.picking: str | None = None  # "task" or "placeholder": the next click on the view picks
        self._refreshing = False
        self.dialog: AskDialog | None = None

        self.title = QLineEdit()
        self.summary = QLineEdit()
        self.title.textEdited.connect(lambda text: self.editor.set_lesson(title=text))
        self.summary.textEdited.connect(lambda text: self.editor.set_lesson(summary=text))
        lesson_form = QFormLayout()
        lesson_form.addRow(self.tr("Lesson title"), self.title)
        lesson_form.addRow(self.tr("Summary"), self.summary)

        self.steps = QListWidget()
        self.steps.setAccessibleName(self.tr("Steps of the lesson being written"))
        self.steps.currentRowChanged.connect(self._chose_step)
        self.add_action = QAction(self.tr("Add this view as a step"), self)
        self.add_action.setShortcut(QKeySequence(ADD_STEP_KEY))
        self.add_action.triggered.connect(self.add_view)
        self.undo_action = QAction(self.tr("Undo"), self)
        self.undo_action.setShortcut(QKeySequence("Ctrl+Z"))
        self.undo_action.triggered.connect(self.editor.undo)
        self.redo_action = QAction(self.tr("Redo"), self)
        self.redo_action.setShortcut(QKeySequence("Ctrl+Shift+Z"))
        self.redo_action.triggered.connect(self.editor.redo)
        for action in (self.undo_action, self.redo_action):
            action.setShortcutContext(Qt.ShortcutContext.WidgetWithChildrenShortcut)
            self.addAction(action)
        self.add_button = self._button(self.tr("Add this view as a step") + f"  ({ADD_STEP_KEY})", self.add_view)
        self.add_button.setObjectName("primary")
        self.adapt_button = self._button(self.tr("Start from the lesson shown"), self.adapt_shown)
        self.adapt_button.setToolTip(self.tr("Its steps, words, questions and tasks, to adapt: saved as a new file"))
        self.update_button = self._button(self.tr("Take this view"), self.take_view)
        self.update_button.setToolTip(self.tr("The chosen step shows the view as it is now"))
        self.up_button = self._button("▲", lambda: self._move(-1))
        self.up_button.setAccessibleName(self.tr("Move the step up"))
        self.down_button = self._button("▼", lambda: self._move(1))
        self.down_button.setAccessibleName(self.tr("Move the step down"))
        self.duplicate_button = self._button(self.tr("Duplicate"), lambda: self._select(
            self.editor.duplicate_step(self.current)))
        self.delete_button = self._button(self.tr("Delete"), lambda: self.editor.delete_step(self.current))
        self.undo_button = self._button("↶  " + self.tr("Undo"), self.editor.undo)
        self.redo_button = self._button("↷  " + self.tr("Redo"), self.editor.redo)
        step_tools = QGridLayout()
        for place, button in enumerate((self.update_button, self.up_button, self.down_button, self.duplicate_button,
                                        self.delete_button)):
            step_tools.addWidget(button, place // 3, place % 3)

        self.step_title = QLineEdit()
        self.caption = QLineEdit()
        self.text = QPlainTextEdit()
        self.text.setAccessibleName(self.tr("Narration"))
        self.teacher = QPlainTextEdit()
        self.teacher.setAccessibleName(self.tr("Teacher note"))
        self.teacher.setMaximumHeight(80)
        self.step_title.textEdited.connect(lambda text: self._words(title=text))
        self.caption.textEdited.connect(lambda text: self._words(caption=text))
        self.text.textChanged.connect(lambda: self._words(text=self.text.toPlainText()))
        self.teacher.textChanged.connect(lambda: self._words(teacher=self.teacher.toPlainText()))
        self.last_text_field: QLineEdit | QPlainTextEdit = self.text
        for field in (self.step_title, self.caption, self.text, self.teacher):
            field.installEventFilter(self)
        self.numbers_menu = QMenu(self)
        self.numbers_menu.aboutToShow.connect(self._offer_numbers)
        self.numbers_button = QPushButton(self.tr("Insert a number"))
        self.numbers_button.setToolTip(self.tr("A placeholder at the cursor: the number this step's scene gives, "
                                               "never stale"))
        self.numbers_button.setMenu(self.numbers_menu)
        self.angle_button = self._button(self.tr("Image angle: click it"), lambda: self.pick("placeholder"))
        self.angle_button.setToolTip(self.tr("Click a star's image on the view: the placeholder of its angle "
                                             "from the centre goes to the cursor"))
        step_form = QFormLayout()
        step_form.addRow(self.tr("Step title"), self.step_title)
        step_form.addRow(self.tr("Caption"), self.caption)
        step_form.addRow(self.tr("Narration"), self.text)
        step_form.addRow(self.tr("Teacher note"), self.teacher)
        numbers = QGridLayout()  # two columns at most: the panel stays narrow beside the view
        numbers.addWidget(self.numbers_button, 0, 0)
        numbers.addWidget(self.angle_button, 0, 1)
        step_form.addRow(numbers)

        self.asked = QListWidget()
        self.asked.setAccessibleName(self.tr("Questions and find-it tasks of the step"))
        self.asked.setMaximumHeight(90)
        self.choice_button = self._button(self.tr("Choice question…"), self.ask_choice_question)
        self.number_button = self._button(self.tr("Number question…"), self.ask_number_question)
        self.task_button = self._button(self.tr("Find-it task: click it…"), lambda: self.pick("task"))
        self.task_button.setToolTip(self.tr("Then click on the view what the student is to find: a star's image, "
                                            "a ring or the silhouette's edge"))
        self.remove_asked_button = self._button(self.tr("Remove"), self.remove_asked)
        asking_tools = QGridLayout()
        asking_tools.addWidget(self.choice_button, 0, 0)
        asking_tools.addWidget(self.number_button, 0, 1)
        asking_tools.addWidget(self.task_button, 1, 0)
        asking_tools.addWidget(self.remove_asked_button, 1, 1)

        self.animate_to = QDoubleSpinBox()
        self.animate_to.setRange(-1e6, 1e6)
        self.animate_to.setDecimals(3)
        self.animate_to.setAccessibleName(self.tr("Proper time at the end of the animation"))
        self.animate_seconds = QDoubleSpinBox()
        self.animate_seconds.setRange(0.5, 600.0)
        self.animate_seconds.setValue(10.0)
        self.animate_seconds.setSuffix(" s")
        self.animate_seconds.setAccessibleName(self.tr("Length of the animation in seconds"))
        self.animate_button = self._button(self.tr("Animate"), self.animate)
        self.no_animation_button = self._button(self.tr("Still"), lambda: self.editor.clear_animation(self.current))
        animation = QGridLayout()
        animation.addWidget(QLabel(self.tr("τ from now to")), 0, 0)
        animation.addWidget(self.animate_to, 0, 1)
        animation.addWidget(self.animate_seconds, 0, 2)
        animation.addWidget(self.animate_button, 1, 1)
        animation.addWidget(self.no_animation_button, 1, 2)

        self.save_button = self._button(self.tr("Save…"), self.ask_save)
        self.copy_button = self._button(self.tr("Save a copy in my lessons"), self.save_copy)
        self.present_button = self._button(self.tr("Present it"), self.open_saved)
        self.present_button.setToolTip(self.tr("Open the saved lesson in the lesson panel, as a student sees it"))
        self.check_button = self._button(self.tr("Check"), self.check)
        self.check_button.setToolTip(self.tr("What relviz lessons check says of the lesson as it would be saved"))
        self.report = QPlainTextEdit()
        self.report.setReadOnly(True)
        self.report.setAccessibleName(self.tr("The check's report"))
        self.report.setMaximumHeight(110)
        self.report.hide()
        self.status = QLabel()
        self.status.setObjectName("editorStatus")
        self.status.setWordWrap(True)
        self.status.setTextFormat(Qt.TextFormat.PlainText)
        history = QHBoxLayout()
        history.addWidget(self.undo_button)
        history.addWidget(self.redo_button)
        files = QGridLayout()
        for index, button in enumerate((self.check_button, self.save_button, self.copy_button, self.present_button)):
            files.addWidget(button, index // 2, index % 2)

        layout = QVBoxLayout(self)
        layout.addLayout(lesson_form)
        layout.addWidget(self.adapt_button)
        layout.addWidget(self.add_button)
        self.steps.setMaximumHeight(130)  # scrolls beyond 6 steps: the words below keep their room
        layout.addWidget(self.steps)
        layout.addLayout(step_tools)
        layout.addLayout(step_form, stretch=2)
        layout.addWidget(QLabel(self.tr("Questions and find-it tasks")))
        layout.addWidget(self.asked)
        layout.addLayout(asking_tools)
        layout.addLayout(animation)
        layout.addLayout(history)
        layout.addLayout(files)
        layout.addWidget(self.status)
        layout.addWidget(self.report)
        self.refresh()

    def _button(self, text: str, slot) -> QPushButton:
        button = QPushButton(text)
        button.clicked.connect(lambda _checked=False: slot())
        return button

    def eventFilter(self, watched, event) -> bool:
        if event.type() == event.Type.FocusIn:
            self.last_text_field = watched  # where a placeholder goes
        return super().eventFilter(watched, event)

    # -- showing the model ---------------------------------------------------------------------
    @property
    def current(self) -> int:
        return self.steps.currentRow()

    def refresh(self) -> None:
        """Show the draft: the lesson's words, the steps, the chosen step's words and what it asks."""
        draft = self.editor.draft
        self._refreshing = True
        try:
            for edit, text in ((self.title, draft.title), (self.summary, draft.summary)):
                if edit.text() != text:
                    edit.setText(text)
            row = self.steps.currentRow()
            self.steps.clear()
            for number, step in enumerate(draft.steps, start=1):
                self.steps.addItem(self.tr("{number}. {title}").format(number=number, title=step.title or "…"))
            self.steps.setCurrentRow(min(max(row, 0), len(draft.steps) - 1) if draft.steps else -1)
            self._show_step()
        finally:
            self._refreshing = False
        chosen = self.current >= 0
        for widget in (self.update_button, self.duplicate_button, self.delete_button, self.step_title, self.caption,
                       self.text, self.teacher, self.choice_button, self.number_button, self.task_button,
                       self.animate_button, self.no_animation_button, self.numbers_button, self.angle_button):
            widget.setEnabled(chosen)
        self.up_button.setEnabled(self.current > 0)
        self.down_button.setEnabled(chosen and self.current < len(draft.steps) - 1)
        self.remove_asked_button.setEnabled(chosen and self.asked.count() > 0)
        self.undo_button.setEnabled(self.editor.can_undo)
        self.redo_button.setEnabled(self.editor.can_redo)
        for button in (self.save_button, self.copy_button, self.check_button):
            button.setEnabled(bool(draft.steps))
        self.present_button.setEnabled(self.path is not None)

    def _show_step(self) -> None:
        step = self.editor.draft.steps[self.current] if self.current >= 0 else None
        for edit, text in ((self.step_title, step.title if step else ""), (self.caption, step.caption if step else "")):
            if edit.text() != text:
                edit.setText(text)
        for edit, text in ((self.text, step.text if step else ""), (self.teacher, step.teacher if step else "")):
            if edit.toPlainText() != text:
                edit.setPlainText(text)
        self.asked.clear()
        if step is not None:
            for question in step.questions:
                kind = self.tr("Number") if "choices" not in question else self.tr("Choice")
                self.asked.addItem(f"{kind}: {question['prompt']}")
            for task in step.tasks:
                self.asked.addItem(self.tr("Find it: {prompt}").format(prompt=task["prompt"]))
            if step.animation is not None:
                self.animate_to.setValue(step.animation["to"])
                self.animate_seconds.setValue(step.animation["seconds"])

    def _chose_step(self, row: int) -> None:
        """A step chosen in the list: its words below, its scene and labels in the view."""
        if self._refreshing:
            return
        self.refresh()
        if row >= 0:
            step = self.editor.draft.steps[row]
            self.window_.model.replace(step.scene)
            self.window_.viewport.set_labels(bool(step.labels), step.labels or None)

    def _select(self, row: int) -> None:
        self.steps.setCurrentRow(row)

    def say(self, text: str) -> None:
        self.status.setText(text)

    # -- edits ---------------------------------------------------------------------------------
    def view_labels_shown(self) -> tuple[str, ...]:
        """The names the view labels now (L, or a step's labels): what a recorded step labels."""
        viewport = self.window_.viewport
        if not viewport.labels_on:
            return ()
        if viewport.label_names is not None:
            return tuple(viewport.label_names)
        width, height = max(viewport.width(), 1), max(viewport.height(), 1)
        shown = view_labels(self.window_.model.view, width, height)
        return tuple(dict.fromkeys([label.name for label in shown.images] + [curve.name for curve in shown.curves]))

    def add_view(self) -> None:
        """The window's scene and labels as the next step, after the chosen one."""
        scene: Scene = self.window_.model.scene
        index = self.editor.add_step(scene, self.view_labels_shown(),
                                     after=self.current if self.current >= 0 else None)
        self._select(index)
        self.say(self.tr("Step {number} added: write its narration.").format(number=index + 1))

    def take_view(self) -> None:
        self.editor.set_scene(self.current, self.window_.model.scene, self.view_labels_shown())

    def _words(self, **words: str) -> None:
        if not self._refreshing and self.current >= 0:
            self.editor.set_words(self.current, **words)

    def _move(self, by: int) -> None:
        to = self.current + by
        self.editor.move_step(self.current, to)
        self._select(to)

    def ask_number_question(self) -> NumberQuestionDialog:
        return self._open_dialog(NumberQuestionDialog(lambda table: self.editor.add_question(self.current, table),
                                                      self, self.offers()))

    @property
    def language(self) -> str:
        """The language the lesson's numbers are shown in: the lesson panel's."""
        return getattr(self.window_.lesson_panel, "language", "en")

    def offers(self) -> list[tuple[str, str]]:
        """The chosen step's placeholders and their values now (relviz.teaching.authoring.placeholder_offers)."""
        if self.current < 0:
            return []
        step = self.editor.draft.steps[self.current]
        return placeholder_offers(step.scene, step.labels, self.language)

    def _offer_numbers(self) -> None:
        """The "Insert a number" menu: each placeholder of the step with its value; one chosen goes to
        the cursor of the text field last written in."""
        self.numbers_menu.clear()
        for name, value in self.offers():
            action = self.numbers_menu.addAction(f"{name}    {value}")
            action.setData(name)
            action.triggered.connect(lambda _checked=False, name=name: self.insert_placeholder(name))

    def ask_choice_question(self) -> ChoiceQuestionDialog:
        return self._open_dialog(ChoiceQuestionDialog(lambda table: self.editor.add_question(self.current, table),
                                                      self))

    def _open_dialog(self, dialog: AskDialog) -> AskDialog:
        self.dialog = dialog
        dialog.open()
        return dialog

    def remove_asked(self) -> None:
        row, step = self.asked.currentRow(), self.editor.draft.steps[self.current]
        row = row if row >= 0 else self.asked.count() - 1
        if row < len(step.questions):
            self.editor.remove_question(self.current, row)
        else:
            self.editor.remove_task(self.current, row - len(step.questions))

    def pick(self, purpose: str) -> None:
        """The next click on the view picks a target: a find-it task's ("task") or an image whose angle
        goes into the text ("placeholder")."""
        self.picking = purpose
        self.say(self.tr("Click on the view: a star's image, a ring or the silhouette's edge.") if purpose == "task"
                 else self.tr("Click on a star's image in the view: its angle from the centre goes into the text."))

    def picked(self, x: float, y: float, width: int, height: int) -> None:
        """A click on the view while picking: what is there becomes a task (in a dialog to word it) or
        a placeholder at the text's cursor."""
        purpose, self.picking = self.picking, None
        target = pick_target(self.window_.model.view, x, y, width, height)
        if target is None or (purpose == "placeholder" and target["find"] != "image"):
            self.say(self.tr("Nothing to find there: click closer to a star's image, a ring or an edge."))
            return
        if purpose == "placeholder":
            name = placeholder_for(target)
            try:
                shown = resolve(name, self.window_.model.scene, self.language)
            except PlaceholderError as error:  # a star the sky does not name: no placeholder for it
                self.say(str(error))
                return
            self.insert_placeholder(name)
            self.say(self.tr("{name} is {value} in this step's scene; it follows the scene when it changes.").format(
                name=name, value=shown))
            return
        self._open_dialog(TaskDialog(target, lambda table: self.editor.add_task(self.current, table), self))

    def insert_placeholder(self, text: str) -> None:
        """Put a placeholder at the cursor of the text field last written in."""
        field = self.last_text_field
        field.insert(text) if isinstance(field, QLineEdit) else field.insertPlainText(text)
        field.setFocus()

    def animate(self) -> None:
        """The step plays its proper time from the recorded τ to the chosen one."""
        self.editor.set_animation(self.current, "observer.tau", self.animate_to.value(), self.animate_seconds.value())

    # -- files -------------------------------------------------------------------------------
    def save(self, path: str | Path) -> Lesson | None:
        """Save the lesson (validated first: an error names the file, step and field, nothing is
        written); the lesson as it will be read, or None."""
        try:
            lesson = self.editor.draft.save(path)
        except LessonError as error:
            self.say(str(error))
            self.window_.show_message(str(error))
            return None
        except OSError as error:
            self.say(self.tr("Could not write {path}: {error}").format(path=path, error=error))
            return None
        self.path = Path(path)
        self.refresh()
        report = self.check()
        self.say(self.tr("Saved to {path}").format(path=path) + " — " + report.summary())
        return lesson

    def save_copy(self) -> Lesson | None:
        """A copy in the user's lesson folder, listed in the chooser under "My lessons"."""
        folder = user_lessons_folder()
        try:
            folder.mkdir(parents=True, exist_ok=True)
        except OSError as error:
            self.say(self.tr("Could not write {path}: {error}").format(path=folder, error=error))
            return None
        lesson = self.save(file_name(self.editor.draft.title, folder))
        if lesson is not None:
            self.window_.lesson_panel.list_lessons()
        return lesson

    def ask_save(self) -> None:
        start = str(self.path or file_name(self.editor.draft.title, Path.home()))
        path, _ = QFileDialog.getSaveFileName(self, self.tr("Save lesson"), start, self.tr("Lessons (*.toml)"))
        if path:
            self.save(path)

    def check(self):
        """``relviz lessons check``'s report of the lesson as it would be saved, one finding a line,
        shown below the buttons (as plain text); the report."""
        report = check_draft(self.editor.draft, self.path)
        lines = [str(finding) for finding in report.findings] + [report.summary()]
        self.report.setPlainText("\n".join(lines))
        self.report.show()
        self.say(self.tr("Checked as it would be saved: the report is below."))
        return report

    def open_saved(self) -> None:
        """The saved lesson in the lesson panel, as a student will see it."""
        if self.path is not None:
            self.window_.open_lesson(self.path)

    def edit_lesson(self, lesson: Lesson) -> None:
        """Write on from an existing lesson (its steps, words, questions and tasks); a shipped one is
        saved as a new file, never over relviz's own."""
        self.editor.open(Draft.from_lesson(lesson))
        shipped = lesson.path.resolve().parent == resource_dir("lessons").resolve()
        self.path = None if shipped else lesson.path
        self._select(0)
        self.refresh()

    def adapt_shown(self) -> None:
        """The lesson shown in the lesson panel, in English with its placeholders as written, to adapt."""
        shown = self.window_.lesson_panel.lesson
        if shown is None:
            self.say(self.tr("No lesson is shown: choose one in the lesson panel first."))
            return
        try:
            lesson = Lesson.load(shown.path)
        except LessonError as error:
            self.say(str(error))
            return
        self.edit_lesson(lesson)
        self.say(self.tr("Writing on from {title}: save it as a file of your own.").format(title=lesson.title))
