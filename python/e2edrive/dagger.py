"""dagger(): dataset aggregation (Ross, Gordon and Bagnell, 2011) around the recorder, prepare and
the trainer, in one resumable loop (./e2e dagger, docs/DAGGER.md):

    report = dagger(['run/best.e2e'], out='dagger', rounds=3)

Round 0 is the trained model as given. Each round r = 1..N, for each model on its own:
  1. collect: in the training town the current model drives (collect(learner=...)), the expert's
     command taking over at each step with probability beta_r (schedule(r); by default
     expert_share * share_decay ** (r - 1)); the expert labels every frame, the three cameras are
     recorded, episodes end as evaluation ends them (off route, stuck)    OUT/<model>/round_r/recording
     (and in each of extra_towns the same way          OUT/<model>/round_r/recording_<k>_<town>)
  2. aggregate: the model's own training recording and every round's recording so far, as one
     recording of links (no copies)                                   OUT/<model>/round_r/aggregate
  3. prepare it with the options of the model's own training set (side cameras, augmentation,
     balance, split, sequences)                                        OUT/<model>/round_r/set
  4. fine-tune: every weight from the round before (train(init_from=..., init_all=True)), a fixed
     number of epochs, the best-validation epoch kept                 OUT/<model>/round_r/run
  5. evaluate it on the unseen town's route (the paper's protocol) and in the training town
                                                                       OUT/<model>/round_r/eval_<town>
Then OUT/report.md (a table per round), OUT/report.json ({"rounds": [{"round", "observations",
"cnn", "cnn_lstm", ...}]}) and OUT/completion.png (completion against rounds).

Each stage is deterministic for a given configuration and thread count and leaves a marker that
a rerun finds (collect resumes by episode, training by epoch, prepare and evaluation write their
results last), so an interrupted round resumed gives the same result as an uninterrupted one.
OUT/dagger.json holds the configuration; rerunning into OUT with another one is refused."""
import json
import os
import shutil
import tempfile
import time

from .atomic import save_figure_atomic, write_text_atomic
from .data import _PREPARE_FIELDS, PAPER_WEATHERS, collect, prepare
from .evaluate import evaluate
from .reproduce import _folder_name

# The loop's settings and their defaults (docs/DAGGER.md says why these values).
DEFAULTS = dict(
    rounds=3,
    observations=6000,       # recorded frames per round and model
    expert_share=0.5,        # beta of round 1: the first round after behaviour cloning
    share_decay=0.5,         # beta_r = expert_share * share_decay ** (r - 1)
    epochs=2,                # fine-tuning epochs per round
    learning_rate=3e-4,      # Adam, fresh each round: a third of the paper's 1e-3
    max_batches=0,           # per epoch and split (0: the whole aggregate)
    town='town1',            # where the learner drives and is corrected
    # More towns where the learner drives each round (extra_observations frames in each), so
    # that its corrected states come from the towns its training data came from (a model
    # trained on town1 and generated towns, corrected in town1 only, learned town1).
    extra_towns=[], extra_observations=0,
    test_town='town2',       # the unseen town of the evaluation
    runs=10, test_vehicles=15, train_vehicles=20,
    vehicles=[0, 20],        # traffic settings of the recorded episodes
    weathers=list(PAPER_WEATHERS),
    noise=0.0,               # the learner's own drift is the disturbance
    recovery=0.2,
    episode_frames=400,
    frame_stride=0,          # 0: the training recording's
    brake_threshold=0.4,
    # Fine-tune the head only: the convolutional layers keep the start checkpoint's weights (as a
    # head trained with train --freeze-features was; the whole model overfitted them there).
    freeze_features=False,
    time_limit_s=0.0,        # per evaluation run (0: the benchmark's own, from the route)
    seed=0,
)
MODELS = ('cnn', 'cnn_lstm')
# Settings added after runs were made, with the value those runs had.
_ADDED_SETTINGS = {'freeze_features': False, 'extra_towns': [], 'extra_observations': 0}


class ConfigMismatch(ValueError):
    """OUT holds another DAgger run."""


class DaggerError(ValueError):
    """A start checkpoint or its training set is missing or unusable."""


def _read_json(path):
    with open(path) as f:
        return json.load(f)


def model_kind(checkpoint):
    """'cnn' for a model of one frame, 'cnn_lstm' for a sequence model."""
    from .model import Model
    with Model.load(checkpoint) as m:
        return 'cnn_lstm' if m.sequence_length > 1 else 'cnn'


def training_set_of(checkpoint, data=None):
    """The training set a checkpoint was trained on: `data`, or the set_dir in RUN/train.json
    beside it. Returns (set_dir, set_json, recording): the recording found as the engine finds it
    (`source` relative to the set first, then `source_absolute`)."""
    if data is None:
        run_json = os.path.join(os.path.dirname(os.path.abspath(checkpoint)), 'train.json')
        if not os.path.exists(run_json):
            raise DaggerError('%s: no train.json beside the checkpoint to name its training set; '
                              'give the set with data=' % checkpoint)
        data = _read_json(run_json).get('set_dir')
        if not isinstance(data, str) or not data:
            raise DaggerError('%s names no set_dir; give the set with data=' % run_json)
    set_json = os.path.join(os.fspath(data), 'set.json')
    if not os.path.exists(set_json):
        raise DaggerError('%s: the training set of %s is not there (no set.json); collect and '
                          'prepare it again or name it with data=' % (data, checkpoint))
    info = _read_json(set_json)
    candidates = []
    if info.get('source'):
        candidates.append(os.path.normpath(os.path.join(os.fspath(data), info['source'])))
    if info.get('source_absolute'):
        candidates.append(info['source_absolute'])
    for source in candidates:
        if os.path.isdir(source):
            return os.fspath(data), info, source
    raise DaggerError('the recording of training set %s is not there (%s)'
                      % (data, ' nor '.join(candidates) or 'set.json names none'))


def default_schedule(config):
    """beta_r = expert_share * share_decay ** (r - 1): the expert's share of the driving."""
    return lambda r: config['expert_share'] * config['share_decay'] ** (r - 1)


def aggregate(recordings, out):
    """One recording of links to every episode of `recordings` ([(prefix, folder), ...]), episode
    names prefixed so that they stay apart; built in a temporary folder and renamed, so `out` is
    whole or absent. Returns the number of episodes."""
    if os.path.isdir(out):
        return sum(1 for n in os.listdir(out) if not n.startswith('.'))
    parent, name = os.path.split(os.path.abspath(out))
    os.makedirs(parent, exist_ok=True)
    for stale in os.listdir(parent):  # what a killed run left
        if stale.startswith(name + '.tmp.'):
            shutil.rmtree(os.path.join(parent, stale), ignore_errors=True)
    tmp = tempfile.mkdtemp(prefix=name + '.tmp.', dir=parent)
    count = 0
    for prefix, folder in recordings:
        for name in sorted(os.listdir(folder)):
            source = os.path.join(folder, name)
            if name.startswith('.') or not os.path.isfile(os.path.join(source, 'meta.json')):
                continue
            os.symlink(os.path.relpath(os.path.realpath(source), os.path.realpath(tmp)),
                       os.path.join(tmp, '%s_%s' % (prefix, name)))
            count += 1
    os.replace(tmp, out)
    return count


def _episode_metas(recording):
    """The meta.json of every episode of a (possibly aggregated) recording, in name order."""
    for name in sorted(os.listdir(recording)):
        meta = os.path.join(recording, name, 'meta.json')
        if not name.startswith('.') and os.path.isfile(meta):
            yield _read_json(meta)


def _observations(recording):
    """Recorded frames of a recording: its episodes' meta.json frames."""
    return sum(int(m.get('frames', 0)) for m in _episode_metas(recording))


def _learner_share_of(recordings):
    """The share of the recordings' frames the learner drove (episodes weighted by frames)."""
    metas = [m for recording in recordings for m in _episode_metas(recording)]
    frames = sum(int(m.get('frames', 0)) for m in metas)
    driven = sum(float(m.get('learner_share', 0.0)) * int(m.get('frames', 0)) for m in metas)
    return driven / frames if frames else 0.0


def _strip(evaluation):
    """An evaluation without its trajectories (they stay in its own evaluation.json)."""
    runs = [{k: v for k, v in r.items() if k != 'trajectory'} for r in evaluation['runs']]
    return {'runs': runs, 'summary': evaluation['summary']}


class Dagger:
    """The loop's stages for one model; run() is the default schedule, and each stage may be
    called on its own (a variant: another schedule, another agent, more epochs per round)."""

    def __init__(self, checkpoint, out, config, data=None, jobs=0, threads=0, log=None,
                 make_bar=None, schedule=None):
        self.start = os.fspath(checkpoint)
        self.kind = model_kind(self.start)
        self.set_dir, self.set_info, self.base_recording = training_set_of(self.start, data)
        self.out, self.config = os.path.join(os.fspath(out), self.kind), config
        self.jobs, self.threads = int(jobs), int(threads)
        self.log = log or (lambda line: None)
        self.make_bar = make_bar
        self.schedule = schedule or default_schedule(config)
        options = dict(self.set_info.get('options', {}))
        # The set's own preparation options (set.json), as prepare() takes them; how it ran (threads,
        # skip_bad) is this loop's to choose.
        self.prepare_options = {k: v for k, v in options.items()
                                if k in _PREPARE_FIELDS and k not in ('threads', 'skip_bad')}
        self.frame_stride = int(config['frame_stride']) or self._recorded_stride()
        # A sequence model's frames are the set's interval of recorded frames apart, in steps.
        self.interval = int(options.get('sequence_interval', 3)) * self.frame_stride

    def _recorded_stride(self):
        return next((int(m.get('frame_stride', 1)) for m in _episode_metas(self.base_recording)), 1)

    def path(self, r, *parts):
        return os.path.join(self.out, 'round_%d' % r, *parts)

    def checkpoint(self, r):
        """The model after round r (round 0: the start checkpoint)."""
        return self.start if r == 0 else self.path(r, 'run', 'best.e2e')

    def _timed(self, r, label, fn, **kwargs):
        self.log('== %s round %d: %s' % (self.kind, r, label))
        bar = self.make_bar('%s r%d %s' % (self.kind, r, label)) if self.make_bar else None
        start = time.monotonic()
        try:
            return fn(progress=bar, **kwargs)
        finally:
            if bar is not None:
                bar.finish()
            self._add_time(r, label, time.monotonic() - start)

    def _add_time(self, r, label, seconds):
        """Wall time per stage, summed over the sessions a round took (OUT/.../times.json)."""
        os.makedirs(self.path(r), exist_ok=True)
        path = self.path(r, 'times.json')
        times = _read_json(path) if os.path.exists(path) else {}
        times[label] = round(times.get(label, 0.0) + seconds, 1)
        write_text_atomic(path, json.dumps(times, indent=1))

    def recordings(self, r):
        """Round r's recordings: [(aggregate prefix, town, folder, observations)], the training
        town's first (OUT/.../round_r/recording, as before extra towns existed)."""
        c = self.config
        out = [('r%d' % r, c['town'], self.path(r, 'recording'), c['observations'])]
        for k, town in enumerate(c['extra_towns'], start=1):
            name = '%d_%s' % (k, _folder_name(town))
            out.append(('r%d_%s' % (r, name), town, self.path(r, 'recording_' + name),
                        c['extra_observations']))
        return out

    def collect(self, r):
        """The learner of round r - 1 drives with the expert's share beta_r in the training town
        (and each extra town); returns the result, observations and episodes summed."""
        c = self.config
        beta = float(self.schedule(r))
        if not 0.0 <= beta <= 1.0:
            raise ValueError('the schedule gave an expert share of %r for round %d; it must be '
                             'in [0, 1]' % (beta, r))
        result = {'observations': 0, 'episodes': 0}
        for k, (_, town, folder, observations) in enumerate(self.recordings(r)):
            label = 'collect' if k == 0 else 'collect in %s' % town
            part = self._timed(r, label, collect, out=folder, town=town,
                               observations=observations, weathers=c['weathers'],
                               vehicles=c['vehicles'], noise=c['noise'], recovery=c['recovery'],
                               seed=c['seed'] * 1000 + r + 100 * k, jobs=self.jobs,
                               frame_stride=self.frame_stride,
                               episode_frames=c['episode_frames'],
                               learner=self.checkpoint(r - 1), expert_share=beta,
                               learner_sequence_interval=self.interval,
                               learner_brake_threshold=c['brake_threshold'])
            result['observations'] += part['observations']
            result['episodes'] += part['episodes']
        result['expert_share'] = beta
        return result

    def aggregate(self, r):
        """The training recording and rounds 1..r as one recording of links."""
        sources = [('base', self.base_recording)] + [
            (prefix, folder) for k in range(1, r + 1) for prefix, _, folder, _ in
            self.recordings(k)]
        return aggregate(sources, self.path(r, 'aggregate'))

    def prepare(self, r):
        out = self.path(r, 'set')
        if os.path.exists(os.path.join(out, 'set.json')):  # written last: the set is whole
            return _read_json(os.path.join(out, 'set.json'))['summary']
        def run(progress=None):  # prepare reports no progress
            return prepare(self.path(r, 'aggregate'), out, threads=self.threads,
                           **self.prepare_options)
        return self._timed(r, 'prepare', run)

    def fine_tune(self, r):
        from .model import Model
        from .train import train
        c = self.config
        run = self.path(r, 'run')
        with Model.load(self.checkpoint(r - 1)) as m:
            spec = m.spec
        return self._timed(r, 'fine-tune (%d epochs)' % c['epochs'], train,
                           data=self.path(r, 'set'), model=spec,
                           out=run, epochs=c['epochs'], seed=c['seed'] + r,
                           threads=self.threads, learning_rate=c['learning_rate'],
                           max_batches=c['max_batches'], init_from=self.checkpoint(r - 1),
                           init_all=True, freeze_features=bool(c['freeze_features']),
                           resume=os.path.exists(os.path.join(run, 'train.json')))

    def evaluate(self, r, town):
        c = self.config
        out = self.path(r, 'eval_%s' % town)
        done = os.path.join(out, 'evaluation.json')
        if os.path.exists(done):  # written last, atomically
            return _read_json(done)
        vehicles = c['test_vehicles'] if town == c['test_town'] else c['train_vehicles']
        return self._timed(r, 'evaluate in %s' % town, evaluate, agent=self.checkpoint(r),
                           town=town, route='default', runs=c['runs'], vehicles=vehicles,
                           seed=c['seed'], weathers=c['weathers'],
                           time_limit_s=c['time_limit_s'], brake_threshold=c['brake_threshold'],
                           sequence_interval=self.interval, model_threads=self.threads, out=out)

    def round(self, r):
        """Runs (or resumes) round r and returns its entry; round 0 only evaluates the start."""
        done = self.path(r, 'round.json')
        if os.path.exists(done):
            return _read_json(done)
        entry = {'round': r}
        if r == 0:
            entry['observations'] = _observations(self.base_recording)
            entry['expert_share'] = None
        else:
            collected = self.collect(r)
            self.aggregate(r)
            entry['set'] = self.prepare(r)
            trained = self.fine_tune(r)
            entry['observations'] = _observations(self.path(r, 'aggregate'))
            entry['recorded'] = collected['observations']
            entry['expert_share'] = collected['expert_share']
            entry['learner_share'] = _learner_share_of(
                [folder for _, _, folder, _ in self.recordings(r)])
            entry['training'] = {k: trained[k] for k in ('epochs_completed', 'best_epoch',
                                                         'best_val_loss', 'train_items',
                                                         'val_items')}
        c = self.config
        entry['test'] = _strip(self.evaluate(r, c['test_town']))
        entry['training_town'] = _strip(self.evaluate(r, c['town']))
        times = self.path(r, 'times.json')
        entry['wall_s'] = round(sum(_read_json(times).values()), 1) if os.path.exists(times) \
            else 0.0
        entry['checkpoint'] = os.path.abspath(self.checkpoint(r))
        write_text_atomic(done, json.dumps(entry, indent=1))
        return entry


def make_config(**overrides):
    config = dict(DEFAULTS)
    for key, value in overrides.items():
        if key not in config:
            raise ValueError('unknown dagger setting %r' % key)
        if value is not None:
            config[key] = list(value) if isinstance(value, tuple) else value
    for key in ('rounds', 'observations', 'epochs', 'runs', 'episode_frames'):
        if int(config[key]) < 1:
            raise ValueError('%s must be at least 1, got %r' % (key, config[key]))
    config['extra_towns'] = [str(t) for t in config['extra_towns']]
    towns = [str(config['town'])] + config['extra_towns']
    if len(set(towns)) != len(towns):
        raise ValueError('a town is named twice: %s' % ', '.join(towns))
    if config['extra_towns'] and int(config['extra_observations']) < 1:
        raise ValueError('extra_observations must be at least 1 with extra towns, got %r'
                         % config['extra_observations'])
    for key in ('expert_share', 'share_decay'):
        if not 0.0 <= float(config[key]) <= 1.0:
            raise ValueError('%s must be in [0, 1], got %r' % (key, config[key]))
    if not float(config['learning_rate']) > 0:
        raise ValueError('learning_rate must be positive, got %r' % config['learning_rate'])
    return config


def _check_out(out, identity):
    path = os.path.join(out, 'dagger.json')
    if os.path.exists(path):
        old = _read_json(path).get('config')
        if isinstance(old, dict):  # settings added since, with the value runs before them had
            old = dict(_ADDED_SETTINGS, **old)
        if old != identity:
            diff = sorted(k for k in set(old or {}) | set(identity)
                          if (old or {}).get(k) != identity.get(k))
            raise ConfigMismatch('%s holds a DAgger run with other settings (%s); use another '
                                 '--out or the same settings' % (out, ', '.join(diff)))
    else:
        write_text_atomic(path, json.dumps({'config': identity}, indent=1))


def dagger(init, out='dagger', data=None, jobs=0, threads=0, log=None, make_bar=None,
           schedule=None, **settings):
    """Runs (or resumes) DAgger from the checkpoints `init` (one path or a list: a CNN, a CNN-LSTM
    or both, each on its own) into `out`; returns the report dict (report.json). data: the
    training set the checkpoints were trained on (default: RUN/train.json's). schedule(r) ->
    the expert's share of round r (default expert_share * share_decay ** (r - 1)); settings as
    DEFAULTS. A schedule other than the default is not part of the stored configuration."""
    inits = [init] if isinstance(init, (str, os.PathLike)) else list(init)
    if not inits:
        raise DaggerError('no start checkpoint')
    for path in inits:
        if not os.path.isfile(path):
            raise DaggerError('%s: no such checkpoint' % path)
    config = make_config(**settings)
    os.makedirs(out, exist_ok=True)
    loops = [Dagger(p, out, config, data=data, jobs=jobs, threads=threads, log=log,
                    make_bar=make_bar, schedule=schedule) for p in inits]
    kinds = [d.kind for d in loops]
    if len(set(kinds)) != len(kinds):
        raise DaggerError('two start checkpoints of the same kind (%s); give at most one CNN and '
                          'one CNN-LSTM' % ', '.join(kinds))
    # rounds is left out: a finished run may be extended by more rounds.
    identity = dict({k: v for k, v in config.items() if k != 'rounds'},
                    init={d.kind: os.path.abspath(d.start) for d in loops},
                    data={d.kind: os.path.abspath(d.set_dir) for d in loops},
                    custom_schedule=schedule is not None)
    _check_out(out, identity)
    entries = {d.kind: [] for d in loops}
    for r in range(config['rounds'] + 1):
        for d in loops:
            entries[d.kind].append(d.round(r))
        # After every round, so that a long run's report is current when it stops.
        report = report_dict(config, entries)
        write_text_atomic(os.path.join(out, 'report.json'), json.dumps(report, indent=1))
        write_text_atomic(os.path.join(out, 'report.md'), report_markdown(report))
        plot_rounds(report, os.path.join(out, 'completion.png'))
    return report


def report_dict(config, entries):
    """{"config", "rounds": [{"round", "observations", "cnn", "cnn_lstm", ...}]}: each model's
    entry is its `evaluate` result (runs, summary) in the unseen town; "observations" the frames
    each model was trained on by then ({model: n}); "training_town" the evaluation in the training
    town, "models" each model's round details (beta, learner share, training, wall time)."""
    rounds = []
    count = max(len(e) for e in entries.values())
    for r in range(count):
        row = {'round': r, 'observations': {}, 'training_town': {}, 'models': {}}
        for kind, es in entries.items():
            e = es[r]
            row[kind] = e['test']
            row['training_town'][kind] = e['training_town']
            row['observations'][kind] = e['observations']
            row['models'][kind] = {k: v for k, v in e.items()
                                   if k not in ('test', 'training_town')}
        rounds.append(row)
    return {'config': config, 'rounds': rounds}


def report_markdown(report):
    c = report['config']
    names = {'cnn': 'CNN', 'cnn_lstm': 'CNN-LSTM'}
    done = len(report['rounds']) - 1
    lines = ['# DAgger: %d of %d round(s) in %s, evaluated in the unseen %s' % (
                 done, c['rounds'], c['town'], c['test_town']), '',
             'Each round the model drives %s (the expert taking over each step with probability '
             'beta), %d frames are recorded%s and labelled by the expert, aggregated with all '
             'earlier data, prepared as the training set was, and the model is fine-tuned for '
             '%d epoch(s) at learning rate %g. Evaluation: the default route, %d runs, %d '
             'vehicles, %s. Settings in report.json.' % (
                 c['town'], c['observations'],
                 ' (and %d in each of %s)' % (c['extra_observations'], ', '.join(c['extra_towns']))
                 if c.get('extra_towns') else '',
                 c['epochs'], c['learning_rate'], c['runs'],
                 c['test_vehicles'], ', '.join(c['weathers'])), '']
    kinds = [k for k in MODELS if k in report['rounds'][0]]
    for kind in kinds:
        lines += ['## %s' % names[kind], '',
                  '| Round | beta | Observations | Completions | Avg. completion | Minor | '
                  'Moderate | Severe | Catastrophic | Driving score | %s completion | Wall time '
                  '(min) |' % c['town'],
                  '| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |']
        for row in report['rounds']:
            s, m = row[kind]['summary'], row['models'][kind]
            t = row['training_town'][kind]['summary']
            f = s['failures_per_run']
            beta = m.get('expert_share')
            lines.append('| %d | %s | %d | %d/%d | %.0f%% +/- %.0f | %.2f | %.2f | %.2f | %.2f | '
                         '%.3f | %d/%d, %.0f%% | %.1f |' % (
                             row['round'], '-' if beta is None else '%.3g' % beta,
                             m['observations'], s['completions'], s['runs'],
                             100 * s['route_completion_mean'], 100 * s['route_completion_std'],
                             f['minor'], f['moderate'], f['severe'], f['catastrophic'],
                             s['driving_score_mean'], t['completions'], t['runs'],
                             100 * t['route_completion_mean'], m.get('wall_s', 0.0) / 60.0))
        lines.append('')
    lines += ['Completion against rounds: [completion.png](completion.png). Per round and model: '
              '`<model>/round_<r>/eval_<town>/report.md` (runs, trajectories, video), '
              '`<model>/round_<r>/run/` (history, checkpoints).', '']
    return '\n'.join(lines)


def plot_rounds(report, path):
    """Average route completion (and completions) against rounds, per model and town."""
    import matplotlib
    matplotlib.use('Agg')
    import matplotlib.pyplot as plt
    rounds = [row['round'] for row in report['rounds']]
    kinds = [k for k in MODELS if k in report['rounds'][0]]
    fig, ax = plt.subplots(figsize=(6, 3.6))
    for kind in kinds:
        for where, style in (('test', '-'), ('training_town', '--')):
            values = [100 * (row[kind] if where == 'test' else row['training_town'][kind])
                      ['summary']['route_completion_mean'] for row in report['rounds']]
            town = report['config']['test_town' if where == 'test' else 'town']
            ax.plot(rounds, values, style, marker='o', label='%s, %s' % (kind, town))
    ax.set_xlabel('DAgger round')
    ax.set_ylabel('average route completion (%)')
    ax.set_ylim(0, 100)
    ax.set_xticks(rounds)
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    return save_figure_atomic(fig, path)
