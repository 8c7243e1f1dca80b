"""tools/corpus_sample.py's pieces: the sample's arithmetic and the feature scan, on small
texts (the real run needs the povray-examples and openscad packages)."""
from __future__ import annotations

import os
import random
import sys

import pytest

from conftest import ROOT

sys.path.insert(0, os.path.join(ROOT, "tools"))
import corpus_features as cf  # noqa: E402
import corpus_sample as cs  # noqa: E402


def test_places_are_shared_in_proportion_by_largest_remainder():
    share = cs.allocate({"a": 74, "b": 44, "c": 1, "d": 9}, 25)
    assert sum(share.values()) == 25
    assert share == {"a": 14, "b": 9, "c": 0, "d": 2}   # quotas 14.45, 8.59, 0.20, 1.76


def test_each_category_draws_on_its_own():
    cands = [(f"a/{i}.pov", "a") for i in range(30)] + [(f"b/{i}.pov", "b") for i in range(10)]
    one = cs.stratified_sample(cands, 8, 2011, "povray")
    assert one == cs.stratified_sample(list(reversed(cands)), 8, 2011, "povray")
    more_b = cands + [("b/extra.pov", "b")]
    two = cs.stratified_sample(more_b, 8, 2011, "povray")
    # b's new file leaves a's draw as it was
    assert [p for p, c in one if c == "a"] == [p for p, c in two if c == "a"]
    assert one != cs.stratified_sample(cands, 8, 2012, "povray")


def test_comments_go_and_strings_stay():
    text = 'a // x { \n"//not" /* b { */ c'
    assert cs.strip_pov_comments(text) == 'a \n"//not"   c'


def test_blocks_match_nested_braces():
    text = "camera { location <0,0,0> right x } finish { reflection { 0.5 } phong 1 }"
    assert cs.blocks(text, "finish") == [" reflection { 0.5 } phong 1 "]
    assert cs.blocks(text, "reflection") == [" 0.5 "]


def scan(text: str) -> dict:
    return {f.name: f.issue for f in cf.POVRAY_FEATURES if f.found(text, cs.blocks)}


def test_the_scan_tells_features_apart():
    found = scan("fog { distance 2 octaves 5 } sphere {0,1 finish { phong 1 phong_size 40 }}")
    assert "fog: octaves/omega/lambda" in found
    assert "pattern modifiers (octaves, omega, lambda, frequency, phase, warp, waves)" not in found
    assert found["finish: phong_size"] is None      # gencompile has it
    assert scan("sphere {0,1 finish { subsurface { translucency 0.5 } }}")[
        "finish: subsurface"] is None
    assert scan("sphere {0,1 finish { diffuse 0.6, 0.3 }}")[
        "finish: backside diffuse (diffuse a, b)"] is None   # gencompile has it
    assert scan("camera { mesh_camera { 1 0 mesh { triangle { 0, x, y } } } }")[
        "camera: mesh_camera"] == "12.7"                 # and not this one
    found = scan("camera { right x*image_width/image_height } #declare A = image_width;")
    assert found["camera: right from the image's aspect (image_width/image_height)"] is None
    assert "image_width/image_height in expressions" in found
    assert "image_width/image_height in expressions" not in scan(
        "camera { right -x*image_width/image_height }")
    # gradient x/y/z and <vector> are gencompile's (SDL `gradient x`): nothing blocks
    assert all(issue is None for issue in scan("sphere {0,1 pigment { gradient y }}").values())
    assert scan("sphere {0,1 pigment { gradient <1, 1, 0> }}")["pattern: gradient <vector>"] is None
    assert "pattern: radial" not in scan("sphere {0,1 pigment { Red }} // radial")
    assert "pattern: radial" in scan("box {0,1 normal { radial 0.5 }}")
    assert scan("sphere {0,1 texture { pigment {Red} } texture { pigment {rgbt 1} } }")[
        "layered textures"] is None                 # found, and gencompile has it
    assert scan("box {0,1 pigment { bozo slope_map { [0 Red] } }}")[
        "maps (material_map, slope_map, density_map)"] == "12.3"
    assert "layered textures" not in scan("#declare T = texture { pigment {Red} } box {0,1}")


def test_library_items_by_kind(tmp_path):
    (tmp_path / "colors.inc").write_text("#declare Orange = rgb <1, 0.5, 0>;\n")
    (tmp_path / "shapes_old.inc").write_text("#declare Cube = box { -1, 1 }\n"
                                             "#declare Paraboloid_Y = quadric { <1,0,1>,"
                                             " <0,0,0>, <0,-1,0>, 0 }\n"
                                             "#declare Ring = disc { 0, y, 1, 0.5 }\n")
    (tmp_path / "woods.inc").write_text("#declare P_WoodGrain1A = pigment { wood }\n"
                                        "#declare P_NotInTheData = pigment { wood }\n"
                                        "#macro Make(A) sphere {0, A} #end\n")
    includes = ["colors.inc", "shapes_old.inc", "woods.inc"]
    assert cf.library_status("object { Cube pigment { Orange } }", includes, str(tmp_path)) == {}
    # a quadric is written by value, like a box; other shapes are library data
    assert cf.library_status("object { Paraboloid_Y }", includes, str(tmp_path)) == {}
    assert cf.library_status("object { Ring }", includes, str(tmp_path)) == {
        "library data: shapes_old.inc": "11"}
    assert cf.library_status("Make(1) box {0,1 pigment {P_NotInTheData}}", includes,
                             str(tmp_path)) == {"woods.inc macros": "12.8",
                                                "library data: woods.inc": "12.4"}
    # items of gencompile's library data (compiler/library_data.json) are expressible
    assert cf.library_status("box {0,1 pigment {P_WoodGrain1A}}", includes, str(tmp_path)) == {}
    # gencompile's own library items are expressible
    assert cf.library_status("texture { T_Chrome_5E }", ["woods.inc"], str(tmp_path)) == {}


def test_a_stale_correction_is_an_error(monkeypatch):
    monkeypatch.setitem(cf.REVIEW, "povray/x.pov", {"drop": ["shape: blob"], "note": "read"})
    monkeypatch.setattr(cs, "REVIEW", cf.REVIEW)
    inv = cs.Inventory("x.pov", "objects", {"shape: blob": "11.5", "media": "12.2"})
    assert cs.review(inv, "povray").blockers == {"media": "12.2"}
    inv = cs.Inventory("x.pov", "objects", {"media": "12.2"})
    with pytest.raises(SystemExit, match="no longer finds"):
        cs.review(inv, "povray")


def test_the_build_order_counts_scenes_unblocked():
    invs = [cs.Inventory("a", "c", {"f": "12.1"}), cs.Inventory("b", "c", {"f": "12.1", "g": "11.1"}),
            cs.Inventory("c", "c", {"g": "11.1", "h": "11.2"}), cs.Inventory("d", "c", {})]
    assert cs.item_plan(invs) == [("12.1", 2, 1, 2), ("11.1", 2, 1, 3), ("11.2", 1, 1, 4)]


def test_random_is_not_reseeded_globally():
    state = random.getstate()
    cs.stratified_sample([("a/1", "a"), ("a/2", "a")], 1, 2011, "povray")
    assert random.getstate() == state
