# SPDX-License-Identifier: MIT
"""How strata's Python tools create files, as the C++ applications do
(apps/common/staged_file.hpp): created exclusively under an unpredictable name in the destination
directory (tempfile.mkstemp: O_CREAT | O_EXCL, no symlink followed), written, flushed, then
renamed over the final name. A failure leaves the final name as it was."""

import os
import tempfile


def _umask():
    mask = os.umask(0)
    os.umask(mask)
    return mask


def replace_file(path, write, binary=False):
    """Call write(f) on a new temporary file beside `path`, then rename it to `path`."""
    directory = os.path.dirname(os.path.abspath(path))
    fd, tmp = tempfile.mkstemp(prefix=f".{os.path.basename(path)}.", suffix=".tmp", dir=directory)
    try:
        with os.fdopen(fd, "wb" if binary else "w", newline="" if not binary else None) as f:
            write(f)
            f.flush()
            os.fsync(f.fileno())
        os.chmod(tmp, 0o644 & ~_umask())
        os.replace(tmp, path)
    finally:
        if os.path.exists(tmp):
            os.remove(tmp)


def write_text(path, text):
    """Write `text` to `path` through replace_file."""
    replace_file(path, lambda f: f.write(text))
