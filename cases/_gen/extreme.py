from common import *
D = "extreme/"
SL = "GL 2.1 §2.14.1 (Lighting)"
def case(name, what, exp, title, tags, body, size=(32, 32), robust=False, tol=""):
    write(D + name + ".case", what + "\n" + ("Expected: a defined verdict only (no crash, no hang): outside the spec's ranges. " if robust else "Expected (hand calculation): ") + exp,
          title, "extreme " + tags, body, size, "@robustness" if robust else tol)
O = ortho(32, 32, -100, 100)
LIT0 = O + dark() + "Enable LIGHTING\nEnable LIGHT0\nLightModel LIGHT_MODEL_AMBIENT 0 0 0 1\n"
def L0(amb=(0, 0, 0, 1), dif=(0, 0, 0, 1), spec=(0, 0, 0, 1), pos=(0, 0, 1, 0)): return light(0, amb, dif, spec, pos)
def pts(normals, y=10.5): return "Begin POINTS\n" + "".join("  Normal %s\n  Vertex %s 0\n" % (n, fs(2.5 + 4 * k, y)) for k, n in enumerate(normals)) + "End\n"

# 1: shininess 128 near n.h = 1 (light +z, infinite viewer: h = +z exactly, n.h = n_z exactly)
cs = [1.0, 1 - 2 ** -24, 1 - 2 ** -20, 0.999]
case("shininess128_near_one", "Shininess 128 with n.h = 1, 1-2^-24, 1-2^-20, 0.999 (h = +z exactly, so n.h is the normal's z, exact in binary32). pow is ill-conditioned here: relative error x 128. " + SL + ".",
     "1, (1-2^-24)^128 = 0.9999924, (1-2^-20)^128 = 0.9998779, 0.999^128 = 0.8798.", "shininess 128 near n.h = 1", "specular shininess",
     LIT0 + L0(spec=(1, 1, 1, 1)) + "Material FRONT SPECULAR 1 1 1 1\nMaterial FRONT SHININESS 128\n" + pts(["%s 0 %s" % (f(math.sqrt(max(0, 1 - c * c))), "0x%s" % float(c).hex()[2:] if False else repr(c)) for c in cs]),
     tol="@tolerance color 0.071 the error model's own bound at n.h = 1, shininess 128: 128 x 53 ops x 1e-5 (docs/error-model.md §2.2, specular)")
# 2: shininess x n.h grid; L = +x: h = normalize(1,0,1), n.h exactly 0 for n = (1,0,-1)
for s, tag in [(0, "0"), (1e-6, "1e-6"), (127.99, "127.99"), (128, "128")]:
    pw = lambda x: 1.0 if s == 0 else (0.0 if x <= 0 else x ** s)
    case("shininess_%s_grid" % tag.replace(".", "p").replace("-", "m"), "Shininess %s against n.h = 0 (exact: n = (1,0,-1), h = (1,0,1)/sqrt2), 1e-7 and 0.5, all with n.L > 0. (n (.) h)^s with 0^0 = 1 (GL 2.1 §2.1.1); Mesa's shininess-zero key and LIT clamp sit here. %s." % (tag, SL),
         "specular = %s, %s, %s." % (f(round(pw(0), 6)), f(round(pw(1e-7), 6)), f(round(pw(0.5), 6))), "shininess %s against n.h in {0, 1e-7, 0.5}" % tag, "specular shininess",
         LIT0 + L0(spec=(1, 1, 1, 1), pos=(1, 0, 0, 0)) + "Material FRONT SPECULAR 1 1 1 1\nMaterial FRONT SHININESS %s\n" % f(s) +
         pts(["1 0 -1", "1 0 %s" % f(-1 + 1e-7 * math.sqrt(2)), "%s 0 %s" % (f(math.sin(rad(105))), f(math.cos(rad(105))))]))
case("two_sided_back_shininess0", "Two-sided lighting, front shininess 100, back shininess 0; the back face (-n) has n.L > 0 and n.h = 0: GL says 0^0 = 1 (§2.1.1, §2.14.1).",
     "back triangle specular = s_cm 1 * 1 = 1 (white); front triangle n.L < 0 -> 0.", "back face with shininess 0 and n.h = 0", "specular twoside",
     LIT0 + "LightModel LIGHT_MODEL_TWO_SIDE 1\n" + L0(spec=(1, 1, 1, 1), pos=(1, 0, 0, 0)) + "Material FRONT_AND_BACK SPECULAR 1 1 1 1\nMaterial FRONT SHININESS 100\nMaterial BACK SHININESS 0\n" +
     "Begin TRIANGLES\n  Normal -1 0 1\n  Vertex 16.25 2.25 0\n  Vertex 16.25 28.25 0\n  Vertex 30.25 2.25 0\nEnd\n")
# normals
case("normalize_tiny_1e-6", "NORMALIZE of a normal of length 1e-6 (n.n = 1e-12, a normal binary32): the unit normal. GL 2.1 §2.11.3.", "diffuse 1 (n = +z) and 0.6 (n = (0.8,0,0.6)e-6).",
     "tiny normal with NORMALIZE", "normal normalize", LIT0 + L0(dif=(1, 1, 1, 1)) + "Enable NORMALIZE\nMaterial FRONT DIFFUSE 1 1 1 1\n" + pts(["0 0 1e-6", "8e-7 0 6e-7"]))
case("normalize_huge_2p32", "NORMALIZE of a normal of length 2^32 (n.n = 2^64, in range): the unit normal. GL 2.1 §2.11.3, §2.1.1 (values up to 2^32).", "diffuse 1 and 0.6.",
     "huge normal with NORMALIZE", "normal normalize", LIT0 + L0(dif=(1, 1, 1, 1)) + "Enable NORMALIZE\nMaterial FRONT DIFFUSE 1 1 1 1\n" + pts(["0 0 4294967296", "3435973837 0 2576980378"]))
case("normalize_tiny_1e-20", "NORMALIZE of |n| = 1e-20: n.n = 1e-40 is subnormal in binary32 and flushes to zero under FTZ (NaN or black).", "any colour, no crash.",
     "subnormal n.n with NORMALIZE", "normal normalize", LIT0 + L0(dif=(1, 1, 1, 1)) + "Enable NORMALIZE\nMaterial FRONT DIFFUSE 1 1 1 1\n" + pts(["0 0 1e-20"]), robust=True)
case("normalize_tiny_1e-24", "NORMALIZE of |n| = 1e-24: n.n underflows to 0 even in IEEE binary32.", "any colour, no crash.", "underflowing n.n with NORMALIZE", "normal normalize",
     LIT0 + L0(dif=(1, 1, 1, 1)) + "Enable NORMALIZE\nMaterial FRONT DIFFUSE 1 1 1 1\n" + pts(["0 0 1e-24"]), robust=True)
case("normalize_huge_1e20", "NORMALIZE of |n| = 1e20: n.n = 1e40 overflows binary32 to infinity.", "any colour, no crash.", "overflowing n.n with NORMALIZE", "normal normalize",
     LIT0 + L0(dif=(1, 1, 1, 1)) + "Enable NORMALIZE\nMaterial FRONT DIFFUSE 1 1 1 1\n" + pts(["0 0 1e20"]), robust=True)
case("normal_huge_no_normalize", "A normal of length 1000 without NORMALIZE: n.L = +-1000, clamped to [0,1] (GL 2.1 §2.11.3, §2.14.6).", "n = (0,0,1000): 1; n = (0,0,-1000): 0.",
     "huge raw normal clamps", "normal clamp", LIT0 + L0(dif=(1, 1, 1, 1)) + "Material FRONT DIFFUSE 1 1 1 1\n" + pts(["0 0 1000", "0 0 -1000"]))
case("near_singular_modelview", "Scale 1 1 1e-3 (near-singular modelview): n M^-1 = (0,0,1000), NORMALIZE brings it back to +z. GL 2.1 §2.11.3.", "diffuse 1; normal (0.6,0,0.8) -> (0.6,0,800)/|.| -> 0.9999997.",
     "near-singular modelview", "normal transform", LIT0 + L0(dif=(1, 1, 1, 1)) + "Enable NORMALIZE\nScale 1 1 0.001\nMaterial FRONT DIFFUSE 1 1 1 1\n" + pts(["0 0 1", "0.6 0 0.8"]))
case("singular_modelview", "Scale 1 1 0: the modelview has no inverse, so the eye normal is undefined.", "any colour, no crash.", "singular modelview", "normal transform",
     LIT0 + L0(dif=(1, 1, 1, 1)) + "Enable NORMALIZE\nScale 1 1 0\nMaterial FRONT DIFFUSE 1 1 1 1\n" + pts(["0 0 1"]), robust=True)
# attenuation
case("attenuation_far_2p32", "A positional light 2^32 above the vertex with k2 = 2^-64: d^2 = 2^64 stays in binary32 range, att = 1. GL 2.1 §2.14.1, §2.1.1 (2^32).", "diffuse 1*att 1*n.L 1 = 1 (light diffuse 1).",
     "attenuation at distance 2^32", "attenuation", LIT0 + L0(dif=(1, 1, 1, 1), pos=(10.5, 10.5, 4294967296, 1)) + "Light LIGHT0 CONSTANT_ATTENUATION 0\nLight LIGHT0 QUADRATIC_ATTENUATION 0x1p-64\nMaterial FRONT DIFFUSE 1 1 1 1\nBegin POINTS\n  Normal 0 0 1\n  Vertex 10.5 10.5 0\nEnd\n")
case("attenuation_far_1e20", "A positional light 1e20 away: d^2 = 1e40 overflows binary32 and the diffuse term is lost or NaN.", "any colour, no crash.", "attenuation at distance 1e20", "attenuation",
     LIT0 + L0(dif=(1, 1, 1, 1), pos=(10.5, 10.5, 1e20, 1)) + "Light LIGHT0 QUADRATIC_ATTENUATION 1\nMaterial FRONT DIFFUSE 1 1 1 1\nBegin POINTS\n  Normal 0 0 1\n  Vertex 10.5 10.5 0\nEnd\n", robust=True)
case("attenuation_all_zero", "k0 = k1 = k2 = 0: att = 1/0 = infinity, and infinity * 0 = NaN where n.L = 0.", "any colour, no crash.", "zero attenuation constants", "attenuation",
     LIT0 + L0(amb=(0.5, 0.5, 0.5, 1), dif=(1, 1, 1, 1), pos=(10.5, 10.5, 4, 1)) + "Light LIGHT0 CONSTANT_ATTENUATION 0\nMaterial FRONT DIFFUSE 1 1 1 1\nBegin POINTS\n  Normal 0 0 1\n  Vertex 10.5 10.5 0\n  Normal 1 0 0\n  Vertex 14.5 10.5 0\nEnd\n", robust=True)
case("vertex_at_light", "The vertex coincides with the positional light: VP = 0, normalize(0) = 0/0.", "any colour, no crash.", "vertex at the light position", "attenuation",
     LIT0 + L0(dif=(1, 1, 1, 1), spec=(1, 1, 1, 1), pos=(10.5, 10.5, 0, 1)) + "Material FRONT DIFFUSE 1 1 1 1\nMaterial FRONT SPECULAR 1 1 1 1\nMaterial FRONT SHININESS 10\nBegin POINTS\n  Normal 0 0 1\n  Vertex 10.5 10.5 0\nEnd\n", robust=True)
# spots
case("spot_cutoff90_on_edge", "Spot cutoff 90, exponent 0, vertex exactly on the cone edge (PV.s = 0 exactly): GL lights it (PV.s >= cos 90 = 0, and 0^0 = 1). GL 2.1 §2.14.1, §2.1.1.",
     "light at (16.5,16.5,0,1), spot direction +x; vertex (16.5,26.5,0): PV = (0,1,0), PV.s = 0 -> spot 1: ambient 1. Vertex (26.5,16.5,0): PV.s = 1 -> 1. Vertex (6.5,16.5,0): -1 -> 0.",
     "spot cone edge at 90 degrees", "spot edge",
     LIT0 + L0(amb=(1, 1, 1, 1), pos=(16.5, 16.5, 0, 1)) + "Light LIGHT0 SPOT_DIRECTION 1 0 0\nLight LIGHT0 SPOT_CUTOFF 90\nMaterial FRONT AMBIENT 1 1 1 1\nBegin POINTS\n  Normal 0 0 1\n  Vertex 16.5 26.5 0\n  Vertex 26.5 16.5 0\n  Vertex 6.5 16.5 0\nEnd\n")
case("spot_cutoff0_aligned", "Spot cutoff 0: only PV.s >= cos 0 = 1 is lit; the vertex straight below the light has PV.s = 1 exactly. GL 2.1 §2.14.1 (>=).",
     "vertex under the light: ambient 1; vertex 1 px aside (angle 5.7 deg): 0.", "spot cutoff 0 on axis", "spot edge",
     LIT0 + L0(amb=(1, 1, 1, 1), pos=(10.5, 10.5, 10, 1)) + "Light LIGHT0 SPOT_DIRECTION 0 0 -1\nLight LIGHT0 SPOT_CUTOFF 0\nMaterial FRONT AMBIENT 1 1 1 1\nBegin POINTS\n  Normal 0 0 1\n  Vertex 10.5 10.5 0\n  Vertex 11.5 10.5 0\nEnd\n")
case("spot_cutoff_tiny", "Spot cutoff 0.01 deg: cos(0.01 deg) = 1 - 1.5e-8 rounds to 1.0 in binary32; the on-axis vertex (PV.s = 1) is lit either way, a vertex 0.5 deg off is dark. GL 2.1 §2.14.1.",
     "on axis: 1; 0.5 deg off (x offset 10 tan 0.5 = 0.0873): 0.", "spot cutoff 0.01 degrees", "spot edge",
     LIT0 + L0(amb=(1, 1, 1, 1), pos=(10.5, 10.5, 10, 1)) + "Light LIGHT0 SPOT_DIRECTION 0 0 -1\nLight LIGHT0 SPOT_CUTOFF 0.01\nLight LIGHT0 SPOT_EXPONENT 128\nMaterial FRONT AMBIENT 1 1 1 1\nBegin POINTS\n  Normal 0 0 1\n  Vertex 10.5 10.5 0\n  Vertex 10.5873 14.5 0\nEnd\n")
case("spot_behind_exponent128", "Vertices behind a 45-degree spot with exponent 128: PV.s < 0, outside the cone -> spot 0 (never pow of a negative base). GL 2.1 §2.14.1.",
     "all three vertices 0; one vertex in the cone on the axis: 1.", "vertices behind a spot light", "spot",
     LIT0 + L0(amb=(1, 1, 1, 1), pos=(16.5, 16.5, 0, 1)) + "Light LIGHT0 SPOT_DIRECTION 1 0 0\nLight LIGHT0 SPOT_CUTOFF 45\nLight LIGHT0 SPOT_EXPONENT 128\nMaterial FRONT AMBIENT 1 1 1 1\nBegin POINTS\n  Normal 0 0 1\n  Vertex 6.5 16.5 0\n  Vertex 10.5 20.5 0\n  Vertex 12.5 12.5 0\n  Vertex 26.5 16.5 0\nEnd\n",
     tol="@tolerance color 0.22 the error model's own bound on the cone axis with spot exponent 128: 128 x the light direction's error, light 10 px away (docs/error-model.md §2.2, spot)")
case("local_viewer_l_equals_minus_v", "Local viewer, two-sided, back face, light exactly opposite the view vector: VP + VP_e = 0 and h = normalize(0).", "any colour, no crash.",
     "half vector of zero length", "specular localviewer",
     LIT0 + "LightModel LIGHT_MODEL_LOCAL_VIEWER 1\nLightModel LIGHT_MODEL_TWO_SIDE 1\n" + L0(spec=(1, 1, 1, 1), pos=(0, 0, -20, 1)) + "Material FRONT_AND_BACK SPECULAR 1 1 1 1\nMaterial FRONT_AND_BACK SHININESS 5\nBegin POINTS\n  Normal 0 0 1\n  Vertex 0 0 -10\nEnd\n", robust=True)
# colour sums at clamp ties
case("color_sum_clamp_ties", "Colour sums at 1 - 2^-24, exactly 1 and 1 + 2^-23, and channels at (k + 0.5)/255: the clamp to [0,1] is exact (GL 2.1 §2.14.6); DITHER is off.",
     "emission 0.5 + ambient (0.5 - 2^-25 | 0.5 | 0.5 + 2^-24): R = 1 - 2^-25 (1.0 once rounded to binary32), 1, 1 + 2^-24 -> 1 (clamped); G = 127.5/255 = 0.5; B = 200.5/255.", "colour sums at clamp ties", "clamp",
     LIT0 + "LightModel LIGHT_MODEL_AMBIENT 1 1 1 1\n" + L0() + "Begin POINTS\n" + "".join("  Material FRONT EMISSION 0.5 %s %s 1\n  Material FRONT AMBIENT %s 0 0 1\n  Vertex %s 10.5 0\n" % (f(127.5 / 255), f(200.5 / 255), a, f(2.5 + 4 * k)) for k, a in enumerate(["0x1.fffffep-2", "0.5", "0x1.000002p-1"])) + "End\n")
case("color_huge_values", "Material values at +-2^10 (the largest colour magnitudes the spec covers) clamp to 1 and 0. GL 2.1 §2.14.6.", "emission (1024, -1024, 0.5) -> (1, 0, 0.5).",
     "colour values at 2^10", "clamp", LIT0 + L0() + "Material FRONT EMISSION 1024 -1024 0.5 1\nBegin POINTS\n  Vertex 10.5 10.5 0\nEnd\n")
# far clipped endpoints
ID = ""
for e, val in [("1e2", 1e2), ("1e4", 1e4), ("1e6", 1e6), ("2p32", 4294967296.0)]:
    case("far_endpoint_%s" % e, "A line from inside to x = %s * w: the clipped end must stay at x = w (a far-side t error moves it by 0.01/0.8/59 px for 1e2/1e4/1e6 in naive float). GL 2.1 §2.12." % e,
         "clipped at x = 1 -> window x 32; at t = 1.3/(%s + 0.3) the y of the cut is 0.2 + t*(0.5 - 0.2)." % e, "far clipped endpoint at %s w" % e, "clip long",
         "Begin LINES\n  Color 1 0 0\n  Vertex -0.3 0.2 0\n  Color 0 1 0\n  Vertex %s 0.5 0\nEnd\n" % f(val))
case("endpoint_1e30", "A line endpoint at 1e30 (beyond the spec's 2^32 range).", "any output, no crash.", "endpoint at 1e30", "clip long",
     "Begin LINES\n  Vertex -0.3 0.2 0\n  Vertex 1e30 0.5 0\nEnd\n", robust=True)
case("endpoint_nan", "A line endpoint with a NaN coordinate.", "any output, no crash.", "NaN endpoint", "clip nan", "Begin LINES\n  Vertex -0.3 0.2 0\n  Vertex nan 0.5 0\nEnd\n", robust=True)
case("w_tiny_positive", "A point with w = 2^-20 and x = 0.53 w: NDC 0.53, a legal homogeneous point near w = 0. GL 2.1 §2.12, §2.11 (perspective division).",
     "x/w = 0.53 -> window 24.48, y/w = 0.025 -> 16.4: pixel (24, 16).", "point with w near 0", "clip w",
     "Begin POINTS\n  Vertex 0x1.0f5c28p-21 0x1.99999ap-26 0 0x1p-20\nEnd\n")
case("w_1e-30", "A vertex with w = 1e-30 and x = 0.5: x/w overflows.", "any output, no crash.", "w = 1e-30", "clip w", "Begin POINTS\n  Vertex 0.5 0.5 0 1e-30\nEnd\nBegin LINES\n  Vertex 0 0 0 1\n  Vertex 0.5 0.5 0 1e-30\nEnd\n", robust=True)
case("vertex_all_zero", "The homogeneous vertex (0,0,0,0): inside every plane (-0 <= 0 <= 0) but with no window position.", "any output, no crash.", "vertex (0,0,0,0)", "clip w",
     "Begin POINTS\n  Vertex 0 0 0 0\nEnd\nBegin LINES\n  Vertex 0 0 0 0\n  Vertex 0.5 0.5 0 1\nEnd\n", robust=True)
case("both_w_negative_inside_ndc", "Both endpoints with w = -2 and x/w, y/w inside the viewport: no point of the segment satisfies -w <= x <= w. GL 2.1 §2.12.",
     "nothing drawn.", "both w negative, inside in NDC", "clip w", "Begin LINES\n  Vertex 0.6 0.4 0 -2\n  Vertex -0.8 -0.2 0.5 -2\nEnd\n")
case("point_on_left_plane", "A point exactly on x = -w (inside, <=) lands on window x = 0, pixel column 0 by floor. GL 2.1 §2.12, §3.3.1.", "pixel (0, 10); feedback x = 0.",
     "point exactly on the left plane", "clip tie", "Begin POINTS\n  Vertex -1 -0.35 0\nEnd\n")
case("wide_point_centre_outside", "A size-5 point centred 1 px outside the right edge: clipped by its centre, nothing drawn (a guard-band implementation would draw 2 columns). GL 2.1 §2.12, §3.3.",
     "no fragment, no feedback.", "wide point centred outside", "clip point wide", "PointSize 5\nBegin POINTS\n  Vertex 1.0625 0.1 0\nEnd\n")
# subpixel ties
case("line_on_pixel_boundary", "A horizontal line exactly on y = 10 (between rows 9 and 10): it only touches the open diamonds' corners; GL perturbs endpoints to break the tie (§3.4.1), so either row is legal.",
     "one row (9 or 10) lit across columns 3..26; the coverage layer allows both (MAY).", "line on a pixel boundary", "line tie",
     O + "Begin LINES\n  Vertex 3.3 10\n  Vertex 27.7 10\nEnd\n")
case("line_pixel_centre_endpoints", "A line between exact pixel centres: the start diamond is left (produced), the end diamond is entered only at its centre (not produced). GL 2.1 §3.4.1.",
     "(3.5,5.5) -> (20.5,5.5): columns 3..19 of row 5 (17 pixels).", "line between pixel centres", "line tie",
     O + "Begin LINES\n  Vertex 3.5 5.5\n  Vertex 20.5 5.5\nEnd\n")
case("line_endpoints_k512", "Endpoints at odd multiples of 1/512 px: ties for a 1/256 subpixel snap (round-half-even), no tie for the diamond rule. GL 2.1 §3.4.1; §2.1.1.",
     "(3.25 + 1/512, 7.3 + 3/512) -> (28.75 - 5/512, 12.2 + 7/512): one pixel per column 3..27.", "endpoints at k/512", "line tie",
     O + "Begin LINES\n  Vertex %s %s\n  Vertex %s %s\nEnd\n" % (f(3.25 + 1 / 512), f(7.3 + 3 / 512), f(28.75 - 5 / 512), f(12.2 + 7 / 512)))
case("point_at_integer_coordinates", "Size-1 points at exact integer window coordinates: floor(5.0) = 5 is exact, but a snapping rasterizer may round the other way. GL 2.1 §3.3.1.",
     "(5,5) -> pixel (5,5); (12,7) -> pixel (12,7).", "points on integer coordinates", "point tie",
     O + "Begin POINTS\n  Vertex 5 5\n  Vertex 12 7\nEnd\n")
case("line_bbox_127_128_129", "Horizontal lines of 127, 128 and 129 px (bounding boxes around a rasterizer's block size). GL 2.1 §3.4.1.", "exactly 127, 128, 129 pixels in rows 2, 6, 10.",
     "line lengths around 128 px", "line long", ortho(160, 16, -1, 1) + "Begin LINES\n  Vertex 3.3 2.3\n  Vertex 130.3 2.3\n  Vertex 3.3 6.3\n  Vertex 131.3 6.3\n  Vertex 3.3 10.3\n  Vertex 132.3 10.3\nEnd\n", size=(160, 16))
case("long_line_slope_third", "A 1000-px line at slope 1/3: a float DDA drifts; the diamond rule fixes every pixel (rule 1: within 1 px). GL 2.1 §3.4.1.",
     "one pixel per column 0..999 near y = 0.37 + x/3.", "1000-px line at slope 1/3", "line long", ortho(1024, 344, -1, 1) + "Begin LINES\n  Color 1 0 0\n  Vertex 0.3 0.47\n  Color 0 0 1\n  Vertex 1000.3 333.8033\nEnd\n", size=(1024, 344))
case("strip_crossing_slope_one", "A LINE_STRIP zig-zagging between slopes 0.9 and 1.1 (x-major and y-major) with shared endpoints: no duplicates, no gaps (rule 4). GL 2.1 §3.4.1.",
     "each segment one fragment per major step; the shared vertices drawn once.", "strip crossing slope 1", "line strip",
     O + "Begin LINE_STRIP\n  Vertex 2.3 2.2\n  Vertex 12.3 11.2\n  Vertex 21.3 21.1\n  Vertex 30.3 29.2\nEnd\n")
case("edge_on_triangle_two_sided", "A lit triangle with near-zero window area and two-sided lighting: facing is decided by a determinant near 0.", "any output, no crash.",
     "edge-on triangle with two-sided lighting", "polygon twoside",
     LIT0 + "LightModel LIGHT_MODEL_TWO_SIDE 1\n" + L0(dif=(1, 1, 1, 1)) + "Material FRONT DIFFUSE 1 0 0 1\nMaterial BACK DIFFUSE 0 0 1 1\nBegin TRIANGLES\n  Normal 0 0 1\n  Vertex 2.3 2.3 0\n  Vertex 29.7 29.7 0\n  Vertex 16.0 16.000001 0\nEnd\n", robust=True)
