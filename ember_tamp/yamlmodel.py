"""A pydantic model read from a YAML file, with every problem reported as BadInput (file, line, closest key)."""

from __future__ import annotations

from pathlib import Path
from typing import Any, TypeVar

import yaml
from pydantic import BaseModel, ValidationError

from ember_tamp.errors import BadInput, Problem, closest, nearest_file

M = TypeVar("M", bound=BaseModel)


def load_model(cls: type[M], file: Path, missing: str, expected: str, empty_ok: bool = True, **extra: Any) -> M:
    """``cls`` validated from the mapping in ``file`` (and ``extra``).

    ``missing`` is the message for a file that is not there, ``expected`` for one that is not a
    mapping (an empty file reads as ``{}`` when ``empty_ok``); a missing file's message names the
    nearest file beside it. A YAML error names its line; a field error its dotted location, and
    an unknown key the closest field.
    """
    if not file.exists():
        raise BadInput(Problem(missing, file, hint=nearest_file(file)))
    try:
        doc = yaml.safe_load(file.read_text())
    except yaml.YAMLError as e:
        line = getattr(getattr(e, "problem_mark", None), "line", None)
        raise BadInput(
            Problem(f"not valid YAML: {getattr(e, 'problem', e)}", file, None if line is None else line + 1)
        ) from None
    if doc is None and empty_ok:
        doc = {}
    if not isinstance(doc, dict):
        raise BadInput(Problem(expected, file))
    try:
        return cls.model_validate({**doc, **extra})
    except ValidationError as e:
        fields = list(cls.model_fields)
        raise BadInput(
            Problem(
                f"{'.'.join(str(x) for x in err['loc'])}: {err['msg']}",
                file,
                hint=closest(str(err["loc"][0]), fields) if err["type"] == "extra_forbidden" and err["loc"] else None,
            )
            for err in e.errors()
        ) from None
