"""Training and the offline test loss over e2e_train_* / e2e_test_loss_* (docs/TRAIN.md):

    r = train('set', model='cnn', out='run', epochs=100, batch=32)   # RUN/best.e2e, history.csv
    r = train('set', model='cnn', out='run', epochs=100, resume=True) # after an interruption
    test_loss('run/best.e2e', 'test_set')   # {"loss", "per_output": {...}, "items", "split"}

A run is resumable at every moment: Ctrl-C (or progress returning truthy) stops it cleanly, and
train(..., resume=True) continues after the last completed epoch with the result an
uninterrupted run gives. RUN/loss.png (the loss curves) is redrawn after every epoch."""
import csv
import ctypes as C
import os
import sys
import types

from . import _capi
from ._lib import load
from .atomic import save_figure_atomic
from .data import _Cancellable, _struct
from ._result import last_result
from .errors import check


class _TrainCallback(_Cancellable):
    """_Cancellable (Ctrl-C -> clean cancel) that also takes the engine's per-epoch reports
    (stage "train_epoch", sent once an epoch is committed): it redraws RUN/loss.png and calls
    on_epoch(epoch, epochs, summary). An exception there cannot cross the C callback, so it is
    kept, the run is cancelled and the exception raised afterwards."""

    def __init__(self, progress, run_dir, on_epoch):
        super().__init__(progress)
        self.run_dir, self.on_epoch, self.error = run_dir, on_epoch, None

    def _call(self, user, pr):
        v = pr.contents
        if v.stage != b'train_epoch':
            return super()._call(user, pr)
        if self.interrupted:
            return 1
        try:
            plot_history(self.run_dir)
            if self.on_epoch is not None and self.on_epoch(v.done, v.total, v.message.decode()):
                return 1
        except Exception as e:  # noqa: BLE001 - re-raised after the engine returns
            self.error = e
            return 1
        return 0


def read_history(run_dir):
    """RUN/history.csv as a list of dicts (epoch and best as int, the rest float)."""
    path = os.path.join(os.fspath(run_dir), 'history.csv')
    if not os.path.exists(path):
        return []
    with open(path, newline='') as f:
        rows = list(csv.DictReader(f))
    return [{k: (int(v) if k in ('epoch', 'best') else float(v)) for k, v in row.items()}
            for row in rows]


def plot_history(run_dir, path=None):
    """Draws RUN/loss.png (or `path`): training and validation loss per epoch, the total and each
    output, the best epoch marked. Written atomically; nothing is drawn before the first epoch."""
    rows = read_history(run_dir)
    if not rows:
        return None
    import matplotlib
    matplotlib.use('Agg')
    import matplotlib.pyplot as plt
    path = path or os.path.join(os.fspath(run_dir), 'loss.png')
    outputs = [k[len('val_'):] for k in rows[0] if k.startswith('val_') and k != 'val_loss']
    panels = ['loss'] + outputs
    fig, axes = plt.subplots(1, len(panels), figsize=(4 * len(panels), 3.4), squeeze=False)
    epochs = [r['epoch'] for r in rows]
    best = [r['epoch'] for r in rows if r['best']][-1:]
    for ax, name in zip(axes[0], panels):
        key = 'loss' if name == 'loss' else name
        ax.plot(epochs, [r['train_' + key] for r in rows], marker='.', label='train')
        ax.plot(epochs, [r['val_' + key] for r in rows], marker='.', label='validation')
        if best:
            ax.axvline(best[0], color='grey', linestyle='--', linewidth=1,
                       label='best (epoch %d)' % best[0])
        ax.set_title('MSE' if name == 'loss' else name)
        ax.set_xlabel('epoch')
        if all(r['train_' + key] > 0 and r['val_' + key] > 0 for r in rows):
            ax.set_yscale('log')
        ax.grid(True, alpha=0.3)
    axes[0][0].legend(fontsize=8)
    fig.tight_layout()
    return save_figure_atomic(fig, path)


def train(data, model='cnn', out='run', epochs=100, batch=32, seed=0, threads=0,
          reader_threads=0, resume=False, patience=0, learning_rate=1e-3, clip_norm=0.0,
          max_batches=0, init_from=None, init_all=False, shared_frames=True, pixel_cache=False,
          freeze_features=False, exact_validation=False, progress=None, on_epoch=None):
    """Trains `model` ('cnn', 'cnn_lstm' or a spec text) on the training set `data` into the run
    folder `out`. progress(done, total, message) after every batch (done/total in training and
    validation batches of the run) -> truthy cancels; on_epoch(epoch, epochs, summary) after each
    committed epoch. init_from: a checkpoint whose convolutional layers (with init_all, every
    layer of the same name and shape: a fine-tune) a new run starts from. freeze_features: only
    the head (from the first concat, dense or lstm on) trains; the convolutional feature extractor
    keeps its starting weights. exact_validation: with shared_frames, every augmented window
    validates with its own augmentation (the plain pass's loss) instead of its run's. Ctrl-C cancels cleanly and raises KeyboardInterrupt; the run stays
    resumable. Returns a dict:
    epochs_completed, epochs_run, best_epoch, best_val_loss, stopped_early, finished, resumed,
    train_items, val_items, items_per_s, elapsed_s, best (path), history (one dict per epoch)."""
    lib = load()
    p = _struct(_capi.TrainParams, 'e2e_train_default_params')
    keep = [os.fspath(data).encode(), str(model).encode(), os.fspath(out).encode()]
    p.set_dir, p.model, p.out = keep
    p.epochs, p.batch_size = int(epochs), int(batch)
    p.seed = int(seed) & 0xFFFFFFFFFFFFFFFF
    p.threads, p.reader_threads = int(threads), int(reader_threads)
    p.resume, p.patience = int(bool(resume)), int(patience)
    p.learning_rate, p.clip_norm = float(learning_rate), float(clip_norm)
    p.max_batches = int(max_batches)
    p.shared_frames = int(bool(shared_frames))
    p.pixel_cache = int(bool(pixel_cache))
    if init_from is not None:
        keep.append(os.fspath(init_from).encode())
        p.init_from = keep[-1]
    elif init_all:
        raise ValueError('init_all needs init_from (the checkpoint to fine-tune)')
    p.init_all = int(bool(init_all))
    p.freeze_features = int(bool(freeze_features))
    p.exact_validation = int(bool(exact_validation))
    r = _capi.TrainResult()
    r.struct_size = C.sizeof(r)
    callback = _TrainCallback(progress, os.fspath(out), on_epoch)
    with callback:  # loss.png is redrawn after each committed epoch, so a cancel leaves it current
        p.progress = callback.callback
        status = lib.e2e_train_run(C.byref(p), C.byref(r))
        if callback.error is not None:
            raise callback.error
        check(status)
    result = last_result()
    if not os.path.exists(os.path.join(os.fspath(out), 'loss.png')):
        plot_history(out)  # a finished run resumed after its picture was removed
    result.update(best=os.path.join(os.fspath(out), 'best.e2e'), history=read_history(out))
    return result


def test_loss(checkpoint, data, split='all', batch=64, threads=0, reader_threads=0,
              progress=None):
    """The mean squared error of a checkpoint on a training set's split ('all', 'train' or
    'val'): samples for a CNN, sequences for a sequence model (the paper's Table 2). Returns
    {"loss", "per_output": {name: mse}, "items", "split"}. Ctrl-C cancels (KeyboardInterrupt)."""
    lib = load()
    p = _struct(_capi.TestLossParams, 'e2e_test_loss_default_params')
    split_b = str(split).encode()
    p.split, p.batch_size = split_b, int(batch)
    p.threads, p.reader_threads = int(threads), int(reader_threads)
    r = _capi.TestLossResult()
    r.struct_size = C.sizeof(r)
    with _Cancellable(progress) as cancel:
        p.progress = cancel.callback
        check(lib.e2e_test_loss_run(os.fspath(checkpoint).encode(), os.fspath(data).encode(),
                                    C.byref(p), C.byref(r)))
    return last_result()


class _CallableModule(types.ModuleType):
    """Once this module is imported, `e2edrive.train` names it (the import system sets the
    package attribute), not the function; calling the module calls train() so that
    `e2edrive.train(...)` works either way."""

    def __call__(self, *args, **kwargs):
        return train(*args, **kwargs)


sys.modules[__name__].__class__ = _CallableModule
