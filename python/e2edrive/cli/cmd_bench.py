"""./e2e bench KIND ...: performance figures, JSON on stdout with --json.

Each kind lives in its own module bench_<kind>.py beside this one, with register(subparsers)
adding its parser(s) and setting `func`; modules are found by name, so a new kind touches no
other file. Benchmarks measure; they never assert (tests do that)."""
import importlib
import pkgutil


def _bench_modules():
    from . import __path__ as here
    names = sorted(m.name for m in pkgutil.iter_modules(here) if m.name.startswith('bench_'))
    return [importlib.import_module('%s.%s' % (__package__, n)) for n in names]


def register(sub):
    p = sub.add_parser('bench', help='performance figures (JSON with --json)', description=__doc__)
    kinds = p.add_subparsers(dest='bench_kind', metavar='KIND')
    kinds.required = True
    for module in _bench_modules():
        module.register(kinds)
