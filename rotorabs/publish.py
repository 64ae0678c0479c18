"""The publishable bundle: study datasets, data dictionary, checksums, citation metadata, archive.

``results/publish/`` holds the netCDF4 datasets (checked for the CF-style
attributes, units on every variable, and no absolute paths or user names in any
attribute), ``README.md`` (the data dictionary and how to deposit and cite), ``LICENSE``
(the datasets' licence), ``MANIFEST.sha256``, ``CITATION.cff``, ``.zenodo.json`` (deposit
metadata from the ``publish`` config section) and ``rotorabs-datasets.tar.gz``. Nothing in it
carries a timestamp (the publication date is the datasets' commit date unless configured), so
publishing unchanged results twice gives identical bytes.
"""

from __future__ import annotations

import getpass
import gzip
import hashlib
import io
import json
import logging
import re
import shutil
import tarfile
from pathlib import Path

import xarray as xr

from rotorabs import provenance
from rotorabs.datasets import THESIS_REFERENCE, atomic_path, file_layout, open_dataset, write_text

REQUIRED_GLOBAL = ("Conventions", "title", "source", "history", "references", "rotorabs_version", "git_commit",
                   "config_hash", "environment_lock_sha256", "environment_matches_lock")
ARCHIVE = "rotorabs-datasets.tar.gz"
_PATH_LIKE = re.compile(r"(^|[\s'\"=(])/(home|root|tmp|work|Users|var|mnt|scratch)\b")


class PublishError(ValueError):
    """A dataset is not fit for publication."""


def check_dataset(ds: xr.Dataset, name: str) -> None:
    """Raise :class:`PublishError` unless ``ds`` has the required global attributes, ``units`` and
    ``long_name`` on every variable, and no absolute path or user name in any attribute."""
    problems = [f"missing global attribute {k}" for k in REQUIRED_GLOBAL if k not in ds.attrs]
    if not str(ds.attrs.get("Conventions", "")).startswith("CF-"):
        problems.append("Conventions is not CF-*")
    try:
        user = getpass.getuser()
    except (KeyError, OSError):  # no user database entry (containers)
        user = None
    owners = [("", ds.attrs)] + [(f"{v}.", var.attrs) for v, var in {**ds.coords, **ds.data_vars}.items()]
    for v, var in {**ds.coords, **ds.data_vars}.items():
        problems += [f"{v}: no {a}" for a in ("units", "long_name") if a not in var.attrs]
    for prefix, attrs in owners:
        for key, value in attrs.items():
            text = str(value)
            if _PATH_LIKE.search(text):
                problems.append(f"{prefix}{key} contains an absolute path")
            if user and len(user) > 2 and re.search(rf"\b{re.escape(user)}\b", text) and user != "root":
                problems.append(f"{prefix}{key} contains the user name")
    if problems:
        raise PublishError(f"{name}: " + "; ".join(problems))


def data_dictionary(datasets: dict[str, xr.Dataset]) -> str:
    """Markdown README: for each file its title, dimensions and variables (dims, units, long name)."""
    lines = ["# rotorabs datasets", "",
             f"Computed results reproducing {THESIS_REFERENCE}.", "",
             "Every file is netCDF4 with CF-1.10 style attributes. Nondimensional conventions: frequencies in "
             "/rev (time by 1/Omega), lengths by the rotor radius R, lag angle in rad; complex numbers are stored "
             "as `<name>_real` and `<name>_imag`. Provenance attributes: `rotorabs_version`, `git_commit`, "
             "`config_hash`, `environment_lock_sha256` (the pinned environment) and `environment_matches_lock`. "
             "A dimension labelled by strings (`mode`, `case`, ...) has its labels in the auxiliary "
             "coordinate `<dimension>_label`; `rotorabs.datasets.open_dataset` makes them its index again.", ""]
    for name, ds in datasets.items():
        ds = file_layout(ds)  # the variables as the file holds them
        dims = ", ".join(f"{d} ({n})" for d, n in ds.sizes.items())
        lines += [f"## `{name}`", "", ds.attrs.get("title", ""), "", f"Dimensions: {dims}", "",
                  "| variable | dimensions | units | long name |", "|---|---|---|---|"]
        for v, var in {**ds.coords, **ds.data_vars}.items():
            kind = "coordinate" if v in ds.coords else "variable"
            cells = (f"`{v}` ({kind})", ", ".join(var.dims) or "-", var.attrs.get("units", ""),
                     var.attrs.get("long_name", ""))
            lines.append("| " + " | ".join(str(c).replace("|", "\\|") for c in cells) + " |")
        lines.append("")
    return "\n".join(lines)


PLACEHOLDER_CREATOR = "rotorabs contributors"
"""The default creator of config/config.yaml: a bundle that still names it is not ready to deposit."""
DATA_LICENSE_URL = {"CC-BY-4.0": "https://creativecommons.org/licenses/by/4.0/legalcode",
                    "CC-BY-SA-4.0": "https://creativecommons.org/licenses/by-sa/4.0/legalcode",
                    "CC0-1.0": "https://creativecommons.org/publicdomain/zero/1.0/legalcode",
                    "ODC-By-1.0": "https://opendatacommons.org/licenses/by/1-0/"}


def deposit_metadata(publish: dict, version: str, commit: str) -> dict:
    """The ``publish`` config section completed for one bundle: ``version`` (null: the package version) and
    ``publication_date`` (null: the date of ``commit``, the git commit of the datasets; absent outside git)."""
    meta = dict(publish)
    meta["version"] = meta.get("version") or version
    meta["publication_date"] = meta.get("publication_date") or provenance.commit_date(commit)
    meta["commit"] = commit
    return meta


def deposit_problems(meta: dict) -> list[str]:
    """What a depositor still has to fill in before uploading the bundle (empty when it is ready)."""
    problems = []
    if any(c["name"] == PLACEHOLDER_CREATOR for c in meta["creators"]):
        problems.append(f'creators: replace "{PLACEHOLDER_CREATOR}" by the depositors (config publish.creators)')
    if not meta["related_identifiers"]:
        problems.append("related_identifiers: none given; add the verified identifiers of the thesis and of the "
                        "code repository (config publish.related_identifiers)")
    if not meta["publication_date"]:
        problems.append("publication_date: not set and no git commit to take it from (config publish.publication_date)")
    if str(meta["commit"]).endswith("+dirty") or meta["commit"] == "unknown":
        problems.append(f"the datasets were computed from an uncommitted source tree (git_commit {meta['commit']})")
    return problems


def _cff_person(creator: dict) -> list[str]:
    family, _, given = creator["name"].partition(", ")
    lines = [f'  - family-names: "{family}"', f'    given-names: "{given}"'] if given else \
        [f'  - name: "{creator["name"]}"']
    if "affiliation" in creator:
        lines.append(f'    affiliation: "{creator["affiliation"]}"')
    if "orcid" in creator:
        lines.append(f'    orcid: "https://orcid.org/{creator["orcid"]}"')
    return lines


def citation(meta: dict) -> str:
    """CITATION.cff of the dataset bundle (Citation File Format 1.2.0), naming the thesis it reproduces."""
    lines = ["cff-version: 1.2.0", 'message: "If you use these datasets, cite them and the thesis they reproduce."',
             "type: dataset", f'title: "{meta["title"]}"', f'version: "{meta["version"]}"',
             f'license: {meta["license_data"]}', f'commit: "{meta["commit"]}"']
    if meta["publication_date"]:
        lines.append(f'date-released: "{meta["publication_date"]}"')
    lines.append("authors:")
    for creator in meta["creators"]:
        lines += _cff_person(creator)
    if meta["keywords"]:
        lines.append("keywords:")
        lines += [f'  - "{k}"' for k in meta["keywords"]]
    if meta["related_identifiers"]:
        lines.append("identifiers:")
        for rel in meta["related_identifiers"]:
            kind = "doi" if rel["identifier"].startswith("10.") else "url"
            lines += [f"  - type: {kind}", f'    value: "{rel["identifier"]}"', f'    description: "{rel["relation"]}"']
    lines += ["references:", "  - type: thesis",
              '    title: "Helicopter Rotor Lag Damping Augmentation Based on a Radial Absorber and Coriolis Coupling"',
              "    authors:", "      - family-names: Byers", '        given-names: "Lynn Karen"',
              "    institution:", '      name: "The Pennsylvania State University"', "    year: 2006",
              '    thesis-type: "PhD thesis"']
    return "\n".join(lines) + "\n"


def zenodo(meta: dict) -> str:
    """Zenodo deposition metadata (``.zenodo.json``; its fields map onto DataCite)."""
    record = {
        "title": meta["title"],
        "upload_type": "dataset",
        "version": meta["version"],
        "description": "Tidy xarray/netCDF4 datasets (CF-1.10, units on every variable, provenance) reproducing the "
                       f"computed results of {THESIS_REFERENCE}. See README.md for the data dictionary and "
                       "MANIFEST.sha256 for checksums.",
        "creators": [{k: v for k, v in c.items() if k in ("name", "affiliation", "orcid")} for c in meta["creators"]],
        "access_right": meta["access_right"],
        "license": meta["license_data"].lower(),
        "keywords": list(meta["keywords"]),
        "related_identifiers": [{"identifier": r["identifier"], "relation": r["relation"],
                                 **({"resource_type": r["resource_type"]} if "resource_type" in r else {})}
                                for r in meta["related_identifiers"]],
        "references": list(meta["references"]),
        "notes": f"Computed by rotorabs {meta['version']} at git commit {meta['commit']}; the code is licensed "
                 f"{meta['license_code']}.",
    }
    if meta["publication_date"]:
        record["publication_date"] = meta["publication_date"]
    return json.dumps(record, indent=2, sort_keys=True) + "\n"


def data_license(meta: dict) -> str:
    """The bundle's LICENSE: the datasets' licence and where its legal text is."""
    return (f"The datasets, tables and documents of this bundle are licensed under {meta['license_data']}:\n"
            f"{DATA_LICENSE_URL[meta['license_data']]}\n\n"
            f"Attribution: cite the bundle (CITATION.cff) and the thesis it reproduces, {THESIS_REFERENCE}.\n"
            f"The code that computed them (rotorabs) is licensed {meta['license_code']}; see its repository.\n")


def deposit_notes(meta: dict) -> str:
    """Markdown section of the bundle README: how to deposit, how to cite, what is still missing."""
    problems = deposit_problems(meta)
    lines = ["## Depositing and citing", "",
             "Upload every file of this folder except the archive, or the archive alone, to a data repository "
             "(Zenodo reads `.zenodo.json`); cite the deposit with `CITATION.cff` and the thesis it reproduces.", ""]
    if problems:
        lines += ["Not ready to deposit yet:", ""] + [f"- {p}" for p in problems]
    else:
        lines.append("The metadata are complete.")
    return "\n".join(lines) + "\n"


def _deterministic_archive(root: Path, names: list[str], target: Path) -> None:
    """tar.gz of ``names`` under ``root`` with fixed metadata (mtime 0, uid/gid 0, sorted)."""
    buffer = io.BytesIO()
    with tarfile.open(fileobj=buffer, mode="w", format=tarfile.PAX_FORMAT) as tar:
        for name in sorted(names):
            data = (root / name).read_bytes()
            info = tarfile.TarInfo(name)
            info.size, info.mtime, info.mode = len(data), 0, 0o644
            info.uid = info.gid = 0
            info.uname = info.gname = ""
            tar.addfile(info, io.BytesIO(data))
    with atomic_path(target) as tmp:
        with open(tmp, "wb") as raw, gzip.GzipFile(fileobj=raw, mode="wb", mtime=0, filename="") as gz:
            gz.write(buffer.getvalue())


def assemble(datasets: list, extras: list, out_dir, publish: dict, version: str) -> tuple[list[Path], list[str]]:
    """Build the bundle in ``out_dir`` from dataset files (``results/<study>/<name>.nc``), extra files (e.g.
    the claims scorecard) and the ``publish`` config section (deposit metadata). Returns the files written
    and what a depositor still has to fill in (:func:`deposit_problems`)."""
    out = Path(out_dir)
    loaded = {}
    members = []
    for path in map(Path, datasets):
        name = f"{path.parent.name}/{path.name}"
        ds = open_dataset(path)
        check_dataset(ds, name)
        loaded[name] = ds
        target = out / name
        target.parent.mkdir(parents=True, exist_ok=True)
        with atomic_path(target) as tmp:
            shutil.copyfile(path, tmp)
        members.append(name)
    for path in map(Path, extras):
        with atomic_path(out / path.name) as tmp:
            shutil.copyfile(path, tmp)
        members.append(path.name)
    commits = sorted({str(ds.attrs["git_commit"]) for ds in loaded.values()})
    meta = deposit_metadata(publish, version, commits[0] if len(commits) == 1 else "mixed: " + ", ".join(commits))
    readme = data_dictionary(loaded) + "\n" + deposit_notes(meta)
    for name, text in (("README.md", readme), ("CITATION.cff", citation(meta)), (".zenodo.json", zenodo(meta)),
                       ("LICENSE", data_license(meta))):
        write_text(text, out / name)
        members.append(name)
    manifest = "".join(f"{hashlib.sha256((out / m).read_bytes()).hexdigest()}  {m}\n" for m in sorted(members))
    write_text(manifest, out / "MANIFEST.sha256")
    members.append("MANIFEST.sha256")
    _deterministic_archive(out, members, out / ARCHIVE)
    return [out / m for m in members] + [out / ARCHIVE], deposit_problems(meta)


def publish_job(datasets: list, extras: list, out_dir, metadata: dict):
    """The publish job: :func:`assemble` with the ``publish`` config section as ``metadata`` and the package
    version; logs what it wrote and each reason the bundle is not yet ready to deposit."""
    from rotorabs import __version__

    files, problems = assemble(datasets, extras, out_dir, metadata, __version__)
    log = logging.getLogger("rotorabs.job")
    log.info("published %d files to %s", len(files), out_dir)
    for problem in problems:
        log.warning("not ready to deposit: %s", problem)
