"""python -m e2edrive <command> (./e2e <command>). Each command lives in its own module
`cmd_<name>.py` with `register(subparsers)`, which adds its parser and sets `func`; modules are found
by name, so adding a command touches no other file. Bad input exits 2 with one line on stderr;
engine errors exit 1 with the engine's message."""
import argparse
import importlib
import pkgutil
import sys

from ..errors import E2EError
from .usage import UsageError


def _command_modules():
    from . import __path__ as here
    names = sorted(m.name for m in pkgutil.iter_modules(here) if m.name.startswith('cmd_'))
    return [importlib.import_module('%s.%s' % (__package__, n)) for n in names]


def build_parser():
    parser = argparse.ArgumentParser(prog='e2e', description='e2edrive: simulate, record, train and '
                                     'evaluate end-to-end driving models.')
    sub = parser.add_subparsers(dest='command', metavar='COMMAND')
    sub.required = True
    for module in _command_modules():
        module.register(sub)
    return parser


def main(argv=None):
    parser = build_parser()
    args = parser.parse_args(argv)
    try:
        return args.func(args) or 0
    except UsageError as e:
        print('e2e %s: %s' % (args.command, e), file=sys.stderr)
        return 2
    except (E2EError, OSError) as e:
        print('e2e %s: %s' % (args.command, e), file=sys.stderr)
        return 1
    except KeyboardInterrupt:
        print('e2e %s: interrupted' % args.command, file=sys.stderr)
        return 130
