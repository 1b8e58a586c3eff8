"""Gymnasium's own env checker on our Env, with Gymnasium from PyPI in a test virtualenv at the
repo root (.venv-test, system site packages, so numpy and the engine's deps come from Debian).
The venv is kept between runs: it is only created, and Gymnasium only installed, when missing.
Skips only when pip cannot reach PyPI."""
import os
import subprocess
import sys

import pytest

ROOT = os.path.normpath(os.path.join(os.path.dirname(__file__), '..'))
VENV = os.path.join(ROOT, '.venv-test')
PY = os.path.join(VENV, 'bin', 'python')
NETWORK_MARKERS = ('NewConnectionError', 'Temporary failure in name resolution',
                   'Network is unreachable', 'Max retries exceeded', 'No matching distribution',
                   'Could not find a version', 'ConnectTimeout', 'ProxyError', 'SSLError')

CHECK = r'''
import warnings
import gymnasium
from gymnasium.utils.env_checker import check_env
from e2edrive.gym_compat import make_gymnasium_env, register

kw = dict(town='town2', vehicles=3, time_limit_s=5.0)
with warnings.catch_warnings(record=True) as caught:
    warnings.simplefilter('always')
    env = make_gymnasium_env(**kw)
    check_env(env, skip_render_check=True)
    env.close()
    made = gymnasium.make(register(), render_mode='rgb_array', **kw)
    check_env(made.unwrapped)
    made.close()
for w in caught:
    print('WARNING', w.message)
print('CHECKED', gymnasium.__version__)
'''


def _run(args, timeout):
    return subprocess.run(args, capture_output=True, text=True, timeout=timeout)


def _gymnasium_venv():
    if not os.path.exists(PY):
        r = _run(['/usr/bin/python3', '-m', 'venv', '--system-site-packages', VENV], 120)
        assert r.returncode == 0, 'venv creation failed: %s' % r.stderr
    if _run([PY, '-c', 'import gymnasium'], 60).returncode == 0:
        return PY
    r = _run([PY, '-m', 'pip', 'install', '--disable-pip-version-check', '-q', 'gymnasium'], 600)
    if r.returncode != 0:
        text = r.stdout + r.stderr
        if any(m in text for m in NETWORK_MARKERS):
            pytest.skip('pip cannot reach PyPI to install gymnasium: %s' %
                        (text.strip().splitlines() or ['?'])[-1])
        pytest.fail('pip install gymnasium failed:\n%s' % text)
    return PY


def test_gymnasium_check_env_accepts_our_env():
    py = _gymnasium_venv()
    env = dict(os.environ, PYTHONPATH=os.path.join(ROOT, 'python'))
    r = subprocess.run([py, '-c', CHECK], env=env, capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stdout + r.stderr
    assert 'CHECKED' in r.stdout
    warnings = [l for l in r.stdout.splitlines() if l.startswith('WARNING')]
    assert warnings == [], '\n'.join(warnings)


def test_gymnasium_is_not_needed_by_the_package():
    # The engine's own Env must not import gymnasium (the system Python has none).
    r = subprocess.run([sys.executable, '-c', 'import sys, e2edrive.env, e2edrive.vec_env; '
                        'print("gymnasium" in sys.modules)'],
                       env=dict(os.environ, PYTHONPATH=os.path.join(ROOT, 'python')),
                       capture_output=True, text=True, timeout=60)
    assert r.returncode == 0 and r.stdout.strip() == 'False', r.stderr
