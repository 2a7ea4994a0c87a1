"""Reading input text files the same way in every stage: UTF-8, or an error naming the line."""

from __future__ import annotations

from pathlib import Path

from foonkb.runtime.errors import InputError


def read_text_file(path: Path) -> str:
    """Read a file as UTF-8, or raise an InputError naming the first undecodable line.

    Only regular files: a device or a pipe (``/dev/zero``) could be read forever.
    """
    try:
        if path.exists() and not path.is_dir() and not path.is_file():
            raise InputError(path, None, "not a regular file (a device or a pipe); give a file")
        data = path.read_bytes()
    except FileNotFoundError:
        raise InputError(path, None, "no such file") from None
    except IsADirectoryError:
        raise InputError(path, None, "is a directory, expected a file") from None
    except OSError as error:
        raise InputError(path, None, f"cannot read: {error.strerror}") from None
    try:
        text = data.decode("utf-8")
    except UnicodeDecodeError as error:
        line = data.count(b"\n", 0, error.start) + 1
        raise InputError(path, line, f"not UTF-8 (byte 0x{data[error.start]:02x})") from None
    return text.removeprefix("\ufeff")
