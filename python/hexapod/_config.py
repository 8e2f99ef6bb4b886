"""Keyword arguments → the env config table, with the TOML config's key names.

``HexapodEnv(reward={"speed": 5.0}, **{"obs.prev_action": True}, v_target=0.3)`` means the same as
the TOML table::

    v_target = 0.3
    [reward]
    speed = 5.0
    [obs]
    prev_action = true

The table is parsed in Rust by the same ``deny_unknown_fields`` parser as a config file, so a
misspelt key raises ``ValueError`` with the message TOML gives.
"""

from __future__ import annotations

import json
from collections.abc import Mapping
from typing import Any


def _put(table: dict[str, Any], path: list[str], value: Any) -> None:
    """Set ``table[path[0]][path[1]]... = value``, merging tables that meet."""
    head, rest = path[0], path[1:]
    if not rest:
        if isinstance(value, Mapping) and isinstance(table.get(head), dict):
            for k, v in value.items():
                _put(table[head], str(k).split("."), v)
        else:
            table[head] = _plain(value)
        return
    inner = table.setdefault(head, {})
    if not isinstance(inner, dict):
        raise ValueError(f"env config: `{head}` is set to a value and also used as a table")
    _put(inner, rest, value)


def _plain(value: Any) -> Any:
    """Copy nested mappings into dicts (dotted keys inside them are expanded too)."""
    if isinstance(value, Mapping):
        out: dict[str, Any] = {}
        for k, v in value.items():
            _put(out, str(k).split("."), v)
        return out
    return value


def nest(*sources: Mapping[str, Any] | None) -> dict[str, Any]:
    """Merge mappings of nested or dotted keys into one nested table; later sources win."""
    table: dict[str, Any] = {}
    for source in sources:
        for key, value in (source or {}).items():
            _put(table, str(key).split("."), value)
    return table


def _json_default(value: Any) -> Any:
    # NumPy scalars and arrays arrive from users' code.
    if hasattr(value, "tolist"):
        return value.tolist()
    raise TypeError(f"env config: {value!r} ({type(value).__name__}) is not a TOML value")


def to_json(table: Mapping[str, Any]) -> str:
    """The table as the JSON the native layer parses (NaN is refused: TOML settings are finite)."""
    try:
        return json.dumps(table, allow_nan=False, default=_json_default)
    except ValueError as e:
        raise ValueError(f"env config: {e}") from None
