"""The ``souffle`` engine: run the real Soufflé binary on the same files.

The binary is ``$FOONKB_SOUFFLE`` or ``souffle`` on PATH. Interpreted by default; ``compiled=True``
passes ``-c`` (Soufflé then needs a C++ compiler). Outputs are Soufflé's own ``.csv`` files.

Soufflé does not check its writes: on a full disk it writes short files and exits 0. So when the
caller names the files the program writes (``outputs``), Soufflé writes each one into a named pipe
in a private temporary folder, and a thread of ours copies the bytes into ``out_dir``: every write
is then Python's, and a failed one (``No space left on device``) is an error, not a short file.
"""

from __future__ import annotations

import contextlib
import os
import re
import select
import shutil
import signal
import subprocess
import tempfile
import threading
from collections.abc import Iterator, Sequence
from pathlib import Path

from foonkb.runtime.errors import time_limit_problem

from .errors import DatalogError

NO_SOUFFLE = "the souffle binary is not installed (set FOONKB_SOUFFLE or put it on PATH)"


def souffle_path() -> str | None:
    """The Soufflé binary to use, or None when there is none."""
    named = os.environ.get("FOONKB_SOUFFLE")
    if named:
        return named if Path(named).is_file() else shutil.which(named)
    return shutil.which("souffle")


def run_souffle(
    program: Path,
    fact_dir: Path,
    out_dir: Path,
    jobs: int = 1,
    compiled: bool = False,
    time_limit: float | None = None,
    outputs: Sequence[str] | None = None,
    shown_as: str | Path | None = None,
) -> None:
    """``souffle -F fact_dir -D out_dir [-j N] [-c] program``; its errors become DatalogError.

    ``outputs``: the file names (relative to ``out_dir``) of the program's ``.output`` relations.
    Given, they reach ``out_dir`` through our own checked writes (see the module docs), and a
    write that fails raises OSError naming the file; one that Soufflé, exiting 0, never wrote is
    an error too (it writes every output, an empty one included). None lets Soufflé write into
    ``out_dir`` itself, unchecked. ``shown_as``: the program as errors name it (what the user
    gave, when ``program`` is a private copy of its text); default ``program``.
    """
    binary = souffle_path()
    named = program if shown_as is None else shown_as
    if binary is None:
        raise DatalogError(named, None, NO_SOUFFLE)
    problem = time_limit_problem(time_limit) if time_limit is not None else None
    if problem is not None:
        raise DatalogError("--time-limit", None, problem)
    out_dir.mkdir(parents=True, exist_ok=True)
    with _checked_outputs(out_dir, outputs) as (souffle_out, copies):
        command = [binary, "-F", str(fact_dir), "-D", str(souffle_out), f"-j{jobs}"]
        if compiled:
            command.append("-c")
        command.append(str(program))
        try:
            returncode, stdout, stderr = _run_in_own_group(command, time_limit)
        except subprocess.TimeoutExpired:
            raise DatalogError(named, None, f"souffle stopped at the time limit of {time_limit:g} s") from None
        if returncode != 0:
            raise souffle_error(stderr or stdout, Path(named), returncode)
        copies.finish()
        unwritten = copies.unwritten()
        if unwritten:
            raise DatalogError(
                named, None,
                f"souffle ({binary}) exited 0 without writing {', '.join(unwritten)}, which the program's "
                ".output asks for; nothing was written",
            )  # fmt: skip


def _run_in_own_group(command: list[str], time_limit: float | None) -> tuple[int, str, str]:
    """Run ``command`` in a process group of its own, and wait for it (up to ``time_limit``
    seconds); its exit status, stdout and stderr. At the time limit, or on Ctrl-C or SIGTERM, the
    whole group is killed: Soufflé's children too (a compiled program's binary, the C++ compiler),
    which killing Soufflé alone left running on as orphans, holding our pipes open."""
    from foonkb.runtime.interrupts import signals_held

    process = None
    try:
        # Started with the signals held: a Ctrl-C while Popen waits for the exec left the group
        # running, its process not yet known to be killed. One that came is raised once it is.
        with signals_held() as received:
            process = subprocess.Popen(
                command, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, start_new_session=True
            )
        for number in dict.fromkeys(received):
            signal.raise_signal(number)
        stdout, stderr = process.communicate(timeout=time_limit)
    except BaseException:
        if process is not None:
            _kill_group(process)
        raise
    return process.returncode, stdout, stderr


def _kill_group(process: subprocess.Popen[str]) -> None:
    """Kill ``process``'s whole group (it leads one: ``start_new_session``) and reap it."""
    with contextlib.suppress(ProcessLookupError, PermissionError):
        os.killpg(process.pid, signal.SIGKILL)
    with contextlib.suppress(ProcessLookupError):
        process.kill()  # it left the group itself (setsid): it goes all the same
    process.wait()
    for pipe in (process.stdout, process.stderr):
        if pipe is not None:
            pipe.close()


class _Copies:
    """One thread per output: it waits for Soufflé to open the pipe, and copies what Soufflé writes
    into the real file, every write checked. A pipe Soufflé never opens makes no file."""

    def __init__(self, pipes: Path, out_dir: Path, names: Sequence[str]) -> None:
        self.errors: list[tuple[Path, OSError]] = []
        self.never_opened: list[str] = []  # outputs whose pipe Soufflé did not open (list.append: thread-safe)
        self.stop = threading.Event()  # Soufflé has ended: a pipe not opened by now never will be
        self.threads = []
        for name in names:
            pipe = pipes / name
            os.mkfifo(pipe)
            thread = threading.Thread(target=self._copy, args=(pipe, out_dir / name), daemon=True)
            thread.start()
            self.threads.append(thread)

    def _copy(self, pipe: Path, destination: Path) -> None:
        # Opened without waiting for a writer; Linux reports no hang-up on a pipe that never had
        # one, so a poll that finds nothing means Soufflé has not opened it yet.
        source = os.open(pipe, os.O_RDONLY | os.O_NONBLOCK)
        target = None
        failed = False
        try:
            poller = select.poll()
            poller.register(source, select.POLLIN | select.POLLHUP)
            opened = False
            while True:
                # Whether Soufflé had ended is read before looking at the pipe: it ended after all
                # it did to the pipe, so a look after that sees the pipe opened if it ever was.
                # Read after an empty look instead, a copy whose thread was held up between the two
                # while Soufflé opened, wrote, closed and exited gave up on a whole relation.
                ended = self.stop.is_set()
                if not poller.poll(0 if ended else 20):
                    if ended and not opened:
                        self.never_opened.append(pipe.name)
                        return
                    continue
                if not opened:
                    opened = True
                    try:
                        target = open(destination, "wb")  # noqa: SIM115 -- written as Soufflé writes, closed when its pipe ends
                    except OSError as error:
                        self.errors.append((destination, error))
                        failed = True
                try:
                    chunk = os.read(source, 1 << 16)
                except BlockingIOError:
                    continue
                if not chunk:
                    break  # Soufflé closed it: the relation is whole
                if target is not None and not failed:
                    try:
                        target.write(chunk)
                    except OSError as error:
                        # Go on draining the pipe, so that Soufflé is never left blocked.
                        self.errors.append((destination, error))
                        failed = True
            if target is not None and not failed:
                target.close()  # a write the buffer still held fails here
                target = None
        except OSError as error:
            self.errors.append((destination, error))
        finally:
            os.close(source)
            if target is not None:
                with contextlib.suppress(OSError):
                    target.close()

    def release(self) -> None:
        """Soufflé has ended: let every thread finish."""
        self.stop.set()
        for thread in self.threads:
            thread.join()

    def finish(self) -> None:
        """After Soufflé succeeded: every copy complete, or the first failed write raised."""
        self.release()
        if self.errors:
            destination, error = self.errors[0]
            raise OSError(error.errno, error.strerror, str(destination))

    def unwritten(self) -> list[str]:
        """After :meth:`release`: the outputs Soufflé never opened, by name."""
        return sorted(self.never_opened)


class _Unchecked:
    """Soufflé writes into the folder itself: nothing to wait for."""

    def finish(self) -> None:
        pass

    def unwritten(self) -> list[str]:
        return []


@contextlib.contextmanager
def _checked_outputs(out_dir: Path, names: Sequence[str] | None) -> Iterator[tuple[Path, _Copies | _Unchecked]]:
    """The folder to give Soufflé as ``-D``, and what copies its outputs from there."""
    if names is None or any(Path(name).is_absolute() or len(Path(name).parts) != 1 for name in names):
        yield out_dir, _Unchecked()
        return
    with tempfile.TemporaryDirectory(prefix="foonkb-souffle-pipes-") as pipes:
        copies = _Copies(Path(pipes), out_dir, sorted(set(names)))
        try:
            yield Path(pipes), copies
        finally:
            copies.release()


_LOCATION = re.compile(r" in file (?P<file>.+?) at line (?P<line>\d+)$")
_CARET = re.compile(r"^-*\^-*$")


def souffle_error(text: str, program: Path, returncode: int = 1) -> DatalogError:
    """Soufflé's error text as ``PROGRAM:LINE: message``, on one line.

    Soufflé writes ``Error: <message> in file F at line N``, often followed by more lines, each
    with a location, the source line and a caret line under it (``Unable to stratify relation(s)
    {win}`` / ``Relation win in file program.dl at line 4`` / ... / ``has cyclic negation in file
    program.dl at line 5``). The message keeps the first line and the further notes, each with its
    line; the location is the last one given, the most specific (the negation, not the declaration).
    """
    lines = [line.rstrip() for line in text.strip().splitlines()]
    if not lines:
        return DatalogError(program, None, f"souffle failed with exit status {returncode} and no message")
    parts: list[str] = []
    where: int | None = None
    for index, line in enumerate(lines):
        following = lines[index + 1] if index + 1 < len(lines) else ""
        if _CARET.match(line) or _CARET.match(following) or re.fullmatch(r"\d+ errors? generated.*", line):
            continue  # a caret line, or the source line it marks, or the closing count
        line = line.removeprefix("Error: ")
        found = _LOCATION.search(line)
        if found:
            where = int(found.group("line"))
            line = line[: found.start()] + ("" if not parts else f" (line {where})")
        parts.append(line.strip())
    message = parts[0] + (": " + " ".join(parts[1:]) if len(parts) > 1 else "")
    return DatalogError(program, where, message)
