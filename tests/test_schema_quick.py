"""compiler/schema_quick.py: the Python check of a small document says what
python-jsonschema (the reference validator) says, whenever it says anything."""
import copy
import glob
import math
import os
import random

import jsonschema
import pytest

from conftest import ROOT
from gencompile import loader, schema
from gencompile.schema_quick import QuickCheck

SCENES = sorted(glob.glob(os.path.join(ROOT, "examples", "**", "*.yaml"), recursive=True)
                + glob.glob(os.path.join(ROOT, "tests", "bad", "*.yaml"))
                + glob.glob(os.path.join(ROOT, "tests", "corpus", "**", "*.yaml"),
                            recursive=True))
REFS = (None, "#/$defs/node", "#/$defs/library")


@pytest.fixture(scope="module")
def checks():
    python, _ = schema._python_schema()
    references = {ref: jsonschema.Draft202012Validator(schema._schema_for(python, ref))
                  for ref in REFS}
    return QuickCheck(schema.scene_schema(), schema._python_regex), references


def _documents():
    for path in SCENES:
        try:
            doc = loader.load_file(path)
        except Exception:        # the loader's own refusals (tests/bad): not schema cases
            continue
        if getattr(doc, "literal_lists", None):
            from gencompile.literal_text import make_plain
            make_plain(doc)
        yield path, doc.data


def _places(data, path=()):
    yield path
    if isinstance(data, dict):
        for k, v in data.items():
            yield from _places(v, path + (k,))
    elif isinstance(data, list):
        for i, v in enumerate(data):
            yield from _places(v, path + (i,))


REPLACEMENTS = ["x", "", "Red", "sphere", 0, -1, 1, 2, 0.5, 1.0, -1e9, 300, True, False, None,
                [], {}, [1, 2], [1, 2, 3], [0, 0, 0, 0], {"zzz": 1}, {"sphere": {"radius": 1}},
                "nan", "$x + 1"]


def _mutated(data, rng):
    """A copy of `data` with one change at a random place: a value replaced, a key removed
    or added, a list item repeated or dropped."""
    data = copy.deepcopy(data)
    path = rng.choice(list(_places(data)))
    if not path:
        return rng.choice(REPLACEMENTS)
    parent = data
    for p in path[:-1]:
        parent = parent[p]
    last = path[-1]
    move = rng.randrange(4)
    if move == 0 or not isinstance(parent[last], (dict, list)):
        parent[last] = copy.deepcopy(rng.choice(REPLACEMENTS))
    elif isinstance(parent[last], dict):
        target = parent[last]
        if move == 1 and target:
            del target[rng.choice(list(target))]
        else:
            target[rng.choice(["zzz", "radius", "material", "translate", "A_1", "1x"])] = \
                copy.deepcopy(rng.choice(REPLACEMENTS))
    elif parent[last]:
        target = parent[last]
        if move == 1:
            target.pop(rng.randrange(len(target)))
        else:
            target.append(copy.deepcopy(rng.choice(target)))
    return data


def test_the_scenes_get_the_reference_validators_answer(checks):
    """Every example, corpus and bad scene, as a whole and (a top level's objects) through
    the definition and library references: decided, and decided as the reference does."""
    quick, references = checks
    decided, documents = 0, list(_documents())
    for path, data in documents:
        answer = quick.check(data)
        assert answer in (None, references[None].is_valid(data)), path
        decided += answer is not None
        if isinstance(data, dict):
            for item in data.get("objects") or []:
                assert quick.check(item, "#/$defs/node") in \
                    (None, references["#/$defs/node"].is_valid(item)), path
            library = {k: v for k, v in data.items() if k in ("define", "materials")}
            assert quick.check(library, "#/$defs/library") in \
                (None, references["#/$defs/library"].is_valid(library)), path
    assert len(documents) > 300 and decided >= 0.95 * len(documents)


@pytest.mark.parametrize("seed", range(4))
def test_mutated_scenes_get_the_reference_validators_answer(checks, seed):
    """One random change to a scene (a wrong type, a missing or unknown key, a list one
    longer or shorter): the quick answer, when there is one, is the reference's."""
    quick, references = checks
    rng = random.Random(seed)
    answers = {True: 0, False: 0, None: 0}
    documents = list(_documents())
    for path, data in rng.sample(documents, 120):
        for _ in range(4):
            changed = _mutated(data, rng)
            answer = quick.check(changed)
            answers[answer] += 1
            assert answer in (None, references[None].is_valid(changed)), (path, changed)
    assert answers[True] > 40 and answers[False] > 100, answers


@pytest.mark.parametrize("value", [math.nan, math.inf, b"bytes", (1, 2)])
def test_a_value_outside_plain_json_is_left_to_the_validators(checks, value):
    quick, _ = checks
    assert quick.check({"objects": [{"sphere": {"radius": value}}]}) is None


def test_a_key_that_is_not_a_string_is_left_to_the_validators(checks):
    quick, _ = checks
    assert quick.check({"objects": [{"sphere": {1: 2, "radius": 1}}]}) is None


def test_a_document_over_the_budget_is_left_to_the_validators():
    objects = [{"sphere": {"radius": 1, "center": [i, 0, 0]}} for i in range(400)]
    small = QuickCheck(schema.scene_schema(), schema._python_regex, budget=1000)
    assert small.check({"objects": objects[:10]}) is True
    assert small.check({"objects": objects}) is None
    assert small.check({"objects": objects[:10]}) is True     # the budget is per check


def test_integers_booleans_and_enums_as_python_jsonschema_reads_them(checks):
    quick, references = checks
    cases = [{"objects": [{"sphere": {"radius": r}}]} for r in (1, 1.0, 2.5, True, None, "1")]
    cases += [{"objects": [{"polyhedron": {"points": [[0, 0, 0]] * 3, "faces": [[0, 1, i]]}}]}
              for i in (2, 2.0, 2.5, -1, True, "2")]
    cases += [{"settings": {"noise_generator": n}} for n in (1, 1.0, 2, 4, True, False, "1",
                                                             None)]
    cases += [{"camera": {"type": t}} for t in ("perspective", "orthographic", "fisheye", 1,
                                                 True, None)]
    for case in cases:
        case.setdefault("objects", [])
    for case in cases:
        assert quick.check(case) is references[None].is_valid(case), case
