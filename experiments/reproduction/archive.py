"""Finished runs kept in the repository, so that a reproduction that takes longer than one machine
lasts goes on where it stopped: per run one xz-compressed JSON of the files the report reads.

The population is left out (it is most of a checkpoint and only a resume needs it; a finished run
is never resumed), so an archive restores a run folder that can be analysed, reported and reused,
and `evodyn evolve --resume` on it says it is finished.
"""
import json
import lzma
import os
from pathlib import Path

from .report import write_atomically

FORMAT = "evodyn-run-archive"
VERSION = 1
# What the report reads of a finished run (reproduction/measures.py, study.py, runs.py).
FILES = ("checkpoint.json", "result.json", "best.json", "log.csv")


class ArchiveError(RuntimeError):
    pass


def without_population(checkpoint_text):
    checkpoint = json.loads(checkpoint_text)
    checkpoint["ga"] = {k: v for k, v in checkpoint["ga"].items() if k != "population"}
    return json.dumps(checkpoint)


def pack(folder):
    folder = Path(folder)
    files = {name: (folder / name).read_text() for name in FILES}
    files["checkpoint.json"] = without_population(files["checkpoint.json"])
    document = {"format": FORMAT, "version": VERSION, "run": folder.name, "files": files}
    return lzma.compress(json.dumps(document, sort_keys=True).encode(), preset=9 | lzma.PRESET_EXTREME)


def save(folder, path):
    """Archives a finished run folder at `path`."""
    write_atomically(path, pack(folder))


def unpack(path):
    """The files of an archive, {name: text}; ArchiveError naming the file when it is not one."""
    try:
        document = json.loads(lzma.decompress(Path(path).read_bytes()))
    except (OSError, lzma.LZMAError, ValueError) as e:
        raise ArchiveError(f"{path}: not a readable run archive ({e})") from e
    if not isinstance(document, dict) or document.get("format") != FORMAT:
        raise ArchiveError(f"{path}: not an evodyn run archive")
    if document.get("version") != VERSION:
        raise ArchiveError(f"{path}: run archive version {document.get('version')} is not the supported {VERSION}")
    files = document.get("files")
    if not isinstance(files, dict) or set(files) != set(FILES) or not all(isinstance(t, str) for t in files.values()):
        raise ArchiveError(f"{path}: a run archive must hold exactly {', '.join(FILES)}")
    return files


def restore(path, folder):
    """Writes the archived run into `folder`, which must not exist yet; the folder appears whole or not
    at all (it is filled beside and renamed)."""
    folder = Path(folder)
    files = unpack(path)
    partial = folder.with_name(folder.name + ".restoring")
    partial.mkdir(parents=True, exist_ok=True)
    for name, text in files.items():
        (partial / name).write_text(text)
    os.replace(partial, folder)
