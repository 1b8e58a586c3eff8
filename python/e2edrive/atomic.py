"""write_text_atomic, save_figure_atomic: readers see the old file or the whole new one (temporary name in the same
folder, flushed, then renamed), so an interrupted run leaves nothing half-written. A writer killed
before it could clean up leaves its temporary (NAME.tmp.PID...); the next writer of NAME removes
those whose process is gone (remove_stale_temporaries)."""
import glob
import os


def _alive(pid):
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except PermissionError:  # another user's process
        return True
    return True


def remove_stale_temporaries(prefix):
    """Deletes PREFIX.tmp.<pid>[...] files whose writer process no longer runs (a kill -9 or a
    killed session left them); a live process's temporaries, and anything else, stay. Returns the
    paths removed."""
    removed = []
    for path in glob.glob(glob.escape(prefix) + '.tmp.*'):
        rest = path[len(prefix) + len('.tmp.'):]
        digits = rest.split('.', 1)[0]
        if not digits.isdigit() or int(digits) == os.getpid() or _alive(int(digits)):
            continue
        try:
            os.unlink(path)
            removed.append(path)
        except FileNotFoundError:
            pass
    return removed


def write_text_atomic(path, text):
    path = os.fspath(path)
    folder = os.path.dirname(os.path.abspath(path))
    os.makedirs(folder, exist_ok=True)
    remove_stale_temporaries(path)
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
    remove_stale_temporaries(path)
    tmp = '%s.tmp.%d%s' % (path, os.getpid(), os.path.splitext(path)[1])
    try:
        fig.savefig(tmp, dpi=dpi)
        os.replace(tmp, path)
    finally:
        plt.close(fig)
        if os.path.exists(tmp):
            os.unlink(tmp)
    return path
