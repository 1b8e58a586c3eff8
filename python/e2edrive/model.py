"""Model: the paper's CNN and CNN-LSTM, or any model spec (docs/NN.md), on numpy arrays, over the
e2e_model_* C functions.

    with Model('cnn', threads=2) as m:
        loss = m.train_step(images, (measurements, hlc), targets)   # one Adam step
        controls = m.predict(images, (measurements, hlc))           # (N, 3): steer, throttle, brake
        m.save('run/best.e2e')

images are uint8 (N, H, W, C), or (N, S, H, W, C) for a model with S time steps (a single
sample may leave out N). features are float32 (N, [S,] F): the spec's vector inputs concatenated,
or a sequence of arrays concatenated along the last axis. Bad shapes, dtypes or NaN values raise
E2EError with the engine's message."""
import ctypes as C

import numpy as np

from . import _capi
from ._handle import Handle
from ._lib import load
from .errors import E2EError, check

_INVALID_ARG = -1
_U8 = C.POINTER(C.c_uint8)
_F32 = C.POINTER(C.c_float)


def _params(threads, seed, learning_rate, beta1, beta2, epsilon, clip_norm):
    lib = load()
    p = _capi.ModelParams()
    p.struct_size = C.sizeof(_capi.ModelParams)
    check(lib.e2e_model_default_params(C.byref(p)))
    p.threads, p.seed = int(threads), int(seed)
    p.learning_rate, p.beta1, p.beta2 = float(learning_rate), float(beta1), float(beta2)
    p.epsilon, p.clip_norm = float(epsilon), float(clip_norm)
    return p


class Model(Handle):
    """Model(spec='cnn'): 'cnn', 'cnn_lstm' or the text of a model spec. Keyword arguments are
    the training settings (Adam with Keras's defaults) and the kernel thread count (0: all)."""
    _destroy = 'e2e_model_destroy'

    def __init__(self, spec='cnn', *, threads=0, seed=1, learning_rate=1e-3, beta1=0.9,
                 beta2=0.999, epsilon=1e-7, clip_norm=0.0):
        lib = load()
        p = _params(threads, seed, learning_rate, beta1, beta2, epsilon, clip_norm)
        out = C.c_void_p()
        check(lib.e2e_model_create(str(spec).encode(), C.byref(p), C.byref(out)))
        super().__init__(out)
        self._read_info()

    @classmethod
    def load(cls, path, *, threads=0, learning_rate=1e-3, beta1=0.9, beta2=0.999, epsilon=1e-7,
             clip_norm=0.0):
        """A model from a checkpoint written by save() (its spec, weights, Adam state, seed)."""
        lib = load()
        p = _params(threads, 1, learning_rate, beta1, beta2, epsilon, clip_norm)
        out = C.c_void_p()
        check(lib.e2e_model_load(str(path).encode(), C.byref(p), C.byref(out)))
        self = cls.__new__(cls)
        Handle.__init__(self, out)
        self._read_info()
        return self

    def _read_info(self):
        i = _capi.ModelInfo()
        i.struct_size = C.sizeof(_capi.ModelInfo)
        check(self._lib.e2e_model_get_info(self, C.byref(i)))
        self.sequence_length = i.sequence_length
        self.image_shape = (i.image_height, i.image_width, i.image_channels)
        self.features_per_step = i.features_per_step
        self.outputs = i.outputs
        self.threads = i.threads
        self.parameter_count = i.parameter_count
        return i

    @property
    def optimizer_steps(self):
        """Adam steps taken so far (kept in checkpoints)."""
        return self._read_info().optimizer_steps

    @property
    def spec(self):
        """The model spec in canonical form."""
        needed = C.c_size_t()
        check(self._lib.e2e_model_spec(self, None, 0, C.byref(needed)))
        buf = C.create_string_buffer(needed.value)
        check(self._lib.e2e_model_spec(self, buf, needed.value, C.byref(needed)))
        return buf.value.decode()

    def save(self, path):
        """Writes a checkpoint atomically."""
        check(self._lib.e2e_model_save(self, str(path).encode()))

    def load_weights(self, path):
        """Weights and Adam state from a checkpoint of the same spec."""
        check(self._lib.e2e_model_load_weights(self, str(path).encode()))

    def export_npz(self, path):
        """Weights in PyTorch's names and layouts; np.load(path) gives a state_dict."""
        check(self._lib.e2e_model_export_npz(self, str(path).encode()))

    def import_npz(self, path):
        """Weights from an .npz of the export's names and shapes (numpy.savez)."""
        check(self._lib.e2e_model_import_npz(self, str(path).encode()))

    def set_loss_weights(self, weights):
        w = np.ascontiguousarray(weights, dtype=np.float32).ravel()
        check(self._lib.e2e_model_set_loss_weights(self, w.ctypes.data_as(_F32), w.size))

    def set_profiling(self, on=True):
        """Gather each layer's time and FLOPs in the passes that follow (on clears what was
        gathered; off stops and keeps it); read them with layer_profile()."""
        check(self._lib.e2e_model_set_profiling(self, 1 if on else 0))

    def layer_profile(self):
        """[{'name', 'forward_s', 'backward_s', 'forward_flops', 'backward_flops'}] per layer,
        summed over the profiled passes (docs/NN.md)."""
        count = C.c_size_t()
        check(self._lib.e2e_model_layer_profile(self, None, 0, C.sizeof(_capi.LayerProfile),
                                                C.byref(count)))
        entries = (_capi.LayerProfile * count.value)()
        check(self._lib.e2e_model_layer_profile(self, entries, count.value,
                                                C.sizeof(_capi.LayerProfile), C.byref(count)))
        return [{'name': e.name.decode(), 'forward_s': e.forward_s, 'backward_s': e.backward_s,
                 'forward_flops': e.forward_flops, 'backward_flops': e.backward_flops}
                for e in entries]

    # ---- batches ----
    def _images(self, images):
        a = np.asarray(images)
        if a.dtype != np.uint8:
            raise E2EError(_INVALID_ARG, 'images must be uint8 camera pixels, got %s' % a.dtype)
        sample = ((self.sequence_length,) if self.sequence_length > 1 else ()) + self.image_shape
        if a.shape == sample:
            a = a[None]
        if a.ndim != len(sample) + 1 or a.shape[1:] != sample or a.shape[0] == 0:
            raise E2EError(_INVALID_ARG, 'images has shape %s; this model needs (N, %s) uint8' %
                           (a.shape, ', '.join(str(d) for d in sample)))
        return np.ascontiguousarray(a)

    def _features(self, features, n):
        if isinstance(features, (list, tuple)):
            features = np.concatenate([np.asarray(f, dtype=np.float32) for f in features], -1)
        f = np.ascontiguousarray(features, dtype=np.float32)
        step = (self.sequence_length,) if self.sequence_length > 1 else ()
        want = (n,) + step + (self.features_per_step,)
        if f.shape == want[1:]:
            f = f[None]
        if f.shape != want:
            raise E2EError(_INVALID_ARG, 'features has shape %s; %d samples need %s float32 '
                           '(the spec\'s vector inputs concatenated)' % (f.shape, n, want))
        return f

    def _targets(self, targets, n):
        t = np.ascontiguousarray(targets, dtype=np.float32)
        if t.shape == (self.outputs,):
            t = t[None]
        if t.shape != (n, self.outputs):
            raise E2EError(_INVALID_ARG, 'targets has shape %s; %d samples need (%d, %d)' %
                           (t.shape, n, n, self.outputs))
        return t

    def _batch(self, images, features):
        img = self._images(images)
        n = img.shape[0]
        f = self._features(features, n)
        return n, img, f

    def predict(self, images, features):
        """(N, outputs) float32 predictions (dropout off)."""
        n, img, f = self._batch(images, features)
        out = np.empty((n, self.outputs), dtype=np.float32)
        check(self._lib.e2e_model_predict(self, n, img.ctypes.data_as(_U8), img.size,
                                          f.ctypes.data_as(_F32), f.size,
                                          out.ctypes.data_as(_F32), out.size, None))
        return out

    def train_step(self, images, features, targets):
        """One Adam step on the batch's (weighted) mean squared error; returns the loss before
        the step."""
        n, img, f = self._batch(images, features)
        t = self._targets(targets, n)
        loss = C.c_float()
        check(self._lib.e2e_model_train_step(self, n, img.ctypes.data_as(_U8), img.size,
                                             f.ctypes.data_as(_F32), f.size,
                                             t.ctypes.data_as(_F32), t.size, C.byref(loss)))
        return loss.value

    def train_step_shared(self, frames, frame_features, frame_of, targets):
        """One Adam step of a sequence model on shared frames: frames (F, H, W, C) uint8,
        frame_features (F, per-step) float32, frame_of (N, sequence) int indices into the frames,
        targets (N, outputs). Each frame goes through the convolutional layers once; the same as
        train_step on frames[frame_of]. Returns the loss before the step."""
        img = np.ascontiguousarray(frames, dtype=np.uint8)
        f = np.ascontiguousarray(frame_features, dtype=np.float32)
        idx = np.ascontiguousarray(frame_of, dtype=np.int32)
        if idx.ndim != 2:
            raise ValueError('frame_of must be (samples, sequence), got shape %s' % (idx.shape,))
        n = idx.shape[0]
        t = self._targets(targets, n)
        loss = C.c_float()
        check(self._lib.e2e_model_train_step_shared(
            self, n, img.shape[0], img.ctypes.data_as(_U8), img.size, f.ctypes.data_as(_F32),
            f.size, idx.ctypes.data_as(C.POINTER(C.c_int32)), idx.size, t.ctypes.data_as(_F32),
            t.size, C.byref(loss)))
        return loss.value

    def evaluate_loss(self, images, features, targets):
        """The loss without training."""
        n, img, f = self._batch(images, features)
        t = self._targets(targets, n)
        loss = C.c_float()
        check(self._lib.e2e_model_evaluate_loss(self, n, img.ctypes.data_as(_U8), img.size,
                                                f.ctypes.data_as(_F32), f.size,
                                                t.ctypes.data_as(_F32), t.size, C.byref(loss)))
        return loss.value
