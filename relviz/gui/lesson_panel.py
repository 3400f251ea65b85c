"""The lessons panel: pick a lesson (its summary is the chooser's tooltip), read its steps in large
text (for a projector), step through them and play each step's animation. A step is applied as one
batched scene change.

A step's questions are asked below its text and its find-it tasks judge the clicks on the view
(relviz.teaching.questions: right or wrong, the explanation, try again). A predict question holds the step's
switches and text back until it is answered. The glossary's terms in the text are links. Progress
(steps seen, questions answered, tasks found, the step to resume at) is kept in the settings
(QSettings) between runs; the teacher notes show only in the teacher view."""

from __future__ import annotations

import functools
import html
import math
import re
import sys

from PySide6.QtCore import QT_TRANSLATE_NOOP, QLocale, QSettings, Qt, Signal
from PySide6.QtGui import QAction
from PySide6.QtWidgets import (
    QButtonGroup,
    QMessageBox,
    QComboBox,
    QFrame,
    QHBoxLayout,
    QLabel,
    QLineEdit,
    QMenu,
    QPushButton,
    QRadioButton,
    QScrollArea,
    QStyle,
    QStyleOptionComboBox,
    QStylePainter,
    QTabWidget,
    QToolButton,
    QVBoxLayout,
    QWidget,
)

from relviz.teaching.glossary import GLOSSARY_SCHEME, glossary_term, keep_together, narration_html, term_html
from relviz.gui.editor import user_lessons
from relviz.gui.i18n import number, translate
from relviz.gui.model import SceneModel
from relviz.gui.player import Player
from relviz.teaching.lessons import LEVELS, Lesson, LessonError, Step, lesson_names, load_lesson, translated
from relviz.teaching.progress import Progress
from relviz.teaching.questions import Question, Task, Verdict
from relviz.sky.named import NAMED_STARS, RING, SILHOUETTE
from relviz.scene import SceneError

PROGRESS_KEY = "lessons/progress"  # the QSettings key of the progress (relviz.teaching.progress JSON)
TEXT_TAB, QUESTIONS_TAB, TEACHER_TAB = range(3)
NAME_ROLE = Qt.ItemDataRole.UserRole + 1  # a shipped lesson's name on its chooser row (headings have none)
LEVEL_HEADINGS = {  # the chooser's heading over the lessons of a level after the first (relviz.teaching.lessons.LEVELS)
    "school": QT_TRANSLATE_NOOP("LessonPanel", "For schools (ages 14–18), without formulas"),
}
LINK_COLOUR = "#8cc8ff"  # the glossary links in the narration: readable on the dark panel
RIGHT_MARK, WRONG_MARK = "✔", "✘"  # with the words: the outcome is not told by colour alone


HINT_AFTER, ANSWER_AFTER = 2, 3  # wrong numbers before a hint, and before the answer can be shown
STAR_NAMES = dict(NAMED_STARS)
LONG_WORD = 20  # characters: a word this long may not fit the panel's width
ZERO_WIDTH_SPACE = "\u200b"


def breakable(text: str) -> str:
    """The text with line-break chances after the dots and underscores of very long words
    ("spacetime.white_hole_temperature"), so that a narrow panel wraps them instead of cutting them."""
    return re.sub(rf"\S{{{LONG_WORD},}}", lambda word: re.sub(r"([._])(?=\w)", rf"\1{ZERO_WIDTH_SPACE}", word[0]),
                  text)


@functools.lru_cache(maxsize=None)
def shipped_lesson(name: str) -> Lesson | LessonError:
    """A shipped lesson, read once per session; the LessonError if its file is invalid."""
    try:
        return load_lesson(name)
    except LessonError as error:
        return error


@functools.lru_cache(maxsize=None)
def translated_lesson(name: str, language: str) -> Lesson | LessonError:
    """A shipped lesson in another language (relviz.teaching.lessons.translated), read once per session."""
    try:
        return translated(load_lesson(name), language)
    except LessonError as error:
        return error


class ElidedComboBox(QComboBox):
    """A drop-down list whose shown entry ends in "…" when the box is narrower than it (the full
    title is in the list and in the tooltip), instead of being cut mid-letter."""

    def paintEvent(self, _event) -> None:
        painter = QStylePainter(self)
        option = QStyleOptionComboBox()
        self.initStyleOption(option)
        painter.drawComplexControl(QStyle.ComplexControl.CC_ComboBox, option)
        field = self.style().subControlRect(QStyle.ComplexControl.CC_ComboBox, option,
                                            QStyle.SubControl.SC_ComboBoxEditField, self)
        option.currentText = self.fontMetrics().elidedText(option.currentText, Qt.TextElideMode.ElideRight,
                                                           field.width())
        painter.drawControl(QStyle.ControlElement.CE_ComboBoxLabel, option)


def _label(text: str = "", name: str = "", rich: bool = False) -> QLabel:
    """A wrapping label; file text is plain unless made HTML here (escaped first)."""
    label = QLabel(text)
    label.setWordWrap(True)
    label.setTextFormat(Qt.TextFormat.RichText if rich else Qt.TextFormat.PlainText)
    if name:
        label.setObjectName(name)
    return label


def _scrolling(widget: QWidget) -> QScrollArea:
    """A frameless area that scrolls its widget up and down, never sideways."""
    area = QScrollArea()
    area.setWidgetResizable(True)
    area.setFrameShape(QScrollArea.Shape.NoFrame)
    area.setHorizontalScrollBarPolicy(Qt.ScrollBarPolicy.ScrollBarAlwaysOff)
    area.setWidget(widget)
    return area


# relviz.teaching.questions.VERDICT_WORDS, gathered for the translation (a test holds the two lists together)
TRANSLATED_VERDICTS = (
    QT_TRANSLATE_NOOP("Verdict", "Choose one of the answers."), QT_TRANSLATE_NOOP("Verdict", "Right."),
    QT_TRANSLATE_NOOP("Verdict", "Not quite."), QT_TRANSLATE_NOOP("Verdict", "Give a number."),
    QT_TRANSLATE_NOOP("Verdict", "Give a number in {unit}."), QT_TRANSLATE_NOOP("Verdict", "Right: {answer}."),
    QT_TRANSLATE_NOOP("Verdict", "Not quite: {value} is too high. Try again."),
    QT_TRANSLATE_NOOP("Verdict", "Not quite: {value} is too low. Try again."),
    QT_TRANSLATE_NOOP("Verdict", "It is not in the view just now: restart the step."),
    QT_TRANSLATE_NOOP("Verdict", "Found it."), QT_TRANSLATE_NOOP("Verdict", "Not there."),
)


def shown_number(value: float) -> str:
    """A number of a question as the student reads it (the lessons' digits, the window's decimal sign)."""
    return number(value, "g")


def numeric_hint(question: Question, value: float) -> str:
    """After wrong numbers, how far the last one is from the answer, in the window's language: of
    the wrong sign, more than twice it, less than half, or within a factor of two (a slip in the
    arithmetic or the unit)."""
    ratio = value / question.answer if question.answer else math.inf
    if ratio < 0:
        words = translate("QuestionBox", "Hint: {value} has the wrong sign.")
    elif ratio > 2:
        words = translate("QuestionBox", "Hint: {value} is more than twice the answer. Look again at the step's text.")
    elif ratio < 0.5:
        words = translate("QuestionBox", "Hint: {value} is less than half the answer. Look again at the step's text.")
    else:
        words = translate("QuestionBox", "Hint: {value} is within a factor of two of the answer. Check the "
                                         "arithmetic and the unit.")
    return words.format(value=shown_number(value))


def task_targets(task: Task) -> set:
    """What a find-it task asks for, as relviz.sky.labels' ``hidden`` names it: the silhouette for
    an edge, the Einstein ring for the first ring, a star's image as (name, order)."""
    if task.find == "edge":
        return {SILHOUETTE}
    if task.find == "ring" and task.order == 1:
        return {RING}
    if task.find == "image" and task.star in STAR_NAMES:
        return {(STAR_NAMES[task.star], task.order)}
    return set()


def verdict_text(verdict: Verdict) -> str:
    """The outcome as shown, in the window's language: a mark and the words (never colour alone)."""
    words = translate("Verdict", verdict.words)
    return f"{RIGHT_MARK if verdict.right else WRONG_MARK}  {keep_together(verdict.said(words, shown_number))}"


class AskingBox(QFrame):
    """A question's or a task's frame: its prompt on top."""

    def __init__(self, name: str, prompt: str, parent=None):
        super().__init__(parent)
        self.setObjectName(name)
        self.box = QVBoxLayout(self)
        self.box.setContentsMargins(0, 6, 0, 6)
        self.prompt = _label(keep_together(prompt), f"{name}Prompt")
        self.box.addWidget(self.prompt)


class ChoiceLabel(QLabel):
    """A choice's words, wrapped; a click on them chooses it."""

    def __init__(self, text: str, button: QRadioButton):
        super().__init__(text)
        self.button = button
        self.setWordWrap(True)
        self.setTextFormat(Qt.TextFormat.PlainText)

    def mousePressEvent(self, event) -> None:
        self.button.click()


class QuestionBox(AskingBox):
    """One question: its prompt, the choices (radio buttons) or a number field, Check, the outcome."""

    answered = Signal(bool)  # right or not

    def __init__(self, number: int, question: Question, done: bool, parent=None):
        super().__init__("question", self.tr("Question {number}. {prompt}").format(number=number,
                                                                                    prompt=question.prompt), parent)
        self.question = question
        layout = self.box
        self.choices = QButtonGroup(self)
        self.number = QLineEdit()
        row = QHBoxLayout()
        if question.numeric:
            self.number.setPlaceholderText(self.tr("a number in {unit}").format(unit=question.unit)
                                           if question.unit else self.tr("a number"))
            self.number.setAccessibleName(self.tr("Answer to question {number}").format(number=number))
            self.number.returnPressed.connect(self.check)
            row.addWidget(self.number, stretch=1)
            if question.unit:
                unit = QLabel(question.unit)
                unit.setTextFormat(Qt.TextFormat.PlainText)  # a lesson file's text, as every other field
                row.addWidget(unit)
        else:
            for index, choice in enumerate(question.choices):
                button = QRadioButton()  # its words in a label beside it, which wraps (a button's does not)
                button.setAccessibleName(self.tr("Question {number}, answer {letter}: {choice}").format(
                    number=number, letter=chr(ord("A") + index), choice=choice))
                self.choices.addButton(button, index)
                line = QHBoxLayout()
                line.addWidget(button, alignment=Qt.AlignmentFlag.AlignTop)
                line.addWidget(ChoiceLabel(keep_together(choice), button), stretch=1)
                layout.addLayout(line)
        self.check_button = QPushButton(self.tr("Check"))
        self.check_button.setAccessibleName(self.tr("Check the answer to question {number}").format(number=number))
        self.check_button.clicked.connect(self.check)
        row.addStretch(0 if question.numeric else 1)
        row.addWidget(self.check_button)
        layout.addLayout(row)
        self.outcome = _label(name="outcome")
        self.outcome.setAccessibleName(self.tr("Outcome of question {number}").format(number=number))
        layout.addWidget(self.outcome)
        self.outcome.setVisible(done)
        self.wrong_numbers = 0
        self.show_answer_button = QPushButton(self.tr("Show the answer"))
        self.show_answer_button.setAccessibleName(self.tr("Show the answer to question {number}").format(number=number))
        self.show_answer_button.clicked.connect(self.show_answer)
        self.show_answer_button.hide()
        layout.addWidget(self.show_answer_button, alignment=Qt.AlignmentFlag.AlignLeft)
        if done:
            self.outcome.setText(f"{RIGHT_MARK}  " + self.tr("Answered before: {answer}.").format(
                answer=keep_together(question.answer_text(shown_number))))

    def check(self) -> Verdict:
        """Judge what is entered or chosen, show the outcome, and announce it."""
        given = self.number.text() if self.question.numeric else self.choices.checkedId()
        verdict = self.question.judge(given if given != -1 else None, QLocale().decimalPoint())
        text = verdict_text(verdict)
        tried = dict(verdict.values).get("value")
        if self.question.numeric and not verdict.right and isinstance(tried, float):  # a number, wrong
            self.wrong_numbers += 1
            if self.wrong_numbers >= HINT_AFTER:
                text += "\n" + keep_together(numeric_hint(self.question, tried))
            self.show_answer_button.setVisible(self.wrong_numbers >= ANSWER_AFTER)
        self.outcome.setText(text)
        self.outcome.setProperty("right", verdict.right)
        self.outcome.show()
        self.answered.emit(verdict.right)
        return verdict

    def show_answer(self) -> None:
        """The answer and its explanation (after ANSWER_AFTER wrong numbers)."""
        self.outcome.setText(keep_together(self.tr("The answer: {answer}. {explanation}").format(
            answer=self.question.answer_text(shown_number), explanation=self.question.explain[0])))
        self.show_answer_button.hide()


class TaskBox(AskingBox):
    """One find-it task: its prompt and the outcome of the last click on the view."""

    def __init__(self, number: int, task: Task, done: bool, parent=None):
        super().__init__("task", self.tr("Find it {number}. {prompt} (click on the view)").format(
            number=number, prompt=task.prompt), parent)
        self.task = task
        self.found = done
        self.outcome = _label(f"{RIGHT_MARK}  " + self.tr("Found before.") if done else "", "outcome")
        self.outcome.setAccessibleName(self.tr("Outcome of find-it task {number}").format(number=number))
        self.outcome.setVisible(done)
        self.box.addWidget(self.outcome)

    def show_verdict(self, verdict: Verdict) -> None:
        self.found = self.found or verdict.right
        self.outcome.setText(verdict_text(verdict))
        self.outcome.show()


class LessonPanel(QWidget):
    """Lesson chooser, step title and text, previous / next, play the step's animation; the step's
    questions and find-it tasks, the teacher notes, restart the step, reset the progress."""

    step_shown = Signal(str, int)  # lesson name, step index (0-based)
    step_spoken = Signal(str)  # the lesson and step shown, in words for a screen reader ("" with no lesson)
    task_found = Signal()  # a find-it task is done: its target may be labelled
    open_file = Signal(str)  # one of the user's lessons was chosen: the window opens its file

    def __init__(self, model: SceneModel, player: Player, parent=None):
        super().__init__(parent)
        self.model = model
        self.player = player
        self.lesson: Lesson | None = None
        self.step_index = 0
        self.waiting = False  # a predict question holds the step's switches and text back
        self.ask_predictions = True  # off for screenshots: steps show whole
        self.predict_always = False  # presenting: the class predicts each time, answered before or not
        self.questions: list[QuestionBox] = []
        self.tasks: list[TaskBox] = []
        self._progress_warned = False  # a settings file that cannot be read or written is told once
        self.progress = self._stored_progress(warn=True)
        self.chooser = ElidedComboBox()
        self.chooser.setSizeAdjustPolicy(QComboBox.SizeAdjustPolicy.AdjustToMinimumContentsLengthWithIcon)
        self.chooser.setMinimumContentsLength(12)
        self.chooser.setAccessibleName(self.tr("Lesson"))
        self.chooser.setAccessibleDescription(self.tr("Choose a lesson; it opens where you left it"))
        self.names = lesson_names()
        self.language = "en"
        self._list_lessons()
        self.chooser.setPlaceholderText(self.tr("Choose a lesson"))
        self.chooser.activated.connect(self._chosen)
        self.step_title = _label(name="stepTitle")
        self.text = _label(name="lessonText")
        self.text.setAlignment(Qt.AlignmentFlag.AlignTop | Qt.AlignmentFlag.AlignLeft)
        self.text.setTextInteractionFlags(Qt.TextInteractionFlag.TextSelectableByMouse
                                          | Qt.TextInteractionFlag.LinksAccessibleByMouse
                                          | Qt.TextInteractionFlag.LinksAccessibleByKeyboard)
        self.text.setAccessibleName(self.tr("Step text"))
        self.text.linkActivated.connect(self.show_term)
        self.term = _label(name="glossaryEntry", rich=True)
        self.term.setAccessibleName(self.tr("Glossary entry"))
        self.term.hide()
        self.teacher = _label(name="teacherNote")
        self.teacher.setAlignment(Qt.AlignmentFlag.AlignTop | Qt.AlignmentFlag.AlignLeft)  # read from the top
        self.teacher.setAccessibleName(self.tr("Teacher note"))
        self.done_label = _label(name="explanation")
        self.done_label.setAccessibleName(self.tr("Progress in this lesson"))
        content = QWidget()  # the questions tab: progress, questions, tasks
        self.asking = QVBoxLayout(content)
        self.asking.addWidget(self.done_label)
        self.asking.addStretch(1)
        asking_area, teacher_area = _scrolling(content), _scrolling(self.teacher)
        asking_area.setObjectName("panelScroll")  # it scrolls; the narration shows whole
        teacher_area.setObjectName("panelScroll")
        self.tabs = QTabWidget()  # the narration keeps the panel's whole height in its own tab
        self.tabs.addTab(_scrolling(self.text), self.tr("Text"))
        self.tabs.addTab(asking_area, self.tr("Questions"))
        self.tabs.addTab(teacher_area, self.tr("Teacher"))
        self.tabs.setTabVisible(TEACHER_TAB, False)
        self.tabs.setUsesScrollButtons(False)  # a narrow panel elides the tabs' names: every tab stays in view
        self.tabs.setElideMode(Qt.TextElideMode.ElideRight)
        self.tabs.setAccessibleName(self.tr("Step text, questions and teacher notes"))
        self.previous_button = self._button("◀  " + self.tr("Previous"), self.tr("Previous step"),
                                            lambda: self.show_step(self.step_index - 1))
        self.next_button = self._button(self.tr("Next") + "  ▶", self.tr("Next step"),
                                        lambda: self.show_step(self.step_index + 1))
        self.next_button.setObjectName("primary")
        self.play_button = self._button("", self.tr("Play the step's animation"), self.toggle_animation)
        player.playing_changed.connect(self._label_play_button)
        self.restart_button = QToolButton()  # a tool button: it fits the tabs' row
        self.restart_button.setText("↺")
        self.restart_button.setAccessibleName(self.tr("Restart this step from its start"))
        self.restart_button.setToolTip(self.tr("Restart step"))
        self.restart_button.setFocusPolicy(Qt.FocusPolicy.StrongFocus)
        self.restart_button.clicked.connect(lambda _checked=False: self.show_step(self.step_index))
        self.teacher_action = QAction(self.tr("Teacher notes"), self)
        self.teacher_action.setCheckable(True)
        self.teacher_action.toggled.connect(lambda _on: self._show_teacher())
        self.reset_action = QAction(self.tr("Reset progress (forget every answer, task and step done)"), self)
        self.reset_action.triggered.connect(lambda _checked=False: self.ask_reset_progress())
        more = QToolButton()  # in the tabs' row, which has room: the narration keeps the height
        more.setText("⋯")
        more.setAccessibleName(self.tr("More: teacher notes, reset progress"))
        more.setToolTip(self.tr("Teacher notes, reset progress"))
        more.setPopupMode(QToolButton.ToolButtonPopupMode.InstantPopup)
        more.setFocusPolicy(Qt.FocusPolicy.StrongFocus)
        menu = QMenu(more)
        menu.addAction(self.teacher_action)
        menu.addAction(self.reset_action)
        more.setMenu(menu)
        corner = QWidget()
        tools = QHBoxLayout(corner)
        tools.setContentsMargins(0, 0, 0, 0)
        tools.addWidget(self.restart_button)
        tools.addWidget(more)
        self.tabs.setCornerWidget(corner, Qt.Corner.TopRightCorner)
        steps = QHBoxLayout()
        steps.addWidget(self.previous_button)
        steps.addWidget(self.next_button)
        steps.addStretch(1)
        steps.addWidget(self.play_button)
        layout = QVBoxLayout(self)
        layout.addWidget(self.chooser)
        layout.addLayout(steps)
        layout.addWidget(self.step_title)
        layout.addWidget(self.tabs, stretch=1)
        layout.addWidget(self.term)

    def step_heading(self, index: int, count: int, title: str) -> str:
        """ "Step 2 of 5: The silhouette" (index 0-based), in the window's language."""
        return self.tr("Step {number} of {count}: {title}").format(number=index + 1, count=count, title=title)

    def _list_lessons(self) -> None:
        """The shipped lessons by level (relviz.teaching.lessons.LEVELS): the first level's first, then
        each other level under its heading; then the user's own."""
        self.chooser.clear()
        lessons = {name: self._lesson(name) for name in self.names}
        levels = {name: lesson.level if isinstance(lesson, Lesson) else LEVELS[0] for name, lesson in lessons.items()}
        for level in LEVELS:
            names = [name for name in self.names if levels[name] == level]
            if names and level in LEVEL_HEADINGS and self.chooser.count():
                self._heading(translate("LessonPanel", LEVEL_HEADINGS[level]))
            for name in names:
                lesson = lessons[name]
                self.chooser.addItem(lesson.title if isinstance(lesson, Lesson)
                                     else self.tr("{name} (cannot be read)").format(name=name))
                self.chooser.setItemData(self.chooser.count() - 1, name, NAME_ROLE)
        self._list_my_lessons()

    def _heading(self, text: str) -> None:
        """A heading row of the chooser, after a separator: it cannot be chosen."""
        self.chooser.insertSeparator(self.chooser.count())
        self.chooser.addItem(text)
        self.chooser.model().item(self.chooser.count() - 1).setEnabled(False)

    def _row(self, name: str) -> int:
        """The chooser's row of a shipped lesson."""
        return self.chooser.findData(name, NAME_ROLE)

    def _list_my_lessons(self) -> None:
        """The user's own lessons (relviz.gui.editor.user_lessons) under a heading "My lessons"."""
        self.my_lessons = user_lessons()
        if not self.my_lessons:
            return
        self._heading(self.tr("My lessons"))
        for path in self.my_lessons:
            self.chooser.addItem(path.stem, str(path))

    def list_lessons(self) -> None:
        """List the lessons again (a lesson was saved in the user's folder), keeping the one shown."""
        shown = self.chooser.currentIndex()
        self._list_lessons()
        self.chooser.setCurrentIndex(shown)

    def _chosen(self, index: int) -> None:
        """A lesson chosen: a shipped one where it was left, or one of the user's from its file."""
        name = self.chooser.itemData(index, NAME_ROLE)
        if name:
            self.show_lesson(name, self.progress.resume_step(name))
        elif self.chooser.itemData(index):
            self.open_file.emit(self.chooser.itemData(index))

    def show_lesson_file(self, lesson: Lesson, step_index: int = 0) -> None:
        """Show a lesson read from a file (relviz.teaching.lessons.Lesson.load), as a shipped one."""
        self.lesson = lesson
        self.chooser.setCurrentIndex(self.chooser.findData(str(lesson.path)))
        self.chooser.setToolTip(f"<b>{html.escape(lesson.title)}</b><br>{html.escape(lesson.summary)}")
        self.show_step(max(0, min(step_index, len(lesson.steps) - 1)))

    def _lesson(self, name: str) -> Lesson | LessonError:
        """A shipped lesson in the panel's language (English where it has no translation)."""
        lesson = shipped_lesson(name)
        if isinstance(lesson, LessonError) or self.language == "en":
            return lesson
        return translated_lesson(name, self.language)

    def set_language(self, language: str) -> None:
        """Show the lessons in ``language`` (relviz.teaching.lessons.languages(); the window's own words are
        in the language of the translator installed: relviz.gui.i18n)."""
        self.language = language
        self._list_lessons()
        if self.lesson is not None and self.lesson.path == getattr(shipped_lesson(self.lesson.name), "path", None):
            self.show_lesson(self.lesson.name, self.step_index)
        elif self.lesson is not None:  # a lesson from a file: read again, in the new language
            self.open_file.emit(str(self.lesson.path))

    def _button(self, text: str, name: str, slot) -> QPushButton:
        button = QPushButton(text)
        button.setAccessibleName(name)
        button.clicked.connect(lambda _checked=False: slot())
        return button

    def show_no_lesson(self, text: str, title: str = "") -> None:
        """No lesson is open (the scene came from elsewhere, or the lesson cannot be read); the
        title "No lesson" by default."""
        self.lesson = None
        self.chooser.setCurrentIndex(-1)  # shows "Choose a lesson"
        self.chooser.setToolTip("")
        self.step_title.setText(title or self.tr("No lesson"))
        self.text.setTextFormat(Qt.TextFormat.PlainText)
        self.text.setText(text)
        self._ask(None)
        self.previous_button.setEnabled(False)
        self.next_button.setEnabled(False)
        self.restart_button.setEnabled(False)
        self.play_button.hide()
        self.done_label.clear()
        self.step_spoken.emit("")

    def show_lesson(self, name: str, step_index: int = 0) -> None:
        """Open a shipped lesson at one of its steps (0-based); an unreadable lesson shows its error."""
        lesson = self._lesson(name)
        if isinstance(lesson, LessonError):
            self.show_no_lesson(str(lesson), self.tr("This lesson cannot be read"))
            self.chooser.setCurrentIndex(self._row(name))
            return
        self.chooser.setCurrentIndex(self._row(name))
        self.lesson = lesson
        self.chooser.setToolTip(f"<b>{html.escape(lesson.title)}</b><br>{html.escape(lesson.summary)}")
        self.show_step(max(0, min(step_index, len(lesson.steps) - 1)))

    def show_step(self, index: int) -> None:
        """Apply a step's scene (at the start of its animation) and show its text and questions; a
        predict question first shows the scene before the step's switches, and no text."""
        if self.lesson is None or not 0 <= index < len(self.lesson.steps):
            return
        self.player.pause()
        step = self.lesson.steps[index]
        waiting = self.ask_predictions and step.predicting() and (self.predict_always or not all(
            self.progress.is_answered(self.lesson.name, index, number)
            for number, question in enumerate(step.questions) if question.predict))
        try:
            self.model.replace(step.asking.before if waiting else step.scene_at(0.0))
        except SceneError:
            return  # announced by the model
        self.step_index = index
        self.waiting = waiting
        self.progress.seen(self.lesson.name, index)
        count = len(self.lesson.steps)
        self.step_title.setText(breakable(self.step_heading(index, count, step.title)))
        self._show_text(step)
        self._ask(step)
        self.previous_button.setEnabled(index > 0)
        self.next_button.setEnabled(index < count - 1)
        self.restart_button.setEnabled(True)
        self.play_button.setVisible(step.animation is not None and not waiting)
        self._label_play_button(False)
        self._save_progress()
        self.step_shown.emit(self.lesson.name, index)
        self.step_spoken.emit(self.tr("{lesson}, step {number} of {count}: {title}.").format(
            lesson=self.lesson.title, number=index + 1, count=count, title=step.title))

    def _show_text(self, step: Step) -> None:
        self.text.setTextFormat(Qt.TextFormat.RichText)
        if self.waiting:
            self.text.setText("<i>" + html.escape(self.tr("Predict first: answer the question below. The step's "
                                                          "view and its text follow your answer.")) + "</i>")
        else:
            self.text.setText(narration_html(step.text, links=True, language=self.language, link_colour=LINK_COLOUR))
        self.term.hide()
        self.teacher.setText(step.teacher or self.tr("No teacher note for this step."))
        self.tabs.setCurrentIndex(QUESTIONS_TAB if self.waiting else TEXT_TAB)

    def _ask(self, step: Step | None) -> None:
        """Replace the questions and tasks shown by those of the step (none for None)."""
        for box in self.questions + self.tasks:
            self.asking.removeWidget(box)
            box.hide()  # at once: it is deleted only when the event loop next runs
            box.deleteLater()
        self.questions, self.tasks = [], []
        if step is None or self.lesson is None:
            self._label_questions_tab()
            return
        name, index = self.lesson.name, self.step_index
        for number, question in enumerate(step.questions):
            box = QuestionBox(number + 1, question, self.progress.is_answered(name, index, number))
            box.answered.connect(lambda right, number=number: self._answered(number, right))
            self.questions.append(box)
            self.asking.insertWidget(self.asking.count() - 1, box)
        for number, task in enumerate(step.tasks):
            box = TaskBox(number + 1, task, self.progress.is_found(name, index, number))
            self.tasks.append(box)
            self.asking.insertWidget(self.asking.count() - 1, box)
        self._show_done()
        self._label_questions_tab()

    def _answered(self, number: int, right: bool) -> None:
        """After an answer: keep a right one, and reveal the step if it was waiting for a prediction."""
        if self.lesson is None:
            return
        step = self.lesson.steps[self.step_index]
        if right:
            self.progress.answered(self.lesson.name, self.step_index, number)
            self._save_progress()
        if self.waiting and step.questions[number].predict:
            self.reveal()
            self.tabs.setCurrentIndex(QUESTIONS_TAB)  # the answer's explanation stays in view
        self._show_done()

    def reveal(self) -> None:
        """Show the step a prediction held back: its switches and its text."""
        if self.lesson is None or not self.waiting:
            return
        step = self.lesson.steps[self.step_index]
        try:
            self.model.replace(step.scene_at(0.0))
        except SceneError:
            return
        self.waiting = False
        self._show_text(step)
        self.play_button.setVisible(step.animation is not None)
        self.step_shown.emit(self.lesson.name, self.step_index)

    def prediction(self) -> Question | None:
        """The predict question the step waits on, or None."""
        if self.lesson is None or not self.waiting:
            return None
        return next(question for question in self.lesson.steps[self.step_index].questions if question.predict)

    def open_targets(self) -> frozenset:
        """What the step's find-it tasks not yet done ask for (relviz.sky.labels' ``hidden``)."""
        return frozenset().union(*(task_targets(box.task) for box in self.tasks if not box.found))

    def judge_click(self, x: float, y: float, width: int, height: int) -> Verdict | None:
        """Judge a click on the view (x, y in a width × height view) for every task not yet found: the
        first it finds is found (one open task never blocks the others), else the miss is said on the
        first; None when the step has none left."""
        open_tasks = [(number, box) for number, box in enumerate(self.tasks) if not box.found]
        if self.lesson is None or not open_tasks:
            return None
        judged = [(number, box, box.task.judge(self.model.view, x, y, width, height)) for number, box in open_tasks]
        number, box, verdict = next((each for each in judged if each[2].right), judged[0])
        box.show_verdict(verdict)
        if verdict.right:
            self.progress.found(self.lesson.name, self.step_index, number)
            self._save_progress()
            self._show_done()
            self.task_found.emit()
        return verdict

    def show_term(self, link: str) -> None:
        """Show the glossary entry of a linked term below the text."""
        term = glossary_term(link.removeprefix(GLOSSARY_SCHEME), self.language)
        if term is not None:
            self.term.setText(term_html(term, self.language))
            self.term.show()

    def _show_teacher(self) -> None:
        """The teacher view: a tab with the step's teacher note (never in the student's text)."""
        self.tabs.setTabVisible(TEACHER_TAB, self.teacher_action.isChecked())
        if self.teacher_action.isChecked():
            self.tabs.setCurrentIndex(TEACHER_TAB)

    def _label_questions_tab(self) -> None:
        """The questions tab, with how many questions and tasks the step has; hidden when none."""
        count = len(self.questions) + len(self.tasks)
        self.tabs.setTabText(QUESTIONS_TAB, self.tr("Questions ({count})").format(count=count))
        self.tabs.setTabVisible(QUESTIONS_TAB, count > 0)

    def teacher_note(self) -> str:
        """The step's teacher note (for the presenter's notes); "" when none or no lesson."""
        return self.lesson.steps[self.step_index].teacher if self.lesson is not None else ""

    def ask_reset_progress(self) -> bool:
        """Reset the progress once the student confirms it (it forgets every lesson); whether it did."""
        confirmed = QMessageBox.question(
            self, self.tr("Reset progress"),
            self.tr("Forget every answer, task and step done, in every lesson? This cannot be undone."),
            QMessageBox.StandardButton.Yes | QMessageBox.StandardButton.No,
            QMessageBox.StandardButton.No) == QMessageBox.StandardButton.Yes
        if confirmed:
            self.reset_progress()
        return confirmed

    def reset_progress(self) -> None:
        """Forget all progress, and show the step again as new."""
        self.progress = Progress()
        self._save_progress(merge=False)
        if self.lesson is not None:
            self.show_step(self.step_index)

    def _warn_once(self, settings: QSettings, what: str) -> None:
        if not self._progress_warned:
            self._progress_warned = True
            print(f"relviz: {settings.fileName()}: {what}", file=sys.stderr)

    def _stored_progress(self, warn: bool) -> Progress:
        """The progress in the settings (as another window may have saved it since); one that cannot
        be read is no progress, and said once (naming the settings file) where ``warn``."""
        settings = QSettings()
        settings.sync()
        try:
            return Progress.parse(settings.value(PROGRESS_KEY, ""))
        except ValueError as error:
            if warn:
                self._warn_once(settings, f"the lesson progress cannot be read ({error}); starting with none")
            return Progress()

    def _save_progress(self, merge: bool = True) -> None:
        """Save the progress, merged with what another window with the same settings saved meanwhile
        (not on a reset); a settings file that cannot be written is said once."""
        if merge:
            self.progress = self.progress.merged(self._stored_progress(warn=False))
        settings = QSettings()
        settings.setValue(PROGRESS_KEY, self.progress.to_json())
        settings.sync()
        if settings.status() != QSettings.Status.NoError:
            self._warn_once(settings, "the lesson progress cannot be saved (is the folder full or read-only?); "
                                      "it is kept only until the window closes")

    def _show_done(self) -> None:
        if self.lesson is None:
            return
        done = self.progress.of(self.lesson.name)
        asked = sum(len(step.questions) for step in self.lesson.steps)
        tasks = sum(len(step.tasks) for step in self.lesson.steps)
        self.done_label.setText(self.tr("Done in this lesson: steps seen {seen} of {steps}, questions {answered} of "
                                        "{questions}, find-it tasks {found} of {tasks}.").format(
            seen=len(done.steps), steps=len(self.lesson.steps), answered=len(done.questions), questions=asked,
            found=len(done.tasks), tasks=tasks))

    def caption(self) -> tuple[str, str]:
        """The step's title and narration as plain text (for the presentation's caption);
        ("", "") when no lesson is open, the narration empty while a prediction is awaited."""
        if self.lesson is None:
            return "", ""
        return self.step_title.text(), "" if self.waiting else self.lesson.steps[self.step_index].text

    def toggle_animation(self) -> None:
        if self.player.playing:
            self.player.pause()
        elif self.lesson is not None and self.lesson.steps[self.step_index].animation is not None:
            self.player.play_animation(self.lesson.steps[self.step_index].animation)

    def _label_play_button(self, playing: bool) -> None:
        step = self.lesson.steps[self.step_index] if self.lesson is not None else None
        if step is not None and step.animation is not None:
            seconds = number(step.animation.seconds, "g")
            self.play_button.setText("❚❚  " + self.tr("Pause") if playing else
                                     "▶  " + self.tr("Play ({seconds} s)").format(seconds=seconds))
