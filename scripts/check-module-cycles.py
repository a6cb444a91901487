#!/usr/bin/env python3
"""Find import circles between the source files of each crate in the workspace.

An edge runs from file A to file B when A names an item that B defines: through a `use`
(`use crate::nn::lanes::F64x2;`, `use super::{Matrix, NnError};`) or a path in its code
(`crate::rng::uniform(..)`, `super::kernels::dot(..)`, `kernels::try_layer(..)` after
`use crate::nn::kernels;`). A circle (A reaches itself along edges) means neither file can be
read, changed or moved without the other, which is what the rule forbids.

Two things are deliberately not edges, so that the usual layout passes:
- A parent's `mod child;` is a declaration of structure, not a use of the child's contents.
- Re-exports are followed to the file that defines the item: `use super::Matrix` in
  `nn/tape.rs`, where `nn.rs` has `pub use matrix::Matrix`, is an edge to `nn/matrix.rs`,
  not to `nn.rs`. A facade parent that re-exports its children is then never in a circle
  with them, unless a child uses an item the parent itself defines; that item belongs in a
  child of its own.
The script exits 1 and lists every circle, with one path of edges around it.

    scripts/check-module-cycles.py                      every crate: crates/*/src, web/src
    scripts/check-module-cycles.py crates/icepole       only the crates (folders) given
    scripts/check-module-cycles.py --self-test          checks the checker on tiny crates

What it reads is text, not a compiled crate, so it sees every `#[cfg]` branch at once, and
it does not expand macros (a path a macro builds from pieces is not seen; a path written in a
macro's body is). An item a module takes in with `use path::*` is attributed to the file of
`path`'s module unless that module names it as a child module or a `use` of its own.
Python 3 standard library only.
"""

from __future__ import annotations

import re
import sys
import tempfile
from dataclasses import dataclass, field
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent

# --- Reading a file as tokens ---------------------------------------------------------------

TOKEN = re.compile(
    r"""
    (?P<space>\s+)
  | (?P<line_comment>//[^\n]*)
  | (?P<block_comment>/\*)
  | (?P<raw_string>b?r(?P<hashes>\#*)")
  | (?P<string>b?"(?:[^"\\]|\\.)*")
  | (?P<char>b?'(?:[^'\\\n]|\\(?:x[0-9a-fA-F]{2}|u\{[0-9a-fA-F]{1,6}\}|.))')
  | (?P<lifetime>'[A-Za-z_][A-Za-z0-9_]*)
  | (?P<ident>(?:r\#)?[A-Za-z_][A-Za-z0-9_]*|\$crate)
  | (?P<path_sep>::)
  | (?P<number>[0-9][0-9A-Za-z_.]*)
  | (?P<punct>.)
    """,
    re.VERBOSE | re.DOTALL,
)


@dataclass
class Token:
    kind: str  # "ident", "string", "::" or a punctuation character
    text: str
    line: int


def tokens(source: str) -> list[Token]:
    """The identifiers, strings, `::` and punctuation of `source`; no comments or spaces."""
    out: list[Token] = []
    at, line = 0, 1
    while at < len(source):
        m = TOKEN.match(source, at)
        assert m is not None
        kind = m.lastgroup if m.lastgroup != "hashes" else "raw_string"
        end = m.end()
        if m.group("block_comment"):
            depth, end = 1, m.end()
            while depth and end < len(source):
                if source.startswith("/*", end):
                    depth, end = depth + 1, end + 2
                elif source.startswith("*/", end):
                    depth, end = depth - 1, end + 2
                else:
                    end += 1
        elif m.group("raw_string"):
            close = '"' + m.group("hashes")
            end = source.find(close, m.end())
            end = len(source) if end < 0 else end + len(close)
            out.append(Token("string", source[m.end() : end - len(close)], line))
        elif m.group("string"):
            out.append(Token("string", m.group("string")[m.group("string").index('"') + 1 : -1], line))
        elif m.group("ident"):
            text = m.group("ident")
            out.append(Token("ident", text[2:] if text.startswith("r#") else text, line))
        elif m.group("path_sep"):
            out.append(Token("::", "::", line))
        elif m.group("punct"):
            out.append(Token(m.group("punct"), m.group("punct"), line))
        line += source.count("\n", at, end)
        at = end
    return out


# --- Modules and what they name --------------------------------------------------------------


@dataclass
class Reference:
    """A path named in `module`'s code, from the module's point of view."""

    segments: list[str]
    line: int
    in_use: bool


@dataclass
class Module:
    path: tuple[str, ...]
    file: Path
    parent: "Module | None"
    children: dict[str, "Module"] = field(default_factory=dict)
    # Names a `use` brings in: name -> the path it stands for.
    bindings: dict[str, list[str]] = field(default_factory=dict)
    globs: list[list[str]] = field(default_factory=list)
    references: list[Reference] = field(default_factory=list)
    # Where `mod child;` finds its file: <children_dir>/child.rs or child/mod.rs.
    children_dir: Path = ROOT


def parse_use_tree(toks: list[Token], i: int, prefix: list[str], out: list) -> int:
    """Reads one use tree at `toks[i]`; appends (segments, binding name or "*") to `out`."""
    segments = list(prefix)
    while i < len(toks):
        t = toks[i]
        if t.kind == "::":
            i += 1
        elif t.kind == "{":
            i += 1
            while toks[i].kind != "}":
                i = parse_use_tree(toks, i, segments, out)
                if toks[i].kind == ",":
                    i += 1
            return i + 1
        elif t.kind == "*":
            out.append((segments, "*"))
            return i + 1
        elif t.kind == "ident" and t.text == "as":
            alias = toks[i + 1].text
            if alias != "_":
                out.append((segments, alias))
            return i + 2
        elif t.kind == "ident":
            segments = segments + [t.text]
            i += 1
        else:
            break
    if segments and segments != prefix:
        name = segments[-1]
        if name == "self":
            segments = segments[:-1]
            name = segments[-1] if segments else "self"
        out.append((segments, name))
    return i


def read_module_file(module: Module, crate_files: dict[Path, Module]) -> None:
    """Fills `module` (and the modules its file declares) from its file."""
    crate_files[module.file] = module
    toks = tokens(module.file.read_text(encoding="utf-8"))
    scopes: list[Module | None] = [module]  # one entry per open `{`: a module or None
    pending_path: str | None = None
    i = 0

    def current() -> Module:
        return next(s for s in reversed(scopes) if s is not None)

    while i < len(toks):
        t = toks[i]
        scope = current()
        if t.kind == "#" and i + 2 < len(toks) and toks[i + 1].kind in "[!":
            # An attribute: remember `#[path = "..."]`, skip the rest.
            start = i + 1 if toks[i + 1].kind == "[" else i + 2
            depth, j = 0, start
            while j < len(toks):
                depth += {"[": 1, "]": -1}.get(toks[j].kind, 0)
                if depth == 0:
                    break
                j += 1
            body = toks[start + 1 : j]
            if len(body) == 3 and body[0].text == "path" and body[2].kind == "string":
                pending_path = body[2].text
            i = j + 1
            continue
        if t.kind == "ident" and t.text == "pub" and i + 1 < len(toks) and toks[i + 1].kind == "(":
            # `pub(crate)`, `pub(in crate::x)`: a visibility, not a reference.
            j = i + 1
            while toks[j].kind != ")":
                j += 1
            i = j + 1
            continue
        if t.kind == "ident" and t.text == "mod" and i + 2 < len(toks) and toks[i + 1].kind == "ident":
            name, after = toks[i + 1].text, toks[i + 2].kind
            if after == ";":
                child = declare_file_module(scope, name, pending_path)
                if child is not None:
                    read_module_file(child, crate_files)
                i += 3
            elif after == "{":
                inline = Module(scope.path + (name,), scope.file, scope)
                inline.children_dir = (
                    scope.file.parent / pending_path
                    if pending_path
                    else scope.children_dir / name
                )
                scope.children[name] = inline
                scopes.append(inline)
                i += 3
            else:
                i += 1
            pending_path = None
            continue
        if t.kind == "ident" and t.text == "use" and i + 1 < len(toks) and toks[i + 1].kind in ("ident", "::"):
            trees: list = []
            j = parse_use_tree(toks, i + 1, [], trees)
            for segments, name in trees:
                if segments and segments[0] == "":
                    continue
                if name == "*":
                    scope.globs.append(segments)
                else:
                    scope.bindings[name] = segments
                scope.references.append(Reference(segments, t.line, True))
            while j < len(toks) and toks[j].kind != ";":
                j += 1
            i = j + 1
            continue
        if t.kind == "{":
            scopes.append(None)
        elif t.kind == "}":
            if len(scopes) > 1:
                scopes.pop()
        elif t.kind == "ident" and i + 1 < len(toks) and toks[i + 1].kind == "::" and (
            i == 0 or toks[i - 1].kind != "::"
        ):
            # The start of a path such as `crate::rng::uniform` or `kernels::dot`.
            segments, j = [t.text], i + 1
            while j + 1 < len(toks) and toks[j].kind == "::" and toks[j + 1].kind == "ident":
                segments.append(toks[j + 1].text)
                j += 2
            scope.references.append(Reference(segments, t.line, False))
            i = j
            continue
        pending_path = None if t.kind not in ("#",) and t.kind != "ident" else pending_path
        i += 1


def declare_file_module(parent: Module, name: str, path_attr: str | None) -> Module | None:
    if path_attr is not None:
        base = parent.file.parent if parent.children_dir == children_dir_of(parent.file) else parent.children_dir
        file = (base / path_attr).resolve()
    else:
        file = parent.children_dir / f"{name}.rs"
        if not file.exists():
            file = parent.children_dir / name / "mod.rs"
    if not file.exists():
        print(f"warning: {rel(parent.file)}: no file for `mod {name};`", file=sys.stderr)
        return None
    child = Module(parent.path + (name,), file, parent)
    child.children_dir = children_dir_of(file)
    parent.children[name] = child
    return child


def children_dir_of(file: Path) -> Path:
    if file.name in ("mod.rs", "lib.rs", "main.rs") or file.parent.name == "bin":
        return file.parent
    return file.parent / file.stem


# --- Following paths to the file that defines what they name ---------------------------------


def resolve(module: Module, segments: list[str], root: Module, seen=None) -> Module | None:
    """The module whose file defines what `segments` names, seen from `module`; None when the
    path leaves the crate (std, another crate) or names nothing this script can see."""
    seen = set() if seen is None else seen
    key = (module.path, tuple(segments))
    if key in seen:
        return None
    seen.add(key)
    if not segments:
        return module
    first, rest = segments[0], segments[1:]
    if first in ("crate", "$crate"):
        start = root
    elif first == "super":
        if module.parent is None:
            return None
        start = module.parent
    elif first == "self":
        start = module
    elif first in module.children:
        start, rest = module.children[first], rest
    elif first in module.bindings:
        target = resolve(module, module.bindings[first], root, seen) if module.bindings[first] != [first] else None
        if target is None:
            return None
        return walk(target, rest, root, seen)
    else:
        return None
    return walk(start, rest, root, seen)


def walk(module: Module, rest: list[str], root: Module, seen) -> Module:
    """Follows `rest` down from `module` through child modules and re-exports."""
    for at, name in enumerate(rest):
        if name in ("super", "self"):
            module = resolve(module, rest[at:], root, seen) or module
            return module
        if name in module.children:
            module = module.children[name]
            continue
        if name in module.bindings:
            target = resolve(module, module.bindings[name], root, seen)
            if target is None:
                return module
            return walk(target, rest[at + 1 :], root, seen)
        for glob in module.globs:
            source = resolve(module, glob, root, seen)
            if source is not None and (name in source.children or name in source.bindings):
                return walk(source, rest[at:], root, seen)
        return module  # an item this module defines
    return module


# --- The graph and its circles ---------------------------------------------------------------


def crate_roots(crate_dir: Path) -> list[Path]:
    src = crate_dir / "src"
    roots = [src / name for name in ("lib.rs", "main.rs") if (src / name).exists()]
    roots += sorted((src / "bin").glob("*.rs")) if (src / "bin").is_dir() else []
    return roots


def import_graph(root_file: Path) -> dict[Path, dict[Path, list[str]]]:
    """file -> imported file -> the references that import it ("line N: path")."""
    root = Module((), root_file, None)
    root.children_dir = children_dir_of(root_file)
    files: dict[Path, Module] = {}
    read_module_file(root, files)
    graph: dict[Path, dict[Path, list[str]]] = {f: {} for f in files}

    def visit(module: Module) -> None:
        for ref in module.references:
            target = resolve(module, ref.segments, root)
            if target is not None and target.file != module.file:
                why = f"line {ref.line}: {'use ' if ref.in_use else ''}{'::'.join(ref.segments)}"
                graph[module.file].setdefault(target.file, []).append(why)
        for child in module.children.values():
            visit(child)

    visit(root)
    return graph


def circles(graph: dict[Path, dict[Path, list[str]]]) -> list[list[Path]]:
    """The strongly connected components with more than one file (Tarjan's algorithm)."""
    index: dict[Path, int] = {}
    low: dict[Path, int] = {}
    stack: list[Path] = []
    on_stack: set[Path] = set()
    found: list[list[Path]] = []

    def connect(v: Path) -> None:
        index[v] = low[v] = len(index)
        stack.append(v)
        on_stack.add(v)
        for w in sorted(graph[v]):
            if w not in index:
                connect(w)
                low[v] = min(low[v], low[w])
            elif w in on_stack:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            component = []
            while True:
                w = stack.pop()
                on_stack.discard(w)
                component.append(w)
                if w == v:
                    break
            if len(component) > 1:
                found.append(sorted(component))

    sys.setrecursionlimit(10_000)
    for v in sorted(graph):
        if v not in index:
            connect(v)
    return found


def shortest_circle(graph, component: list[Path]) -> list[Path]:
    """A shortest circle through the first file of `component`, as a list of files."""
    start, members = component[0], set(component)
    paths = {start: [start]}
    queue = [start]
    while queue:
        v = queue.pop(0)
        for w in sorted(graph[v]):
            if w == start:
                return paths[v] + [start]
            if w in members and w not in paths:
                paths[w] = paths[v] + [w]
                queue.append(w)
    return component


def rel(path: Path) -> str:
    try:
        return str(path.relative_to(ROOT))
    except ValueError:
        return str(path)


# --- The checker's own test ------------------------------------------------------------------

# Tiny crates, each with the circles the checker must report (as sets of files under src/).
SELF_TEST_CRATES = {
    "two files that import each other": (
        {
            "lib.rs": "mod a;\nmod b;\n",
            "a.rs": "use crate::b::B;\npub struct A(pub B);\n",
            "b.rs": "pub struct B;\npub fn make() -> crate::a::A { crate::a::A(B) }\n",
        },
        [{"a.rs", "b.rs"}],
    ),
    "a circle of three through a re-export": (
        {
            "lib.rs": "mod a;\nmod b;\nmod c;\npub use c::C;\n",
            "a.rs": "use crate::b::B;\npub struct A;\n",
            "b.rs": "pub struct B(pub crate::C);\n",
            "c.rs": "pub struct C;\nfn f() { let _ = crate::a::A; }\n",
        },
        [{"a.rs", "b.rs", "c.rs"}],
    ),
    "a child that uses an item its parent defines": (
        {
            "lib.rs": "mod mdp;\n",
            "mdp.rs": "mod env;\npub use env::MdpEnv;\npub struct Mdp;\n",
            "mdp/env.rs": "use super::Mdp;\npub struct MdpEnv(pub Mdp);\n",
        },
        [{"mdp.rs", "mdp/env.rs"}],
    ),
    "a facade whose children import each other through it": (
        {
            "lib.rs": "mod mdp;\n",
            "mdp.rs": "mod env;\nmod table;\npub use env::MdpEnv;\npub use table::Mdp;\n",
            "mdp/env.rs": "use super::Mdp;\npub struct MdpEnv(pub Mdp);\n",
            "mdp/table.rs": "/// Not `use super::MdpEnv;`: comments are not read.\npub struct Mdp;\n",
        },
        [],
    ),
    "a parent that only declares the child that uses it": (
        {
            "lib.rs": "mod a;\npub struct Root;\n",
            "a.rs": "use crate::Root;\npub fn root() -> Root {\n    Root\n}\n",
        },
        [],
    ),
}


def self_test() -> int:
    """Runs the checker on SELF_TEST_CRATES; 0 when every crate gives the circles expected."""
    failures = 0
    for name, (files, expected) in SELF_TEST_CRATES.items():
        with tempfile.TemporaryDirectory() as tmp:
            src = Path(tmp) / "src"
            for relative, text in files.items():
                (src / relative).parent.mkdir(parents=True, exist_ok=True)
                (src / relative).write_text(text, encoding="utf-8")
            found = [
                {str(f.relative_to(src.resolve())) for f in component}
                for component in circles(import_graph((src / "lib.rs").resolve()))
            ]
        key = lambda circle: sorted(circle)  # noqa: E731
        ok = sorted(found, key=key) == sorted(expected, key=key)
        failures += not ok
        print(f"{'ok  ' if ok else 'FAIL'} {name}" + ("" if ok else f": expected {expected}, found {found}"))
    return 1 if failures else 0


def main(args: list[str]) -> int:
    if any(a in ("-h", "--help") for a in args):
        print(__doc__)
        return 0
    if args == ["--self-test"]:
        return self_test()
    crates = [ROOT / a for a in args] if args else sorted(
        d for d in [*(ROOT / "crates").iterdir(), ROOT / "web"] if (d / "Cargo.toml").exists()
    )
    total = 0
    for crate in crates:
        roots = crate_roots(crate)
        if not roots:
            print(f"{rel(crate)}: no src/lib.rs, src/main.rs or src/bin/*.rs", file=sys.stderr)
            return 2
        for root_file in roots:
            graph = import_graph(root_file)
            found = circles(graph)
            total += len(found)
            status = "no circles" if not found else f"{len(found)} circle(s)"
            print(f"{rel(root_file)}: {len(graph)} files, {status}")
            for component in found:
                print(f"  circle among {len(component)} files: " + ", ".join(rel(f) for f in component))
                loop = shortest_circle(graph, component)
                for a, b in zip(loop, loop[1:]):
                    print(f"    {rel(a)} -> {rel(b)} ({graph[a][b][0]})")
    return 1 if total else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
