"""Reading YAML that may be hostile: safe loader, size and expansion limits, no duplicate keys.

- The file size is checked before it is read (:data:`MAX_FILE_BYTES`), and at most that many bytes are read.
- Only the safe loader is used (libyaml's ``CSafeLoader`` when available, for speed); a first pass over
  the parser's events (iterative, lazy) refuses explicit tags outside the YAML core schema (``!!python/...``,
  ``!foo``), more than :data:`MAX_ALIASES` aliases, more than :data:`MAX_EVENTS` values and nesting deeper
  than :data:`MAX_DEPTH`, before anything is composed or constructed.
- Aliases are limited (:data:`MAX_ALIASES`) and the size of the document *with aliases expanded* is
  computed on the composed graph (memoized, so linear in its size) and refused above
  :data:`MAX_NODES`: billion-laughs documents fail fast. Recursive aliases are refused.
- The depth check comes first because composing is recursive (libyaml's composer crashes the
  interpreter on documents nested ~100000 deep; PyYAML's raises RecursionError).
- Duplicate mapping keys are an error (PyYAML would silently keep the last one).
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import yaml

from mmps.errors import SpecError

MAX_FILE_BYTES = 5 * 1024 * 1024
MAX_ALIASES = 100
#: parser events (about the nodes written out) of one document: legit specs and fitted files have < 1000;
#: refused in the first, lazy pass, so a large document costs at most this many events of parsing
MAX_EVENTS = 50_000
#: nodes with aliases expanded (what readers of the data iterate over)
MAX_NODES = 200_000
MAX_DEPTH = 100
#: longest number literal (characters): a spec's numbers are at most 1e12 in magnitude
MAX_NUMBER_CHARS = 100

_CORE = "tag:yaml.org,2002:"
ALLOWED_TAGS = {_CORE + t for t in ("str", "int", "float", "bool", "null", "seq", "map")}
_NUMBERS = (_CORE + "int", _CORE + "float")
#: an explicit tag accepts the scalars the core schema would resolve to it (and an integer as a float)
_TAG_ACCEPTS = {_CORE + "int": {_CORE + "int"}, _CORE + "float": {_CORE + "float", _CORE + "int"},
                _CORE + "bool": {_CORE + "bool"}}


_FastLoader = getattr(yaml, "CSafeLoader", yaml.SafeLoader)
_OPEN = (yaml.SequenceStartEvent, yaml.MappingStartEvent)
_CLOSE = (yaml.SequenceEndEvent, yaml.MappingEndEvent)


def _check_events(text: str, file: str | None, loader: type | None = None) -> None:
    """One pass over the parser's events (iterative, no recursion): depth, aliases and explicit tags."""
    depth = aliases = 0
    for count, event in enumerate(yaml.parse(text, Loader=loader or _FastLoader)):
        if count > MAX_EVENTS:
            raise SpecError(f"the YAML document has more than {MAX_EVENTS} values (line {event.start_mark.line + 1}); "
                            "a spec or fitted file is far smaller", file=file)
        if isinstance(event, yaml.AliasEvent):
            aliases += 1
            if aliases > MAX_ALIASES:
                raise SpecError(f"too many YAML aliases (limit {MAX_ALIASES}) at line {event.start_mark.line + 1}; "
                                "write the values out instead", file=file)
            continue
        tag = getattr(event, "tag", None)
        if tag is not None and tag != "!" and tag not in ALLOWED_TAGS:
            raise SpecError(f"YAML tag {tag!r} is not allowed (line {event.start_mark.line + 1}); specs use plain "
                            "mappings, lists, numbers and strings only", file=file)
        if isinstance(event, _OPEN):
            depth += 1
            if depth > MAX_DEPTH:
                raise SpecError(f"the YAML document nests more than {MAX_DEPTH} levels deep "
                                f"(line {event.start_mark.line + 1})", file=file)
        elif isinstance(event, _CLOSE):
            depth -= 1


def _check_scalar(node: yaml.ScalarNode, loader: yaml.BaseResolver, file: str | None) -> None:
    """Number literals are short, and a scalar with an explicit tag holds what that tag reads."""
    line = node.start_mark.line + 1
    if node.tag in _NUMBERS and len(node.value) > MAX_NUMBER_CHARS:
        raise SpecError(f"line {line}: a number written with {len(node.value)} characters "
                        f"(limit {MAX_NUMBER_CHARS})", file=file)
    accepts = _TAG_ACCEPTS.get(node.tag)
    if accepts is not None and loader.resolve(yaml.ScalarNode, node.value, (True, False)) not in accepts:
        kind = node.tag[len(_CORE):]
        raise SpecError(f"line {line}: the value tagged !!{kind} is not a valid {kind}; write a plain number "
                        "or true/false without the tag", file=file)


def _check_graph(root: yaml.Node, file: str | None, loader: yaml.BaseResolver) -> None:
    """Expanded node count (aliases counted as often as they are used), duplicate keys, scalars."""
    sizes: dict[int, int] = {}
    active: set[int] = set()

    def size(node: yaml.Node) -> int:
        key = id(node)
        if key in sizes:
            return sizes[key]
        if key in active:
            raise SpecError("recursive YAML alias (a node contains itself)", file=file)
        active.add(key)
        total = 1
        if isinstance(node, yaml.ScalarNode):
            _check_scalar(node, loader, file)
        elif isinstance(node, yaml.SequenceNode):
            for child in node.value:
                total += size(child)
                if total > MAX_NODES:
                    break
        elif isinstance(node, yaml.MappingNode):
            seen: set[str] = set()
            for k, v in node.value:
                if isinstance(k, yaml.ScalarNode) and k.tag != _CORE + "merge":
                    if k.value in seen:
                        raise SpecError(f"duplicate key {k.value!r} at line {k.start_mark.line + 1}", file=file)
                    seen.add(k.value)
                total += size(k) + size(v)
                if total > MAX_NODES:
                    break
        active.discard(key)
        if total > MAX_NODES:
            raise SpecError(f"the YAML document expands to more than {MAX_NODES} nodes (alias expansion?)",
                            file=file)
        sizes[key] = total
        return total

    size(root)


def _line_map(root: yaml.Node) -> dict[str, int]:
    """``key path -> line`` (1-based) of every node, in the loader's path syntax (``a.b[2].c``)."""
    lines: dict[str, int] = {}
    seen: set[int] = set()
    todo: list[tuple[str, yaml.Node]] = [("", root)]
    while todo:
        path, node = todo.pop()
        lines.setdefault(path, node.start_mark.line + 1)
        if id(node) in seen:  # an alias: its children were mapped under their first path
            continue
        seen.add(id(node))
        if isinstance(node, yaml.MappingNode):
            for k, v in node.value:
                if isinstance(k, yaml.ScalarNode):
                    child = f"{path}.{k.value}" if path else str(k.value)
                    lines.setdefault(child, k.start_mark.line + 1)
                    todo.append((child, v))
        elif isinstance(node, yaml.SequenceNode):
            todo.extend((f"{path}[{i}]", v) for i, v in enumerate(node.value))
    return lines


def line_of(lines: dict[str, int], path: str | None) -> int | None:
    """The line of ``path`` or of its nearest ancestor in ``lines``."""
    while path:
        if path in lines:
            return lines[path]
        cut = max(path.rfind("."), path.rfind("["))
        path = path[:cut] if cut > 0 else ""
    return None


def loads_yaml(text: str, file: str | None = None, lines: dict[str, int] | None = None) -> Any:
    """Parse one YAML document safely (see the module docstring); ``None`` for an empty document.

    When ``lines`` is given it is filled with the line of every key path (for error messages)."""
    if len(text) > MAX_FILE_BYTES:
        raise SpecError(f"the text is {len(text)} characters long (limit {MAX_FILE_BYTES})", file=file)
    loader = None
    try:
        try:
            _check_events(text, file)
        except yaml.YAMLError:
            # libyaml may refuse a document (e.g. its own nesting limit, reached while scanning ahead) before
            # it yields the event that breaks one of ours: the pure-Python parser, lazy and limit-free,
            # finds our error first when there is one, else it raises the YAML error reported below
            _check_events(text, file, yaml.SafeLoader)
        loader = _FastLoader(text)
        root = loader.get_single_node()
        if root is None:
            return None
        _check_graph(root, file, loader)
        if lines is not None:
            lines.update(_line_map(root))
        try:
            return loader.construct_document(root)
        except (ValueError, OverflowError, KeyError, IndexError, TypeError):
            raise SpecError("a value cannot be read as the YAML type it has (e.g. a date that does not exist); "
                            "quote it to make it text", file=file) from None
    except yaml.MarkedYAMLError as exc:
        mark = exc.problem_mark or exc.context_mark
        where = f" (line {mark.line + 1}, column {mark.column + 1})" if mark else ""
        raise SpecError(f"invalid YAML{where}: {exc.problem or exc.context}", file=file) from None
    except yaml.YAMLError as exc:
        raise SpecError(f"invalid YAML: {exc}", file=file) from None
    except RecursionError:
        raise SpecError("the YAML document is nested too deeply", file=file) from None
    finally:
        if loader is not None:
            loader.dispose()


def read_text(path: Path, file: str | None = None) -> str:
    """Read a UTF-8 text file, refusing files larger than :data:`MAX_FILE_BYTES` before reading them."""
    name = file or str(path)
    try:
        size = path.stat().st_size
    except FileNotFoundError:
        raise SpecError("file not found", file=name) from None
    except OSError as exc:
        raise SpecError(f"cannot read the file: {exc.strerror}", file=name) from None
    if path.is_dir():
        raise SpecError("is a folder, expected a file", file=name)
    if not path.is_file():
        raise SpecError("not a regular file", file=name)
    if size > MAX_FILE_BYTES:
        raise SpecError(f"file is {size} bytes (limit {MAX_FILE_BYTES}); refusing to read it", file=name)
    try:
        with path.open("rb") as fh:
            data = fh.read(MAX_FILE_BYTES + 1)
    except OSError as exc:
        raise SpecError(f"cannot read the file: {exc.strerror}", file=name) from None
    if len(data) > MAX_FILE_BYTES:
        raise SpecError(f"file is larger than {MAX_FILE_BYTES} bytes; refusing to read it", file=name)
    try:
        return data.decode("utf-8")
    except UnicodeDecodeError as exc:
        raise SpecError(f"file is not UTF-8 text (byte {exc.start})", file=name) from None


def load_yaml(path: Path, file: str | None = None, lines: dict[str, int] | None = None) -> Any:
    """:func:`read_text` then :func:`loads_yaml`."""
    return loads_yaml(read_text(path, file), file or str(path), lines)
