"""python -m e2edrive <command> (./e2e <command>). Each command lives in its own module with
`register(subparsers)`, which adds its parser and sets `func`. Bad input exits 2 with one line on
stderr; engine errors exit 1 with the engine's message."""
import argparse
import sys

from ..errors import E2EError
from . import cmd_version

COMMANDS = [cmd_version]


class UsageError(Exception):
    """A bad argument found after parsing (e.g. an unknown town); printed as one line, exit 2."""


def build_parser():
    parser = argparse.ArgumentParser(prog='e2e', description='e2edrive: simulate, record, train and '
                                     'evaluate end-to-end driving models.')
    sub = parser.add_subparsers(dest='command', metavar='COMMAND')
    sub.required = True
    for module in COMMANDS:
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
    except E2EError as e:
        print('e2e %s: %s' % (args.command, e), file=sys.stderr)
        return 1
    except OSError as e:
        print('e2e %s: %s' % (args.command, e), file=sys.stderr)
        return 1
    except KeyboardInterrupt:
        print('e2e %s: interrupted' % args.command, file=sys.stderr)
        return 130
