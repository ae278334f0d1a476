"""What scripts/bench's peer scripts share: the bad-input error, best-of-N
timing, and the entry point's result line or one-line failure (exit 2)."""
import json
import sys
import time


class InputError(Exception):
    """Bad input; `path` names the file when it is not the main input."""

    def __init__(self, message, path=None):
        super().__init__(message)
        self.path = path


def timed(call, repeat):
    """(result of the last call, best CPU seconds, best wall seconds) of
    `repeat` calls; CPU is time.process_time(), wall time.perf_counter()."""
    cpu, wall, result = [], [], None
    for _ in range(repeat):
        c0, w0 = time.process_time(), time.perf_counter()
        result = call()
        cpu.append(time.process_time() - c0)
        wall.append(time.perf_counter() - w0)
    return result, min(cpu), min(wall)


def run_main(program, path, work):
    """Prints work()'s result as one JSON object and returns 0. A file that
    cannot be read or does not parse is one line on stderr naming it (path,
    unless the error names another file), and 2."""
    try:
        result = work()
    except OSError as error:
        print(f"{program}: {error.filename or path}: "
              f"{error.strerror or error}", file=sys.stderr)
        return 2
    except InputError as error:
        print(f"{program}: {error.path or path}: {error}", file=sys.stderr)
        return 2
    print(json.dumps(result))
    return 0
