"""One PyTorch peer of `./e2e bench train|infer --vs-torch`, in a process of its own, so that a
PyTorch other than the one this Python imports (a current 2.x in a virtualenv, say) runs beside
ours in the same benchmark:

    PYTHON -m e2edrive.cli.torch_bench_worker --kind train --model cnn --batch 32 --threads 2

prints `ready <torch version>` once the model and its batch are built and warm, then answers
every line `round <seconds>` on stdin with the calls per second of one timed round of at least
that long, and ends at end of input. The batch is the benchmark's own (same shapes, same seed)."""
import argparse
import sys


def engine(kind, model_name, batch, threads):
    """A call of one training step (kind 'train') or one prediction ('infer') on the batch."""
    import torch
    from . import torch_bench_models as tm
    from .bench_nn import random_batch
    model, optimiser = tm.build(model_name, threads)
    images, features, targets = (torch.from_numpy(a) for a in random_batch(model_name, batch))
    if kind == 'train':
        return lambda: tm.train_step(model, optimiser, images, features, targets)
    model.eval()

    def infer():
        with torch.inference_mode():
            model(images, features)
    return infer


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__)
    p.add_argument('--kind', choices=('train', 'infer'), required=True)
    p.add_argument('--model', choices=('cnn', 'cnn_lstm'), required=True)
    p.add_argument('--batch', type=int, required=True)
    p.add_argument('--threads', type=int, required=True)
    args = p.parse_args(argv)
    import torch
    from .bench_nn import rate
    fn = engine(args.kind, args.model, args.batch, args.threads)
    for _ in range(3):  # warm-up: memory layout, caches, lazy initialisation
        fn()
    print('ready', torch.__version__, flush=True)
    for line in sys.stdin:
        words = line.split()
        if len(words) != 2 or words[0] != 'round':
            print('error: expected "round <seconds>", got %r' % line.strip(), flush=True)
            return 2
        print('%.9g' % rate(fn, float(words[1])), flush=True)
    return 0


if __name__ == '__main__':
    sys.exit(main())
