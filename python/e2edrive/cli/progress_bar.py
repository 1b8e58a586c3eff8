"""A one-line progress bar on stderr (stdout stays clean for --json), redrawn in place on a
terminal and printed once per completed unit otherwise."""
import sys
import time


class ProgressBar:
    def __init__(self, label, stream=None, width=30):
        self.label = label
        self.stream = stream or sys.stderr
        self.width = width
        self.tty = hasattr(self.stream, 'isatty') and self.stream.isatty()
        self.start = time.monotonic()
        self._last_done = -1

    def __call__(self, done, total, message=''):
        """Draws; returns False (never cancels), so it can be a progress callback."""
        frac = done / total if total else 0.0
        filled = int(round(self.width * frac))
        line = '%s [%s%s] %d/%d %s (%.0f s)' % (self.label, '#' * filled, '.' * (self.width - filled),
                                                done, total, message, time.monotonic() - self.start)
        if self.tty:
            self.stream.write('\r\x1b[K' + line)
        elif done != self._last_done:
            self.stream.write(line + '\n')
        self._last_done = done
        self.stream.flush()
        return False

    def finish(self):
        if self.tty:
            self.stream.write('\n')
            self.stream.flush()
