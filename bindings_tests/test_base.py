import ctypes
import json
import os
import subprocess
import sys

import pytest

import e2edrive
from e2edrive import _lib
from e2edrive.errors import E2EError, check


def test_version_and_abi():
    lib = _lib.load()
    assert lib.e2e_abi_version() == _lib.ABI_VERSION
    assert e2edrive.version().count('.') == 2


def test_error_carries_status_name():
    err = E2EError(-3, 'bad.xodr:12: <road> lacks id')
    assert err.status_name == 'E2E_ERR_FORMAT'
    assert 'bad.xodr:12' in str(err)


def test_wrong_library_path_names_it(tmp_path):
    code = 'import e2edrive; e2edrive.version()'
    env = dict(os.environ, E2E_LIB_PATH=str(tmp_path / 'missing.so'))
    r = subprocess.run([sys.executable, '-c', code], env=env, capture_output=True, text=True)
    assert r.returncode != 0
    assert 'missing.so' in r.stderr


def test_cli_version_json():
    root = os.path.join(os.path.dirname(__file__), '..')
    env = dict(os.environ, PYTHONPATH=os.path.join(root, 'python'))
    r = subprocess.run([sys.executable, '-m', 'e2edrive', 'version', '--json'], env=env,
                       capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    out = json.loads(r.stdout)
    assert out == {'version': e2edrive.version(), 'abi': _lib.ABI_VERSION}
    assert out['abi'] == 2  # ABI 2: the renames of README's table, with ABI 1's names as aliases


def test_openmp_threads_sleep_unless_the_user_says_otherwise():
    # libgomp reads its waiting policy once, when the library is loaded: the package sets
    # passive before that, and leaves a user's own setting alone.
    code = ('import os, e2edrive; e2edrive.version(); from e2edrive import _lib; '
            'print(os.environ.get("OMP_WAIT_POLICY"), _lib.openmp_policy_defaulted)')
    env = {k: v for k, v in os.environ.items() if k not in ('OMP_WAIT_POLICY', 'GOMP_SPINCOUNT')}
    r = subprocess.run([sys.executable, '-c', code], env=env, capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    assert r.stdout.split() == ['passive', 'True']
    r = subprocess.run([sys.executable, '-c', code], env=dict(env, OMP_WAIT_POLICY='active'),
                       capture_output=True, text=True)
    assert r.stdout.split() == ['active', 'False']
    r = subprocess.run([sys.executable, '-c', code], env=dict(env, GOMP_SPINCOUNT='1000'),
                       capture_output=True, text=True)
    assert r.stdout.split() == ['None', 'False']
