"""The teaching wing: lesson files and their steps (lessons), a step's questions and find-it tasks
judged by the shown view's rays (questions), the glossary, a student's progress, and worksheets.
Pure Python over the scene and physics layers: no Qt, no OpenGL (pictures are rendered by the
caller and handed in)."""
