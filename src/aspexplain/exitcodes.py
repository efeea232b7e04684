"""The exit codes of the command line, one constant each; docs/cli.md's table lists them all.

They live apart from `errors` because the command line needs them before it may import
anything heavy: this module imports nothing, so that starting up stays interruptible.
"""

EXIT_OK = 0
EXIT_INVALID_PLAN = 1
EXIT_BAD_INPUT = 2
EXIT_TIMEOUT = 3
EXIT_INTERNAL = 70  # sysexits' EX_SOFTWARE: a bug of ours, never the user's input
EXIT_IO = 74  # sysexits' EX_IOERR: the output cannot be written (a full disk, ...)
EXIT_INTERRUPTED = 130  # 128 + SIGINT, as shells report a process stopped by Ctrl-C
EXIT_BROKEN_PIPE = 141  # 128 + SIGPIPE: the reader of the output went away (`| head`)
