"""./e2e demo runs through and writes the paper-style report."""
import json
import os
import subprocess
import sys

ROOT = os.path.normpath(os.path.join(os.path.dirname(__file__), '..'))


def test_demo_writes_report_with_paper_tables(tmp_path):
    env = dict(os.environ, PYTHONPATH=os.path.join(ROOT, 'python'))
    r = subprocess.run([sys.executable, '-m', 'e2edrive', 'demo', '--runs', '1', '--out',
                        str(tmp_path)], env=env, capture_output=True, text=True, timeout=600)
    assert r.returncode == 0, r.stderr
    report = (tmp_path / 'report.md').read_text()
    assert 'CNN-LSTM (paper) | 5/10 | 81% +/- 9' in report
    assert 'Autopilot (ours, town2)' in report
    data = json.loads((tmp_path / 'report.json').read_text())
    assert data['autopilot']['summary']['runs'] == 1
    assert (tmp_path / 'town1.png').read_bytes()[:4] == b'\x89PNG'
    assert not [p for p in os.listdir(tmp_path) if '.tmp.' in p]


def test_demo_rejects_bad_runs():
    env = dict(os.environ, PYTHONPATH=os.path.join(ROOT, 'python'))
    r = subprocess.run([sys.executable, '-m', 'e2edrive', 'demo', '--runs', '0'], env=env,
                       capture_output=True, text=True)
    assert r.returncode == 2 and '--runs' in r.stderr
