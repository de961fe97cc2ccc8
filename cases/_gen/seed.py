from common import *
D = "seed/"
def case(name, what, exp, title, tags, body, size=(32, 32)):
    write(D + name + ".case", what + "\n" + "Expected (hand calculation): " + exp, title, "seed " + tags, body, size)
LIT = dark() + "Enable LIGHTING\nEnable LIGHT0\nLightModel LIGHT_MODEL_AMBIENT 0 0 0 1\nLight LIGHT0 SPECULAR 0 0 0 1\nLight LIGHT0 DIFFUSE 1 1 1 1\nMaterial FRONT DIFFUSE 1 1 1 1\n"
case("headlamp", "Lecture slide 'Setting up a Fixed Light' (headlamp): identity modelview, POSITION (0,0,0,1). GL agrees with the slide: the light is transformed by the modelview at the Light call (GL 2.1 §2.14.2), so it sits at the eye whatever the scene's transforms do later.",
     "geometry at eye z = -5 (Translate after the Light call): point (0.5,0.5,-5), n = +z: 5/sqrt(25.5) = 0.9901; point (2.5,0.5,-5): 5/sqrt(31.5) = 0.8909.",
     "slide: headlamp", "lighting headlamp",
     ortho_box(-8, 8, -8, 8, -20, 20) + LIT + "MatrixMode MODELVIEW\nLoadIdentity\nLight LIGHT0 POSITION 0 0 0 1\nTranslate 0 0 -5\nBegin POINTS\n  Normal 0 0 1\n  Vertex 0.5 0.5 0\n  Vertex 2.5 0.5 0\nEnd\n")
case("light_in_scene_lookat", "Lecture slide 'Positioning a Light in a Scene': LoadIdentity; LookAt(e, i, u); POSITION (1,2,3,0). The light is fixed in world coordinates; GL agrees (§2.14.2). LookAt eye (3,4,5) center 0 up y is a rotation plus translation, so the world light direction is rotated into eye space.",
     "the world normal (1,2,3)/sqrt14 equals the light direction: diffuse 1 at that vertex; world normal (0,1,0): 2/sqrt14 = 0.5345; the values do not depend on the eye position.",
     "slide: light in the scene", "lighting lookat",
     ortho_box(-4, 4, -4, 4, -20, 20) + LIT + "LoadIdentity\nLookAt 3 4 5 0 0 0 0 1 0\nLight LIGHT0 POSITION 1 2 3 0\nBegin POINTS\n  Normal 1 2 3\n  Vertex 0.1 0.2 0.3\n  Normal 0 1 0\n  Vertex -1.1 0.7 0.2\nEnd\n")
case("arbitrary_light_pushpop", "Lecture slide 'Arbitrary Light Positioning': LookAt; PushMatrix; Rotate(angle, axis); Translate(x,y,z); POSITION (0,0,0,1); PopMatrix. GL agrees: only the light sees the rotate/translate (§2.14.2, §2.10.2).",
     "identity view; the light at R_z(90) * (3,0,1) = (0,3,1); point (0,0,0) n = +z: 1/sqrt10 = 0.3162; point (0,2.9,0): 1/sqrt(1.01) = 0.995.",
     "slide: arbitrary light with push/pop", "lighting pushpop",
     ortho_box(-4, 4, -4, 4, -20, 20) + LIT + "LoadIdentity\nLookAt 0 0 0 0 0 -1 0 1 0\nPushMatrix\nRotate 90 0 0 1\nTranslate 3 0 1\nLight LIGHT0 POSITION 0 0 0 1\nPopMatrix\nBegin POINTS\n  Normal 0 0 1\n  Vertex 0.01 0.01 0\n  Vertex 0.01 2.9 0\nEnd\n")
O = ortho(32, 32, -1, 1)
SL = ("The slide's DDA sets pixel (x, ROUND(y)) for every integer x from x1 to x2 inclusive; midpoint and Bresenham pick the same pixels as DDA when no tie occurs. "
      "GL (§3.4.1) instead samples pixel centres (x+0.5) and omits the last pixel (the segment ends inside its diamond), so with the slide's pixel (x, y) identified with GL's pixel centre (x+0.5, y+0.5) the three agree with GL on every pixel but the last.")
case("dda_line", "Lecture DDA on a shallow line with colour interpolation ('Adding Color'). " + SL,
     "line (2.5+0.02, 3.5+0.03) -> (27.5+0.02, 12.5+0.03), slope 0.36: DDA pixels (x, ROUND(3.5+0.36(x-2.5)) for x = 2..27; GL the same for x = 2..26 and not 27.",
     "slide: DDA line", "line dda", O + "Begin LINES\n  Color 1 0 0\n  Vertex 2.52 3.53\n  Color 0 0 1\n  Vertex 27.52 12.53\nEnd\n")
case("midpoint_line", "Lecture midpoint algorithm on a line whose midpoints sit close to (but not on) pixel boundaries. " + SL,
     "slope 0.5 from (3.52,4.53) to (25.52,15.53): the midpoint decision and the diamond test agree on every column 3..24.",
     "slide: midpoint line", "line midpoint", O + "Begin LINES\n  Vertex 3.52 4.53\n  Vertex 25.52 15.53\nEnd\n")
case("bresenham_line", "Lecture Bresenham (d <= 0 keeps y) on a line with an exact midpoint tie in integer coordinates. Where the slide breaks the tie towards the lower pixel (d <= 0), GL's diamond rule has no tie here because the endpoints are offset by (0.02, 0.03) from pixel centres: the slide and GL differ only at the tie column, which the perturbation resolves upwards.",
     "integer line (2,3) -> (26,9), slope 1/4: Bresenham ties at x = 4, 8, ...; GL's line (2.52,3.53) -> (26.52,9.53) passes 0.03 above the tie and lights the upper pixel there.",
     "slide: Bresenham line", "line bresenham", O + "Begin LINES\n  Vertex 2.52 3.53\n  Vertex 26.52 9.53\nEnd\n")
C = ("Lecture Cohen-Sutherland region codes: trivial reject when code1 & code2 != 0, trivial accept when code1 | code2 == 0. "
     "GL clips in homogeneous coordinates (§2.12) with no region codes, but on these lines both give the same visible segment.")
case("cohen_sutherland_trivial_accept", C, "both endpoints inside (codes 0000): the whole line is drawn unclipped.", "slide: trivial accept", "clip cohensutherland",
     "Begin LINES\n  Color 1 0 0\n  Vertex -0.7 -0.3 0\n  Color 0 1 0\n  Vertex 0.6 0.4 0\nEnd\n")
case("cohen_sutherland_trivial_reject", C, "both endpoints left of x = -1 (codes share the LEFT bit): nothing is drawn.", "slide: trivial reject", "clip cohensutherland",
     "Begin LINES\n  Vertex -1.5 -0.3 0\n  Vertex -1.2 0.8 0\nEnd\n")
case("cohen_sutherland_clip_both", C + " Here neither test decides: the slide iterates, clipping one endpoint per step; GL computes both t in one pass.", "LEFT|TOP to RIGHT: clipped at y = 1 (x = -0.6) and at x = 1 (y = 0.2).",
     "slide: clip both ends", "clip cohensutherland", "Begin LINES\n  Color 1 0 0\n  Vertex -0.8 1.1 0\n  Color 0 0 1\n  Vertex 1.2 0.1 0\nEnd\n")
case("cohen_sutherland_false_candidate", C + " Codes LEFT and TOP do not share a bit, so no trivial reject, yet the line misses the window: the slide needs two clipping steps to find that; GL finds the empty t interval directly.",
     "y = x + 2.3 between (-1.5,0.8) and (-0.8,1.5): no pixel.", "slide: non-trivial reject", "clip cohensutherland",
     "Begin LINES\n  Vertex -1.5 0.8 0\n  Vertex -0.8 1.5 0\nEnd\n")
case("round_point_placement", "Lecture ROUND(x) = (int)(x + 0.5) placement against GL's floor rule for size-1 points (§3.3.1): they differ for fractions >= 0.5.",
     "x = 5.25 -> GL column 5 (ROUND also 5); x = 7.75 -> GL column 7 (ROUND gives 8).", "slide: ROUND vs floor for points", "point round",
     O + "Begin POINTS\n  Vertex 5.25 5.25\n  Vertex 7.75 7.75\nEnd\n")

# The lecture's three places to supply normals (per face: flat; per vertex: Gouraud; per pixel: Phong,
# which OpenGL does not support natively): flat and Gouraud are GL cases; `ffconform run --variant
# phong` draws the Phong picture beside each (the bench's sphere is the same, harness/bench_phong.cpp).
SHADE = ("Seed lecture, 'Lighting and Shading' (normals per face: flat shading; per vertex: Gouraud shading; per pixel: "
         "Phong shading, 'OpenGL does not support Phong natively'): ")
def shade_lit(position):
    return (dark() + "Enable LIGHTING\nEnable LIGHT0\nLightModel LIGHT_MODEL_AMBIENT 0.1 0.1 0.1 1\nLight LIGHT0 AMBIENT 0 0 0 1\n"
            "Light LIGHT0 DIFFUSE 0.8 0.8 0.8 1\nLight LIGHT0 SPECULAR 0.5 0.5 0.5 1\nLight LIGHT0 POSITION " + position + "\n"
            "Material FRONT AMBIENT 1 1 1 1\nMaterial FRONT DIFFUSE 0.2 0.6 1 1\nMaterial FRONT SPECULAR 1 1 1 1\n"
            "Material FRONT SHININESS 32\n")
SPHERE = ortho_box(-1.25, 1.25, -1.25, 1.25, -10, 10) + shade_lit("-0.4 0.5 1 0") + "Enable CULL_FACE\n"
SPHERE_EXP = 'at the +z pole (n = (0,0,1) for every normals= rule, facing the viewer): VP = (-0.4,0.5,1)/1.18743, n.VP = 0.842152; h = normalize(VP + (0,0,1)), n.h = 0.959727, (n.h)^32 = 0.268366; colour = 0.1 + 0.8*d*0.842152 + 0.5*0.268366 = (0.3689, 0.6384, 0.9079) for d = (0.2, 0.6, 1).'
case("shading_sphere_flat", SHADE + "this is the first, face normals (normals=face) and FLAT shading, every triangle one colour, the provoking (last) vertex's (GL 2.1 §2.14.7); the lighting is §2.14.1; back faces are culled (§3.5.1), as the suite has no depth test. `ffconform run --variant phong` draws the per-pixel picture beside it (flat polygons keep their colour there too).",
     "each face takes its own cross-product normal, so its colour is that of the smooth sphere's formula at the face normal; e.g. for n = (0,0,1) (the smooth sphere's +z pole): VP = (-0.4,0.5,1)/1.18743, n.VP = 0.842152; h = normalize(VP + (0,0,1)), n.h = 0.959727, (n.h)^32 = 0.268366; colour = 0.1 + 0.8*d*0.842152 + 0.5*0.268366 = (0.3689, 0.6384, 0.9079) for d = (0.2, 0.6, 1).",
     "slide: flat shading (per-face normals) on a lit sphere", "lighting shading mesh sphere",
     SPHERE + "ShadeModel FLAT\n@mesh sphere slices=16 stacks=8 radius=1 normals=face\n", (96, 96))
case("shading_sphere_gouraud", SHADE + 'per vertex normals with SMOOTH shading (Gouraud): each vertex lit (GL 2.1 §2.14.1), the clamped colours interpolated across each triangle (§2.14.7, §3.5.1), so the highlight is only as sharp as the mesh. Back faces are culled (§3.5.1): the suite has no depth test. `ffconform run --variant phong` draws the per-pixel (Phong, not GL) picture of the same sphere beside it; the same sphere flat is shading_sphere_flat.',
     SPHERE_EXP, "slide: Gouraud shading (per-vertex normals) on a lit sphere", "lighting shading mesh sphere",
     SPHERE + "ShadeModel SMOOTH\n@mesh sphere slices=16 stacks=8 radius=1 normals=average\n", (96, 96))
TRI = ortho_box(-1, 1, -1, 1, -10, 10) + shade_lit("0 0 1 0")
TRI_DRAW = ("Begin TRIANGLES\n  Normal 0 0.5 0.8660254\n  Vertex 0.015625 0.915625 0\n  Normal -0.4330127 -0.25 0.8660254\n"
            "  Vertex -0.7637979 -0.434375 0\n  Normal 0.4330127 -0.25 0.8660254\n  Vertex 0.7950479 -0.434375 0\nEnd\n")
TRI_EXP = "light and half vector (0,0,1) (directional, infinite viewer); every corner's normal leans 30 degrees from +z, so n.VP = n.h = cos 30 = 0.866025 and (n.h)^32 = (3/4)^16 = 0.010023: each corner is 0.1 + 0.8*d*0.866025 + 0.5*0.010023 = (0.2436, 0.5207, 0.7978) for d = (0.2, 0.6, 1), and so is every fragment. Phong (not GL) at the centroid, pixel (32,32): normal (0,0,1), 0.1 + 0.8*d + 0.5 = (0.76, 1.08 -> 1, 1.4 -> 1)."
case("shading_triangle_flat", SHADE + "the large triangle of shading_triangle_gouraud with FLAT shading: the provoking (last) corner's colour everywhere (GL 2.1 §2.14.7). Its corners light alike, so flat and Gouraud agree here and both miss the highlight between the corners that per-pixel (Phong) shading finds (`ffconform run --variant phong`; flat polygons keep their colour there).",
     TRI_EXP.replace(", and so is every fragment", ", and so is every fragment (the last corner's)"),
     "slide: a highlight between the corners, flat shading", "lighting shading triangle",
     TRI + "ShadeModel FLAT\n" + TRI_DRAW, (64, 64))
case("shading_triangle_gouraud", SHADE + 'one large triangle whose specular highlight falls between its corners. GL lights the corners (GL 2.1 §2.14.1) and interpolates their colours (§3.5.1): all three corners light alike, so the triangle is one colour and the highlight is lost. `ffconform run --variant phong` draws the per-pixel (Phong, not GL) picture, where the interpolated normal reaches +z at the centroid.',
     TRI_EXP, "slide: a highlight between the corners, Gouraud shading", "lighting shading triangle",
     TRI + "ShadeModel SMOOTH\n" + TRI_DRAW, (64, 64))
