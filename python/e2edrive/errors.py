"""E2EError: a failed call into the engine, with its status and the engine's own message."""

STATUS_NAMES = {
    0: 'E2E_OK', -1: 'E2E_ERR_INVALID_ARG', -2: 'E2E_ERR_IO', -3: 'E2E_ERR_FORMAT',
    -4: 'E2E_ERR_BUFFER_TOO_SMALL', -5: 'E2E_ERR_BAD_STATE', -6: 'E2E_ERR_ABI_MISMATCH',
    -7: 'E2E_ERR_RENDER', -8: 'E2E_ERR_OUT_OF_MEMORY', -9: 'E2E_ERR_INTERNAL',
}


class E2EError(RuntimeError):
    """Raised when an e2e_* call returns an error status. `status` is the numeric code and
    `status_name` its E2E_ERR_* name; str(err) is the engine's message (file, line, field)."""

    def __init__(self, status, message):
        self.status = status
        self.status_name = STATUS_NAMES.get(status, 'E2E_ERR_UNKNOWN')
        super().__init__('%s: %s' % (self.status_name, message))


def check(status):
    """Raises E2EError for a non-zero status, with e2e_last_error() of this thread."""
    if status != 0:
        from ._lib import load
        msg = load().e2e_last_error().decode('utf-8', 'replace')
        raise E2EError(status, msg)
