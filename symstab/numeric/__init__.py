"""Certified numeric engines (mpmath intervals, python-flint balls, numpy for drawing)."""
