"""Sphinx configuration for symstab."""

project = "symstab"
author = "symstab developers"
extensions = ["sphinx.ext.autodoc", "sphinx.ext.mathjax", "numpydoc",
              "matplotlib.sphinxext.plot_directive"]
plot_include_source = True
plot_html_show_formats = False
plot_html_show_source_link = False
numpydoc_show_class_members = False
numpydoc_validation_checks: set[str] = set()
autodoc_member_order = "bysource"
html_theme = "alabaster"
exclude_patterns = ["_build"]
nitpicky = False
