"""Exact layer: sympy domains, fraction-free tables, Sturm and Cauchy-index counts.

Nothing here imports :mod:`symstab.numeric`.
"""
