"""The package version (read by pyproject.toml and written into every JSON document)."""

__version__ = "0.2.0.dev0"
