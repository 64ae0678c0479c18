"""Provenance: package version, git commit, configuration hash, solver source hash.

Only the standard library is imported here, so the workflow can compute solver
hashes at planning time without loading numpy or sympy.
"""

from __future__ import annotations

import hashlib
import json
import re
import subprocess
import sys
from functools import cache
from pathlib import Path

PACKAGE = "rotorabs"
_ROOT = Path(__file__).resolve().parent


def package_version() -> str:
    """Installed version of rotorabs."""
    from rotorabs import __version__

    return __version__


@cache
def git_commit() -> str:
    """Commit of the source tree, ``+dirty`` if it has uncommitted changes; ``unknown`` outside git.
    Asked of git once per process (a job; a study's inner loops finalize datasets many times)."""
    try:
        head = subprocess.run(
            ["git", "rev-parse", "HEAD"], cwd=_ROOT, capture_output=True, text=True, check=True
        ).stdout.strip()
        dirty = subprocess.run(
            ["git", "status", "--porcelain", "--untracked-files=no", "--", "."],
            cwd=_ROOT, capture_output=True, text=True, check=True,
        ).stdout.strip()
    except (OSError, subprocess.CalledProcessError):
        return "unknown"
    return head + ("+dirty" if dirty else "")


def commit_date(commit: str) -> str | None:
    """Committer date (``YYYY-MM-DD``) of ``commit`` (a ``+dirty`` suffix is dropped), or None outside git."""
    try:
        return subprocess.run(["git", "show", "-s", "--format=%cs", commit.removesuffix("+dirty")], cwd=_ROOT,
                              capture_output=True, text=True, check=True).stdout.strip() or None
    except (OSError, subprocess.CalledProcessError):
        return None


LOCK_FILE = _ROOT.parent / "requirements.lock"
"""The pinned reproduction environment (``tools/lock_environment.py``), beside the package in a checkout."""


def _version(metadata, name: str) -> str:
    try:
        return metadata.version(name)
    except metadata.PackageNotFoundError:
        return "not installed"


@cache
def environment_lock() -> dict[str, str]:
    """Provenance of the software environment: ``environment_lock_sha256``, the SHA-256 of
    ``requirements.lock``, and ``environment_matches_lock``, ``true`` when every pinned distribution is
    installed at its pinned version, else ``false`` and the differences. Outside a checkout (a wheel install)
    there is no lock to compare with and both say so."""
    from importlib import metadata

    if not LOCK_FILE.is_file():
        return {"environment_lock_sha256": "unknown (no requirements.lock beside the package)",
                "environment_matches_lock": "unknown"}
    text = LOCK_FILE.read_text(encoding="utf-8")

    def key(name):  # PEP 503 normalised name
        return re.sub(r"[-_.]+", "-", name).lower()

    installed = {}  # from the *.dist-info folder names (name-version), first on sys.path wins: a listing, no parsing
    for folder in map(Path, sys.path):
        if folder.is_dir():
            for entry in folder.glob("*.dist-info"):
                name, _, version = entry.name.removesuffix(".dist-info").partition("-")
                installed.setdefault(key(name), version)
    differences = []
    for line in text.splitlines():
        if not line.strip() or line.startswith("#"):
            continue
        name, _, pinned = line.partition("==")
        version = installed.get(key(name)) or _version(metadata, name)
        if version != pinned:
            differences.append(f"{name} {version} (lock {pinned})")
    return {"environment_lock_sha256": hashlib.sha256(text.encode()).hexdigest(),
            "environment_matches_lock": "true" if not differences else "false: " + ", ".join(differences)}


def config_hash(config) -> str:
    """SHA-256 of the canonical JSON form of a configuration (dict, list or scalar)."""
    text = json.dumps(config, sort_keys=True, separators=(",", ":"), default=str)
    return hashlib.sha256(text.encode()).hexdigest()


@cache
def module_file(name: str) -> Path | None:
    """Source file of rotorabs module ``name`` (found on disk, nothing imported); None if not a module.
    Looked up once per name in a process (planning asks for the same modules for every rule)."""
    parts = name.split(".")[1:]
    base = _ROOT.joinpath(*parts)
    for candidate in (base.with_suffix(".py"), base / "__init__.py"):
        if candidate.is_file():
            return candidate
    return None


_IMPORT = re.compile(r"^[ \t]*(?:import[ \t]+(rotorabs[\w.]*)|from[ \t]+(rotorabs[\w.]*)[ \t]+import[ \t]+"
                     r"(\([^)]*\)|[^\n#]*))", re.M)


@cache
def _imported_modules(path: Path) -> frozenset[str]:
    """Names of rotorabs modules (and candidate submodules) imported by the source file ``path``.

    A line scan rather than a parse (parsing every source costs most of the planning time); the
    package uses absolute imports only. Names that are not modules are dropped by the caller.
    """
    found = set()
    for plain, module, names in _IMPORT.findall(path.read_text()):
        if plain:
            found.add(plain)
            continue
        found.add(module)
        for item in names.strip("() \t").replace("\n", " ").split(","):
            name = item.split(" as ")[0].strip()
            if name.isidentifier():
                found.add(f"{module}.{name}")
    return frozenset(found)


def solver_sources(*modules: str) -> list[Path]:
    """Source files of ``modules`` and every rotorabs module they import, transitively.

    Found by parsing the sources (nothing is imported), so it is cheap enough
    to run while Snakemake plans the workflow.
    """
    seen: dict[str, Path] = {}
    todo = list(modules)
    while todo:
        name = todo.pop()
        if name in seen:
            continue
        path = module_file(name)
        if path is None:
            continue
        seen[name] = path
        todo.extend(_imported_modules(path) - seen.keys())
    return sorted(set(seen.values()))


@cache
def solver_hash(*modules: str) -> str:
    """SHA-256 over the source of ``modules`` and their rotorabs imports (see :func:`solver_sources`)."""
    h = hashlib.sha256()
    for path in solver_sources(*modules):
        h.update(path.relative_to(_ROOT.parent).as_posix().encode())
        h.update(_source(path))
    return h.hexdigest()


@cache
def _source(path: Path) -> bytes:
    """The bytes of a source file, read once per process (every rule's hash covers the job layer)."""
    return path.read_bytes()
