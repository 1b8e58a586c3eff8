"""write_text_atomic, save_figure_atomic: readers see the old file or the whole new one (temporary name in the same
folder, flushed, then renamed), so an interrupted run leaves nothing half-written."""
import os


def write_text_atomic(path, text):
    path = os.fspath(path)
    folder = os.path.dirname(os.path.abspath(path))
    os.makedirs(folder, exist_ok=True)
    tmp = '%s.tmp.%d' % (path, os.getpid())
    try:
        with open(tmp, 'w') as f:
            f.write(text)
            f.flush()
            os.fsync(f.fileno())
        os.replace(tmp, path)
    finally:
        if os.path.exists(tmp):
            os.unlink(tmp)


def save_figure_atomic(fig, path, dpi=80):
    """Saves a matplotlib figure as write_text_atomic writes text (the temporary keeps the
    extension, which tells matplotlib the format) and closes it."""
    import matplotlib.pyplot as plt
    tmp = '%s.tmp.%d%s' % (path, os.getpid(), os.path.splitext(path)[1])
    try:
        fig.savefig(tmp, dpi=dpi)
        os.replace(tmp, path)
    finally:
        plt.close(fig)
        if os.path.exists(tmp):
            os.unlink(tmp)
    return path
