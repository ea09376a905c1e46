"""Parameter specifications: every case and method parameter has a default, a unit, an allowed
range and a description. Validation turns user strings into typed values and rejects bad input
with one error that names the field and the allowed range."""
from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any, Callable, Sequence


class ParameterError(ValueError):
    """Bad user input: names the field and what is allowed.

    A subclass of :class:`ValueError`, raised before anything is written (by :func:`pcbench.run`
    when it validates its parameters, and by :func:`pcbench.resume` for a folder it cannot
    continue). The message reads ``parameter '<name>': <what is wrong>; allowed: <what is>``.

    Parameters
    ----------
    name : str
        The parameter (or input field, e.g. ``"out"`` or ``"case"``) at fault.
    message : str
        What is wrong and what is allowed.

    Attributes
    ----------
    name : str
        The parameter at fault.

    Examples
    --------
    >>> import pcbench
    >>> try:
    ...     pcbench.run("dambreak", dp=-1.0)
    ... except pcbench.ParameterError as exc:
    ...     print(exc.name)
    dp
    """

    def __init__(self, name: str, message: str):
        super().__init__(f"parameter '{name}': {message}")
        self.name = name


@dataclass(frozen=True)
class Param:
    name: str
    default: Any
    unit: str
    doc: str
    kind: type = float            # float, int, str, bool, list (probes)
    low: float | None = None      # bounds on the value
    high: float | None = None
    low_open: bool = False        # True: value must be > low (not >=)
    high_open: bool = False
    choices: Sequence[str] | None = None
    parse: Callable[[Any], Any] | None = None  # custom parser (e.g. probe lists)
    cpp: bool = False             # True: the method's compiled parameter struct has a field of this name

    def allowed(self) -> str:
        if self.choices:
            return "one of " + ", ".join(self.choices)
        if self.low is None and self.high is None:
            return {float: "any real number", int: "any integer", str: "any string",
                    bool: "true or false", list: "a list"}.get(self.kind, "any value")
        lo = "" if self.low is None else f"{self.low:g} {'<' if self.low_open else '<='} "
        hi = "" if self.high is None else f" {'<' if self.high_open else '<='} {self.high:g}"
        return f"{lo}{self.name}{hi}"

    def convert(self, value: Any) -> Any:
        if self.parse is not None:
            try:
                return self.parse(value)
            except ParameterError:
                raise
            except Exception as exc:  # noqa: BLE001 - re-raised with the field name
                raise ParameterError(self.name, f"cannot parse {value!r}: {exc}") from None
        if self.kind is bool:
            if isinstance(value, bool):
                v = value
            elif str(value).lower() in ("1", "true", "yes", "on"):
                v = True
            elif str(value).lower() in ("0", "false", "no", "off"):
                v = False
            else:
                raise ParameterError(self.name, f"expected true or false, got {value!r}")
            return v
        if self.kind is str:
            v = str(value)
            if self.choices and v not in self.choices:
                raise ParameterError(self.name, f"{v!r} is not allowed; allowed: {self.allowed()}")
            return v
        try:
            if self.kind is int:
                if isinstance(value, float) and not value.is_integer():
                    raise ValueError
                v = int(str(value)) if not isinstance(value, (int, float)) else int(value)
            else:
                if isinstance(value, bool):
                    raise ValueError
                v = float(value)
        except (TypeError, ValueError):
            raise ParameterError(self.name, f"expected {self.kind.__name__}, got {value!r}; "
                                            f"allowed: {self.allowed()}") from None
        if isinstance(v, float) and not math.isfinite(v):
            raise ParameterError(self.name, f"must be finite, got {value!r}")
        bad = ((self.low is not None and (v <= self.low if self.low_open else v < self.low)) or
               (self.high is not None and (v >= self.high if self.high_open else v > self.high)))
        if bad:
            raise ParameterError(self.name, f"value {v!r} out of range; allowed: {self.allowed()}")
        return v


@dataclass
class ParamSet:
    """An ordered collection of Param with validation against user overrides."""

    params: list[Param] = field(default_factory=list)

    def __post_init__(self):
        self._by_name = {p.name: p for p in self.params}

    def __contains__(self, name: str) -> bool:
        return name in self._by_name

    def __getitem__(self, name: str) -> Param:
        return self._by_name[name]

    def names(self) -> list[str]:
        return [p.name for p in self.params]

    def resolve(self, overrides: dict[str, Any], context: str) -> dict[str, Any]:
        values = {p.name: p.default for p in self.params}
        for name, raw in overrides.items():
            if name not in self._by_name:
                close = [n for n in self._by_name if n.startswith(name[:3])]
                hint = f"; did you mean {', '.join(close)}?" if close else ""
                raise ParameterError(name, f"unknown parameter for {context}{hint} "
                                           f"(`pcbench params` lists them)")
            values[name] = self._by_name[name].convert(raw)
        return values


PROBE_KINDS = {
    "fluid": "fluid pressure, kernel-normalised interpolation at the point",
    "wall": "wall pressure: mean of the first-layer wall particles over sensor_size around the "
            "point (on the wall face), carried to the face",
    "force": "wall load: the normal component of the fluid's pair forces on every wall layer over "
             "sensor_size around the point (on the wall face), per unit length (Pa)",
    "eta": "free-surface elevation gauge: on the vertical line through the point, the height where "
           "the kernel-summed fluid fraction crosses 0.5, minus the point's y (the still level)",
}
PROBE_SYNTAX = ("NAME:X,Y[@fluid|@wall|@force|@eta][~GROUP], ';'-separated. ~GROUP attaches a fluid probe or "
                "gauge to a wall group (e.g. ~tank): X,Y are then in the group's frame (its position "
                "at t = 0) and the point moves with it; wall probes move with their wall particles")


def format_default(value) -> str:
    """A parameter value as `pcbench params` and the parameter reference print it (booleans as
    the accepted input true / false, floats to 6 significant digits, probes in their syntax)."""
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, float):
        return f"{value:.6g}"
    if isinstance(value, list):  # probes
        return format_probes(value) or "none"
    return str(value)


def format_probes(probes: list[dict]) -> str:
    """The probe list in its own syntax (the inverse of parse_probes)."""
    out = []
    for q in probes:
        s = f"{q['name']}:{q['x']:g},{q['y']:g}"
        if q.get("on", "fluid") != "fluid":
            s += f"@{q['on']}"
        if q.get("frame"):
            s += f"~{q['frame']}"
        out.append(s)
    return ";".join(out)


def fill_core_params(target: Any, pset: "ParamSet", values: dict) -> Any:
    """Copy every value whose Param says `cpp=True` into the compiled parameter struct `target`
    (same field name; a string choice becomes the struct's enum member of that name). A field the
    struct lacks (an older build, timed by `bench --compare-core`) is skipped while the value is
    its Param's default, and an error otherwise."""
    for prm in pset.params:
        if not prm.cpp:
            continue
        if not hasattr(target, prm.name):
            if values[prm.name] == prm.default:
                continue  # an older build without this ingredient (bench --compare-core) runs it as off
            raise AttributeError(f"{type(target).__name__} has no field {prm.name!r} (Param {prm.name} says "
                                 f"cpp=True): this build of pcbench._core predates it; allowed here: "
                                 f"{prm.name}={prm.default!r}")
        current = getattr(target, prm.name)
        value = values[prm.name]
        members = getattr(type(current), "__members__", None)
        if members is not None:          # a pybind11 enum
            value = members[value]
        setattr(target, prm.name, value)
    return target


def parse_probes(value: Any) -> list[dict]:
    """Probes as 'NAME:X,Y[@KIND][~GROUP];...' (PROBE_SYNTAX) or a list of (name, x, y[, kind[, group]])
    or {'name', 'x', 'y'[, 'on'][, 'frame']}. Each probe becomes a dict {name, x, y, on, frame}:
    `on` is one of PROBE_KINDS, `frame` the wall group it moves with (None: fixed in the lab)."""
    if value is None or value == "" or value == []:
        return []
    items: list[dict] = []

    def kind_of(tag, what) -> str:
        tag = (tag or "fluid").strip().lower()
        if tag not in PROBE_KINDS:
            raise ParameterError("probes", f"probe {what!r}: kind {tag!r} is not allowed; allowed: "
                                           f"{', '.join(PROBE_KINDS)} (NAME:X,Y@KIND)")
        return tag

    def frame_of(tag, what) -> str | None:
        if tag is None or str(tag).strip() == "":
            return None
        tag = str(tag).strip()
        if not tag.replace("_", "").isalnum():
            raise ParameterError("probes", f"probe {what!r}: wall group {tag!r} is not a name")
        return tag

    def number(text, what, axis) -> float:
        try:
            v = float(text)
        except (TypeError, ValueError):
            raise ParameterError("probes", f"probe {what!r}: {axis} = {text!r} is not a number; "
                                           f"expected {PROBE_SYNTAX}") from None
        if not math.isfinite(v):
            raise ParameterError("probes", f"probe {what!r}: {axis} must be finite")
        return v

    if isinstance(value, str):
        for chunk in value.split(";"):
            chunk = chunk.strip()
            if not chunk:
                continue
            rest, _, frame = chunk.partition("~")
            body, _, tag = rest.partition("@")
            name, _, xy = body.partition(":")
            xs, _, ys = xy.partition(",")
            if not name.strip() or not xs.strip() or not ys.strip() or "," in ys:
                raise ParameterError("probes", f"expected {PROBE_SYNTAX}; got {chunk!r}")
            items.append({"name": name.strip(), "x": number(xs, chunk, "X"), "y": number(ys, chunk, "Y"),
                          "on": kind_of(tag, chunk), "frame": frame_of(frame, chunk)})
    else:
        for it in value:
            if isinstance(it, dict):
                items.append({"name": str(it["name"]), "x": number(it["x"], it, "X"),
                              "y": number(it["y"], it, "Y"), "on": kind_of(it.get("on", "fluid"), it),
                              "frame": frame_of(it.get("frame"), it)})
            else:
                n, x, y, *rest = it
                items.append({"name": str(n), "x": number(x, it, "X"), "y": number(y, it, "Y"),
                              "on": kind_of(rest[0] if rest else "fluid", it),
                              "frame": frame_of(rest[1] if len(rest) > 1 else None, it)})
    names = [p["name"] for p in items]
    if len(set(names)) != len(names):
        raise ParameterError("probes", f"probe names must be unique, got {names}")
    reserved = {"t", "dt", "step"}
    if reserved & set(names):
        raise ParameterError("probes", f"probe names {sorted(reserved & set(names))} are reserved columns")
    return items
