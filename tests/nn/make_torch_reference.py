#!/usr/bin/python3
"""Writes the PyTorch reference fixtures the nn parity test (tests/nn/torch_parity_test.cpp)
compares against: tests/data/nn/torch_reference_<model>.bin for the paper's CNN and CNN-LSTM;
and two .npz files written by NumPy itself for the import test (tests/nn/npz_weights_test.cpp).

    /usr/bin/python3 tests/nn/make_torch_reference.py

The models are written out in plain torch (float64) with e2edrive's layouts: images are
channels-last and flattened in (h, w, c) order, conv weights are PyTorch's [out, in, kh, kw],
dense weights [out, in], the LSTM uses PyTorch's gate order with one bias, and Adam puts eps
where Keras does (see core/nn/optim/adam.hpp). Weights and images come from a tiny integer hash
that the C++ test reproduces exactly, so only inputs, results and gradients are stored.

Fixture format (little-endian): b'E2ENNREF', u32 version, u32 name length, model name,
u32 batch, u32 steps, u32 tensor count, then per tensor: u32 name length, name, u32 rank,
u32 dims[rank], f32 data."""
import math
import os
import struct
import sys

import numpy as np
import torch
import torch.nn.functional as F

VERSION = 1
ADAM_STEPS = 10
LR, BETA1, BETA2, EPS = 1e-3, 0.9, 0.999, 1e-7
HERE = os.path.dirname(os.path.abspath(__file__))
OUT = os.path.join(HERE, '..', 'data', 'nn')
M32 = 0xFFFFFFFF


def fnv32(name):
    h = 2166136261
    for c in name.encode():
        h = ((h ^ c) * 16777619) & M32
    return h


def pattern(name, count):
    """uint32 hashes of 0..count-1 under the tensor's name (mirrored in reference_fixture.hpp)."""
    i = np.arange(count, dtype=np.uint64)
    h = (i * np.uint64(0x9E3779B1) + np.uint64(fnv32(name)) * np.uint64(0x85EBCA77)) & np.uint64(M32)
    h ^= h >> np.uint64(15)
    h = (h * np.uint64(0x2C1B3C6D)) & np.uint64(M32)
    h ^= h >> np.uint64(12)
    h = (h * np.uint64(0x297A2D39)) & np.uint64(M32)
    h ^= h >> np.uint64(15)
    return h


def uniform(name, shape, bound):
    """float32 in [-bound, bound): exact in float32, so C++ gets the same bits."""
    u = (pattern(name, int(np.prod(shape))) >> np.uint64(8)).astype(np.float32)
    v = (u * np.float32(2.0 ** -23) - np.float32(1.0)) * np.float32(bound)
    return v.reshape(shape)


def conv_specs():
    # (name, in, out, kernel, stride): the paper's feature extractor
    return [('conv1', 3, 24, 5, 2), ('conv2', 24, 36, 5, 2), ('conv3', 36, 48, 5, 2),
            ('conv4', 48, 64, 3, 2), ('conv5', 64, 64, 3, 1), ('conv6', 64, 64, 3, 1)]


def parameter_shapes(model):
    """Export names and PyTorch shapes, in e2edrive's parameter order."""
    shapes = []
    for name, cin, cout, k, _ in conv_specs():
        shapes += [(name + '.weight', (cout, cin, k, k)), (name + '.bias', (cout,))]
    dense = [(775, 100), (100, 50), (50, 10), (10, 3)] if model == 'cnn' else [(775, 100), (10, 3)]
    for i, (a, b) in enumerate(dense):
        shapes += [('dense%d.weight' % (i + 1), (b, a)), ('dense%d.bias' % (i + 1), (b,))]
    if model == 'cnn_lstm':
        shapes += [('lstm1.weight_ih', (40, 100)), ('lstm1.weight_hh', (40, 10)),
                   ('lstm1.bias_ih', (40,))]
    return shapes


def bound(shape):
    """Glorot's limit for weights (fans from the PyTorch shape), 0.1 for biases."""
    if len(shape) < 2:
        return 0.1
    field = int(np.prod(shape[2:]))
    return math.sqrt(6.0 / ((shape[0] + shape[1]) * field))


def initial_parameters(model):
    return {name: torch.tensor(uniform(name, shape, bound(shape)), dtype=torch.float64,
                               requires_grad=True)
            for name, shape in parameter_shapes(model)}


def lstm_last_hidden(x, w_ih, w_hh, b):
    """x [N, T, F] -> h_T [N, H], PyTorch's equations and gate order (i, f, g, o)."""
    n, t, _ = x.shape
    units = w_hh.shape[1]
    h = x.new_zeros(n, units)
    c = x.new_zeros(n, units)
    for s in range(t):
        z = x[:, s] @ w_ih.t() + h @ w_hh.t() + b
        i, f, g, o = z.chunk(4, 1)
        c = torch.sigmoid(f) * c + torch.sigmoid(i) * torch.tanh(g)
        h = torch.sigmoid(o) * torch.tanh(c)
    return h


def check_gate_order(p):
    """Our LSTM is torch.nn.LSTM with bias_hh = 0: proves the layout a user loads into."""
    lstm = torch.nn.LSTM(100, 10, batch_first=True).double()
    with torch.no_grad():
        lstm.weight_ih_l0.copy_(p['lstm1.weight_ih'])
        lstm.weight_hh_l0.copy_(p['lstm1.weight_hh'])
        lstm.bias_ih_l0.copy_(p['lstm1.bias_ih'])
        lstm.bias_hh_l0.zero_()
        x = torch.randn(2, 5, 100, dtype=torch.float64)
        ours = lstm_last_hidden(x, p['lstm1.weight_ih'], p['lstm1.weight_hh'], p['lstm1.bias_ih'])
        theirs = lstm(x)[0][:, -1]
    assert torch.allclose(ours, theirs, atol=1e-12), 'LSTM gate order differs from torch.nn.LSTM'


def forward(model, p, images, features, steps):
    """images [N, T, 180, 300, 3] uint8, features [N, T, 7] -> [N, 3]."""
    n = images.shape[0]
    x = torch.from_numpy(images.reshape(n * steps, 180, 300, 3)).double()
    x = x[:, 70:] / 255.0 - 0.5
    x = x.permute(0, 3, 1, 2)
    for name, _, _, _, stride in conv_specs():
        x = F.relu(F.conv2d(x, p[name + '.weight'], p[name + '.bias'], stride=stride))
    f = x.permute(0, 2, 3, 1).flatten(1)  # (h, w, c) order, as e2edrive's flatten
    z = torch.cat([f, torch.from_numpy(features.reshape(n * steps, 7)).double()], 1)
    if model == 'cnn':
        for i in (1, 2, 3):
            z = F.relu(F.linear(z, p['dense%d.weight' % i], p['dense%d.bias' % i]))
        return F.linear(z, p['dense4.weight'], p['dense4.bias'])
    z = F.linear(z, p['dense1.weight'], p['dense1.bias']).reshape(n, steps, 100)
    h = lstm_last_hidden(z, p['lstm1.weight_ih'], p['lstm1.weight_hh'], p['lstm1.bias_ih'])
    return F.linear(h, p['dense2.weight'], p['dense2.bias'])


def keras_adam(p, steps, loss_fn):
    m = {k: torch.zeros_like(v) for k, v in p.items()}
    v = {k: torch.zeros_like(t) for k, t in p.items()}
    for t in range(1, steps + 1):
        for q in p.values():
            q.grad = None
        loss_fn().backward()
        lr_t = LR * math.sqrt(1 - BETA2 ** t) / (1 - BETA1 ** t)
        with torch.no_grad():
            for k, q in p.items():
                g = q.grad
                m[k].mul_(BETA1).add_((1 - BETA1) * g)
                v[k].mul_(BETA2).add_((1 - BETA2) * g * g)
                q.sub_(lr_t * m[k] / (v[k].sqrt() + EPS))


def inputs(batch, steps):
    images = (pattern('image', batch * steps * 180 * 300 * 3) & np.uint64(0xFF)).astype(np.uint8)
    images = images.reshape(batch, steps, 180, 300, 3)
    rng = np.random.RandomState(7)
    meas = rng.uniform(0, 1, (batch, steps, 3))
    meas[..., 2] = rng.randint(0, 2, (batch, steps))
    hlc = np.eye(4)[rng.randint(0, 4, (batch, steps))]
    features = np.concatenate([meas, hlc], -1).astype(np.float32)
    targets = rng.uniform(-1, 1, (batch, 3)).astype(np.float32)
    return images, features, targets


def write(path, model, batch, steps, tensors):
    with open(path, 'wb') as f:
        f.write(b'E2ENNREF')
        f.write(struct.pack('<I', VERSION))
        f.write(struct.pack('<I', len(model)) + model.encode())
        f.write(struct.pack('<III', batch, steps, len(tensors)))
        for name, arr in tensors:
            a = np.ascontiguousarray(arr, dtype='<f4')
            f.write(struct.pack('<I', len(name)) + name.encode())
            f.write(struct.pack('<I', a.ndim) + struct.pack('<%dI' % a.ndim, *a.shape))
            f.write(a.tobytes())


def make(model, batch, steps):
    images, features, targets = inputs(batch, steps)
    p = initial_parameters(model)
    if model == 'cnn_lstm':
        check_gate_order(p)
    tgt = torch.from_numpy(targets).double()

    def loss_fn():
        return ((forward(model, p, images, features, steps) - tgt) ** 2).mean()

    out = forward(model, p, images, features, steps)
    loss = ((out - tgt) ** 2).mean()
    loss.backward()
    tensors = [('input.features', features), ('input.targets', targets),
               ('output', out.detach().numpy()), ('loss', np.array([loss.item()]))]
    tensors += [('grad/' + k, v.grad.numpy()) for k, v in p.items()]
    keras_adam(p, ADAM_STEPS, loss_fn)
    tensors += [('adam%d/' % ADAM_STEPS + k, v.detach().numpy()) for k, v in p.items()]
    path = os.path.join(OUT, 'torch_reference_%s.bin' % model)
    write(path, model, batch, steps, tensors)
    print('%s: loss %.6f, %d tensors, %d bytes' % (path, loss.item(), len(tensors),
                                                   os.path.getsize(path)))


def make_numpy_npz():
    """Weights of tests/nn/tiny_models.hpp's tiny_cnn as NumPy writes them: value i of each
    array is (i % 17 - 8) / 64 (exact in float32), some arrays float64."""
    shapes = [('conv1.weight', (4, 3, 3, 3)), ('conv1.bias', (4,)), ('conv2.weight', (6, 4, 3, 3)),
              ('conv2.bias', (6,)), ('dense1.weight', (8, 67)), ('dense1.bias', (8,)),
              ('dense2.weight', (3, 8)), ('dense2.bias', (3,))]
    arrays = {}
    for k, (name, shape) in enumerate(shapes):
        a = ((np.arange(int(np.prod(shape))) % 17 - 8) / 64.0).reshape(shape)
        arrays[name] = a if k % 2 else a.astype(np.float32)
    np.savez(os.path.join(OUT, 'tiny_cnn_numpy.npz'), **arrays)
    np.savez_compressed(os.path.join(OUT, 'tiny_cnn_compressed.npz'), **arrays)


def main():
    torch.manual_seed(0)
    os.makedirs(OUT, exist_ok=True)
    make_numpy_npz()
    make('cnn', 2, 1)
    make('cnn_lstm', 2, 5)
    return 0


if __name__ == '__main__':
    sys.exit(main())
