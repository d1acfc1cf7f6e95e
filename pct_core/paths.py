"""The files a command reads and writes, checked before it does any work.

A command that plays an episode for a minute and then cannot write its output
has wasted the minute; one that reads ``/dev/zero`` as a spec never ends. So
output paths are checked (and their directory made) up front with
:func:`check_output_file` / :func:`check_output_dir`, and small text inputs are
read with :func:`read_text_file`, which refuses what is not a regular file or
is larger than a size cap. Problems are one-line :class:`~pct_core.errors.UsageError`
(outputs) or :class:`InputFileError` (inputs, wrapped by the caller, e.g. as a
spec problem).
"""

from __future__ import annotations

import errno
import os
import shutil
import stat
import tempfile
import time
from collections.abc import Iterator, Sequence
from contextlib import contextmanager
from pathlib import Path
from typing import IO

from pct_core.errors import UsageError, shown_path

MAX_TEXT_BYTES = 1024 * 1024
"""The largest text input (spec) read: the shipped hierarchies are a few kB."""


TEMP_SUFFIX = ".tmp"
"""The ending of the temporary files :func:`write_output` and :func:`staged_output` write."""


PROBE_PREFIX = ".pct-probe-"
"""Names of the files :func:`check_output_dir` creates and removes to test writability."""


class OutputError(OSError):
    """A write to a command's own output failed (a full disk under ``pct trace``'s rows).

    Why a class of its own: it happens inside an episode, where any other exception is the
    episode's failure; this one is the output's, and ends the command with one line naming the
    file (``filename``; None is standard output), as a write outside an episode does.
    """


class InputFileError(Exception):
    """An input file that cannot be read as text; the message says why, without the name."""


def check_input_file(path: str | Path, kind: str = "file", *,
                     pipes: bool = True) -> os.stat_result:
    """``path``'s status if it is a regular file or (with ``pipes``) a pipe;
    :class:`InputFileError` if not.

    A device (``/dev/zero``), a directory or a link that loops is refused before anything
    reads it.
    """
    try:
        info = Path(path).stat()
    except FileNotFoundError:
        raise InputFileError("file not found") from None
    except OSError as exc:
        raise InputFileError(f"cannot read: {_reason(exc)}") from None
    if stat.S_ISDIR(info.st_mode):
        raise InputFileError(f"is a directory, not a {kind}")
    if not (stat.S_ISREG(info.st_mode) or (pipes and stat.S_ISFIFO(info.st_mode))):
        what = "a device, socket or pipe" if not pipes else "a device or socket"
        raise InputFileError(f"{what}, not a {kind}")
    return info


def read_text_file(path: str | Path, *, kind: str = "text file",
                   limit: int = MAX_TEXT_BYTES, pipes: bool = True) -> str:
    """The UTF-8 text of a regular file or (with ``pipes``) a pipe of at most ``limit`` bytes;
    else InputFileError.

    Reading stops after ``limit`` bytes, so a device or an endless pipe cannot fill memory.
    """
    path = Path(path)
    info = check_input_file(path, kind, pipes=pipes)
    if info.st_size > limit:
        raise InputFileError(f"{info.st_size} bytes, larger than the {_size(limit)} a "
                             f"{kind} may have")
    try:
        if stat.S_ISFIFO(info.st_mode):
            data = _read_pipe(path, limit + 1)
        else:
            with open(path, "rb") as handle:
                data = handle.read(limit + 1)  # the file may have grown since stat
    except OSError as exc:
        raise InputFileError(f"cannot read: {_reason(exc)}") from None
    if len(data) > limit:
        raise InputFileError(f"larger than the {_size(limit)} a {kind} may have")
    try:
        return data.decode("utf-8")
    except UnicodeDecodeError as exc:
        raise InputFileError(f"cannot read: not UTF-8 text (byte {exc.start})") from None


def parse_json(text: str) -> object:
    """``text`` parsed as JSON; ValueError for anything that is not (``json.JSONDecodeError``
    is one), also for nesting too deep for Python's recursive parser (a ``RecursionError``
    traceback otherwise: ``[[[[...`` 100,000 deep in a damaged ``run.json``)."""
    import json

    try:
        return json.loads(text)
    except RecursionError:
        raise ValueError("nested too deeply to be one of pctagent's files") from None


PIPE_WAIT_SECONDS = 30.0
"""How long a pipe may keep a reader waiting for its next bytes before it is given up."""
WRITER_WAIT_SECONDS = 3.0
"""How long a named pipe is given for a program to start writing to it."""


def _read_pipe(path: Path, limit: int) -> bytes:
    """Up to ``limit`` bytes of a pipe (``<(...)``, ``/dev/stdin``, a named pipe), never waiting
    for ever: a named pipe no program writes to is refused at once, and one that sends nothing
    for :data:`PIPE_WAIT_SECONDS` is given up."""
    import select

    fd = os.open(path, os.O_RDONLY | os.O_NONBLOCK)  # an open that waits for no writer
    try:
        chunks: list[bytes] = []
        size = 0
        writer_seen = False
        no_writer_until = time.monotonic() + WRITER_WAIT_SECONDS
        while size < limit:
            if writer_seen:
                ready, _, _ = select.select([fd], [], [], PIPE_WAIT_SECONDS)
                if not ready:
                    raise InputFileError(f"a pipe that sent nothing for {PIPE_WAIT_SECONDS:g} s")
            try:
                chunk = os.read(fd, min(65536, limit - size))
            except BlockingIOError:  # a writer is there but has nothing yet
                writer_seen = True
                continue
            if chunk:
                writer_seen = True
                chunks.append(chunk)
                size += len(chunk)
            elif writer_seen:  # the writer has closed its end: all the data is in
                break
            elif time.monotonic() > no_writer_until:  # no program has opened it to write
                raise InputFileError(f"a named pipe no program wrote to within "
                                     f"{WRITER_WAIT_SECONDS:g} s")
            else:
                time.sleep(0.05)
        return b"".join(chunks)
    finally:
        os.close(fd)


@contextmanager
def naming(path: str | Path) -> Iterator[None]:
    """Writes to ``path`` inside the block whose OSError names no file (a full disk under
    a library's own ``open``) are reported as errors of ``path``, not of standard output."""
    try:
        yield
    except OSError as exc:
        if exc.filename is None:
            raise OSError(exc.errno, exc.strerror or str(exc), str(path)) from None
        raise


def check_output_file(text: str, allowed: Sequence[str] | None = None, *,
                      option: str = "--out", replace: bool = False) -> Path:
    """``option``'s file: extension in ``allowed``, directory made, writable, and not there
    already unless ``replace`` (the command's ``--force``); else UsageError."""
    try:
        return _check_output_file(text, allowed, option, replace)
    except OSError as exc:  # e.g. a name too long for the file system, before anything else
        raise UsageError(f"{option} {shown_path(text)}: {_reason(exc)}") from None


def check_output_dir(text: str | Path, *, option: str = "--out") -> Path:
    """``option``'s directory, made if missing and checked writable; else UsageError."""
    try:
        return _check_output_dir(text, option)
    except OSError as exc:  # e.g. a name too long for the file system, before anything else
        raise UsageError(f"{option} {shown_path(text)}: {_reason(exc)}") from None


def _check_output_file(text: str, allowed: Sequence[str] | None, option: str,
                       replace: bool) -> Path:
    path = Path(text)
    if allowed is not None and path.suffix.lower() not in allowed:
        raise UsageError(f"{option} {text}: unknown extension {path.suffix or '(none)'!r} "
                         f"(allowed: {', '.join(allowed)})")
    if path.is_dir():
        raise UsageError(f"{option} {text}: is a directory; give a file name")
    if not replace and os.path.lexists(path):
        raise UsageError(f"{option} {shown_path(text)}: exists; add --force to replace it")
    parent = path.parent
    _make_directory(parent, text, option, "its directory")
    if path.exists():
        if not os.access(path, os.W_OK):
            raise UsageError(f"{option} {text}: cannot write: Permission denied")
    else:
        _probe_writable(parent, text, option)
    return path


def _check_output_dir(text: str | Path, option: str) -> Path:
    path = Path(text)
    if path.exists() and not path.is_dir():
        raise UsageError(f"{option} {text}: is a file, not a directory")
    _make_directory(path, str(text), option, "the directory")
    _probe_writable(path, str(text), option)
    return path


def _make_directory(directory: Path, text: str, option: str, what: str) -> None:
    blocker = _file_in_the_way(directory)
    if blocker is not None:
        raise UsageError(f"{option} {text}: {blocker} is a file, not a directory")
    try:
        directory.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise UsageError(f"{option} {text}: cannot create {what}: {_reason(exc)}") from None


def _probe_writable(directory: Path, text: str, option: str) -> None:
    """Create and remove a file in ``directory``: the only test that also catches read-only
    file systems and works for the superuser (for whom permission bits do not apply)."""
    try:
        handle, name = tempfile.mkstemp(prefix=PROBE_PREFIX, dir=directory)
    except OSError as exc:
        where = "" if directory == Path(".") else f" in {directory}"
        raise UsageError(f"{option} {text}: cannot write{where}: {_reason(exc)}") from None
    os.close(handle)
    try:
        os.unlink(name)
    except FileNotFoundError:  # removed meanwhile as stale by a process holding the lock
        pass


def _file_in_the_way(directory: Path) -> Path | None:
    """The nearest existing ancestor of ``directory`` (itself included) if it is not a directory."""
    for candidate in (directory, *directory.parents):
        if candidate.exists():
            return None if candidate.is_dir() else candidate
    return None


def _reason(exc: OSError) -> str:
    return exc.strerror or " ".join(str(exc).split())


def _size(limit: int) -> str:
    return f"{limit // (1024 * 1024)} MiB" if limit % (1024 * 1024) == 0 else f"{limit} bytes"


# --- the one checked writer -------------------------------------------------------------------
#
# Every command writes its files through these three, so they all behave the same way on a
# link, a device, a pipe or a full disk: a link is followed (its target is written, the link
# stays), a regular file is replaced atomically (readers see the old or the new content, never
# a part), a device or a pipe is written through without waiting for a reader, and an error
# is an OutputError (an OSError) naming the file the user gave (one line, see pct_core.cli;
# inside an episode it ends the command, not only the episode).


def _target(file: Path) -> tuple[Path, bool]:
    """The path a write of ``file`` lands on (links followed) and whether it is a regular file
    (or not there yet), so that it may be replaced atomically."""
    target = Path(os.path.realpath(file))
    try:
        info = target.stat()
    except FileNotFoundError:
        return target, True
    except OSError as exc:
        raise OutputError(exc.errno, exc.strerror, str(file)) from None
    return target, stat.S_ISREG(info.st_mode)


def is_regular_output(file: str | Path) -> bool:
    """Whether writing ``file`` lands on a regular file (or a new one), links followed: what
    may be written as a temporary and then renamed, rather than streamed through."""
    return _target(Path(file))[1]


def _temporary_beside(target: Path) -> Path:
    """A fresh name beside ``target``: unique per process and call, so two writers never share
    one; ``.NAME.PID.RANDOM.tmp`` (``pct eval`` removes stale ones of its directory)."""
    return target.with_name(f".{target.name}.{os.getpid()}.{os.urandom(4).hex()}{TEMP_SUFFIX}")


def open_output(file: str | Path, mode: str = "w",
                **options: object) -> IO:  # type: ignore[type-arg]
    """``file`` opened to be written as a stream (``pct trace``'s rows), following links.

    A pipe is opened without waiting: if no program reads it the answer is one line
    (``a pipe no program reads from``), not a hang. ``mode`` is ``"w"`` or ``"wb"``.
    """
    flags = os.O_WRONLY | os.O_CREAT | os.O_TRUNC | os.O_NONBLOCK | getattr(os, "O_CLOEXEC", 0)
    try:
        fd = os.open(file, flags, 0o666)
    except OSError as exc:
        if exc.errno == errno.ENXIO:
            raise OutputError(exc.errno, "a pipe no program reads from", str(file)) from None
        raise OutputError(exc.errno, exc.strerror, str(file)) from None
    os.set_blocking(fd, True)
    return open(fd, mode, **options)  # type: ignore[call-overload,no-any-return]


def _publish(tmp: Path, target: Path, file: Path, replace: bool) -> None:
    """``tmp`` becomes ``target`` in one step: renamed onto it, or with ``replace=False``
    linked to its name only if no file has it (two runs started together on one new ``--out``:
    the second is told, its output is not written over the first's)."""
    if replace:
        os.replace(tmp, target)
        return
    try:
        os.link(tmp, target)
    except FileExistsError:
        raise OutputError(errno.EEXIST, "another run wrote it while this one played; give "
                          "--force to replace it", str(file)) from None
    _remove(tmp)


def write_output(file: str | Path, data: str | bytes, *, replace: bool = True) -> None:
    """Write ``data`` (text as UTF-8) to ``file``: atomically (a temporary file beside the
    target, fsynced, then renamed onto it) when it is or will be a regular file; straight
    through when it is a device or a pipe. A link is followed, never replaced. With
    ``replace=False`` a regular file that appeared meanwhile is kept (:func:`_publish`)."""
    file = Path(file)
    payload = data if isinstance(data, bytes) else data.encode("utf-8")
    target, regular = _target(file)
    if not regular:
        with _as_output_error(file), open_output(file, "wb") as handle:
            handle.write(payload)  # /dev/full fails here or in the flush at close
        return
    tmp = _temporary_beside(target)
    try:
        with _as_output_error(file):
            with open(tmp, "xb") as handle:
                handle.write(payload)
                handle.flush()
                os.fsync(handle.fileno())
            _publish(tmp, target, file, replace)
    except BaseException:
        _remove(tmp)
        raise


@contextmanager
def staged_output(file: str | Path, *, replace: bool = True) -> Iterator[Path]:
    """A temporary path to write ``file``'s content to with a library that takes a file name
    (OpenCV, Pillow); when the block ends without an error it becomes ``file`` the way
    :func:`write_output` does, and it is removed in any case.

    Why: OpenCV removes the path it is given before it writes, so a link (to ``/dev/full``,
    or to a file elsewhere) was silently replaced by a new file; and a video killed half way
    is left as a temporary, not as a truncated ``file``. The temporary keeps ``file``'s
    extension, which such libraries read the format from. ``replace`` as in
    :func:`write_output`.
    """
    file = Path(file)
    target, regular = _target(file)
    where = target if regular else file.absolute()
    tmp = _temporary_beside(where).with_suffix(TEMP_SUFFIX + file.suffix)
    _remove_stale_temporaries(where, TEMP_SUFFIX + file.suffix)
    try:
        yield tmp
        with _as_output_error(file):
            if regular:
                with open(tmp, "rb") as handle:
                    os.fsync(handle.fileno())
                _publish(tmp, target, file, replace)
            else:
                with open(tmp, "rb") as source, open_output(file, "wb") as sink:
                    shutil.copyfileobj(source, sink, 1024 * 1024)
    finally:
        _remove(tmp)


@contextmanager
def _as_output_error(file: Path) -> Iterator[None]:
    """An OSError in the block becomes an :class:`OutputError` naming ``file`` (the name the
    user gave, not a temporary's)."""
    try:
        yield
    except OutputError:
        raise
    except OSError as exc:
        raise OutputError(exc.errno, exc.strerror, str(file)) from None


def _remove_stale_temporaries(beside: Path, ending: str) -> None:
    """Remove the temporaries of ``beside`` (``.NAME.PID.RANDOM<ending>``) whose process is
    gone: what a writer killed by SIGKILL half way left (a ``pct record`` of a long video)."""
    prefix = f".{beside.name}."
    try:
        names = os.listdir(beside.parent)
    except OSError:
        return
    for name in names:
        if not (name.startswith(prefix) and name.endswith(ending)):
            continue
        pid = name[len(prefix):].split(".", 1)[0]
        if pid.isdigit() and not pid_alive(int(pid)):
            _remove(beside.parent / name)


def pid_alive(pid: int) -> bool:
    """Whether a process ``pid`` exists (another user's counts as alive)."""
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except OSError:  # another user's process: alive
        return True
    return True


def _remove(path: Path) -> None:
    try:
        path.unlink()
    except OSError:
        pass
