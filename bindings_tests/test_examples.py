"""Every Python example under examples/python runs (with small arguments) and prints what it
promises, so that the examples cannot rot."""
import os
import subprocess
import sys

ROOT = os.path.normpath(os.path.join(os.path.dirname(__file__), '..'))
EXAMPLES = os.path.join(ROOT, 'examples', 'python')


def run(name, *args):
    r = subprocess.run([sys.executable, os.path.join(EXAMPLES, name)] + [str(a) for a in args],
                       capture_output=True, text=True, timeout=600)
    assert r.returncode == 0, r.stderr[-2000:]
    return r.stdout


def test_every_example_has_a_test():
    tested = {'vecenv_loop.py', 'train_from_python.py', 'evaluate_checkpoint.py',
              'dagger_schedule.py'}  # the last in test_dagger.py
    assert set(n for n in os.listdir(EXAMPLES) if n.endswith('.py')) == tested


def test_vecenv_loop():
    out = run('vecenv_loop.py', 2, 300)
    assert out.startswith('2 envs x 300 steps:') and 'env-steps/s' in out


def test_training_from_python_lowers_the_loss_and_the_checkpoint_evaluates(tmp_path):
    out = run('train_from_python.py', tmp_path, 20)
    last = out.strip().splitlines()[-1]
    first5, last5 = (float(last.split()[i].rstrip(',;')) for i in (3, 6))
    assert last5 < first5, out
    out = run('evaluate_checkpoint.py', tmp_path / 'model.e2e', 1, 3.0)
    lines = out.strip().splitlines()
    assert lines[0].startswith('autopilot') and lines[1].startswith('model.e2e')
    assert all('driving score' in line for line in lines)
