"""select_epoch(): which of a training run's epochs drives best, by closed loop in a town the
model was trained in (never the test town). The validation loss does not pick the epoch that
drives: in results/multitown the keyframe CNN-LSTM's epochs 4 and 5 had lower validation losses
than its epoch 3 and completed 1 of 10 routes in both towns where epoch 3 completed 6 of town1's
and 3 of town2's (Codevilla et al., ECCV 2018, found the same in CARLA).

Every RUN/epochs/epoch_NNN.e2e is evaluated on TOWN's route (RUN/selection/epoch_NNN/, the
evaluate files); the epoch with the highest mean route completion wins (then more completions,
then the higher driving score, then the earlier epoch). RUN/selection.json holds every epoch's
figures and the choice, RUN/selected.e2e a copy of the chosen checkpoint, both written
atomically. An epoch whose evaluation.json exists is not driven again, so an interrupted
selection resumes where it stopped; other settings into the same RUN/selection are refused."""
import json
import os
import re
import shutil

from .atomic import remove_stale_temporaries, write_text_atomic
from .evaluate import evaluate

_EPOCH = re.compile(r'^epoch_(\d+)\.e2e$')


def _epochs(run_dir):
    folder = os.path.join(run_dir, 'epochs')
    if not os.path.isdir(folder):
        raise FileNotFoundError('%s: no epochs/ folder (a run of ./e2e train keeps one checkpoint '
                                'per epoch there)' % run_dir)
    found = sorted((int(m.group(1)), os.path.join(folder, name))
                   for name in os.listdir(folder) for m in [_EPOCH.match(name)] if m)
    if not found:
        raise FileNotFoundError('%s: no epoch_NNN.e2e checkpoint' % folder)
    return found


def _rank(entry):
    return (entry['route_completion_mean'], entry['completions'], entry['driving_score_mean'],
            -entry['epoch'])


def select_epoch(run_dir, town='town1', route='default', runs=10, vehicles=-1, seed=0,
                 sequence_interval=3, brake_threshold=0.4, model_threads=0, time_limit_s=0.0,
                 progress=None):
    """Evaluates every epoch of RUN on `town` and returns the selection dict that
    RUN/selection.json holds: {"settings", "epochs": [{"epoch", "checkpoint", "completions",
    "route_completion_mean", "route_completion_std", "failures_per_run", "driving_score_mean"}],
    "selected_epoch", "selected"}. progress(done, total, message) as evaluate's, per epoch."""
    run_dir = os.fspath(run_dir)
    settings = {'town': str(town), 'route': route, 'runs': int(runs), 'vehicles': int(vehicles),
                'seed': int(seed), 'sequence_interval': int(sequence_interval),
                'brake_threshold': float(brake_threshold), 'time_limit_s': float(time_limit_s)}
    folder = os.path.join(run_dir, 'selection')
    os.makedirs(folder, exist_ok=True)
    settings_path = os.path.join(folder, 'settings.json')
    if os.path.exists(settings_path):
        with open(settings_path) as f:
            before = json.load(f)
        if before != settings:
            diff = sorted(k for k in set(before) | set(settings) if before.get(k) != settings.get(k))
            raise ValueError('%s holds a selection with other settings (%s); remove it or give '
                             'the same settings' % (folder, ', '.join(diff)))
    else:
        write_text_atomic(settings_path, json.dumps(settings, indent=1))
    entries = []
    for epoch, checkpoint in _epochs(run_dir):
        out = os.path.join(folder, 'epoch_%03d' % epoch)
        done = os.path.join(out, 'evaluation.json')
        if os.path.exists(done):
            with open(done) as f:
                result = json.load(f)
        else:
            result = evaluate(checkpoint, town=town, route=route, runs=runs, vehicles=vehicles,
                              seed=seed, sequence_interval=sequence_interval,
                              brake_threshold=brake_threshold, model_threads=model_threads,
                              time_limit_s=time_limit_s, progress=progress, out=out)
        s = result['summary']
        entries.append({'epoch': epoch, 'checkpoint': os.path.relpath(checkpoint, run_dir),
                        'completions': s['completions'],
                        'route_completion_mean': s['route_completion_mean'],
                        'route_completion_std': s['route_completion_std'],
                        'failures_per_run': s['failures_per_run'],
                        'driving_score_mean': s['driving_score_mean']})
    best = max(entries, key=_rank)
    selected = os.path.join(run_dir, 'selected.e2e')
    remove_stale_temporaries(selected)
    tmp = '%s.tmp.%d' % (selected, os.getpid())
    shutil.copyfile(os.path.join(run_dir, best['checkpoint']), tmp)
    with open(tmp, 'rb') as f:
        os.fsync(f.fileno())
    os.replace(tmp, selected)
    selection = {'settings': settings, 'epochs': entries, 'selected_epoch': best['epoch'],
                 'selected': 'selected.e2e'}
    write_text_atomic(os.path.join(run_dir, 'selection.json'), json.dumps(selection, indent=1))
    return selection
