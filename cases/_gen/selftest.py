from common import *
D = "selftest/"
def case(name, what, title, body, extra, size=(32, 32)):
    write(D + name + ".expect_fail.case", "SELF-TEST (must FAIL): " + what, title, "selftest", body, size, extra)
O = ortho(32, 32, -100, 100)
case("image_must_differ", "the fuzzy budget demands between 10 and 20 differing pixels of at least 5/255 (WPT lower bounds). A correct implementation matches the reference exactly on this flat emission scene, so the checker must report FAIL; if it passes, the image layer ignores lower bounds.",
     "self-test: image budget with impossible lower bounds",
     O + "Enable LIGHTING\nLightModel LIGHT_MODEL_AMBIENT 0 0 0 1\nMaterial FRONT EMISSION 0.5 0.25 0.75 1\nBegin POINTS\n  Vertex 5.5 5.5 0\n  Vertex 20.5 9.5 0\nEnd\n",
     "@expect image fuzzy maxDifference=5-10 totalPixels=10-20")
case("specular128_zero_tolerance", "shininess 128 at n.h = 0.999 amplifies pow's relative error 128 times (llvmpipe ~1.5e-5); a colour tolerance of 0 is absurdly tight for any float implementation, so the vertex layer must FAIL it.",
     "self-test: zero colour tolerance on shininess 128",
     O + "Enable LIGHTING\nEnable LIGHT0\nLightModel LIGHT_MODEL_AMBIENT 0 0 0 1\nLight LIGHT0 DIFFUSE 0 0 0 1\nMaterial FRONT SPECULAR 1 1 1 1\nMaterial FRONT SHININESS 128\nBegin POINTS\n" +
     "".join("  Normal %s 0 %s\n  Vertex %s 5.5 0\n" % (f(math.sqrt(1 - c * c)), f(c), f(2.5 + 3 * k)) for k, c in enumerate([0.999, 0.9985, 0.998, 0.9975, 0.997, 0.9965, 0.996, 0.9955])) + "End\n",
     "@expect vertices\n@tolerance color 0 self-test: must fail")
case("rotated_positions_zero_tolerance", "vertex positions under Rotate 33 about z and a non-power-of-two Ortho carry binary32 rounding in every implementation; a position tolerance of 0 (exact against the high-precision oracle) must FAIL.",
     "self-test: zero position tolerance under rotation",
     "MatrixMode PROJECTION\nOrtho -1.3 1.7 -1.1 1.9 -3 3\nMatrixMode MODELVIEW\nRotate 33 0 0 1\nBegin POINTS\n" + "".join("  Vertex %s %s 0.1\n" % (f(-0.9 + 0.13 * k), f(0.37 - 0.11 * k)) for k in range(12)) + "End\n",
     "@expect vertices\n@tolerance position 0 self-test: must fail")
case("missing_pixels_budget", "the budget demands at least 1 differing pixel, but the scene is one white point of size 1 well inside pixel (5,5), which every conformant implementation draws exactly as the reference does (GL 2.1 §3.3.1: the fragment (floor(x), floor(y)); colour 1 converts to 255 exactly, §2.14.9): a fuzzy lower bound of 1 differing pixel can never be met by an exact match, so the checker must FAIL on every backend. (A line would not do: §3.4.1 lets a legal rasterizer move its fragments, and then the images differ.)",
     "self-test: point with a lower-bounded pixel budget",
     O.replace("-100 100", "-1 1") + "Color 1 1 1 1\nBegin POINTS\n  Vertex 5.4 5.6\nEnd\n",
     "@expect image fuzzy maxDifference=1-255 totalPixels=1-1000")
