"""The pipeline's configuration, checked while Snakemake parses the workflow, before anything is written.

The Snakefile calls :func:`check_files` on every configuration file before Snakemake's own
reading counts, :func:`check_schema` on the merged configuration and, last,
:func:`check_output_dir`.  Each raises :class:`ConfigError` with a one-line message naming the
file or key; the Snakefile prints it without a traceback and stops before ``workdir:`` creates
``output_dir``, so a refused configuration leaves nothing behind.

Where the pipeline writes (``output_dir``)
------------------------------------------
* a relative path is a folder below the repository (``output/<name>`` for your own
  configurations; ``..`` may not leave the repository);
* ``.``, the repository itself, holds the committed full run (``report/``, ``results/``): only
  the full configuration (``config/config.yaml`` unchanged by ``--configfile`` or ``--config``)
  may write there, so that a small or modified run never overwrites the committed report;
* an absolute path outside the repository is how a user writes elsewhere on purpose (e.g. a
  scratch disk); an absolute path into the repository is judged as the relative path it names.
"""

from __future__ import annotations

import math
import os
from collections.abc import Iterable, Mapping
from pathlib import Path
from typing import Any

from .strict_yaml import YamlFileError, load as load_yaml

#: The largest integer a configuration value may be: beyond it, conversions to a 64-bit number
#: (numpy, a float's 53-bit mantissa aside) overflow or lose the value.
MAX_INTEGER = 2**53
_ONE_LINE = "^[^\\r\\n]+$"  # the schema's pattern of a one-line text


class ConfigError(ValueError):
    """A configuration that cannot run (the one-line message names the file or key and the fix)."""


def refuse(error: Exception) -> None:
    """Stop the parse of the workflow with ``error``'s one-line message: Snakemake prints a
    ``SystemExit``'s message without a traceback and exits with status 1."""
    raise SystemExit(f"Configuration refused: {error}")


def _key(path: Iterable[Any]) -> str:
    return ".".join(str(part) for part in path) or "(top level)"


def _walk(value: Any, path: tuple[Any, ...] = ()) -> Iterable[tuple[tuple[Any, ...], Any]]:
    yield path, value
    if isinstance(value, Mapping):
        for key, item in value.items():
            yield from _walk(item, (*path, key))
    elif isinstance(value, list):
        for index, item in enumerate(value):
            yield from _walk(item, (*path, index))


def _at(document: Any, where: tuple[Any, ...]) -> Any:
    for key in where:
        if not isinstance(document, Mapping) or key not in document:
            return None
        document = document[key]
    return document


def check_files(paths: Iterable[str | Path], overlays: Iterable[str | Path] = ()) -> None:
    """Every configuration file read strictly (duplicate keys, YAML errors: file and line).

    ``overlays`` are the files merged over the default ones (``paths``, by ``--configfile``): an
    empty mapping in one of them where the default has a non-empty one changes nothing (Snakemake
    merges mappings key by key), so ``scenarios: {}`` would silently run every scenario of the
    default; it is refused.
    """
    overlays = [Path(path) for path in overlays]
    defaults: dict[str, Any] = {}
    for path in [*map(Path, paths), *overlays]:
        try:
            document = load_yaml(path)
        except YamlFileError as error:
            raise ConfigError(f"config file {error}") from None
        if path not in overlays:
            defaults = merged(defaults, document or {})
            continue
        for where, value in _walk(document):
            if isinstance(value, Mapping) and not value and where and _at(defaults, where):
                raise ConfigError(
                    f"config file {path}: {_key(where)} is an empty mapping, which changes nothing (config files "
                    "are merged key by key over config/config.yaml); list what it should hold instead"
                )


def check_values(config: Mapping[str, Any]) -> None:
    """No number of the configuration overflows or is not finite (named by its key)."""
    for where, value in _walk(config):
        if isinstance(value, bool):
            continue
        if isinstance(value, int) and abs(value) > MAX_INTEGER:
            raise ConfigError(f"config {_key(where)}: {str(value)[:20]}... is too large (at most {MAX_INTEGER})")
        if isinstance(value, float) and not math.isfinite(value):
            raise ConfigError(f"config {_key(where)}: {value} is not a finite number")


def check_schema(config: Mapping[str, Any], schema: str | Path) -> None:
    """The configuration against the JSON schema; the first error, named by its key, in one line."""
    import jsonschema

    check_values(config)
    validator = jsonschema.Draft202012Validator(load_yaml(schema))
    error = jsonschema.exceptions.best_match(validator.iter_errors(dict(config)))
    if error is not None:
        message = error.message.splitlines()[0]
        if error.validator == "pattern" and error.validator_value == _ONE_LINE:
            message = f"{str(error.instance)[:60]!r} must be one line (no line breaks: it reaches the report's headings and lists)"
        raise ConfigError(f"config {_key(error.absolute_path)}: {message}")


def _inside(path: Path, folder: Path) -> bool:
    return path == folder or folder in path.parents


def output_folder(output_dir: str, repository: str | Path, full: bool) -> Path:
    """The folder ``output_dir`` names (the module docstring's rules), or :class:`ConfigError`.

    Parameters
    ----------
    output_dir : the configuration's ``output_dir``.
    repository : the repository (the Snakefile's folder).
    full : whether the configuration is the full one (``config/config.yaml`` unchanged).
    """
    repository = Path(repository).resolve()
    given = Path(output_dir)
    if given.is_absolute():
        target = Path(os.path.normpath(given))
        if not _inside(target.resolve(), repository):
            return target  # named on purpose: outside the repository
        output_dir = os.path.relpath(target.resolve(), repository)
    relative = os.path.normpath(output_dir)
    if relative == ".." or relative.startswith(".." + os.sep):
        raise ConfigError(
            f"config output_dir: {output_dir!r} leaves the repository; use a folder below it (e.g. output/<name>) "
            "or, to write elsewhere on purpose, an absolute path"
        )
    target = (repository / relative).resolve()
    # a symlinked output/ (e.g. to a scratch disk) is the user's choice; other escapes are not
    if not (_inside(target, repository) or _inside(target, (repository / "output").resolve())):
        raise ConfigError(f"config output_dir: {output_dir!r} resolves to {target}, outside the repository")
    if relative == "." and not full:
        raise ConfigError(
            "config output_dir: '.' is the full run's folder (the committed report/ and results/), and this is not the "
            "full configuration (config/config.yaml as it is); give this run its own folder, e.g. output/<name>"
        )
    return target


def merged(base: Mapping[str, Any], overlay: Mapping[str, Any]) -> dict[str, Any]:
    """``overlay`` merged over ``base`` as Snakemake merges config files (mappings key by key)."""
    out = dict(base)
    for key, value in overlay.items():
        out[key] = merged(out[key], value) if isinstance(value, Mapping) and isinstance(out.get(key), Mapping) else value
    return out


def is_full(config: Mapping[str, Any], full_files: Iterable[str | Path]) -> bool:
    """Whether ``config`` is the full configuration: the files ``full_files`` merged, unchanged."""
    full: dict[str, Any] = {}
    for path in full_files:
        full = merged(full, load_yaml(path) or {})
    return dict(config) == full
