"""Box: the one space kind Env needs, with the part of gymnasium.spaces.Box's interface that agents
use (shape, dtype, low, high, sample, contains, seed), so that e2edrive does not depend on
Gymnasium. e2edrive.gym_compat turns these into real Gymnasium spaces when Gymnasium is there."""
import numpy as np


class Box:
    """A box in R^n: low <= x <= high elementwise, with a fixed shape and dtype."""

    def __init__(self, low, high, dtype=np.float32, seed=None):
        self.dtype = np.dtype(dtype)
        self.low = np.asarray(low, dtype=self.dtype).copy()
        self.high = np.asarray(high, dtype=self.dtype).copy()
        if self.low.shape != self.high.shape:
            raise ValueError('low %s and high %s differ in shape' % (self.low.shape,
                                                                      self.high.shape))
        if not np.all(self.low <= self.high):
            raise ValueError('low must not exceed high')
        self.shape = self.low.shape
        self._rng = np.random.default_rng(seed)

    def seed(self, seed=None):
        """Reseeds sample(); returns [seed] like Gymnasium."""
        self._rng = np.random.default_rng(seed)
        return [seed]

    def sample(self):
        """A uniform sample (the box is bounded)."""
        return self._rng.uniform(self.low, self.high).astype(self.dtype)

    def contains(self, x):
        try:
            a = np.asarray(x, dtype=self.dtype)
        except (TypeError, ValueError):
            return False
        return a.shape == self.shape and bool(np.all(a >= self.low) and np.all(a <= self.high))

    def __contains__(self, x):
        return self.contains(x)

    def __repr__(self):
        return 'Box(%s, %s, %s, %s)' % (self.low.min(), self.high.max(), self.shape, self.dtype)


class Dict:
    """A dictionary of named spaces (the part of gymnasium.spaces.Dict that agents use): camera
    observations are {'left', 'center', 'right', 'measurements'}."""

    def __init__(self, spaces, seed=None):
        self.spaces = dict(spaces)
        self.shape = None
        self.dtype = None
        self.seed(seed)

    def seed(self, seed=None):
        """Reseeds every subspace (subspace k with seed + k when seed is given)."""
        for k, space in enumerate(self.spaces.values()):
            space.seed(None if seed is None else seed + k)
        return [seed]

    def sample(self):
        return {name: space.sample() for name, space in self.spaces.items()}

    def contains(self, x):
        return (isinstance(x, dict) and x.keys() == self.spaces.keys() and
                all(space.contains(x[name]) for name, space in self.spaces.items()))

    def __contains__(self, x):
        return self.contains(x)

    def __getitem__(self, name):
        return self.spaces[name]

    def keys(self):
        return self.spaces.keys()

    def items(self):
        return self.spaces.items()

    def __repr__(self):
        return 'Dict(%s)' % ', '.join('%r: %r' % kv for kv in self.spaces.items())
