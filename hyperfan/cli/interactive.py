"""``hyperfan interactive SURFACE``: the thesis' interactive mode, in a terminal.

The session holds one decorated triangulation (and the history of the ones before it).
After every change it shows the triangulation, its cone in horocycle-length coordinates
(dimension, rays) and the cone's facets, numbered, each with the edges weakly Delaunay on
it: the flips the thesis' program tells you to make to cross it.  Commands::

    flip E [E ...]     flip edges by label (e or ~e), in order; all or none
    cross K            cross facet K: the flip algorithm at p + t d (p inside facet K, d
                       pointing out of the cone), as the fan traversal does; it ends in
                       the maximal cone on the other side
    delaunay [W ...]   flip to Delaunay at the weight W (default: perturbed (1,...,1))
    undo [N]           go back N steps (default 1)
    history            the steps so far
    show               show the current triangulation and cone again
    fan                compute the whole fan and name the current cone (A, B, ... as
                       'hyperfan plot' letters them)
    draw FILE          draw the current surface, the edges to flip dashed (png/svg/pdf;
                       needs hyperfan[plot]; also: picture)
    save FILE [FORMAT] write the current surface (hyperfan, halfedges or polymake)
    help [COMMAND]     this text, or one command's
    quit               leave (also: exit, q, Ctrl-D); with unsaved changes it says so
                       and offers to save

A command that fails is explained and changes nothing: the session's surface is never lost.
Ctrl-C cancels the command that runs (or the line being typed), not the session.  On a
terminal, lines are edited and recalled (arrow keys, history) where Python has readline;
the history is kept between sessions in ``$XDG_STATE_HOME/hyperfan/history`` (by default
``~/.local/state/hyperfan/history``; ``HYPERFAN_HISTORY=FILE`` chooses another file and
``HYPERFAN_HISTORY=`` keeps none), like Python's own ``~/.python_history``.  ``fan`` shows
its progress on a terminal, as ``hyperfan fan`` does.
"""

from __future__ import annotations

import argparse
import os
import shlex
import sys
from pathlib import Path
from typing import Callable, TextIO

from ..errors import HyperfanError, InputError
from ..io.atomic import atomic_write
from ..numbers import format_rational
from ..secondary.triangulation_cone import TriangulationWithCone
from ..surface.delaunay import PerturbedWeight, flip_to_delaunay
from ..surface.formats import FORMATS, read_surface, write_surface
from ..surface.triangulation import DecoratedTriangulation, half_edge_label

HELP = __doc__.split("Commands::", 1)[1].split("A command that fails", 1)[0].rstrip()
ALIASES = {"picture": "draw", "exit": "quit", "q": "quit"}


def command_help() -> dict[str, str]:
    """Each command's lines of :data:`HELP`, by name."""
    entries: dict[str, list[str]] = {}
    name = ""
    for line in HELP.splitlines():
        if line.startswith("    ") and not line.startswith("     "):
            name = line.split()[0]
            entries[name] = []
        if name:
            entries[name].append(line)
    return {key: "\n".join(lines) for key, lines in entries.items()}


def register(subparsers: argparse._SubParsersAction) -> None:
    parser = subparsers.add_parser(
        "interactive",
        help="flip edges and cross facets by hand, seeing the cone of each triangulation",
        description="The thesis' interactive mode: shows the current triangulation and its cone (rays, facets, and "
        "for each facet the edges to flip to cross it); commands flip, cross, delaunay, undo, history, show, fan, "
        "draw, save, help [COMMAND], quit. Reads commands from standard input (one per line; on a terminal with "
        "line editing and history). Leaving with unsaved changes says so and offers to save.",
    )
    parser.add_argument("surface", help="surface file (hyperfan, half-edge or polymake JSON)")
    parser.add_argument("--fan", help="a fan file of the same surface, to name the cones (A, B, ...) as 'hyperfan plot' does")
    parser.set_defaults(func=run_interactive)


def parse_half_edge(token: str, num_edges: int) -> int:
    """``"3"`` or ``"~3"`` to the half-edge, with a message naming the range when it is not one."""
    text = token.strip()
    negative = text.startswith("~")
    digits = text[1:] if negative else text
    if not digits.isdigit():
        raise InputError(f"{token!r} is not an edge label (write e or ~e, e in 0..{num_edges - 1})")
    e = int(digits)
    if e >= num_edges:
        raise InputError(f"there is no edge {e}: edges are 0..{num_edges - 1}")
    return ~e if negative else e


class Session:
    """One interactive session; :meth:`execute` runs one command line."""

    def __init__(self, surface: DecoratedTriangulation, out: TextIO = sys.stdout, fan=None, phases=None):
        self.current = surface
        self.phases = phases  # the command line's Phases: progress of 'fan' on a terminal
        self.steps: list[tuple[str, DecoratedTriangulation]] = []  # (what was done, the surface before it)
        self.out = out
        self.fan = fan  # FanSection, to name cones
        self.saved = surface  # the surface as last saved (or read): leaving without saving loses the changes
        self._cone: TriangulationWithCone | None = None
        self.commands: dict[str, Callable[[list[str]], None]] = {
            "flip": self.cmd_flip,
            "cross": self.cmd_cross,
            "delaunay": self.cmd_delaunay,
            "undo": self.cmd_undo,
            "history": self.cmd_history,
            "show": self.cmd_show,
            "fan": self.cmd_fan,
            "draw": self.cmd_draw,
            "save": self.cmd_save,
            "help": self.cmd_help,
        }

    # -- state -----------------------------------------------------------------------------

    @property
    def cone(self) -> TriangulationWithCone:
        if self._cone is None or self._cone.triangulation is not self.current:
            self._cone = TriangulationWithCone(self.current)
        return self._cone

    def say(self, text: str = "") -> None:
        print(text, file=self.out)

    def change(self, what: str, new: DecoratedTriangulation) -> None:
        self.steps.append((what, self.current))
        self.current = new
        self.show()

    def cone_name(self) -> str | None:
        if self.fan is None:
            return None
        rays = frozenset(self.cone.cone.rays)
        for index, cone in enumerate(self.fan.cones):
            if frozenset(self.fan.rays[i] for i in cone.ray_indices) == rays:
                return self.fan.labels[index]
        return None

    def show(self) -> None:
        t = self.current
        tc = self.cone
        cone = tc.cone
        self.say(f"triangulation: {t.cycle_string()}")
        self.say(f"lengths: {' '.join(f'{e}:{format_rational(x)}' for e, x in enumerate(t.lengths))}")
        if cone.is_full_dimensional:
            kind = "a maximal cone"
        elif cone.dim == 0:
            kind = "{0}: empty (this triangulation is Delaunay for no weight; try 'delaunay')"
        else:
            kind = f"lower-dimensional, dimension {cone.dim} of {cone.ambient_dim} (try 'delaunay' or flips)"
        name = self.cone_name()
        if name is not None:
            kind += f", cone {name} of the fan"
        self.say(f"cone: {kind}")
        if tc.trivial_edges:
            self.say(f"  edges weakly Delaunay everywhere (trivial inequality): {' '.join(map(str, tc.trivial_edges))}")
        self.say(f"  rays: {'  '.join('(' + ','.join(map(str, r)) + ')' for r in cone.rays)}")
        if cone.dim == 0:
            return
        self.say("  facets (cross K crosses facet K; the edges listed are the ones to flip):")
        for i, normal in enumerate(cone.facets):
            rays = " ".join(str(j) for j in sorted(cone.facet_incidences[i]))
            if tc.facet_in_orthant_boundary(i):
                where = "orthant boundary, no neighbour"
            else:
                edges = tc.weakly_delaunay_on_facet(i)
                where = "flip " + " ".join(map(str, edges)) if edges else "no edge to flip"
                if len(edges) > 1:
                    where += f"  ({len(edges)} flips)"
            self.say(f"  {i}: normal ({','.join(map(str, normal))}), rays {rays}: {where}")

    # -- commands ----------------------------------------------------------------------------

    def execute(self, line: str) -> bool:
        """Run one command line; ``False`` when the session should end."""
        try:
            words = shlex.split(line, comments=True)
        except ValueError as error:
            self.say(f"error: cannot read the command: {error}")
            return True
        if not words:
            return True
        name, arguments = words[0].lower(), words[1:]
        name = ALIASES.get(name, name)
        if name == "quit":
            return False
        command = self.commands.get(name)
        if command is None:
            close = [c for c in self.commands if c.startswith(name[:2])]
            hint = f" (did you mean {' or '.join(close)}?)" if close else ""
            self.say(f"error: unknown command {words[0]!r}{hint}; 'help' lists the commands")
            return True
        try:
            command(arguments)
        except HyperfanError as error:
            self.say(f"error: {error}")
            self.say("(nothing was changed)")
        except (ValueError, OSError) as error:
            self.say(f"error: {error}")
            self.say("(nothing was changed)")
        return True

    def cmd_help(self, arguments: list[str]) -> None:
        if not arguments:
            self.say("commands:" + HELP)
            return
        entries = command_help()
        for word in arguments:
            name = ALIASES.get(word.lower(), word.lower())
            if name not in entries:
                raise InputError(f"no command {word!r}; the commands are {', '.join(entries)}")
            self.say(entries[name])

    @property
    def unsaved(self) -> bool:
        """Whether the current surface differs from the one last saved (or read)."""
        return self.current != self.saved

    def cmd_show(self, arguments: list[str]) -> None:
        self.show()

    def cmd_flip(self, arguments: list[str]) -> None:
        if not arguments:
            raise InputError("flip needs one or more edge labels, e.g. 'flip 3' or 'flip 3 ~4'")
        edges = [parse_half_edge(a, self.current.num_edges) for a in arguments]
        new = self.current
        for e in edges:
            new = new.flip(e)  # raises FlipError for a self-folded edge; nothing is changed then
        self.say(f"flipped {' '.join(half_edge_label(e) for e in edges)}")
        self.change("flip " + " ".join(half_edge_label(e) for e in edges), new)

    def cmd_cross(self, arguments: list[str]) -> None:
        cone = self.cone.cone
        if len(arguments) != 1 or not arguments[0].isdigit():
            raise InputError(f"cross needs one facet number, 0..{len(cone.facets) - 1}")
        k = int(arguments[0])
        if not cone.is_full_dimensional:
            raise InputError("this cone is not maximal: its facets do not separate two maximal cones; "
                             "use 'delaunay' to get to a maximal cone first")
        if not 0 <= k < len(cone.facets):
            raise InputError(f"there is no facet {k}: facets are 0..{len(cone.facets) - 1}")
        if self.cone.facet_in_orthant_boundary(k):
            raise InputError(f"facet {k} lies in the orthant's boundary (a coordinate is 0): nothing is on its other side")
        across, flips = self.cone.cross(k)
        new = across.triangulation
        self.say(f"crossed facet {k} by flipping {' '.join(map(str, flips)) or 'nothing'}")
        self.change(f"cross {k} (flips {' '.join(map(str, flips))})", new)

    def cmd_delaunay(self, arguments: list[str]) -> None:
        n = self.current.num_punctures
        if arguments:
            if len(arguments) != n:
                raise InputError(f"a weight has {n} entries, one per puncture; got {len(arguments)}")
            weight = tuple(self.current.backend.parse(a, f"weight of puncture {v}") for v, a in enumerate(arguments))
            if any(x <= 0 for x in weight):
                raise InputError("the flip algorithm needs a positive weight (every entry > 0)")
            description = " ".join(arguments)
        else:
            weight = PerturbedWeight(tuple(self.current.backend.one for _ in range(n)))
            description = "(1,...,1) perturbed"
        new, flips = flip_to_delaunay(self.current, weight)
        if not flips:
            self.say(f"already Delaunay at {description}")
            return
        self.say(f"flip algorithm at {description}: flipped {' '.join(map(str, flips))}")
        self.change(f"delaunay {description}", new)

    def cmd_undo(self, arguments: list[str]) -> None:
        count = 1
        if arguments:
            if not arguments[0].isdigit() or int(arguments[0]) < 1:
                raise InputError("undo takes a positive number of steps")
            count = int(arguments[0])
        if not self.steps:
            raise InputError("nothing to undo: this is the surface the session started with")
        if count > len(self.steps):
            raise InputError(f"only {len(self.steps)} step(s) to undo")
        for _ in range(count):
            what, before = self.steps.pop()
            self.current = before
            self.say(f"undone: {what}")
        self.show()

    def cmd_history(self, arguments: list[str]) -> None:
        if not self.steps:
            self.say("no steps yet")
        for i, (what, _) in enumerate(self.steps, 1):
            self.say(f"  {i}. {what}")

    def cmd_fan(self, arguments: list[str]) -> None:
        from ..plot.fan_geometry import FanSection
        from ..secondary.traversal import secondary_fan

        if self.phases is None:
            self.fan = FanSection(secondary_fan(self.current))
        else:
            with self.phases.phase("traversal", "cones", open_ended=True) as progress:
                self.fan = FanSection(secondary_fan(self.current, progress=progress))
        self.say(f"the fan has {len(self.fan.cones)} maximal cones, f-vector {' '.join(map(str, self.fan.f_vector))}")
        name = self.cone_name()
        self.say(f"the current cone is {name}" if name else "the current cone is not a maximal cone of the fan")

    def cmd_draw(self, arguments: list[str]) -> None:
        if len(arguments) != 1:
            raise InputError("draw needs a file name, e.g. 'draw now.png'")
        from ..plot.surface_pictures import draw_surface

        if not arguments[0].lower().endswith((".png", ".svg", ".pdf")):
            raise InputError("the picture file must end in .png, .svg or .pdf")
        edges: list[int] = []
        tc = self.cone
        if tc.cone.dim:
            for i in range(len(tc.cone.facets)):
                if not tc.facet_in_orthant_boundary(i):
                    edges += tc.weakly_delaunay_on_facet(i)
        picture = draw_surface(self.current, arguments[0], highlight=edges)
        picture.figure.clf()
        self.say(f"picture written: {arguments[0]} (dashed: edges to flip at some facet)")

    def cmd_save(self, arguments: list[str]) -> None:
        if not 1 <= len(arguments) <= 2:
            raise InputError(f"save needs a file name and optionally a format ({', '.join(FORMATS)})")
        fmt = arguments[1] if len(arguments) == 2 else "hyperfan"
        if fmt not in FORMATS:
            raise InputError(f"unknown format {fmt!r}; choose one of {', '.join(FORMATS)}")
        write_surface(self.current, arguments[0], fmt)
        self.saved = self.current
        self.say(f"surface saved: {arguments[0]} ({fmt})")


class LineReader:
    """The session's input: ``read(prompt)`` is the next line, or ``None`` at the end of input.

    On a terminal the prompt is shown, and when the stream is the process's standard input
    the line is read with :func:`input`, which edits lines and keeps a history through
    :mod:`readline` where Python has it (not every platform does).  Ctrl-C while a line is
    typed raises :class:`KeyboardInterrupt` to the caller, which drops the line.
    """

    def __init__(self, stream: TextIO, out: TextIO):
        self.stream = stream
        self.out = out
        self.interactive = stream.isatty()
        self.line_editing = self.interactive and stream is sys.stdin and out is sys.stdout and _readline() is not None

    def read(self, prompt: str) -> str | None:
        if self.line_editing:
            try:
                return input(prompt)
            except EOFError:
                return None
        if self.interactive:
            print(prompt, end="", file=self.out, flush=True)
        line = self.stream.readline()
        return line if line else None


HISTORY_LINES = 1000  # kept between sessions


def history_file() -> Path | None:
    """Where the line history is kept between sessions (see the module docstring), or None."""
    chosen = os.environ.get("HYPERFAN_HISTORY")
    if chosen is not None:
        return Path(chosen) if chosen else None
    state = os.environ.get("XDG_STATE_HOME") or str(Path.home() / ".local" / "state")
    return Path(state) / "hyperfan" / "history"


def load_history(readline, path: Path | None) -> None:
    """Recall the lines of earlier sessions (a missing or unreadable file recalls none)."""
    if readline is None or path is None:
        return
    try:
        readline.read_history_file(str(path))
    except OSError:
        pass


def save_history(readline, path: Path | None) -> None:
    """Keep the last :data:`HISTORY_LINES` lines for the next session, through the one atomic
    writer; a place that cannot be written keeps nothing and says nothing (the session's work
    is not at stake)."""
    if readline is None or path is None:
        return
    count = readline.get_current_history_length()
    lines = [readline.get_history_item(i) for i in range(max(1, count - HISTORY_LINES + 1), count + 1)]
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        atomic_write(path, "".join(f"{line}\n" for line in lines if line))
    except (OSError, HyperfanError):
        pass


def _readline():
    """The readline module, set up to complete command names; ``None`` where there is none."""
    try:
        import readline
    except ImportError:  # pragma: no cover - e.g. some Windows Pythons
        return None
    names = sorted({*command_help(), *ALIASES})

    def complete(text: str, state: int) -> str | None:
        matches = [n + " " for n in names if n.startswith(text)] if " " not in readline.get_line_buffer().lstrip() else []
        return matches[state] if state < len(matches) else None

    readline.set_completer(complete)
    readline.parse_and_bind("tab: complete")
    return readline


PROMPT = "hyperfan> "


def run_session(session: Session, stream: TextIO) -> int:
    reader = LineReader(stream, session.out)
    readline = sys.modules.get("readline") if reader.line_editing else None  # set up by the reader
    history = history_file() if readline is not None else None
    load_history(readline, history)
    try:
        return _converse(session, reader)
    finally:
        save_history(readline, history)


def _converse(session: Session, reader: LineReader) -> int:
    session.say("hyperfan interactive: 'help' lists the commands, 'quit' leaves.")
    session.show()
    while True:
        try:
            line = reader.read(PROMPT)
        except KeyboardInterrupt:  # Ctrl-C while typing: drop the line
            session.say("\n(line dropped; 'quit' leaves)")
            continue
        if line is None:
            if reader.interactive:
                session.say()
            break
        if not reader.interactive:
            session.say(f"> {line.rstrip()}")
        try:
            if not session.execute(line):
                break
        except KeyboardInterrupt:  # Ctrl-C while a command runs: cancel it, keep the session
            session.say("interrupted: the command was cancelled and nothing was changed")
    offer_to_save(session, reader)
    session.say(f"bye ({len(session.steps)} step(s); 'save' keeps a surface)")
    return 0


def offer_to_save(session: Session, reader: LineReader) -> None:
    """On leaving with unsaved changes: say so, and on a terminal ask for a file to save to
    (until a save works, or the answer is empty, or the input ends)."""
    if not session.unsaved:
        return
    session.say(f"the current surface has unsaved changes ({len(session.steps)} step(s) since the start)")
    if not reader.interactive:
        session.say("not saved: no terminal to ask on ('save FILE' before leaving keeps the surface)")
        return
    while True:
        try:
            answer = reader.read("save it to (file name; empty: leave without saving): ")
        except KeyboardInterrupt:
            answer = None
        if answer is None or not answer.strip():
            session.say("\nleft without saving" if answer is None else "left without saving")
            return
        session.execute("save " + shlex.quote(answer.strip()))
        if not session.unsaved:
            return


def run_interactive(args: argparse.Namespace) -> int:
    surface = read_surface(args.surface)
    fan = None
    if args.fan:
        from ..io import read_fan
        from ..plot.fan_geometry import FanSection

        fan = FanSection(read_fan(args.fan))
        if fan.ambient_dim != surface.num_punctures:
            raise InputError(f"the fan file is for {fan.ambient_dim} punctures, the surface has {surface.num_punctures}")
    return run_session(Session(surface, sys.stdout, fan, args.phases), sys.stdin)
