"""./e2e version: the engine's version and ABI."""
import json

from .._lib import load


def register(sub):
    p = sub.add_parser('version', help='print the engine version')
    p.add_argument('--json', action='store_true', help='print JSON')
    p.set_defaults(func=run)


def run(args):
    lib = load()
    info = {'version': lib.e2e_version_string().decode(), 'abi': lib.e2e_abi_version()}
    print(json.dumps(info) if args.json else 'e2edrive %(version)s (ABI %(abi)d)' % info)
