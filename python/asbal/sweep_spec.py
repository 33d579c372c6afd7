"""The sweep spec (TOML or JSON), read and checked whole before any task starts.

    deck = "base.dat"          # the base deck, relative to the spec; ${name} marks a parameter
    results = "results"        # the results folder, relative to the spec (default: NAME-results)
    seeds = [1, 2]             # optional: every combination once per seed, given to the deck as ${seed}
    collect = ["s33", "vma"]   # optional: measurement keys kept from the end of each run (default: all)
    threads = 1                # optional: engine threads per task (default 1)
    [parameters]
    rate = [1e-4, 2e-4]        # a non-empty list of numbers, or of strings

Every combination of the parameters' values (and seeds) is one task. Every mistake is a SpecError
"SPEC: KEY: what was expected", raised before anything runs.
"""
from __future__ import annotations

import hashlib
import itertools
import json
import os
import re
import string
from dataclasses import dataclass, field

KNOWN_KEYS = ("deck", "results", "seeds", "collect", "threads", "parameters", "name")
_NAME = re.compile(r"[A-Za-z_][A-Za-z0-9_]*\Z")
_MAX_TASKS = 100_000


class SpecError(ValueError):
    """A sweep spec that cannot run: the message names the spec file and the key."""


@dataclass
class Task:
    id: str
    params: dict
    deck_text: str
    deck_name: str
    collect: list
    threads: int


@dataclass
class Sweep:
    spec_path: str
    name: str
    deck_path: str
    results: str
    parameters: dict
    seeds: list | None
    collect: list
    threads: int
    tasks: list = field(default_factory=list)


def _load(path: str) -> dict:
    try:
        with open(path, "rb") as f:
            raw = f.read()
    except OSError as e:
        raise SpecError(f"{path}: cannot read the spec: {e.strerror}") from None
    try:
        if path.endswith(".json"):
            data = json.loads(raw.decode("utf-8"))
        elif path.endswith(".toml"):
            import tomllib

            data = tomllib.loads(raw.decode("utf-8"))
        else:
            raise SpecError(f"{path}: expected a .toml or .json spec")
    except (ValueError, UnicodeDecodeError) as e:
        if isinstance(e, SpecError):
            raise
        raise SpecError(f"{path}: not valid {'JSON' if path.endswith('.json') else 'TOML'}: {e}") from None
    if not isinstance(data, dict):
        raise SpecError(f"{path}: expected a table of keys at the top")
    return data


def _is_number(v) -> bool:
    return isinstance(v, (int, float)) and not isinstance(v, bool)


def _values(spec: str, key: str, v) -> list:
    if not isinstance(v, list) or not v:
        raise SpecError(f"{spec}: {key}: expected a non-empty list of values, got {json.dumps(v)}")
    if all(_is_number(x) for x in v) or all(isinstance(x, str) for x in v):
        if len(set(map(repr, v))) != len(v):
            raise SpecError(f"{spec}: {key}: a value is given twice in {json.dumps(v)}")
        return v
    raise SpecError(f"{spec}: {key}: expected numbers or strings (all of one kind), got {json.dumps(v)}")


def _task_id(params: dict) -> str:
    text = ",".join(f"{k}={v!r}" if not isinstance(v, str) else f"{k}={v}" for k, v in params.items())
    safe = re.sub(r"[^A-Za-z0-9._=,+-]", "_", text)
    digest = hashlib.sha1(json.dumps(params, sort_keys=True).encode()).hexdigest()[:8]
    return (safe if len(safe) <= 120 else safe[:100]) + "-" + digest


def load_spec(path: str | os.PathLike, results: str | None = None) -> Sweep:
    """Read and check a spec; returns the Sweep with its tasks. Raises SpecError."""
    from . import _core, check_deck_text, units

    spec = os.fspath(path)
    data = _load(spec)
    base = os.path.dirname(os.path.abspath(spec))
    for k in data:
        if k not in KNOWN_KEYS:
            raise SpecError(f"{spec}: {k}: unknown key (expected one of {', '.join(KNOWN_KEYS)})")

    deck = data.get("deck")
    if not isinstance(deck, str) or not deck:
        raise SpecError(f"{spec}: deck: expected the base deck's file name, got {json.dumps(deck)}")
    deck_path = os.path.join(base, deck)
    try:
        with open(deck_path, encoding="utf-8") as f:
            template = f.read()
    except OSError as e:
        raise SpecError(f"{spec}: deck: cannot read {deck_path}: {e.strerror}") from None

    params = data.get("parameters", {})
    if not isinstance(params, dict):
        raise SpecError(f"{spec}: parameters: expected a table of name = [values]")
    parameters = {}
    for name, v in params.items():
        if not _NAME.match(name) or name == "seed":
            raise SpecError(f"{spec}: parameters.{name}: expected a name of letters, digits and _ (not 'seed')")
        parameters[name] = _values(spec, f"parameters.{name}", v)

    seeds = data.get("seeds")
    if seeds is not None:
        seeds = _values(spec, "seeds", seeds)
        if not all(isinstance(s, int) and not isinstance(s, bool) and s >= 0 for s in seeds):
            raise SpecError(f"{spec}: seeds: expected integers >= 0, got {json.dumps(seeds)}")

    # Every parameter must mark a place in the deck, and every mark must have values.
    placeholders = {}
    for lineno, line in enumerate(template.splitlines(), 1):
        for m in string.Template.pattern.finditer(line):
            name = m.group("named") or m.group("braced")
            if name:
                placeholders.setdefault(name, lineno)
            elif m.group("invalid") is not None:
                raise SpecError(f"{spec}: deck: {deck_path}:{lineno}: a '$' that is not ${{name}}")
    given = dict(parameters)
    if seeds is not None:
        given["seed"] = seeds
    for name in given:
        if name not in placeholders:
            key = "seeds" if name == "seed" else f"parameters.{name}"
            raise SpecError(f"{spec}: {key}: unknown parameter: the deck {deck} has no ${{{name}}}")
    for name, lineno in placeholders.items():
        if name not in given:
            raise SpecError(f"{spec}: parameters: {deck_path}:{lineno} uses ${{{name}}}, which has no values")

    known = list(units())
    collect = data.get("collect", known)
    if not isinstance(collect, list) or not collect or not all(isinstance(c, str) for c in collect):
        raise SpecError(f"{spec}: collect: expected a non-empty list of measurement names, got {json.dumps(collect)}")
    for c in collect:
        if c not in known:
            raise SpecError(f"{spec}: collect: unknown measurement '{c}' (expected some of {', '.join(known)})")

    threads = data.get("threads", 1)
    if not isinstance(threads, int) or isinstance(threads, bool) or not 1 <= threads <= 256:
        raise SpecError(f"{spec}: threads: expected an integer 1..256, got {json.dumps(threads)}")
    name = data.get("name", os.path.splitext(os.path.basename(spec))[0])
    if not isinstance(name, str) or not name:
        raise SpecError(f"{spec}: name: expected a string")
    res = data.get("results", f"{name}-results")
    if not isinstance(res, str) or not res:
        raise SpecError(f"{spec}: results: expected a folder name")

    count = 1
    for v in given.values():
        count *= len(v)
    if count > _MAX_TASKS:
        raise SpecError(f"{spec}: parameters: {count} combinations exceed the limit of {_MAX_TASKS} tasks")

    sweep = Sweep(spec, name, deck_path, results or os.path.join(base, res), parameters, seeds, collect, threads)
    deck_name = os.path.basename(deck_path)
    names = list(given)
    for combo in itertools.product(*given.values()):
        p = dict(zip(names, combo))
        text = string.Template(template).substitute({k: str(v) for k, v in p.items()})
        label = f"{deck_name} with " + ", ".join(f"{k}={v}" for k, v in p.items())
        try:
            check_deck_text(text, label)
        except _core.DeckError as e:
            raise SpecError(f"{spec}: parameters: the deck does not parse with these values:\n{e}") from None
        sweep.tasks.append(Task(_task_id(p), p, text, deck_name, collect, threads))
    return sweep
