"""The command line: ``symstab <command> …`` (:mod:`.main`), its shared helpers
(:mod:`.common`) and the design commands (:mod:`.design`)."""

from .commands import build_parser, help_texts, main

__all__ = ["main", "build_parser", "help_texts"]
