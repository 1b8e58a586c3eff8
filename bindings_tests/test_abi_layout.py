"""The ctypes structures of e2edrive._capi against the C headers: a C program generated from the
structures' own field names prints sizeof and offsetof of each as the C compiler lays them out,
and every size and offset must be ctypes'. A field the header lacks fails the compile (named in
its error); one the wrapper lacks shows as a size that differs."""
import ctypes as C
import inspect
import os
import re
import shutil
import subprocess

import pytest

from e2edrive import _capi

ROOT = os.path.join(os.path.dirname(__file__), '..')
TYPEDEF = re.compile(r'typedef struct (\w+) \{\.\.\.\} (\w+);')


def _structures():
    """(ctypes class, C typedef name) for every structure the wrapper mirrors."""
    out = []
    for _, cls in inspect.getmembers(_capi, inspect.isclass):
        if not issubclass(cls, C.Structure) or cls.__module__ != _capi.__name__:
            continue
        m = TYPEDEF.search(inspect.getsource(cls))
        assert m, '%s has no "# typedef struct ... {...} ..._t;" comment naming its C type' % (
            cls.__name__)
        out.append((cls, m.group(2)))
    return out


def test_every_wrapper_structure_names_its_c_type():
    names = [c_name for _, c_name in _structures()]
    assert len(names) >= 30 and len(set(names)) == len(names)


def test_ctypes_layouts_equal_the_c_compilers(tmp_path):
    cc = shutil.which('cc') or shutil.which('gcc')
    if cc is None:
        pytest.fail('no C compiler (cc) to check the ABI layouts with: install build-essential')
    lines = ['#include <stddef.h>', '#include <stdio.h>', '#include "e2e/e2e.h"',
             'int main(void) {']
    expected = []
    for cls, c_name in _structures():
        lines.append('  printf("%s size %%zu\\n", sizeof(%s));' % (c_name, c_name))
        expected.append('%s size %d' % (c_name, C.sizeof(cls)))
        for field in cls._fields_:
            name = field[0]
            lines.append('  printf("%s.%s offset %%zu\\n", offsetof(%s, %s));' %
                         (c_name, name, c_name, name))
            expected.append('%s.%s offset %d' % (c_name, name, getattr(cls, name).offset))
    lines += ['  return 0;', '}']
    src = tmp_path / 'abi_layout.c'
    src.write_text('\n'.join(lines) + '\n')
    exe = tmp_path / 'abi_layout'
    r = subprocess.run([cc, '-std=c99', '-Wall', '-I', os.path.join(ROOT, 'capi', 'include'),
                        str(src), '-o', str(exe)], capture_output=True, text=True)
    assert r.returncode == 0, 'a wrapper field the header lacks?\n' + r.stderr[-3000:]
    got = subprocess.run([str(exe)], capture_output=True, text=True, check=True).stdout.split('\n')
    differ = [(e, g) for e, g in zip(expected, got) if e != g]
    assert not differ, 'ctypes (left) against C (right):\n' + '\n'.join(
        '%s | %s' % pair for pair in differ[:20])
