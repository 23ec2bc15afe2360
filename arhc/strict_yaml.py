"""Reading YAML files strictly: a duplicate key or a syntax error is an error naming file and line.

PyYAML keeps the last of two equal keys of a mapping without a word, so a configuration or a
``--params`` file whose key appears twice silently runs with one of the two values.  The
loader of :func:`load` refuses a duplicate key, naming it, the file and both lines, and a
syntax error names the file, line and column.  Numbers are plain decimals: YAML 1.1 also
reads ``1_0`` as 10, ``017`` as 15, ``0x1f`` as 31 and ``1:30`` as 90, which a reader of the
file would not expect, so these forms are refused too.  Its messages are one line: the pipeline prints
them at parse time without a traceback (``Snakefile``), the CLI with status 2.
"""

from __future__ import annotations

import re
from pathlib import Path
from typing import Any

import yaml


class YamlFileError(ValueError):
    """A YAML file that cannot be read: missing, not text, a syntax error or a duplicate key."""


class _StrictLoader(yaml.SafeLoader):
    """``yaml.SafeLoader`` refusing a mapping with two equal keys."""


def _mapping(loader: _StrictLoader, node: yaml.MappingNode) -> dict[Any, Any]:
    seen: dict[Any, int] = {}
    for key_node, _ in node.value:  # the keys written here: a merged (<<) key may be overridden
        if key_node.tag == "tag:yaml.org,2002:merge":
            continue
        key = loader.construct_object(key_node, deep=True)
        line = key_node.start_mark.line + 1
        try:
            first = seen.get(key)
        except TypeError:  # an unhashable key: SafeLoader refuses it below, with its own message
            continue
        if first is not None:
            raise YamlFileError(f"{key_node.start_mark.name}, line {line}: duplicate key {key!r} (first at line {first})")
        seen[key] = line
    loader.flatten_mapping(node)  # then merge keys (<<), as SafeLoader does
    return loader.construct_mapping(node, deep=True)


_PLAIN_INT = re.compile(r"[-+]?(0|[1-9][0-9]*)")


def _number_form(loader: _StrictLoader, node: yaml.ScalarNode, plain: bool) -> None:
    if not plain:
        raise YamlFileError(
            f"{node.start_mark.name}, line {node.start_mark.line + 1}: {node.value!r} is not a plain decimal number "
            "(YAML 1.1 reads digit groups, leading zeros, hex and sexagesimal forms as other values); write it with digits only"
        )


def _int(loader: _StrictLoader, node: yaml.ScalarNode) -> int:
    _number_form(loader, node, bool(_PLAIN_INT.fullmatch(node.value)))
    return loader.construct_yaml_int(node)


def _float(loader: _StrictLoader, node: yaml.ScalarNode) -> float:
    _number_form(loader, node, "_" not in node.value and ":" not in node.value)
    return loader.construct_yaml_float(node)


_StrictLoader.add_constructor(yaml.resolver.BaseResolver.DEFAULT_MAPPING_TAG, _mapping)
_StrictLoader.add_constructor("tag:yaml.org,2002:int", _int)
_StrictLoader.add_constructor("tag:yaml.org,2002:float", _float)


def loads(text: str, name: str) -> Any:
    """The YAML document ``text`` (read from ``name``, for the messages), strictly."""
    loader = _StrictLoader(text)
    loader.name = name
    try:
        return loader.get_single_data()
    except yaml.MarkedYAMLError as error:
        mark = error.problem_mark or error.context_mark
        where = f"{name}, line {mark.line + 1}, column {mark.column + 1}" if mark is not None else name
        raise YamlFileError(f"{where}: not valid YAML ({error.problem or error.context})") from None
    except yaml.YAMLError as error:
        raise YamlFileError(f"{name}: not valid YAML ({str(error).splitlines()[0]})") from None
    finally:
        loader.dispose()


def load(path: str | Path) -> Any:
    """The YAML document of the file ``path``, strictly (:class:`YamlFileError` names file and line)."""
    try:
        text = Path(path).read_text(encoding="utf-8")
    except UnicodeDecodeError:
        raise YamlFileError(f"{path}: not a text file (UTF-8)") from None
    except OSError as error:
        raise YamlFileError(f"{path}: cannot read it ({error.strerror or error})") from None
    return loads(text, str(path))
