from common import *
D = "clip/"
CL = "GL 2.1 §2.12 (clipping: -w <= x, y, z <= w)"
ID = ""  # identity projection and modelview: object coordinates are clip coordinates
def w(v): return 16 * v + 16  # NDC -> window on a 32 x 32 viewport
def case(name, what, exp, title, tags, body, size=(32, 32), extra=""):
    write(D + name + ".case", what + "\n" + "Expected (hand calculation): " + exp, title, "clip " + tags, body, size, extra)

planes = {"left": (0, -1), "right": (0, 1), "bottom": (1, -1), "top": (1, 1), "near": (2, -1), "far": (2, 1)}
for nm, (ax, sg) in planes.items():
    vs = []
    for k, (d, col) in enumerate([(0.97, "0 1 0"), (0.99, "0 1 1"), (1.01, "1 0 0"), (1.5, "1 0 1")]):
        p = [0.1 + 0.2 * k - 0.35, 0.13 + 0.2 * k - 0.4, 0.0]
        p[ax] = sg * d
        if ax == 2: p[0], p[1] = -0.6 + 0.4 * k, 0.1
        vs.append((["Color %s" % col], p))
    body = "Begin POINTS\n" + "".join("  %s\n  Vertex %s 1\n" % (c[0], fs(*p)) for c, p in vs) + "End\n"
    case("point_%s_plane" % nm, "Points just inside and just outside the %s clip plane: a point is kept whole or discarded by its vertex alone. %s; points are not clipped otherwise." % (nm, CL),
         "|coord/w| = 0.97, 0.99 kept (green, cyan); 1.01, 1.5 discarded (no red or magenta fragment, no feedback vertex).",
         "points at the %s plane" % nm, "point " + nm, body)

case("point_w2_and_negative_w", "Points with w = 2 and w = -1: the volume scales with w, and w < 0 with |x| < |w| is outside. " + CL + ".",
     "(1.9, 0.2, 0, 2) kept at NDC 0.95 -> window x 31.2; (-0.5, 0.3, 0, -1) discarded: -w = 1 > x.",
     "points with w = 2 and w = -1", "point w",
     "Begin POINTS\n  Color 0 1 0\n  Vertex 1.9 0.2 0 2\n  Color 1 0 0\n  Vertex -0.5 0.3 0 -1\nEnd\n")

def line(p1, p2, c1="1 0 0", c2="0 0 1"):
    return "  Color %s\n  Vertex %s\n  Color %s\n  Vertex %s\n" % (c1, fs(*p1), c2, fs(*p2))
def lines(*ls, mode="LINES"): return "Begin %s\n" % mode + "".join(ls) + "End\n"

case("line_in_to_out", "Line from inside through the right plane: a new vertex at x = w with colour lerped at the same t (GL 2.1 §2.12, §2.14.8).",
     "(-0.3,0.1) -> (1.7,0.35): t = 1.3/2 = 0.65 at x = 1, y = 0.2625; colour (0.35, 0, 0.65).", "line inside to outside", "line",
     lines(line((-0.3, 0.1, 0, 1), (1.7, 0.35, 0, 1))))
case("line_out_to_in", "Line from above the top plane into the volume; the first vertex is replaced by the y = w crossing. " + CL + ", §2.14.8.",
     "(0.21,1.8) -> (-0.13,-0.4): t = 0.8/2.2 = 0.3636 at y = 1, x = 0.0864; colour (0.636, 0, 0.364).", "line outside to inside", "line",
     lines(line((0.21, 1.8, 0, 1), (-0.13, -0.4, 0, 1))))
case("line_out_out_crossing", "Both endpoints outside (left and right), the segment crosses the volume: both ends are clipped. " + CL + ".",
     "x from -3 to 3 at y = 0.1: t = 1/3 and 2/3; colours (2/3,0,1/3) and (1/3,0,2/3) at x = -1 and 1.", "line crossing with both ends outside", "line",
     lines(line((-3, 0.1, 0, 1), (3, 0.1, 0, 1))))
case("line_out_out_missing", "Endpoints left and above the volume, the segment passes outside the corner: nothing is drawn. " + CL + ".",
     "y = x + 2.3: at x = -1, y = 1.3 > 1; at y = 1, x = -1.3 < -1: no primitive, no fragment.", "line outside missing the corner", "line",
     lines(line((-1.5, 0.8, 0, 1), (-0.8, 1.5, 0, 1))))
case("line_corner_graze", "A line cutting the top-right corner by 0.01 NDC: clipped at x = w and y = w to a 0.23-px segment that covers no diamond. " + CL + ", §3.4.1.",
     "x + y = 1.99: clipped ends (0.99,1) and (1,0.99) -> window (31.84,32) and (32,31.84); the nearest diamond (31,31) is at L1 distance 0.84: no fragment, one feedback line.",
     "line grazing a corner", "line corner",
     lines(line((0.5, 1.49, 0, 1), (1.49, 0.5, 0, 1))))
case("line_in_far_plane", "A line lying in the far plane z = w: on the plane counts as inside (<=). " + CL + ".",
     "z = 1 at both ends: drawn whole, window z = 1.", "line lying in the far plane", "line plane",
     lines(line((-0.8, 0.1, 1, 1), (0.8, 0.3, 1, 1))))
case("line_in_right_plane", "A line lying in the right plane x = w: kept (<=), its window x is 32, outside the framebuffer, so it has feedback vertices and no fragment. " + CL + ".",
     "feedback: one line from (32, 8.8) to (32, 24.8); image empty.", "line lying in the right plane", "line plane",
     lines(line((1, -0.45, 0, 1), (1, 0.55, 0, 1))))
case("line_both_w_negative", "Both endpoints have w < 0 with x/w inside [-1,1]: the whole line is outside (-w <= x <= w has no solution). " + CL + ".",
     "nothing drawn, no feedback.", "line with both w negative", "line w",
     lines(line((-0.5, -0.2, 0, -1), (0.5, 0.3, 0, -1))))
case("line_mixed_sign_w", "An external segment: w goes from 1 to -0.5. Only the part with w > 0 inside the volume is produced; dividing first would draw the complement. " + CL + ".",
     "x = -0.3+0.9t, y = 0.1+0.4t, w = 1-1.5t; y <= w is the tightest: t <= 0.9/1.9 = 0.4737; clipped end (0.1263, 0.2895, 0, 0.2895) = NDC (0.436, 1); colour (0.526, 0, 0.474).",
     "line with mixed-sign w", "line w",
     lines(line((-0.3, 0.1, 0, 1), (0.6, 0.5, 0, -0.5))))
case("line_near_clip", "A line crossing the near plane z = -w: new vertex at z = -1, colour lerped. " + CL + ".",
     "z from -3 to 0.5 at x = -0.8..0.6: t = 2/3.5 = 0.5714 at z = -1; x = 0, colour (0.4286, 0, 0.5714).", "line clipped by the near plane", "line near",
     lines(line((-0.8, 0.1, -3, 1), (0.6, 0.3, 0.5, 1))))
case("line_near_and_far", "A line crossing both the near and far planes. " + CL + ".",
     "z from -2 to 2: t = 0.25 and 0.75; x = -0.9 + 1.4t gives clipped ends at NDC x -0.55 and 0.15 (window 7.2 and 18.4).", "line clipped by near and far", "line near far",
     lines(line((-0.9, -0.2, -2, 1), (0.5, 0.4, 2, 1))))
case("line_perspective_near", "Under Frustum, a line from in front of the near plane to behind it: clipped at z_clip = -w_clip, colour lerped in clip space (perspective-correct). GL 2.1 §2.12, §2.14.8, §2.11 (Frustum).",
     "computed by the reference from the Frustum matrix; the near end is at the near plane.", "line clipped at a perspective near plane", "line near perspective",
     "MatrixMode PROJECTION\nFrustum -1 1 -1 1 1 10\nMatrixMode MODELVIEW\n" + lines(line((-0.3, 0.2, -0.5), (0.4, -0.3, -4))))
case("line_long_clipped", "A long line from inside to (1000, 50): clipped at x = w; the clipped end must land on the window edge, not drift. " + CL + ".",
     "y(x=1) = 0.2 + (49.8/1000.3)*1.3 = 0.2647 -> window y 20.24.", "long line clipped", "line long",
     lines(line((-0.3, 0.2, 0, 1), (1000, 50, 0, 1))))
case("line_color_at_clip_vertices", "Colour interpolation at both clip-generated vertices of a red-to-green line (GL 2.1 §2.14.8: c = t c1 + (1-t) c2 with the clip t).",
     "x from -2 to 2.2 at y = -0.3: t_left = 1/4.2 = 0.2381 -> (0.762, 0.238, 0); t_right = 3/4.2 = 0.7143 -> (0.286, 0.714, 0).",
     "colours at clip-generated line vertices", "line color",
     lines(line((-2, -0.3, 0, 1), (2.2, -0.3, 0, 1), "1 0 0", "0 1 0")))
case("triangle_clipped_colors", "A triangle with one vertex outside the right plane: clipping makes a quadrilateral whose new vertices carry lerped colours (GL 2.1 §2.12 polygon clipping, §2.14.8).",
     "vertices (-0.7,-0.6) red, (1.6,0.1) green, (-0.5,0.7) blue; the two new vertices lie on x = 1 with colours lerped along the cut edges.",
     "triangle clipped at the right plane", "polygon color",
     "Begin TRIANGLES\n  Color 1 0 0\n  Vertex -0.7 -0.6 0\n  Color 0 1 0\n  Vertex 1.6 0.1 0\n  Color 0 0 1\n  Vertex -0.5 0.7 0\nEnd\n")
case("user_clip_plane", "User clip plane x >= 0 (ClipPlane (1,0,0,0), CLIP_PLANE0): points left of it are discarded, a line across it is cut, colour lerped. GL 2.1 §2.12 (p_eye . (a,b,c,d) >= 0).",
     "points at x = -0.3 (gone) and 0.3 (kept); line -0.6..0.6: cut at x = 0, t = 0.5, colour (0.5,0,0.5).", "user clip plane", "user",
     "ClipPlane CLIP_PLANE0 1 0 0 0\nEnable CLIP_PLANE0\nBegin POINTS\n  Color 1 1 0\n  Vertex -0.3 0.5 0\n  Color 0 1 0\n  Vertex 0.3 0.5 0\nEnd\n" +
     lines(line((-0.6, -0.2, 0, 1), (0.6, -0.1, 0, 1))))
case("user_clip_plane_modelview", "ClipPlane is transformed by the inverse of the modelview current at the call (GL 2.1 §2.12: (a b c d) M^-1). Under Translate 0.25 0 0, plane (1,0,0,0) becomes x_eye >= 0.25.",
     "after PopMatrix (identity) points at x = 0.2 are clipped, x = 0.3 kept; line cut at x = 0.25.", "user clip plane under a modelview", "user",
     "PushMatrix\nTranslate 0.25 0 0\nClipPlane CLIP_PLANE1 1 0 0 0\nPopMatrix\nEnable CLIP_PLANE1\nBegin POINTS\n  Color 1 1 0\n  Vertex 0.2 0.5 0\n  Color 0 1 0\n  Vertex 0.3 0.5 0\nEnd\n" +
     lines(line((-0.6, -0.2, 0, 1), (0.6, -0.1, 0, 1))))
case("user_clip_planes_all_six", "All six user clip planes enabled, forming the box |x|, |y| <= 0.5, |z| <= 0.5, together with the view volume. GL 2.1 §2.12.",
     "a line from (-0.9,-0.1) to (0.9,0.2) is cut at x = -0.5 and 0.5; a point at (0.7,0.7) is gone, (0.1,0.1) kept.", "six user clip planes", "user",
     "ClipPlane CLIP_PLANE0 1 0 0 0.5\nClipPlane CLIP_PLANE1 -1 0 0 0.5\nClipPlane CLIP_PLANE2 0 1 0 0.5\nClipPlane CLIP_PLANE3 0 -1 0 0.5\nClipPlane CLIP_PLANE4 0 0 1 0.5\nClipPlane CLIP_PLANE5 0 0 -1 0.5\n" +
     "".join("Enable CLIP_PLANE%d\n" % i for i in range(6)) + "Begin POINTS\n  Color 1 0 0\n  Vertex 0.7 0.7 0\n  Color 0 1 0\n  Vertex 0.1 0.1 0\nEnd\n" + lines(line((-0.9, -0.1, 0, 1), (0.9, 0.2, 0, 1))))
case("user_clip_plane_disabled", "A clip plane that is specified but not enabled has no effect. GL 2.1 §2.12.",
     "both points and the whole line drawn.", "user clip plane disabled", "user",
     "ClipPlane CLIP_PLANE0 1 0 0 0\nBegin POINTS\n  Color 1 1 0\n  Vertex -0.3 0.5 0\n  Color 0 1 0\n  Vertex 0.3 0.5 0\nEnd\n" + lines(line((-0.6, -0.2, 0, 1), (0.6, -0.1, 0, 1))))
case("viewport_subset", "Clipping is against the view volume; with Viewport 8 8 16 16 the clipped line ends at the viewport edge (window x = 24). GL 2.1 §2.12, §2.11.1 (viewport).",
     "x from -0.5 to 3 at y 0.1: clipped at x = 1 -> window x 24; colour t = 1.5/3.5 -> (0.571, 0, 0.429).", "clipping with a smaller viewport", "viewport",
     "Viewport 8 8 16 16\n" + lines(line((-0.5, 0.1, 0, 1), (3, 0.15, 0, 1))))
case("line_loop_clipped", "A LINE_LOOP partly outside: each segment, including the closing one, is clipped on its own. " + CL + ".",
     "triangle loop (-0.6,-0.5), (1.4,-0.2), (-0.3,0.8): two segments cut at x = 1, the closing one inside.", "line loop clipped", "line loop",
     lines(line((-0.6, -0.5, 0, 1), (1.4, -0.2, 0, 1)), "  Color 0 1 0\n  Vertex -0.3 0.8 0 1\n", mode="LINE_LOOP"))
case("wide_point_center_inside", "A size-5 point whose centre is just inside the right edge is drawn whole (clipped by its centre), fragments outside the window are dropped. GL 2.1 §2.12, §3.3.",
     "centre window x 31.52, y 16.4: square x 29..33, y 14..18 -> columns 29..31 visible.", "wide point centred inside", "point wide",
     "PointSize 5\nBegin POINTS\n  Color 0 1 0\n  Vertex 0.97 0.025 0\nEnd\n")
