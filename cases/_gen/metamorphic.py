from common import *
D = "metamorphic/"
def case(name, what, exp, title, tags, body, size=(32, 32)):
    write(D + name + ".case", what + "\n" + "Expected (hand calculation): " + exp + "\nEach twin must pass against the reference on its own; the tool does not compare twins with each other yet.", title, "metamorphic " + tags, body, size)
O = ortho(32, 32, -1, 1)
LN = "Begin LINES\n  Color 1 0 0\n  Vertex %s\n  Color 0 0 1\n  Vertex %s\n  Vertex %s\n  Color 0 1 0\n  Vertex %s\nEnd\n"
base = [(3.3, 4.2), (17.7, 9.1), (5.2, 12.3), (11.6, 27.4)]
for tw, (dx, dy) in [("a", (0, 0)), ("b", (3, 5))]:
    ps = [fs(x + dx, y + dy) for x, y in base]
    case("translate_whole_pixels_%s" % tw, "Twin %s of a translation by whole pixels (%d, %d): GL 2.1 §3.4.1 and §3.3.1 are translation-invariant for integer offsets, so twin b's fragments are twin a's shifted by (3, 5)." % (tw, dx, dy),
         "an x-major and a y-major line; b = a shifted by (3,5) pixel for pixel, same colours.", "translation twin %s" % tw, "translate", O + LN % tuple(ps))
strip = [(2.3, 3.2), (12.7, 8.1), (20.2, 5.3), (29.6, 14.4)]
case("strip_vs_segments_a", "Twin a: a LINE_STRIP. GL 2.1 §2.6.1: a strip is the same segments as independent LINES sharing endpoints (rule 4 on shared endpoints, §3.4.1).", "same fragments and colours as twin b.", "strip twin", "strip",
     O + "Begin LINE_STRIP\n" + "".join("  Color %s\n  Vertex %s\n" % (c, fs(*p)) for c, p in zip(["1 0 0", "0 1 0", "0 0 1", "1 1 1"], strip)) + "End\n")
case("strip_vs_segments_b", "Twin b: the strip of twin a as independent LINES (colours repeated at shared vertices). GL 2.1 §2.6.1.", "same fragments and colours as twin a.", "segments twin", "strip",
     O + "Begin LINES\n" + "".join("  Color %s\n  Vertex %s\n  Color %s\n  Vertex %s\n" % (c1, fs(*p1), c2, fs(*p2)) for (c1, p1), (c2, p2) in zip(list(zip(["1 0 0", "0 1 0", "0 0 1"], strip[:3])), list(zip(["0 1 0", "0 0 1", "1 1 1"], strip[1:])))) + "End\n")
SCENE = ("Enable LIGHTING\nEnable LIGHT0\nLightModel LIGHT_MODEL_AMBIENT 0.1 0.1 0.1 1\nLight LIGHT0 POSITION 0.3 0.4 1 0\nMaterial FRONT DIFFUSE 0.7 0.5 0.3 1\nMaterial FRONT SPECULAR 0.5 0.5 0.5 1\nMaterial FRONT SHININESS 12\n"
         "Begin POINTS\n  Normal 0 0 1\n  Vertex 5.5 5.5 0\n  Normal 0.6 0 0.8\n  Vertex 12.5 5.5 0\nEnd\nBegin LINES\n  Normal 0 0.6 0.8\n  Vertex 3.3 20.2 0\n  Normal 0.3 0.3 0.9\n  Vertex 28.7 24.1 0\nEnd\n")
case("state_noop_base", "Base scene for the Appendix A rule 2 twins (state with no side effects): lit points and a lit line. GL 2.1 Appendix A.", "colours from the lighting equation (§2.14.1).", "no-op state: base", "invariance", O + SCENE)
case("state_noop_clearcolor", "Appendix A rule 2: clear values have no side effect on rendering. ClearColor is changed after the Clear and reset; the scene must equal state_noop_base.", "identical to state_noop_base.",
     "no-op state: clear colour", "invariance", O + "ClearColor 0 0 0 0\nClear COLOR_BUFFER_BIT\nClearColor 1 0.5 0.25 1\n" + SCENE + "ClearColor 0 0 0 0\n")
case("state_noop_scissor_box", "Appendix A rule 2: scissor parameters have no side effect while SCISSOR_TEST is disabled. The scissor box is set to a 2x2 corner.", "identical to state_noop_base.",
     "no-op state: scissor box", "invariance", O + "Scissor 0 0 2 2\n" + SCENE + "Scissor 0 0 32 32\n")
case("state_noop_nontop_matrices", "Appendix A rule 2: non-top matrices have no side effect. Junk is pushed below the current modelview and projection tops.", "identical to state_noop_base.",
     "no-op state: non-top matrices", "invariance",
     "MatrixMode PROJECTION\nRotate 33 1 2 3\nPushMatrix\nLoadIdentity\nOrtho 0 32 0 32 -1 1\nMatrixMode MODELVIEW\nScale 5 0.2 7\nPushMatrix\nLoadIdentity\n" + SCENE + "PopMatrix\nMatrixMode PROJECTION\nPopMatrix\nMatrixMode MODELVIEW\n")
case("state_noop_disabled_light", "Parameters of a disabled light (LIGHT3, bright and positional) have no effect. GL 2.1 §2.14.1 (sum over enabled lights).", "identical to state_noop_base.",
     "no-op state: disabled light", "invariance", O + "Light LIGHT3 DIFFUSE 1 1 1 1\nLight LIGHT3 AMBIENT 1 0 0 1\nLight LIGHT3 POSITION 10 10 5 1\n" + SCENE)
case("state_noop_back_material", "With two-sided lighting off and only front-facing geometry, BACK material values have no effect. GL 2.1 §2.14.1.", "identical to state_noop_base.",
     "no-op state: back material", "invariance", O + "Material BACK DIFFUSE 1 0 0 1\nMaterial BACK EMISSION 0 1 0 1\n" + SCENE)
RS = ("Enable LIGHTING\nEnable LIGHT0\nLightModel LIGHT_MODEL_AMBIENT 0 0 0 1\nLight LIGHT0 POSITION 0.3 0.4 1 0\nMaterial FRONT DIFFUSE 0.7 0.5 0.3 1\n")
pts = [("0 0 1", 5.5, 5.5), ("0.6 0 0.8", 12.5, 5.5), ("0 0.6 0.8", 20.5, 5.5)]
case("rescale_twin_unscaled", "Twin a: lit points, no scale. GL 2.1 §2.11.3.", "d_cm * max(n.L, 0) with L = (0.3,0.4,1)/|.|: e.g. n = +z -> 0.9119 * d_cm.", "rescale twin: unscaled", "rescale",
     O + RS + "Begin POINTS\n" + "".join("  Normal %s\n  Vertex %s 0\n" % (n, fs(x, y)) for n, x, y in pts) + "End\n")
case("rescale_twin_scaled", "Twin b: the same points under Scale 4 4 4 (positions divided by 4, so window positions match) with RESCALE_NORMAL: the eye normals and colours equal twin a's. GL 2.1 §2.11.3.",
     "identical to rescale_twin_unscaled.", "rescale twin: uniform scale 4", "rescale",
     O + RS + "Enable RESCALE_NORMAL\nScale 4 4 4\nBegin POINTS\n" + "".join("  Normal %s\n  Vertex %s 0\n" % (n, fs(x / 4, y / 4)) for n, x, y in pts) + "End\n")
case("rotation_twin_a", "Twin a: a directional light and normals in the xz plane. GL 2.1 §2.14.1.", "L = +z: n = +z -> 1; n = (0.6,0,0.8) -> 0.8.", "rotation twin a", "rotate",
     O + "Enable LIGHTING\nEnable LIGHT0\nLightModel LIGHT_MODEL_AMBIENT 0 0 0 1\nLight LIGHT0 POSITION 0 0 1 0\nMaterial FRONT DIFFUSE 1 1 1 1\nBegin POINTS\n  Normal 0 0 1\n  Vertex 5.5 5.5 0\n  Normal 0.6 0 0.8\n  Vertex 12.5 5.5 0\nEnd\n")
case("rotation_twin_b", "Twin b: light and normals rotated together by 90 deg about x (Rotate before Light, normals transformed by the same rotation): n.L and the colours are unchanged. GL 2.1 §2.14.2, §2.11.3.",
     "identical colours to rotation_twin_a: 1 and 0.8.", "rotation twin b", "rotate",
     O + "Enable LIGHTING\nEnable LIGHT0\nLightModel LIGHT_MODEL_AMBIENT 0 0 0 1\nMaterial FRONT DIFFUSE 1 1 1 1\nPushMatrix\nRotate 90 1 0 0\nLight LIGHT0 POSITION 0 0 1 0\nPopMatrix\nBegin POINTS\n  Normal 0 -1 0\n  Vertex 5.5 5.5 0\n  Normal 0.6 -0.8 0\n  Vertex 12.5 5.5 0\nEnd\n")
