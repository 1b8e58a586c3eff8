"""UsageError: a bad argument found after parsing (an unknown town, a malformed --at); the CLI
prints it as one line on stderr and exits 2, like argparse does for its own errors."""


class UsageError(Exception):
    pass
