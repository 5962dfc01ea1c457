"""Atomic outputs: a reader sees the old result or the new one, never half of one."""

from __future__ import annotations

import contextlib
import hashlib
import io
import json
import os
import shutil
import tempfile
from collections.abc import Iterable, Iterator, Sequence
from pathlib import Path
from typing import Any


class OutputExistsError(FileExistsError):
    """The output exists and is not empty, and the caller did not say --force."""


class DataError(ValueError):
    """A data file that cannot be used as it is: names the file, the line and the field."""


def _umask() -> int:
    mask = os.umask(0)
    os.umask(mask)
    return mask


def sha256_file(path: str | Path, chunk: int = 1 << 20) -> str:
    h = hashlib.sha256()
    with open(path, "rb") as f:
        while block := f.read(chunk):
            h.update(block)
    return h.hexdigest()


def atomic_write_bytes(path: str | Path, data: bytes) -> None:
    """Write ``data`` to a temporary file beside ``path``, fsync it, then rename it into place."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".tmp", dir=path.parent)
    os.chmod(tmp, 0o666 & ~_umask())  # mkstemp makes 0600; the result should read like any file
    try:
        with os.fdopen(fd, "wb") as f:
            f.write(data)
            f.flush()
            os.fsync(f.fileno())
        os.replace(tmp, path)
    except BaseException:
        with contextlib.suppress(FileNotFoundError):
            os.unlink(tmp)
        raise


def atomic_write_text(path: str | Path, text: str) -> None:
    # newline="\n" semantics: the text is written as given, UTF-8, whatever the platform
    atomic_write_bytes(path, text.encode("utf-8"))


def atomic_savefig(fig, path: str | Path, **kwargs) -> None:
    """A matplotlib figure as a PNG, rendered in memory and written atomically."""

    buf = io.BytesIO()
    fig.savefig(buf, format="png", **kwargs)
    atomic_write_bytes(path, buf.getvalue())


def dumps_jsonl(rows: Iterable[dict[str, Any]]) -> str:
    # sort_keys off: field order is part of the documented record format; ensure_ascii keeps
    # files byte-identical whatever the locale.
    return "".join(json.dumps(r, ensure_ascii=True, separators=(", ", ": ")) + "\n" for r in rows)


def read_jsonl(path: str | Path, required: Sequence[str] = ()) -> list[dict[str, Any]]:
    """The rows of a JSONL file (blank lines skipped). A line that is not JSON, or with
    ``required`` not an object with those fields, is a DataError that names the file and the line."""
    rows = []
    try:
        with open(path, encoding="utf-8") as f:
            for lineno, line in enumerate(f, 1):
                if not line.strip():
                    continue
                try:
                    row = json.loads(line)
                except json.JSONDecodeError as e:
                    raise DataError(f"{path}:{lineno}: not a JSON line: {e}") from None
                if required:
                    if not isinstance(row, dict):
                        raise DataError(f"{path}:{lineno}: not a JSON object; each line here is one object "
                                        f"with the fields {', '.join(map(repr, required))}")
                    missing = [k for k in required if k not in row]
                    if missing:
                        raise DataError(f"{path}:{lineno}: no {missing[0]!r} field (a row here needs "
                                        f"{', '.join(map(repr, required))})")
                rows.append(row)
    except IsADirectoryError:
        raise DataError(f"{path}: a directory, not a JSONL file; pass the .jsonl file (one JSON object a line)") from None
    except UnicodeDecodeError as e:
        raise DataError(f"{path}: not UTF-8 text ({e.reason} at byte {e.start})") from None
    return rows


def check_output_dir(out: str | Path, force: bool) -> Path:
    out = Path(out)
    if out.exists() and not out.is_dir():
        raise OutputExistsError(f"{out} exists and is not a directory")
    if out.exists() and any(out.iterdir()) and not force:
        raise OutputExistsError(f"{out} exists and is not empty; pass --force to replace it")
    return out


@contextlib.contextmanager
def atomic_dir(out: str | Path, force: bool = False) -> Iterator[Path]:
    """Yield a fresh temporary directory next to ``out``; on success it replaces ``out``.

    On failure the temporary directory is removed and ``out`` is left as it was.
    """
    out = check_output_dir(out, force)
    out.parent.mkdir(parents=True, exist_ok=True)
    tmp = Path(tempfile.mkdtemp(prefix=f".{out.name}.", suffix=".tmp", dir=out.parent))
    os.chmod(tmp, 0o777 & ~_umask())
    try:
        yield tmp
    except BaseException:
        shutil.rmtree(tmp, ignore_errors=True)
        raise
    old = None
    if out.exists():
        old = out.with_name(f".{out.name}.old-{os.getpid()}")
        os.replace(out, old)
    os.replace(tmp, out)
    if old is not None:
        shutil.rmtree(old, ignore_errors=True)
