"""Atomic writes: readers see the old file or the whole new one, and what a killed writer left
(NAME.tmp.PID...) is removed by the next writer once its process is gone, while a live writer's
temporary and unrelated files stay."""
import os
import subprocess
import sys

from e2edrive.atomic import remove_stale_temporaries, write_text_atomic


def dead_pid():
    p = subprocess.Popen([sys.executable, '-c', 'pass'])
    p.wait()
    return p.pid


def test_a_killed_writers_temporaries_go_and_others_stay(tmp_path):
    target = tmp_path / 'report.md'
    gone = dead_pid()
    stale = [tmp_path / ('report.md.tmp.%d' % gone), tmp_path / ('report.md.tmp.%d.png' % gone)]
    live = tmp_path / ('report.md.tmp.%d' % os.getppid())  # a running process: the test's parent
    other = [tmp_path / 'report.md.tmp.notapid', tmp_path / ('other.md.tmp.%d' % gone)]
    for p in stale + [live] + other:
        p.write_text('partial')
    write_text_atomic(target, 'whole\n')
    assert target.read_text() == 'whole\n'
    assert not any(p.exists() for p in stale)
    assert live.exists() and all(p.exists() for p in other)
    assert remove_stale_temporaries(str(target)) == []


def test_a_kill_mid_write_leaves_the_old_file_whole(tmp_path):
    target = tmp_path / 'data.json'
    write_text_atomic(target, 'old\n')
    # A writer killed after its temporary was written but before the rename.
    code = ('import os, signal; from e2edrive.atomic import write_text_atomic; import e2edrive.atomic as a; '
            'a.os.replace = lambda *x: os.kill(os.getpid(), signal.SIGKILL); '
            'write_text_atomic(%r, "new\\n")' % str(target))
    r = subprocess.run([sys.executable, '-c', code], env=dict(os.environ))
    assert r.returncode == -9
    assert target.read_text() == 'old\n'
    left = [p for p in os.listdir(tmp_path) if p.startswith('data.json.tmp.')]
    assert len(left) == 1  # what the kill left behind...
    write_text_atomic(target, 'newer\n')
    assert target.read_text() == 'newer\n'
    assert not [p for p in os.listdir(tmp_path) if p.startswith('data.json.tmp.')]  # ...is gone
