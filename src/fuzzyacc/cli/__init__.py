"""Command line: ``fuzzyacc COMMAND ...`` (or ``python -m fuzzyacc``), one module a command.

Errors in what the user supplied (files, values, names, options) print one line naming
it, with the nearest valid choice where there is one, and exit with status 2; outputs
are checked before any work runs. An internal error prints one line and exits with
status 1 (``--debug`` shows its traceback).
"""

from .main import main, parser

__all__ = ["main", "parser"]
