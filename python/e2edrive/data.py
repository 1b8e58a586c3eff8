"""Driving data over the e2e_collect_* / e2e_data_* / e2e_prepare_* / e2e_dataset_* C functions:

    collect(out='rec', town='town1', observations=2000, jobs=4, progress=bar)   # a campaign
    stats('rec')                     # what a recording holds, as a dict
    prepare('rec', out='set')        # the paper's training set (an index over rec's images)
    with Dataset('set', split='train', batch_size=32) as ds:
        images, measurements, hlc, targets, epoch = ds.next()   # numpy arrays

A campaign can be interrupted (Ctrl-C, a kill) and rerun with the same arguments: complete episodes
are kept, unfinished ones are recorded again."""
import ctypes as C
import json
import signal
import threading

from . import _capi
from ._handle import Handle
from ._lib import load
from ._result import last_result
from .errors import check

PAPER_WEATHERS = ('ClearNoon', 'CloudyNoon', 'ClearSunset', 'CloudySunset')


def _struct(cls, default_fn):
    v = cls()
    v.struct_size = C.sizeof(cls)
    check(getattr(load(), default_fn)(C.byref(v)))
    return v


class _Cancellable:
    """A C progress callback around progress(done, total, message) -> truthy to cancel, with Ctrl-C
    turned into a clean cancel: while the engine works, SIGINT only sets a flag (Python runs the
    handler in the callback, where an exception could not propagate), and the callback answers
    non-zero so the engine stops, removes what is incomplete and returns."""

    def __init__(self, progress):
        self.progress, self.interrupted, self._old = progress, False, None
        self.callback = _capi.PROGRESS_FN(self._call)

    def _call(self, _user, pr):
        if self.interrupted:
            return 1
        if self.progress is None:
            return 0
        v = pr.contents
        return 1 if self.progress(v.done, v.total, v.message.decode()) else 0

    def _on_sigint(self, _signum, _frame):
        self.interrupted = True

    def __enter__(self):
        if threading.current_thread() is threading.main_thread():
            self._old = signal.signal(signal.SIGINT, self._on_sigint)
        return self

    def __exit__(self, *exc):
        if self._old is not None:
            signal.signal(signal.SIGINT, self._old)
        if self.interrupted:  # the engine's "cancelled" error, or none if it had just finished
            raise KeyboardInterrupt


def _json_out(fn, *args, first_cap=1 << 16):
    """Calls the job fn(*args, buf, cap, needed) once and parses its JSON: when the buffer was
    short the job's text is read from e2e_last_result (the job is not run again)."""
    needed = C.c_size_t()
    buf = C.create_string_buffer(first_cap)
    status = fn(*args, buf, len(buf), C.byref(needed))
    if status == -4:  # E2E_ERR_BUFFER_TOO_SMALL: the job ran, its text is the last result
        return last_result()
    check(status)
    return json.loads(buf.value.decode())


def collect(out, town='town1', observations=1000, weathers=PAPER_WEATHERS, vehicles=(0, 20),
            noise=0.2, recovery=0.2, seed=0, jobs=0, frame_stride=1, episode_frames=400,
            route_length_m=0.0, png_threads=0, png_compression=1, shadow_map_size=-1,
            smooth_stops=False, learner=None, expert_share=0.0, learner_sequence_interval=3,
            learner_brake_threshold=0.4, progress=None):
    """Records (or resumes) a campaign into `out`. Returns a dict with episodes, observations,
    recorded_episodes, recorded_observations, kept_episodes, removed_temporaries, elapsed_s,
    obs_per_s. progress(done, total, message) is called from this thread about 4 times a second.
    learner: a checkpoint that drives instead of the expert (DAgger), the expert's command taking
    over with probability expert_share at each step; the expert labels every frame."""
    lib = load()
    p = _struct(_capi.CollectParams, 'e2e_collect_default_params')
    keep = [str(town).encode(), str(out).encode(), ','.join(weathers).encode(),
            ','.join(str(int(v)) for v in vehicles).encode()]
    p.town, p.out, p.weathers, p.vehicles = keep
    p.observations = int(observations)
    p.noise_share, p.recovery_share = float(noise), float(recovery)
    p.seed = int(seed) & 0xFFFFFFFFFFFFFFFF
    p.jobs, p.frame_stride, p.episode_frames = int(jobs), int(frame_stride), int(episode_frames)
    p.route_length_m = float(route_length_m)
    p.png_threads, p.png_compression = int(png_threads), int(png_compression)
    p.shadow_map_size = int(shadow_map_size)
    p.smooth_stops = int(bool(smooth_stops))
    if learner is not None:
        keep.append(str(learner).encode())
        p.learner = keep[-1]
    p.expert_share = float(expert_share)
    p.learner_sequence_interval = int(learner_sequence_interval)
    p.learner_brake_threshold = float(learner_brake_threshold)
    r = _capi.CollectResult()
    r.struct_size = C.sizeof(r)
    with _Cancellable(progress) as cancel:
        p.progress = cancel.callback
        check(lib.e2e_collect_run(C.byref(p), C.byref(r)))
    return last_result()


def stats(recording, skip_bad=False, check_images=False, steer_bins=20, threads=0):
    """Statistics of a recording (see docs/DATA.md) as a dict."""
    lib = load()
    p = _struct(_capi.DataReadParams, 'e2e_data_read_default_params')
    p.skip_bad, p.check_images = int(bool(skip_bad)), int(bool(check_images))
    p.steer_bins, p.threads = int(steer_bins), int(threads)
    return _json_out(lib.e2e_data_stats, str(recording).encode(), C.byref(p))


LIGHT_INPUTS = ('red', 'not_green')  # e2e_prepare_params_t.light_input 0, 1


def _light_input(name):
    if name not in LIGHT_INPUTS:
        raise ValueError('light_input must be one of %s, got %r' % (', '.join(LIGHT_INPUTS), name))
    return LIGHT_INPUTS.index(name)


_PREPARE_FIELDS = {
    'side_cameras': bool, 'side_steer_shift': float, 'augment': bool, 'include_noisy': bool,
    'small_steer': float, 'small_steer_keep': float, 'large_steer': float,
    'large_steer_copies': int, 'balance_hlc': bool, 'stationary_keep': float,
    'train_share': float, 'sequence_length': int, 'sequence_interval': int, 'seed': int,
    'skip_bad': bool, 'threads': int, 'red_light_horizon_m': float,
    'per_camera_balance': bool, 'start_windows': bool, 'keyframe_copies': int,
    'keyframe_change': float, 'light_input': _light_input, 'brake_copies': int,
}


def prepare(recording, out, **options):
    """Makes a training set in `out` from a recording; options as e2e_prepare_params_t's fields
    (side_steer_shift=0.2, small_steer_keep=0.3, red_light_horizon_m=12, light_input='red' or
    'not_green', seed=0, ...); an option
    given as None keeps the library's default. Returns the summary dict."""
    lib = load()
    p = _struct(_capi.PrepareParams, 'e2e_prepare_default_params')
    keep = str(out).encode()
    p.out = keep
    for key, value in options.items():
        if key not in _PREPARE_FIELDS:
            raise TypeError('prepare() got an unknown option %r' % key)
        if value is None:
            continue
        conv = _PREPARE_FIELDS[key]
        setattr(p, key, int(bool(value)) if conv is bool else conv(value))
    return _json_out(lib.e2e_prepare_run, str(recording).encode(), C.byref(p))


class Dataset(Handle):
    """Batches of a training set's split, decoded ahead on native threads. next() returns
    (images uint8 [B, S, H, W, 3], measurements float32 [B, S, 3], hlc int32 [B, S],
    targets float32 [B, 3], epoch) with S = 1 for samples (the S axis is kept so that samples and
    sequences look alike); B is smaller for the last batch of an epoch.

    skip_bad=True leaves out items whose image went missing or does not decode (their batch comes
    out shorter; `skipped` counts them, each once, and they stay out of later epochs) and the bad
    index lines or log rows met on opening (`skipped_at_open`); without it such an image is an
    error naming the file."""
    _destroy = 'e2e_dataset_destroy'

    def __init__(self, set_dir, split='train', sequences=False, batch_size=32, shuffle=True,
                 seed=0, threads=0, prefetch=2, skip_bad=False):
        lib = load()
        p = _struct(_capi.DatasetParams, 'e2e_dataset_default_params')
        split_b = str(split).encode()
        p.split, p.sequences, p.batch_size = split_b, int(bool(sequences)), int(batch_size)
        p.shuffle, p.seed = int(bool(shuffle)), int(seed) & 0xFFFFFFFFFFFFFFFF
        p.threads, p.prefetch, p.skip_bad = int(threads), int(prefetch), int(bool(skip_bad))
        ptr = C.c_void_p()
        check(lib.e2e_dataset_create(str(set_dir).encode(), C.byref(p), C.byref(ptr)))
        super().__init__(ptr)
        info = self._info()
        self.items, self.steps = info.items, info.steps
        self.height, self.width = info.height, info.width
        self.batch_size = info.batch_size
        import numpy as np
        b, s = self.batch_size, self.steps
        self._images = np.empty((b, s, self.height, self.width, 3), np.uint8)
        self._measurements = np.empty((b, s, info.measurements), np.float32)
        self._hlc = np.empty((b, s), np.int32)
        self._targets = np.empty((b, info.targets), np.float32)

    def _info(self):
        info = _capi.DatasetInfo()
        info.struct_size = C.sizeof(info)
        check(self._lib.e2e_dataset_get_info(self, C.byref(info)))
        return info

    @property
    def skipped(self):
        """Items left out as bad so far (skip_bad)."""
        return self._info().skipped_items

    @property
    def skipped_at_open(self):
        """Episodes, log rows and index lines left out as bad when the set was opened."""
        return self._info().skipped_at_open

    def __len__(self):
        return self.items

    def next(self):
        count, epoch = C.c_int32(), C.c_int32()
        a = (self._images, self._measurements, self._hlc, self._targets)
        check(self._lib.e2e_dataset_next(
            self, a[0].ctypes.data, a[0].nbytes, a[1].ctypes.data, a[1].size,
            a[2].ctypes.data, a[2].size, a[3].ctypes.data, a[3].size, C.byref(count),
            C.byref(epoch)))
        n = count.value
        return (a[0][:n].copy(), a[1][:n].copy(), a[2][:n].copy(), a[3][:n].copy(), epoch.value)
