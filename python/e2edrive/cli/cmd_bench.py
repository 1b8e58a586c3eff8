"""./e2e bench KIND ...: performance figures, JSON on stdout with --json.

Each kind lives in its own module bench_<kind>.py beside this one, with register(subparsers)
adding its parser(s) and setting `func`; modules are found by name, so a new kind touches no
other file. Benchmarks measure; they never assert (tests do that).

Every kind takes --load N: N busy processes (each spinning one core) run beside the benchmark for
its whole length, as on a machine that is never idle; the JSON then says "load": N."""
import contextlib
import importlib
import io
import json
import pkgutil
import subprocess
import sys

from .usage import UsageError

BUSY = 'while True:\n    pass\n'


def _bench_modules():
    from . import __path__ as here
    names = sorted(m.name for m in pkgutil.iter_modules(here) if m.name.startswith('bench_'))
    return [importlib.import_module('%s.%s' % (__package__, n)) for n in names]


class _KindsWithLoad:
    """The kinds' subparsers, each given --load as it is made."""

    def __init__(self, kinds):
        self._kinds = kinds

    def add_parser(self, *args, **kwargs):
        p = self._kinds.add_parser(*args, **kwargs)
        p.add_argument('--load', type=int, default=0, metavar='N',
                       help='busy processes beside the benchmark (0)')
        return p


def register(sub):
    p = sub.add_parser('bench', help='performance figures (JSON with --json)', description=__doc__)
    kinds = p.add_subparsers(dest='bench_kind', metavar='KIND')
    kinds.required = True
    for module in _bench_modules():
        module.register(_KindsWithLoad(kinds))
    for parser in kinds.choices.values():
        parser.set_defaults(func=_with_load(parser.get_default('func')))


@contextlib.contextmanager
def busy_processes(n):
    """n processes that each keep one core busy until the block ends."""
    procs = [subprocess.Popen([sys.executable, '-c', BUSY]) for _ in range(n)]
    try:
        yield
    finally:
        for q in procs:
            q.kill()
        for q in procs:
            q.wait()


def _with_load(func):
    if func is None or getattr(func, 'with_load', False):
        return func

    def run(args):
        load = getattr(args, 'load', 0)
        if load < 0 or load > 64:
            raise UsageError('--load must be from 0 to 64, got %d' % load)
        if load == 0:
            return func(args)
        out = io.StringIO()
        with busy_processes(load), contextlib.redirect_stdout(out):
            rc = func(args)
        text = out.getvalue()
        if getattr(args, 'json', False):
            try:
                result = json.loads(text)
            except ValueError:
                result = None
            if isinstance(result, dict):
                result['load'] = load
                text = json.dumps(result) + '\n'
        sys.stdout.write(text)
        return rc
    run.with_load = True
    return run
