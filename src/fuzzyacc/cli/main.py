"""The parser of every command, and ``main``: what a user's mistake and what a bug print."""

from __future__ import annotations

import sys

from .. import __version__
from ..errors import FuzzyaccError
from . import fmu, fuzzy, listing, recorded, run, stability, suite, sweep, tune, vehicle, warmup
from .common import Parser, UserError, unrecognized

#: the commands in the order ``--help`` shows them
COMMANDS = (run, suite, sweep, tune, recorded, stability, vehicle, fuzzy, fmu, listing, warmup)


def parser() -> Parser:
    p = Parser(prog="fuzzyacc", description="Design, simulate and evaluate adaptive cruise "
               "control: the paper's fuzzy-PID ACC, its peers, a realistic car.")  # fmt: skip
    p.add_argument("--version", action="version", version=f"fuzzyacc {__version__}")
    p.add_argument("--debug", action="store_true", help="show the traceback of an internal error")
    sub = p.add_subparsers(dest="command", required=True, metavar="COMMAND")
    for module in COMMANDS:
        module.add(sub)
    return p


def _chosen(p: Parser, args) -> Parser:
    """The (sub)parser of the command given: where an unknown option was meant to go."""
    for dest in ("command", "fuzzy_command", "fmu_command"):
        name = getattr(args, dest, None)
        action = next((a for a in p._subparsers._group_actions if a.dest == dest), None)
        if name is None or action is None:
            break
        p = action.choices[name]
        if p._subparsers is None:
            break
    return p


def _os_error(err: OSError) -> str:
    if err.filename is not None and err.strerror:
        return f"{err.filename}: {err.strerror}"
    return str(err)


def main(argv: list[str] | None = None) -> int:
    p = parser()
    args, extras = p.parse_known_args(argv)
    if extras:
        _chosen(p, args).error(unrecognized(_chosen(p, args), extras))
    from .._numba import announce_compiling

    announce_compiling()
    try:
        args.func(args)
    except BrokenPipeError:  # output piped into a reader that stopped early
        return 0
    except (UserError, FuzzyaccError) as err:
        print(f"fuzzyacc: error: {err}", file=sys.stderr)
        return 2
    except OSError as err:
        print(f"fuzzyacc: error: {_os_error(err)}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        again = "; go on with --resume" if hasattr(args, "resume") else ""
        print(f"fuzzyacc: interrupted{again}", file=sys.stderr)
        return 130
    except Exception as err:  # a bug: one line, the traceback behind --debug
        if args.debug:
            raise
        print(f"fuzzyacc: internal error ({type(err).__name__}: {err}); this is a bug in "
              "fuzzyacc: please report it with the command that caused it (--debug shows "
              "the traceback)", file=sys.stderr)  # fmt: skip
        return 1
    return 0
