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


def _cli_reference() -> None:
    """docs/_generated/cli.txt: every command's --help, from the parser itself."""
    import pathlib

    from symstab.cli.commands import help_texts

    text = []
    for name, body in help_texts():
        if name != "symstab":
            title = f"symstab {name}"
            text += [title, "-" * len(title), ""]
        text += ["::", "", *("    " + line for line in body.splitlines()), ""]
    folder = pathlib.Path(__file__).parent / "_generated"
    folder.mkdir(exist_ok=True)
    (folder / "cli.txt").write_text("\n".join(text), encoding="utf-8")


_cli_reference()
