"""Rendering: text tables, LaTeX (booktabs), JSON and matplotlib figures.

Renderers read result objects and never recompute; matplotlib is imported inside
:mod:`.plots` functions only.
"""
