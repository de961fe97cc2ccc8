from common import *
D = "raster/"
PT = "GL 2.1 §3.3.1 (aliased points: size rounded, 0 -> 1; odd sizes centred on floor(x)+1/2, even on floor(x+1/2))"
LN = "GL 2.1 §3.4.1 (diamond-exit: fragment if the segment meets the open diamond |x-xf|+|y-yf| < 1/2 and does not end in it)"
O = ortho(32, 32, -1, 1)
def case(name, what, exp, title, tags, body, size=(32, 32)):
    write(D + name + ".case", what + "\n" + "Expected (hand calculation): " + exp, title, "raster " + tags, body, size)
offs = [(4.25, 4.75), (10.03, 9.97), (16.97, 16.47), (22.53, 23.03), (27.5, 27.5)]
for n in range(1, 6):
    body = O + "PointSize %d\nBegin POINTS\n" % n + "".join("  Color %s\n  Vertex %s\n" % (["1 0 0", "0 1 0", "0 0 1", "1 1 0", "0 1 1"][k], fs(x, y)) for k, (x, y) in enumerate(offs)) + "End\n"
    if n % 2:
        exp = "size %d (odd): squares of %d x %d centred on floor(x)+0.5: lower-left pixels %s." % (n, n, n, ", ".join("(%d,%d)" % (int(x) - n // 2, int(y) - n // 2) for x, y in offs))
    else:
        exp = "size %d (even): squares centred on floor(x+0.5): lower-left pixels %s." % (n, ", ".join("(%d,%d)" % (int(x + 0.5) - n // 2, int(y + 0.5) - n // 2) for x, y in offs))
    case("point_size_%d" % n, "Aliased points of size %d at fractional positions (offsets >= 1/32 px from integers and from .5). %s." % (n, PT), exp, "points of size %d" % n, "point size", body)
case("point_size_rounding", "Point sizes are rounded to the nearest integer and 0 becomes 1. " + PT + ".",
     "PointSize 0.4 -> 1 px at (5,5); 2.4 -> 2 x 2 from (15,5) (centre floor(15.7+0.5)=16); 2.6 -> 3 x 3 from (24,4).", "point size rounding", "point size",
     O + "PointSize 0.4\nBegin POINTS\n  Vertex 5.7 5.7\nEnd\nPointSize 2.4\nBegin POINTS\n  Vertex 15.7 5.7\nEnd\nPointSize 2.6\nBegin POINTS\n  Vertex 25.7 5.7\nEnd\n")
case("point_pixel_edges", "Size-1 points 1/32 px either side of pixel edges: floor decides the pixel. " + PT + ".",
     "x = 5+1/32 -> column 5; 6-1/32 -> column 5; 6+1/32 -> column 6; same for y rows 10/11.", "points next to pixel edges", "point edge",
     O + "Begin POINTS\n  Vertex 5.03125 10.03125\n  Vertex 5.96875 12.96875\n  Vertex 6.03125 15.03125\n  Vertex 10.96875 11.03125\nEnd\n")
def seg(p1, p2, c1="1 0 0", c2="0 0 1"):
    return "  Color %s\n  Vertex %s\n  Color %s\n  Vertex %s\n" % (c1, fs(*p1), c2, fs(*p2))
c = (16.3, 16.2)
octs = [(13, 4), (4, 13), (-4, 13), (-13, 4), (-13, -4), (-4, -13), (4, -13), (13, -4)]
case("line_octants", "Eight lines from one start point into the eight octants (|slope| 0.31 and 3.25). " + LN + "; rule 3: one fragment per column (x-major) or row (y-major).",
     "each line lights one pixel per major-axis step from the start pixel (16,16) up to the pixel before its end.", "lines in all octants", "line octant",
     O + "Begin LINES\n" + "".join(seg(c, (c[0] + dx + 0.11, c[1] + dy + 0.07)) for dx, dy in octs) + "End\n")
case("line_horizontal", "A horizontal line (slope 0) between fractional endpoints. " + LN + ".",
     "y = 10.3 from x = 3.3 to 27.7: the start diamond (3,10) is entered at 3.3 (|dx| 0.2 + |dy| 0.2 < 0.5), 27.7 ends inside the diamond of 27 (x in (27.2, 27.8)), so it is not produced. Row 10, columns 3..26.",
     "horizontal line", "line slope", O + "Begin LINES\n" + seg((3.3, 10.3), (27.7, 10.3)) + "End\n")
case("line_vertical", "A vertical line between fractional endpoints. " + LN + ".", "x = 20.6 from y = 2.7 to 29.2: column 20; 2.7 starts inside the diamond of row 2 (0.1+0.2 < 0.5) and exits: produced; 29.2 ends inside the diamond of row 29: not produced. Rows 2..28.",
     "vertical line", "line slope", O + "Begin LINES\n" + seg((20.6, 2.7), (20.6, 29.2)) + "End\n")
case("line_diagonal_positive", "A slope +1 line offset 0.2 from the pixel-centre diagonal (no diamond ties). " + LN + ".", "y = x - 0.2 from (3.45,3.25) to (25.45,25.25): pixels (k,k), k = 3..24 (25 ends inside its diamond; neighbours (k+1,k) are 0.8 away in L1).",
     "diagonal line slope +1", "line slope", O + "Begin LINES\n" + seg((3.45, 3.25), (25.45, 25.25)) + "End\n")
case("line_diagonal_negative", "A slope -1 line. " + LN + ".", "from (4.4,27.3) to (26.4,5.3): pixels (k, 31-k) for the columns crossed.", "diagonal line slope -1", "line slope",
     O + "Begin LINES\n" + seg((4.4, 27.3), (26.4, 5.3)) + "End\n")
case("line_shallow_steep", "A shallow (slope 0.2) and a steep (slope 5) line. " + LN + "; rule 3.",
     "shallow: one pixel per column 2..29; steep: one per row 2..29.", "shallow and steep lines", "line slope",
     O + "Begin LINES\n" + seg((2.2, 3.3), (29.8, 8.82)) + seg((23.3, 2.2), (28.82, 29.8)) + "End\n")
case("line_fractional_endpoints", "Endpoints inside diamonds: the start pixel is produced (the segment exits its diamond), the end pixel is not (the segment ends inside it). " + LN + ".",
     "(3.6,10.6) -> (10.6,10.6): columns 3..9 of row 10 (7 pixels); reversed (10.6,20.6) -> (3.6,20.6): columns 10..4.", "endpoints inside diamonds", "line endpoint",
     O + "Begin LINES\n" + seg((3.6, 10.6), (10.6, 10.6)) + seg((10.6, 20.6), (3.6, 20.6)) + "End\n")
case("line_subpixel_inside_diamond", "A segment that starts and ends inside one diamond produces no fragment. " + LN + ".",
     "(5.4,5.5) -> (5.6,5.5) inside the diamond of (5,5): 0 fragments.", "segment inside one diamond", "line endpoint",
     O + "Begin LINES\n" + seg((5.4, 5.5), (5.6, 5.5)) + "End\n")
case("line_strip_shared_endpoints", "A LINE_STRIP whose segments share endpoints: rule 4 forbids duplicates or gaps at a shared endpoint between same-direction segments. " + LN + ".",
     "three x-major segments through (10.3,6.2), (18.7,9.1): each column 2..29 lit exactly once.", "line strip shared endpoints", "line strip",
     O + "Begin LINE_STRIP\n  Color 1 0 0\n  Vertex 2.2 4.1\n  Color 0 1 0\n  Vertex 10.3 6.2\n  Color 0 0 1\n  Vertex 18.7 9.1\n  Color 1 1 1\n  Vertex 29.8 7.3\nEnd\n")
case("line_strip_slope_change", "A LINE_STRIP changing between x-major and y-major. " + LN + ".", "x-major segment then y-major one; the shared vertex pixel drawn once.",
     "line strip crossing slope 1", "line strip", O + "Begin LINE_STRIP\n  Vertex 2.3 2.2\n  Vertex 14.7 8.1\n  Vertex 18.1 27.6\nEnd\n")
case("line_loop", "A LINE_LOOP closes back to the first vertex. " + LN + "; GL 2.1 §2.6.1 (LINE_LOOP).", "triangle outline (4.3,4.2), (27.6,6.1), (12.2,26.7) plus the closing segment.",
     "line loop", "line loop", O + "Begin LINE_LOOP\n  Color 1 0 0\n  Vertex 4.3 4.2\n  Color 0 1 0\n  Vertex 27.6 6.1\n  Color 0 0 1\n  Vertex 12.2 26.7\nEnd\n")
for wd in range(1, 6):
    case("line_width_%d" % wd, "Aliased lines of width %d: x-major replicated vertically, y-major horizontally (GL 2.1 §3.4.2)." % wd,
         "x-major line: %d fragments per column; y-major: %d per row; centred on the 1-wide line ((w-1)/2 offset)." % (wd, wd), "lines of width %d" % wd, "line wide",
         O + "LineWidth %d\nBegin LINES\n" % wd + seg((2.3, 6.2), (29.7, 11.1)) + seg((20.2, 14.3), (24.9, 29.6)) + "End\n")
case("line_width_fractional", "Line width 2.6 rounds to 3 (aliased). GL 2.1 §3.4.2.", "3 fragments per column.", "fractional line width", "line wide",
     O + "LineWidth 2.6\nBegin LINES\n" + seg((2.3, 10.2), (29.7, 15.1)) + "End\n")
case("line_color_interpolation", "Colour along a horizontal red-to-green line: t = (p_r - p_a).(p_b - p_a)/|p_b - p_a|^2 at each fragment centre. GL 2.1 §3.4.1 (line attributes).",
     "from x = 2.3 to 29.7 at y = 15.3: column k centre k+0.5 gives t = (k+0.5-2.3)/27.4; e.g. column 16: t = 0.5657 -> (0.434, 0.566, 0).", "colour along a line", "line color",
     O + "Begin LINES\n" + seg((2.3, 15.3), (29.7, 15.3), "1 0 0", "0 1 0") + "End\n")
case("line_color_interpolation_diagonal", "Colour along a slope-0.6 line: the spec's t is the projection onto the line, not onto the major axis. GL 2.1 §3.4.1.",
     "t per fragment from the projection; the major-axis shortcut differs by up to ~0.3/|pb-pa| per pixel.", "colour along a diagonal line", "line color",
     O + "Begin LINES\n" + seg((2.3, 3.2), (29.7, 19.64), "1 0 0", "0 0 1") + "End\n")
case("line_flat_shading", "ShadeModel FLAT: each independent line takes the colour of its second (provoking) vertex. GL 2.1 §2.14.7, Table 2.12.",
     "line 1 entirely blue (0,0,1); line 2 entirely green.", "flat-shaded lines", "line flat",
     O + "ShadeModel FLAT\nBegin LINES\n" + seg((2.3, 5.2), (29.7, 8.1)) + seg((2.3, 20.2), (29.7, 24.1), "1 0 0", "0 1 0") + "End\n")
L = "GL 2.1 §3.5.1 (polygon rasterization: sample at pixel centres, shared edges covered once), " + "§2.14.1 lighting"
LIT = O + "Enable LIGHTING\nEnable LIGHT0\nLightModel LIGHT_MODEL_AMBIENT 0 0 0 1\nLight LIGHT0 POSITION 0 0 1 0\nLight LIGHT0 DIFFUSE 1 1 1 1\nLight LIGHT0 SPECULAR 0 0 0 1\nMaterial FRONT DIFFUSE 0.8 0.6 0.4 1\nMaterial FRONT AMBIENT 0 0 0 1\n"
case("lit_triangles_shared_edge", "Two lit triangles sharing an edge, smooth normals differing per vertex: spans interpolate the lit vertex colours. " + L + ".",
     "vertex colours d_cm*n.L: n = +z -> (0.8,0.6,0.4); n = (0.6,0,0.8) -> (0.64,0.48,0.32); pixels interpolate them.", "lit triangles with a shared edge", "polygon lit",
     LIT + "Begin TRIANGLES\n  Normal 0 0 1\n  Vertex 3.3 3.2\n  Normal 0.6 0 0.8\n  Vertex 28.7 4.1\n  Normal 0 0.6 0.8\n  Vertex 15.2 28.6\n  Normal 0.6 0 0.8\n  Vertex 28.7 4.1\n  Normal 0.8 0 0.6\n  Vertex 30.1 27.9\n  Normal 0 0.6 0.8\n  Vertex 15.2 28.6\nEnd\n")
case("lit_quad_strip", "A lit QUAD_STRIP (quads split along shared edges). " + L + ".", "diffuse n.L per vertex; four vertex normals tilted in x.", "lit quad strip", "polygon lit",
     LIT + "Begin QUAD_STRIP\n" + "".join("  Normal %s\n  Vertex %s\n  Vertex %s\n" % (fs(math.sin(rad(20 * k - 30)), 0, math.cos(rad(20 * k - 30))), fs(3.3 + 8.3 * k, 4.2), fs(3.1 + 8.3 * k, 27.7)) for k in range(4)) + "End\n")
case("lit_triangle_fan", "A lit TRIANGLE_FAN around a centre vertex. " + L + ".", "centre n = +z (0.8,0.6,0.4); rim normals tilted 45 deg -> x0.7071.", "lit triangle fan", "polygon lit",
     LIT + "Begin TRIANGLE_FAN\n  Normal 0 0 1\n  Vertex 16.2 16.3\n" + "".join("  Normal %s\n  Vertex %s\n" % (fs(0.7071 * math.cos(rad(a)), 0.7071 * math.sin(rad(a)), 0.7071), fs(16.2 + 12.3 * math.cos(rad(a)), 16.3 + 12.3 * math.sin(rad(a)))) for a in range(10, 371, 60)) + "End\n")
case("lit_polygon_flat", "ShadeModel FLAT on lit TRIANGLES: each triangle takes the colour of its last vertex (GL 2.1 §2.14.7, Table 2.12).",
     "triangle 1 all (0.64,0.48,0.32) (third vertex n = (0.6,0,0.8)); triangle 2 all (0.8,0.6,0.4).", "flat-shaded lit triangles", "polygon lit flat",
     LIT + "ShadeModel FLAT\nBegin TRIANGLES\n  Normal 0 0 1\n  Vertex 3.3 3.2\n  Vertex 14.7 4.1\n  Normal 0.6 0 0.8\n  Vertex 8.2 28.6\n  Normal 0.6 0 0.8\n  Vertex 17.3 3.2\n  Vertex 29.7 4.1\n  Normal 0 0 1\n  Vertex 22.2 28.6\nEnd\n")
# Rule 4 of §3.4.1 under additive blending: where two same-direction segments of a strip or loop share an
# endpoint, no fragment may be produced twice. With BlendFunc ONE ONE and one constant colour c = 0.25 per
# fragment, a pixel holds n·c for n fragments, so a doubled shared endpoint reads 0.5 (mutant last-pixel-drawn).
RULE4 = ("GL 2.1 §3.4.1 rule 4 (same-direction segments sharing an endpoint: no duplicated fragment, no gap) "
         "and §4.1.8 (BlendFunc ONE ONE, FUNC_ADD: C = Cs + Cd, sums kept below 1)")
# The check is the colour layer's: the reference's writer map (ref/coverage.h) counts a rule-4 pair once, so
# at such a pixel GL must show one fragment, 0.25; pixels two primitives may legally write are not compared.
RULE4_EXPECT = ("@expect vertices coverage color\n"
                "# Rule 4 is checked by the colour layer: where the reference's writer map allows one fragment (a "
                "rule-4 pair counts once), GL must show 0.25, and a doubled fragment reads 0.5; %s")
BLEND = "Enable BLEND\nBlendFunc ONE ONE\nColor 0.25 0.25 0.25 0.25\n"
def vfrac(vs): return "".join("  Vertex %s\n" % fs(x, y) for x, y in vs)
def blend_case(name, what, exp, title, tags, mode, strips, why):
    body = O + BLEND + "".join("Begin %s\n" % mode + vfrac(vs) + "End\n" for vs in strips)
    write(D + name + ".case", what + " " + RULE4 + ".\nExpected (hand calculation): " + exp, title, "raster " + tags, body,
          (32, 32), RULE4_EXPECT % why)
# Every vertex sits inside a pixel's diamond, 0.3 from its centre in L1 (fractions .3/.6), never on a centre
# (Mesa 22.3's short-line bug) nor on a diamond edge.
blend_case("line_strip_blend_x_major", "An x-major LINE_STRIP drawn left to right, zigzagging between octant 0 (up) and octant 7 (down): all five shared endpoints fall under rule 4.",
           "each shared vertex lies in a diamond: the segment ending there does not produce it, the next one does: every lit pixel 0.25, none 0.5; "
           "the mutant doubles the 5 shared pixels and draws the last one (30,12): 6 pixels differ.", "x-major strip, shared endpoints under additive blending", "line strip blend",
           "LINE_STRIP", [[(2.3, 10.6), (7.6, 14.3), (12.3, 10.6), (17.6, 14.3), (22.3, 10.6), (27.6, 14.3), (30.3, 12.6)]],
           "all five junctions bind.")
blend_case("line_strip_blend_y_major", "Two y-major LINE_STRIPs: one drawn bottom to top (octants 1 and 2), one top to bottom (octants 5 and 6): every shared endpoint falls under rule 4.",
           "each shared vertex is produced once, by the segment leaving it: every lit pixel 0.25; the mutant doubles the 2 x 4 shared pixels and draws both last pixels: 10 pixels differ.",
           "y-major strips both ways, shared endpoints under additive blending", "line strip blend",
           "LINE_STRIP", [[(4.6, 2.3), (8.3, 7.6), (4.6, 12.3), (8.3, 17.6), (4.6, 22.3), (8.3, 27.6)],
                          [(22.6, 29.3), (26.3, 24.6), (22.6, 19.3), (26.3, 14.6), (22.6, 9.3), (26.3, 4.6)]],
           "all eight junctions bind.")
blend_case("line_loop_blend_shared_endpoints", "A LINE_LOOP of ten vertices: x-major runs left to right on top and right to left at the bottom, y-major sides; "
           "the closing segment and the first one are both x-major left to right, so the loop's closing vertex falls under rule 4 (GL 2.1 §2.6.1 LINE_LOOP).",
           "every vertex is produced once, by the segment leaving it: every lit pixel 0.25; rule 4 binds at v0 (closing), v1, v2, v5, v6, v8; "
           "the mutant doubles all ten vertex pixels: 10 pixels differ. The writer map pairs consecutive segments only, so v0 (closing and first segment) counts two writers and is not compared.", "line loop, shared endpoints under additive blending", "line loop blend",
           "LINE_LOOP", [[(13.6, 26.3), (18.3, 22.6), (23.6, 26.3), (28.3, 22.6), (23.6, 8.3), (18.3, 4.6), (13.6, 8.3), (8.3, 4.6), (3.6, 14.3), (8.3, 22.6)]],
           "the four junctions where the direction changes (v3, v4, v7, v9) may hold two fragments and are not compared there.")
