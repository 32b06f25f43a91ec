"""The tables of the bad-input suite: every command and file format, one row per bad input.

A case is ``(id, argv, files, message)``: the command line (``{name}`` is the path of the file
``name`` in the run's folder, ``{dir}`` the folder itself), the files written before the run
(text, or a function of the good files of :data:`GOOD`, which the suite makes first) and a
substring the error message must contain.  Every case must exit with status 2.
"""

from __future__ import annotations

import json
from typing import Any, Callable, Union

Content = Union[str, bytes, Callable[[dict[str, str]], str]]
Case = tuple[str, list[str], dict[str, Content], str]

TETRAHEDRON = {
    "triangulation": "(0,1,2)(~0,3,4)(~1,~4,5)(~2,~5,~3)",
    "lengths": ["1", "1", "1", "1", "1", "1"],
}


def surface(**changes: Any) -> str:
    data = dict(TETRAHEDRON, **changes)
    return json.dumps({k: v for k, v in data.items() if v is not None})


def replace(name: str, old: str, new: str, count: int = 1) -> Callable[[dict[str, str]], str]:
    """The good file ``name`` with ``old`` replaced (which must occur)."""

    def make(good: dict[str, str]) -> str:
        assert old in good[name], (name, old)
        return good[name].replace(old, new, count)

    return make


def json_edit(name: str, edit: Callable[[Any], Any]) -> Callable[[dict[str, str]], str]:
    """The good JSON file ``name`` changed in place by ``edit(data)``."""

    def make(good: dict[str, str]) -> str:
        data = json.loads(good[name])
        edit(data)
        return json.dumps(data)

    return make


def stream_edit(line: int, edit: Callable[[Any], Any]) -> Callable[[dict[str, str]], str]:
    """The good stream with its line ``line`` (0: the header) changed in place by ``edit``."""

    def make(good: dict[str, str]) -> str:
        lines = good["stream"].splitlines()
        data = json.loads(lines[line])
        edit(data)
        lines[line] = json.dumps(data)
        return "\n".join(lines) + "\n"

    return make


HUGE = "7" * 3_000_000  # a 3 MB number
DEEP = "[" * 100_000

# -- surface files: every command that reads one -----------------------------------------------

BAD_SURFACES: list[tuple[str, Content, str]] = [
    ("empty", "", "malformed JSON"),
    ("not-json", "hello", "malformed JSON at line 1"),
    ("truncated", surface()[:-5], "malformed JSON"),
    ("array", "[1, 2, 3]", "JSON object"),
    ("string", '"surface"', "JSON object"),
    ("no-known-key", "{}", "cannot tell the surface format"),
    ("binary", b"\xff\xfe\x00\x01", "not a text file"),
    ("huge-number", '{"triangulation": "(0,1,2)(~0,~1,~2)", "lengths": [' + HUGE + ", 1, 1]}", "--max-digits"),
    ("huge-string-number", '{"triangulation": "(0,1,2)(~0,~1,~2)", "lengths": ["' + HUGE + '", "1", "1"]}', "--max-digits"),
    ("deep", DEEP, "nested"),
    ("deep-in-object", '{"triangulation": ' + DEEP, "nested"),
    ("triangulation-number", surface(triangulation=5), "'triangulation' must be a str"),
    ("lengths-missing", surface(lengths=None), "'lengths' is missing"),
    ("lengths-string", surface(lengths="1 1 1 1 1 1"), "'lengths' must be a list"),
    ("lengths-float", surface(lengths=[1.5, 1, 1, 1, 1, 1]), "float"),
    ("lengths-word", surface(lengths=["one", "1", "1", "1", "1", "1"]), "one"),
    ("lengths-zero", surface(lengths=["0", "1", "1", "1", "1", "1"]), "positive"),
    ("lengths-negative", surface(lengths=["-1", "1", "1", "1", "1", "1"]), "positive"),
    ("lengths-null", surface(lengths=[None, "1", "1", "1", "1", "1"]), "length"),
    ("lengths-bool", surface(lengths=[True, "1", "1", "1", "1", "1"]), "length"),
    ("lengths-nested", surface(lengths=[["1"], "1", "1", "1", "1", "1"]), "length"),
    ("lengths-too-few", surface(lengths=["1", "1"]), "6"),
    ("lengths-too-many", surface(lengths=["1"] * 9), "6"),
    ("lengths-zero-denominator", surface(lengths=["1/0", "1", "1", "1", "1", "1"]), "1/0"),
    ("lengths-infinity", surface(lengths=["inf", "1", "1", "1", "1", "1"]), "inf"),
    ("lengths-nan", surface(lengths=["nan", "1", "1", "1", "1", "1"]), "nan"),
    ("cycle-unclosed", surface(triangulation="(0,1,2)(~0,3,4"), "cycle notation"),
    ("cycle-garbage", surface(triangulation="hello"), "cycle notation"),
    ("cycle-empty", surface(triangulation="", lengths=[]), "triangulation"),
    ("cycle-two-sides", surface(triangulation="(0,1)(~0,~1)", lengths=["1", "1"]), "triangle"),
    ("cycle-no-twin", surface(triangulation="(0,1,2)", lengths=["1", "1", "1"]), "twin"),
    ("cycle-half-edge-twice", surface(triangulation="(0,0,1)(~0,~1,2)(~2,3,~3)", lengths=["1"] * 4), "half-edge 0 is repeated"),
    ("cycle-gap-in-labels", surface(triangulation="(0,1,7)(~0,~1,~7)", lengths=["1"] * 3), "edge"),
    ("punctures-number", surface(punctures=5), "punctures"),
    ("punctures-too-few", surface(punctures=[[0, 1]]), "puncture numbering"),
    ("punctures-words", surface(punctures=[["a", "b"]] * 6), "'a' is not an integer"),
    ("punctures-inconsistent", surface(punctures=[[0, 0]] * 6), "punctures"),
    ("halfedges-not-list", '{"half_edges": 3}', "'half_edges' must be a list"),
    ("halfedges-empty", '{"half_edges": []}', "half-edge"),
    ("halfedges-entry-number", '{"half_edges": [1, 2]}', "half-edge"),
    ("halfedges-no-partner", '{"half_edges": [{"successor": 0, "length": "1"}]}', "cannot be paired"),
    ("halfedges-partner-far", '{"half_edges": [{"partner": 9, "successor": 0, "length": "1"}, {"partner": 0, "successor": 1, "length": "1"}]}', "partner"),
    ("halfedges-partner-word", '{"half_edges": [{"partner": "x", "successor": 0, "length": "1"}, {"partner": 0, "successor": 1, "length": "1"}]}', "partner"),
    ("halfedges-partner-self", '{"half_edges": [{"partner": 0, "successor": 0, "length": "1"}]}', "cannot be paired"),
    ("halfedges-lengths-differ", replace("halfedges", '"length": "1", "puncture": 1', '"length": "2", "puncture": 1'), "length"),
    ("halfedges-successor-far", replace("halfedges", '"successor": 2,', '"successor": 99,'), "successor"),
    ("halfedges-successor-word", replace("halfedges", '"successor": 2,', '"successor": "two",'), "successor"),
    ("halfedges-length-float", replace("halfedges", '"length": "1"', '"length": 1.5', 2), "float"),
    ("polymake-dcel-number", '{"DCEL": 3, "PENNER_COORDINATES": []}', "DCEL"),
    ("polymake-no-coordinates", replace("polymake", ', "PENNER_COORDINATES": ["2", "1", "1", "1", "1", "1", "1", "1", "1"]', ""), "PENNER_COORDINATES"),
    ("polymake-row-short", replace("polymake", "[1, 0, 2, 17]", "[1, 0]"), "DCEL"),
    ("polymake-row-words", replace("polymake", "[1, 0, 2, 17]", '["a", 0, 2, 17]'), "DCEL"),
    ("polymake-index-far", replace("polymake", "[1, 0, 2, 17]", "[1, 0, 2, 99]"), "DCEL"),
    ("polymake-coordinates-few", replace("polymake", '["2", "1", "1", "1", "1", "1", "1", "1", "1"]', '["2", "1"]'), "9 edges need 9 lengths"),
    ("polymake-coordinate-word", replace("polymake", '["2", "1",', '["two", "1",'), "two"),
]

SURFACE_COMMANDS: list[tuple[str, list[str]]] = [
    ("fan", ["fan", "{in}"]),
    ("fan-reverse", ["fan", "{in}", "--reverse-search"]),
    ("cone", ["cone", "{in}"]),
    ("convert", ["convert", "{in}", "--to", "halfedges"]),
]

# -- fan files: verify, polytopal ----------------------------------------------------------------

PLAIN_FAN = '{"format": "hyperfan-fan/1", "ambient_dim": 2, "rays": [[1, 0], [0, 1], [-1, -1]], "maximal_cones": [[0, 1], [1, 2], [2, 0]]}'


def plain(**changes: Any) -> str:
    data = json.loads(PLAIN_FAN)
    data.update(changes)
    return json.dumps({k: v for k, v in data.items() if v is not None})


BAD_FANS: list[tuple[str, Content, str]] = [
    ("empty", "", "not a fan file"),
    ("words", "hello world", "not a fan file"),
    ("binary", b"\x00\xff\xfe", "not a text file"),
    ("json-broken", PLAIN_FAN[:-3], "malformed JSON"),
    ("json-array", "[1]", "not a fan file"),
    ("json-other-format", '{"format": "something/2"}', "not a hyperfan fan file"),
    ("huge-number", plain(rays=[[1, 0]]).replace("[[1, 0]]", "[[" + HUGE + ", 0]]"), "--max-digits"),
    ("deep", "{" + '"a":' + DEEP, "nested"),
    ("no-ambient-dim", plain(ambient_dim=None), '"ambient_dim"'),
    ("no-rays", plain(rays=None), '"rays"'),
    ("no-cones", plain(maximal_cones=None), '"maximal_cones"'),
    ("ambient-dim-word", plain(ambient_dim="two"), '"ambient_dim"'),
    ("ambient-dim-negative", plain(ambient_dim=-2), '"ambient_dim"'),
    ("ambient-dim-huge", '{"format":"hyperfan-fan/1","ambient_dim":100000000,"rays":[],"maximal_cones":[[]]}', "--max-dim"),
    ("rays-number", plain(rays=3), "rays"),
    ("rays-float", plain(rays=[[1.5, 0], [0, 1], [-1, -1]]), "float"),
    ("rays-word", plain(rays=[["x", 0], [0, 1], [-1, -1]]), "rays"),
    ("ray-too-long", plain(rays=[[1, 0, 0], [0, 1], [-1, -1]]), "ray"),
    ("ray-too-short", plain(rays=[[1], [0, 1], [-1, -1]]), "ray"),
    ("cone-index-far", plain(maximal_cones=[[0, 7], [1, 2], [2, 0]]), "7"),
    ("cone-index-negative", plain(maximal_cones=[[0, -1], [1, 2], [2, 0]]), "-1"),
    ("cone-index-word", plain(maximal_cones=[["a", 1], [1, 2], [2, 0]]), "maximal_cones"),
    ("cones-number", plain(maximal_cones=5), "maximal_cones"),
    ("lineality-word", plain(lineality="x"), "lineality"),
    ("support-word", plain(support="everything"), '"support"'),
    ("support-bad-inequalities", plain(support={"inequalities": [[1, "x"]]}), "support"),
    ("support-short-inequalities", plain(support={"inequalities": [[1]]}), "has 1 coordinates, expected 2"),
    ("surface-fan-no-facets", json_edit("fan", lambda d: d["cones"][0].pop("facets")), "facets"),
    ("surface-fan-bad-surface", json_edit("fan", lambda d: d.update(surface={"triangulation": 3})), "triangulation"),
    ("surface-fan-ray-index-far", json_edit("fan", lambda d: d["cones"][0].update(rays=[999])), "cones are malformed"),
    ("stream-header-broken", replace("stream", '"format"', '"form', 1), "line 1"),
    ("stream-no-ambient-dim", stream_edit(0, lambda d: d.pop("ambient_dim")), "ambient_dim"),
    ("stream-ambient-dim-word", stream_edit(0, lambda d: d.update(ambient_dim="five")), "ambient_dim"),
    ("stream-ambient-dim-huge", stream_edit(0, lambda d: d.update(ambient_dim=100_000_000)), "--max-dim"),
    ("stream-no-surface", stream_edit(0, lambda d: d.pop("surface")), "surface"),
    ("stream-bad-surface", stream_edit(0, lambda d: d.update(surface={"triangulation": "(0,1", "lengths": []})), "cycle notation"),
    ("stream-record-not-object", lambda good: good["stream"].replace("\n", "\n[1, 2]\n", 1), "line 2"),
    ("stream-record-no-rays", stream_edit(1, lambda d: d.pop("rays")), "line 2"),
    ("stream-record-short-ray", stream_edit(1, lambda d: d.update(rays=[[1, 2]])), "line 2"),
    ("stream-record-no-facets", stream_edit(1, lambda d: d.pop("facets")), "line 2"),
    ("stream-record-facet-far", stream_edit(1, lambda d: d["facets"][0].update(rays=[99])), "line 2"),
    ("stream-record-broken", lambda good: good["stream"].replace("\n", "\n{oops\n", 1), "line 2"),
    ("stream-record-huge-number", lambda good: good["stream"].replace("\n", "\n[" + HUGE + "]\n", 1), "--max-digits"),
    ("stream-no-end", lambda good: "".join(good["stream"].splitlines(True)[:-1]), "no end line"),
    ("stream-wrong-count", stream_edit(-1, lambda d: d.update(maximal_cones=3)), "end line"),
    ("stream-cut-off", lambda good: good["stream"][:-20], "cut off"),
    ("orbits-no-group", json_edit("orbits", lambda d: d.pop("group")), "orbits"),
    ("orbits-bad-generator", json_edit("orbits", lambda d: d["group"].update(generators=[[0, 0, 9, 9]])), "orbits"),
    ("orbits-generators-word", json_edit("orbits", lambda d: d["group"].update(generators="all")), "orbits"),
    ("orbits-no-representatives", json_edit("orbits", lambda d: d.pop("representatives")), "orbits"),
    ("orbits-representative-broken", json_edit("orbits", lambda d: d["representatives"][0].pop("facets")), "orbits"),
    ("polymake-no-rays", json_edit("polymake", lambda d: d.pop("RAYS")), "RAYS"),
    ("polymake-rays-number", json_edit("polymake", lambda d: d.update(RAYS=3)), "RAYS"),
    ("polymake-ray-word", json_edit("polymake", lambda d: d["RAYS"][0].__setitem__(0, "x")), "RAYS"),
    ("polymake-dim-word", json_edit("polymake", lambda d: d.update(FAN_AMBIENT_DIM="four")), "FAN_AMBIENT_DIM"),
    ("polymake-dim-huge", json_edit("polymake", lambda d: d.update(FAN_AMBIENT_DIM=100_000_000)), "--max-dim"),
    ("polymake-cone-far", json_edit("polymake", lambda d: d["MAXIMAL_CONES"].__setitem__(0, [0, 999])), "999"),
    ("polymake-sparse-no-cols", json_edit("polymake", lambda d: d["RAYS"].__setitem__(0, {"3": "1"})), "sparse"),
    ("polymake-sparse-bad-column", json_edit("polymake", lambda d: d["RAYS"].__setitem__(0, {"x": "1"}) or d["RAYS"].append({"cols": 4})), "sparse"),
    ("polymake-sparse-column-far", json_edit("polymake", lambda d: d["RAYS"].__setitem__(0, {"9": "1"}) or d["RAYS"].append({"cols": 4})), "sparse"),
    ("polymake-sparse-cols-word", json_edit("polymake", lambda d: d["RAYS"].__setitem__(0, {"3": "1"}) or d["RAYS"].append({"cols": "four"})), "cols"),
    ("polymake-sparse-cols-huge", json_edit("polymake", lambda d: d["RAYS"].__setitem__(0, {"3": "1"}) or d["RAYS"].append({"cols": 100_000_000})), "--max-dim"),
    ("polymake-wrong-type", json_edit("polymake", lambda d: d.update(_type="topaz::Thing")), "PolyhedralFan"),
    ("gfan-dim-word", replace("gfan", "AMBIENT_DIM\n4", "AMBIENT_DIM\nfive"), "AMBIENT_DIM"),
    ("gfan-dim-huge", replace("gfan", "AMBIENT_DIM\n4", "AMBIENT_DIM\n100000000"), "--max-dim"),
    ("gfan-ray-word", replace("gfan", "0 0 0 1\t# 0", "0 x 0 1\t# 0"), "RAYS"),
    ("gfan-ray-huge-number", replace("gfan", "0 0 0 1\t# 0", "0 " + HUGE + " 0 1\t# 0"), "--max-digits"),
    ("gfan-cone-word", replace("gfan", "MAXIMAL_CONES\n{", "MAXIMAL_CONES\n{x "), "cone"),
    ("gfan-cone-far", replace("gfan", "MAXIMAL_CONES\n{", "MAXIMAL_CONES\n{999 "), "999"),
    ("gfan-no-rays", replace("gfan", "RAYS\n", "SPOKES\n"), "RAYS"),
    ("gfan-support-broken", replace("gfan", '# support: "orthant"', "# support: {oops"), "support"),
    ("gfan-stray-line", replace("gfan", "_application fan", "_application fan\n\nstray words"), "outside a block"),
]

FAN_COMMANDS: list[tuple[str, list[str]]] = [
    ("verify", ["verify", "{in}"]),
    ("polytopal", ["polytopal", "{in}"]),
]

# -- planar point sets -------------------------------------------------------------------------

BAD_POINTS: list[tuple[str, Content, str]] = [
    ("empty", "", "point"),
    ("one-point", "0 0\n", "point"),
    ("two-points", "0 0\n1 0\n", "point"),
    ("collinear", "0 0\n1 0\n2 0\n3 0\n", "line"),
    ("repeated", "0 0\n1 0\n0 1\n0 0\n", "points 0 and 3 are the same point"),
    ("words", "0 0\n1 zero\n0 1\n", "zero"),
    ("three-coordinates", "0 0 0\n1 0 0\n0 1 0\n", "line 1"),
    ("one-coordinate", "0\n1\n2\n", "line 1"),
    ("binary", b"\xff\x00\x01", "not a text file"),
    ("huge-number", "0 0\n1 0\n0 " + HUGE + "\n", "--max-digits"),
    ("forty-points", "".join(f"{i} {i * i}\n" for i in range(40)), "--max-cones"),
    ("json-broken", '{"points": [[0, 0], [1, 0]', "malformed JSON"),
    ("json-no-points", '{"dots": []}', '"points"'),
    ("json-points-number", '{"points": 5}', '"points"'),
    ("json-float", '{"points": [[0, 0], [1.5, 0], [0, 1]]}', "float"),
    ("json-triples", '{"points": [[0, 0, 0], [1, 0, 0], [0, 1, 0]]}', "point"),
    ("json-deep", '{"points": ' + DEEP, "nested"),
    ("json-huge-number", '{"points": [[0, 0], [1, 0], [0, ' + HUGE + "]]}", "--max-digits"),
    ("json-forty-points", json.dumps({"points": [[i, i * i] for i in range(40)]}), "--max-cones"),
]

# -- census specs ------------------------------------------------------------------------------

ROW = {"genus": 0, "punctures": 4}


def spec(*surfaces: Any, **keys: Any) -> str:
    return json.dumps(dict(keys, surfaces=list(surfaces) if surfaces else [ROW]))


BAD_SPECS: list[tuple[str, Content, str]] = [
    ("empty", "", "malformed JSON"),
    ("array", "[]", "a census spec is a JSON object"),
    ("no-surfaces", "{}", '"surfaces"'),
    ("surfaces-empty", '{"surfaces": []}', '"surfaces"'),
    ("surfaces-word", '{"surfaces": "all"}', '"surfaces"'),
    ("unknown-key", spec(job=2), "'job'"),
    ("jobs-word", spec(jobs="abc"), "'jobs'"),
    ("jobs-zero", spec(jobs=0), "'jobs'"),
    ("jobs-negative", spec(jobs=-2), "'jobs'"),
    ("jobs-float", spec(jobs=1.5), "'jobs'"),
    ("jobs-bool", spec(jobs=True), "'jobs'"),
    ("max-cones-word", spec(polytopality_max_cones="many"), "polytopality_max_cones"),
    ("max-cones-negative", spec(polytopality_max_cones=-1), "polytopality_max_cones"),
    ("entry-number", spec(3), "surfaces[0]"),
    ("entry-unknown-key", spec(dict(ROW, colour="red")), "'colour'"),
    ("entry-no-genus", spec({"punctures": 4}), '"genus"'),
    ("entry-no-punctures", spec({"genus": 0}), '"punctures"'),
    ("genus-word", spec({"genus": "zero", "punctures": 4}), '"genus"'),
    ("genus-negative", spec({"genus": -1, "punctures": 4}), '"genus"'),
    ("punctures-word", spec({"genus": 0, "punctures": "four"}), '"punctures"'),
    ("punctures-zero", spec({"genus": 0, "punctures": 0}), '"punctures"'),
    ("punctures-empty-list", spec({"genus": 0, "punctures": []}), '"punctures"'),
    ("punctures-list-word", spec({"genus": 0, "punctures": [4, "x"]}), '"punctures"'),
    ("punctures-not-hyperbolic", spec({"genus": 0, "punctures": 2}), "hyperbolic"),
    ("punctures-too-many", spec({"genus": 0, "punctures": 40}), "--max-cones"),
    ("decoration-word", spec(dict(ROW, decoration="pretty")), '"decoration"'),
    ("seeds-number", spec(dict(ROW, decoration="random", seeds=5)), '"seeds"'),
    ("seeds-string", spec(dict(ROW, decoration="random", seeds="ab")), '"seeds"'),
    ("seeds-floats", spec(dict(ROW, decoration="random", seeds=[1.5])), '"seeds"'),
    ("seeds-empty", spec(dict(ROW, decoration="random", seeds=[])), '"seeds"'),
    ("seeds-standard", spec(dict(ROW, seeds=[1, 2])), '"seeds"'),
    ("max-numerator-zero", spec(dict(ROW, decoration="random", max_numerator=0)), "max_numerator"),
    ("max-denominator-word", spec(dict(ROW, decoration="random", max_denominator="x")), "max_denominator"),
    ("name-number", spec(dict(ROW, name=5)), '"name"'),
    ("file-number", spec({"file": 5}), '"file"'),
    ("file-missing", spec({"file": "nowhere.json"}), "nowhere.json"),
    ("file-bad-surface", spec({"file": "bad.json"}), "bad.json"),
    ("deep", DEEP, "nested"),
    ("huge-number", '{"jobs": ' + HUGE + ', "surfaces": [{"genus": 0, "punctures": 4}]}', "--max-digits"),
]

# -- output paths: checked before the computation ------------------------------------------------

OUTPUT_OPTIONS: list[tuple[str, list[str]]] = [
    ("fan-o", ["fan", "{surface}", "-o", "OUT"]),
    ("fan-o-stream", ["fan", "{surface}", "-o", "OUT.jsonl"]),
    ("fan-o-gfan", ["fan", "{surface}", "--format", "gfan", "-o", "OUT"]),
    ("fan-checkpoint", ["fan", "{surface}", "--checkpoint", "OUT"]),
    ("fan-checkpoint-stream", ["fan", "{surface}", "--checkpoint", "{dir}/ck", "-o", "OUT.jsonl"]),
    ("fan-orbits", ["fan", "{surface}", "--symmetry", "--orbits", "-o", "OUT"]),
    ("convert-o", ["convert", "{surface}", "-o", "OUT"]),
    ("surface-o", ["surface", "sphere", "4", "-o", "OUT"]),
    ("planar-o", ["planar", "{points}", "-o", "OUT"]),
    ("polytopal-certificate", ["polytopal", "{fan}", "--certificate", "OUT"]),
    ("census-o", ["census", "{spec}", "-o", "OUT"]),
    ("census-markdown", ["census", "{spec}", "--markdown", "OUT"]),
    ("bench-json", ["bench", "--quick", "--surface", "{surface}", "--json", "OUT"]),
    ("bench-csv", ["bench", "--quick", "--surface", "{surface}", "--csv", "OUT"]),
    ("plot-o", ["plot", "{fan}", "-o", "OUT.png"]),
    ("draw-o", ["draw", "{surface}", "-o", "OUT.png"]),
]

BAD_PLACES: list[tuple[str, str, str]] = [
    ("missing-folder", "{dir}/no/such/folder/out", "does not exist"),
    ("a-folder", "{dir}", "is a folder"),
    ("under-a-file", "{surface}/out", "is not a folder"),
]

# -- arguments -----------------------------------------------------------------------------------

BAD_ARGUMENTS: list[tuple[str, list[str], str]] = [
    ("no-command", [], "usage"),
    ("unknown-command", ["frobnicate"], "invalid choice"),
    ("fan-no-surface", ["fan"], "surface"),
    ("fan-missing-file", ["fan", "{dir}/nowhere.json"], "nowhere.json"),
    ("fan-folder-as-file", ["fan", "{dir}"], "cannot read"),
    ("fan-jobs-zero", ["fan", "{surface}", "-j", "0"], "--jobs"),
    ("fan-jobs-word", ["fan", "{surface}", "-j", "many"], "--jobs"),
    ("fan-interval-nan", ["fan", "{surface}", "--checkpoint", "{dir}/ck", "--checkpoint-interval", "nan"], "--checkpoint-interval"),
    ("fan-interval-inf", ["fan", "{surface}", "--checkpoint", "{dir}/ck", "--checkpoint-interval", "inf"], "--checkpoint-interval"),
    ("fan-interval-negative", ["fan", "{surface}", "--checkpoint", "{dir}/ck", "--checkpoint-interval", "-5"], "--checkpoint-interval"),
    ("fan-interval-word", ["fan", "{surface}", "--checkpoint", "{dir}/ck", "--checkpoint-interval", "soon"], "--checkpoint-interval"),
    ("fan-resume-no-checkpoint", ["fan", "{surface}", "--resume"], "--checkpoint"),
    ("fan-resume-missing", ["fan", "{surface}", "--resume", "--checkpoint", "{dir}/nowhere.ck"], "nowhere.ck"),
    ("fan-orbits-alone", ["fan", "{surface}", "--orbits"], "--symmetry"),
    ("fan-symmetry-jobs", ["fan", "{surface}", "--symmetry", "-j", "2"], "--symmetry"),
    ("fan-check-scale", ["fan", "{surface}", "--check", "--reverse-search"], "--check"),
    ("fan-bad-arithmetic", ["fan", "{surface}", "--arithmetic", "floats"], "--arithmetic"),
    ("fan-bad-format", ["fan", "{surface}", "--format", "xml"], "--format"),
    ("fan-max-digits-zero", ["fan", "{surface}", "--max-digits", "0"], "--max-digits"),
    ("fan-max-digits-word", ["fan", "{surface}", "--max-digits", "lots"], "--max-digits"),
    ("fan-max-cones-negative", ["fan", "{surface}", "--max-cones", "-1"], "--max-cones"),
    ("fan-max-dim-word", ["fan", "{surface}", "--max-dim", "x"], "--max-dim"),
    ("fan-big-surface", ["fan", "{big_surface}"], "--max-cones"),
    ("fan-big-surface-reverse", ["fan", "{big_surface}", "-j", "2"], "--max-cones"),
    ("fan-lower-max-cones", ["fan", "{surface}", "--max-cones", "10"], "--max-cones"),
    ("fan-lower-max-digits", ["fan", "{long_surface}", "--max-digits", "5"], "--max-digits"),
    ("fan-lower-max-dim", ["fan", "{surface}", "--max-dim", "3"], "--max-dim"),
    ("verify-lower-max-dim", ["verify", "{fan}", "--max-dim", "3"], "--max-dim"),
    ("planar-lower-max-cones", ["planar", "{points}", "--max-cones", "3"], "--max-cones"),
    ("census-jobs-zero", ["census", "{spec}", "--jobs", "0"], "--jobs"),
    ("census-jobs-word", ["census", "{spec}", "--jobs", "abc"], "--jobs"),
    ("census-jobs-past-cores", ["census", "{spec}", "--jobs", "4096"], "--oversubscribe"),
    ("fan-jobs-past-cores", ["fan", "{surface}", "--jobs", "4096"], "--oversubscribe"),
    ("census-missing-spec", ["census", "{dir}/nowhere.json"], "nowhere.json"),
    ("cone-missing-file", ["cone", "{dir}/nowhere.json"], "nowhere.json"),
    ("convert-bad-format", ["convert", "{surface}", "--to", "xml"], "--to"),
    ("surface-unknown-kind", ["surface", "klein-bottle"], "KIND"),
    ("surface-sphere-two", ["surface", "sphere", "2"], "not hyperbolic"),
    ("surface-sphere-word", ["surface", "sphere", "four"], "invalid int"),
    ("surface-lengths-count", ["surface", "sphere", "5", "--lengths", "1", "2"], "9 edges need 9 lengths"),
    ("surface-lengths-negative", ["surface", "sphere", "4", "--lengths", "1", "-2", "1", "1", "1", "1"], "positive"),
    ("surface-lengths-word", ["surface", "sphere", "4", "--lengths", "1", "two", "1", "1", "1", "1"], "two"),
    ("surface-numerators-reversed", ["surface", "sphere", "5", "--seed", "1", "--numerators", "3..1"], "1 <= low <= high"),
    ("surface-numerators-word", ["surface", "sphere", "5", "--seed", "1", "--numerators", "a..b"], "--numerators"),
    ("surface-denominators-zero", ["surface", "sphere", "5", "--seed", "1", "--denominators", "0..3"], "1 <= low <= high"),
    ("surface-flips-negative", ["surface", "random", "0", "5", "--seed", "1", "--flips", "-3"], "--flips"),
    ("surface-huge-sphere", ["surface", "sphere", "100000000"], "--max-dim"),
    ("verify-missing-file", ["verify", "{dir}/nowhere.json"], "nowhere.json"),
    ("verify-bad-support", ["verify", "{fan}", "--support", "half"], "--support"),
    ("polytopal-check-missing", ["polytopal", "{fan}", "--check", "{dir}/nowhere.json"], "nowhere.json"),
    ("polytopal-check-broken", ["polytopal", "{fan}", "--check", "{broken}"], "malformed JSON"),
    ("polytopal-check-array", ["polytopal", "{fan}", "--check", "{array}"], "JSON object"),
    ("planar-missing-file", ["planar", "{dir}/nowhere.points"], "nowhere.points"),
    ("planar-bad-format", ["planar", "{points}", "--format", "xml"], "--format"),
    ("bench-repeat-zero", ["bench", "--quick", "--surface", "{surface}", "--repeat", "0"], "--repeat"),
    ("bench-bad-backend", ["bench", "--quick", "--surface", "{surface}", "--backends", "abacus"], "abacus"),
    ("bench-missing-surface", ["bench", "--quick", "--surface", "{dir}/nowhere.json"], "nowhere.json"),
    ("bench-missing-table", ["bench", "--table", "{dir}/nowhere.json"], "nowhere.json"),
    ("bench-broken-table", ["bench", "--table", "{broken}"], "malformed JSON"),
    ("bench-output-dir-missing", ["bench", "--quick", "--surface", "{surface}", "--output-dir", "{dir}/nowhere"], "--output-dir"),
    ("plot-missing-fan", ["plot", "{dir}/nowhere.json", "-o", "{dir}/out.png"], "nowhere.json"),
    ("plot-bad-suffix", ["plot", "{fan}", "-o", "{dir}/out.doc"], ".doc"),
    ("draw-missing-surface", ["draw", "{dir}/nowhere.json", "-o", "{dir}/out.png"], "nowhere.json"),
    ("draw-bad-suffix", ["draw", "{surface}", "-o", "{dir}/out.doc"], ".doc"),
    ("interactive-missing-surface", ["interactive", "{dir}/nowhere.json"], "nowhere.json"),
]
