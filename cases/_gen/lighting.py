from common import *
D = "lighting/"
S_LIGHT = "GL 2.1 §2.14.1 (Lighting)"
PRE = ortho() + dark()

def case(name, what, expected, title, tags, body, size=(64, 64), extra=""):
    write(D + name + ".case", what + "\n" + "Expected (hand calculation): " + expected, title, "lighting " + tags, body, size, extra)

# ---------------- term isolation ----------------
case("term_emission", "Emission alone: c = e_cm; alpha is the diffuse material's alpha. " + S_LIGHT + ", §2.14.1 alpha rule.",
     "rgba = (0.25, 0.5, 0.75, 0.5) at both points, whatever the normal.",
     "emission term alone", "emission term",
     PRE + lit() + light(0) + "Material FRONT EMISSION 0.25 0.5 0.75 1\nMaterial FRONT DIFFUSE 0 0 0 0.5\n" +
     points([(["Normal 0 0 1"], 10.5, 10.5), (["Normal 0 0 -1"], 20.5, 10.5)]))

case("term_global_ambient", "Light-model ambient alone: c = a_cm * a_cs. " + S_LIGHT + ", Table 2.10 LIGHT_MODEL_AMBIENT.",
     "rgb = (0.5*0.5, 0.25*1, 1*0.5) = (0.25, 0.25, 0.5), alpha 1.",
     "global ambient term alone", "ambient lightmodel",
     PRE + lit(lma=(0.5, 0.25, 1, 1)) + light(0) + "Material FRONT AMBIENT 0.5 1 0.5 1\n" +
     points([(["Normal 0 0 1"], 10.5, 10.5), (["Normal 1 0 0"], 20.5, 10.5)]))

case("term_light_ambient", "Per-light ambient alone: att*spot*a_cm*a_cli, independent of the normal. " + S_LIGHT + ".",
     "rgb = (1*0.5, 0.5*0.5, 0.25*1) = (0.5, 0.25, 0.25) for normals +z and -z.",
     "per-light ambient term alone", "ambient",
     PRE + lit() + light(0, amb=(1, 0.5, 0.25, 1)) + "Material FRONT AMBIENT 0.5 0.5 1 1\n" +
     points([(["Normal 0 0 1"], 10.5, 10.5), (["Normal 0 0 -1"], 20.5, 10.5)]))

case("term_diffuse_facing", "Diffuse with n = L: (n.L) d_cm d_cli. " + S_LIGHT + ".",
     "rgb = (1*0.5, 0.5*1, 0.25*1) = (0.5, 0.5, 0.25).",
     "diffuse term, normal facing the light", "diffuse",
     PRE + lit() + light(0, dif=(1, 0.5, 0.25, 1)) + "Material FRONT DIFFUSE 0.5 1 1 1\n" +
     points([(["Normal 0 0 1"], 10.5, 10.5)]))

angs = [0, 30, 45, 60, 89, 90, 120, 180]
pts = []
for k, a in enumerate(angs):
    n = "Normal %s" % fs(0 if a in (0, 180) else (1 if a == 90 else math.sin(rad(a))), 0, -1 if a == 180 else (0 if a == 90 else math.cos(rad(a))))
    pts.append(([n], *grid(k)))
case("term_diffuse_cosine", "Diffuse falls off as max(n.L, 0) (u (.) v = max(u.v, 0)). " + S_LIGHT + "; n.L = 0 and n.L < 0 give exactly 0.",
     "grey = cos(angle) for angles 0,30,45,60,89,90,120,180 deg: 1, 0.8660, 0.7071, 0.5, 0.01745, 0, 0, 0.",
     "diffuse cosine falloff and clamp at 90 degrees", "diffuse",
     PRE + lit() + light(0, dif=(1, 1, 1, 1)) + "Material FRONT DIFFUSE 1 1 1 1\n" + points(pts))

case("term_diffuse_unnormalized_normal", "Without NORMALIZE the raw normal enters the dot products (GL 2.1 §2.11.3); then §2.14.6 clamps to [0,1].",
     "normal (0,0,0.5): grey 0.5; normal (0,0,2): n.L = 2 -> clamped 1; normal (0,0,0.25): 0.25.",
     "unnormalized normal scales the diffuse term", "diffuse normal",
     PRE + lit() + light(0, dif=(1, 1, 1, 1)) + "Material FRONT DIFFUSE 1 1 1 1\n" +
     points([(["Normal 0 0 0.5"], 10.5, 10.5), (["Normal 0 0 2"], 20.5, 10.5), (["Normal 0 0 0.25"], 30.5, 10.5)]))

s60, c60 = math.sin(rad(60)), math.cos(rad(60))
s30, c30 = math.sin(rad(30)), math.cos(rad(30))
case("term_specular_half_vector", "Specular uses h = normalize(VP + (0,0,1)) for an infinite viewer; (n.h)^s * s_cm * s_cli. " + S_LIGHT + ".",
     "light at 60 deg from +z: h is at 30 deg. n at 30 deg: n.h = 1 -> 0.5. n = +z: n.h = cos30, s = 2 -> 0.75*0.5 = 0.375.",
     "specular term and the half vector", "specular",
     PRE + lit() + light(0, spec=(1, 1, 1, 1), pos=(s60, 0, c60, 0)) + "Material FRONT SPECULAR 0.5 0.5 0.5 1\nMaterial FRONT SHININESS 2\n" +
     points([(["Normal %s" % fs(s30, 0, c30)], 10.5, 10.5), (["Normal 0 0 1"], 20.5, 10.5)]))

s100, c100 = math.sin(rad(100)), math.cos(rad(100))
case("term_specular_gated_by_diffuse", "f_i = 1 iff n.L > 0: the specular term is exactly 0 when the light is behind the surface, even if n.h > 0. " + S_LIGHT + ".",
     "light at 100 deg (n.L < 0, n.h = cos50 > 0) -> 0; light along +x (n.L = 0, n.h = 0.7071) -> 0 (second light LIGHT1).",
     "specular is zero when n.L <= 0", "specular",
     PRE + lit((0, 1)) + light(0, spec=(1, 1, 1, 1), pos=(s100, 0, c100, 0)) + light(1, spec=(1, 1, 1, 1), pos=(1, 0, 0, 0)) +
     "Material FRONT SPECULAR 1 1 1 1\nMaterial FRONT SHININESS 1\n" + points([(["Normal 0 0 1"], 10.5, 10.5)]))

case("term_specular_shininess0_nh_negative", "Shininess 0 with n.L > 0 but n.h < 0: (n (.) h)^0 = 0^0 = 1 (GL 2.1 §2.1.1 0^0 = 1; " + S_LIGHT + ").",
     "L = normalize(1,0,-0.2), n = (0.2,0,-1): n.L = 0.392 > 0, n.h = -0.48 -> max 0 -> 0^0 = 1: rgb = s_cm = 0.5.",
     "shininess 0 gives full specular when n.h <= 0", "specular shininess zero",
     PRE + lit() + light(0, spec=(1, 1, 1, 1), pos=(1, 0, -0.2, 0)) + "Material FRONT SPECULAR 0.5 0.5 0.5 1\n" +
     points([(["Normal 0.2 0 -1"], 10.5, 10.5)]))

case("term_alpha_is_diffuse_alpha", "The lit alpha is the diffuse material alpha, not a sum. " + S_LIGHT + " (\"the alpha value is d_cm's\").",
     "emission rgb 0.5; alphas: emission 0.9, ambient 0.7, specular 0.3, diffuse 0.25 -> rgba (0.5, 0.5, 0.5, 0.25).",
     "alpha comes from the diffuse material", "alpha",
     PRE + lit() + light(0, amb=(1, 1, 1, 1), dif=(1, 1, 1, 1), spec=(1, 1, 1, 1)) +
     "Material FRONT EMISSION 0.5 0.5 0.5 0.9\nMaterial FRONT AMBIENT 0 0 0 0.7\nMaterial FRONT SPECULAR 0 0 0 0.3\nMaterial FRONT DIFFUSE 0 0 0 0.25\n" +
     points([(["Normal 0 0 1"], 10.5, 10.5)]))

case("term_full_sum", "All terms at once: e + a_cm a_cs + att spot (a_cm a_cl + (n.L) d_cm d_cl + f (n.h)^s s_cm s_cl). " + S_LIGHT + ".",
     "e (0.1,0.2,0.3) + 0.5*0.2 + 0.5*0.2 + 0.5*0.6 + 0.25*0.4 = (0.7, 0.8, 0.9), alpha 1.",
     "every lighting term summed", "sum",
     PRE + lit(lma=(0.2, 0.2, 0.2, 1)) + light(0, amb=(0.2, 0.2, 0.2, 1), dif=(0.6, 0.6, 0.6, 1), spec=(0.4, 0.4, 0.4, 1)) +
     "Material FRONT EMISSION 0.1 0.2 0.3 1\nMaterial FRONT AMBIENT 0.5 0.5 0.5 1\nMaterial FRONT DIFFUSE 0.5 0.5 0.5 1\nMaterial FRONT SPECULAR 0.25 0.25 0.25 1\nMaterial FRONT SHININESS 7\n" +
     points([(["Normal 0 0 1"], 10.5, 10.5)]))

case("term_sum_clamps", "The sum is clamped to [0,1] per channel after lighting (GL 2.1 §2.14.6); negative material values are legal.",
     "emission (-0.5, 2, 0.5) + diffuse 0.25: R -0.25 -> 0, G 2.25 -> 1, B 0.75.",
     "lit colour clamps at 0 and 1", "clamp",
     PRE + lit() + light(0, dif=(1, 1, 1, 1)) + "Material FRONT EMISSION -0.5 2 0.5 1\nMaterial FRONT DIFFUSE 0.25 0.25 0.25 1\n" +
     points([(["Normal 0 0 1"], 10.5, 10.5)]))

# ---------------- each of the 8 lights ----------------
for i in range(8):
    r, g, b = (i + 1) / 8, (8 - i) / 8, 0.5
    ang = 15 * i
    case("light%d_only" % i, "Only LIGHT%d enabled (LIGHT0 keeps its default white diffuse but is disabled, so it must add nothing); each channel distinct. %s." % (i, S_LIGHT),
         "point 1 (n = L): rgb = (%s, %s, 0.5); point 2 (n at %d deg from L): rgb * cos(%d deg) = %s." % (f(r), f(g), ang, ang, fs(*(round(c * math.cos(rad(ang)), 5) for c in (r, g, b)))),
         "light %d alone" % i, "lights",
         ortho() + dark() + "Enable LIGHTING\nEnable LIGHT%d\nLightModel LIGHT_MODEL_AMBIENT 0 0 0 1\n" % i +
         light(i, dif=(r, g, b, 1), pos=(0, 0, 1, 0)) + "Material FRONT DIFFUSE 1 1 1 1\n" +
         points([(["Normal 0 0 1"], 10.5, 10.5), (["Normal %s" % fs(math.sin(rad(ang)), 0, math.cos(rad(ang)))], 20.5, 10.5)]))

body = ortho() + dark() + lit(range(8))
for i in range(8):
    body += light(i, dif=(0.1, 0.05, 0.02, 1), pos=(0, 0, 1, 0))
case("all_eight_lights", "All 8 lights enabled at once, each contributing (0.1, 0.05, 0.02): the sum over i runs over every enabled light. " + S_LIGHT + ".",
     "rgb = 8*(0.1, 0.05, 0.02) = (0.8, 0.4, 0.16).", "eight lights summed", "lights",
     body + "Material FRONT DIFFUSE 1 1 1 1\n" + points([(["Normal 0 0 1"], 10.5, 10.5)]))

case("no_lights_enabled", "LIGHTING on with no light enabled: c = e_cm + a_cm a_cs only. " + S_LIGHT + ".",
     "e (0.1, 0.2, 0.3) + a_cm 0.5 * a_cs 0.4 = (0.3, 0.4, 0.5).", "lighting with every light disabled", "lights",
     ortho() + dark() + "Enable LIGHTING\nLightModel LIGHT_MODEL_AMBIENT 0.4 0.4 0.4 1\nMaterial FRONT EMISSION 0.1 0.2 0.3 1\nMaterial FRONT AMBIENT 0.5 0.5 0.5 1\nMaterial FRONT DIFFUSE 1 1 1 1\n" +
     points([(["Normal 0 0 1"], 10.5, 10.5)]))

# ---------------- materials: FRONT / BACK / FRONT_AND_BACK x CW / CCW ----------------
def tri_pair(nf="0 0 1", nb="0 0 -1"):
    # T1 is counter-clockwise in window coordinates, T2 clockwise.
    return ("Begin TRIANGLES\n  Normal %s\n  Vertex 4.25 4.25 0\n  Vertex 28.25 4.25 0\n  Vertex 4.25 28.25 0\n"
            "  Normal %s\n  Vertex 36.25 4.25 0\n  Vertex 36.25 28.25 0\n  Vertex 60.25 4.25 0\nEnd\n") % (nf, nb)

MAT = {
    "ambient": ("AMBIENT", (0.5, 0.25, 0, 1), (0, 0.25, 0.5, 1), dict(amb=(1, 1, 1, 1)), "a_cm * a_cl with a_cl = 1"),
    "diffuse": ("DIFFUSE", (0.75, 0.5, 0.25, 1), (0.25, 0.5, 0.75, 1), dict(dif=(1, 1, 1, 1)), "(n.L = 1) * d_cm"),
    "specular": ("SPECULAR", (0.5, 0, 0, 1), (0, 0, 0.5, 1), dict(spec=(1, 1, 1, 1)), "(n.h = 1)^0 * s_cm"),
    "emission": ("EMISSION", (0.5, 0.25, 0, 1), (0, 0.25, 0.5, 1), dict(), "e_cm"),
}
for key, (pn, fv, bv, lk, how) in MAT.items():
    for ff in ("CCW", "CW"):
        front_tri, back_tri = ("T1 (left, CCW)", "T2 (right, CW)") if ff == "CCW" else ("T2 (right, CW)", "T1 (left, CCW)")
        fn, bn = ("0 0 1", "0 0 -1") if ff == "CCW" else ("0 0 -1", "0 0 1")
        case("material_%s_front_back_%s" % (key, ff.lower()),
             "Material %s set separately on FRONT and BACK, FrontFace %s, two-sided lighting: the front-facing triangle uses the front material with n, the back-facing one the back material with -n. %s; facing from the window-space signed area (§2.14.1, §3.5.1)." % (pn, ff, S_LIGHT),
             "%s is front: rgb = %s = %s; %s is back (normal chosen so -n = +z): rgb = %s." % (front_tri, how, fs(*fv[:3]), back_tri, fs(*bv[:3])),
             "%s material front vs back, FrontFace %s" % (key, ff), "material twoside " + key,
             ortho() + dark() + lit() + "LightModel LIGHT_MODEL_TWO_SIDE 1\nFrontFace %s\n" % ff + light(0, **lk) +
             "Material FRONT %s %s\nMaterial BACK %s %s\n" % (pn, fs(*fv), pn, fs(*bv)) + tri_pair(fn, bn))
    case("material_%s_front_and_back" % key,
         "Material %s set with FRONT_AND_BACK: front- and back-facing triangles both get it (two-sided, -n on the back). %s." % (pn, S_LIGHT),
         "both triangles rgb = %s." % fs(*fv[:3]), "%s material on FRONT_AND_BACK" % key, "material twoside " + key,
         ortho() + dark() + lit() + "LightModel LIGHT_MODEL_TWO_SIDE 1\n" + light(0, **lk) +
         "Material FRONT_AND_BACK %s %s\n" % (pn, fs(*fv)) + tri_pair())

for ff in ("CCW", "CW"):
    fn, bn = ("0 0 1", "0 0 -1") if ff == "CCW" else ("0 0 -1", "0 0 1")
    case("material_shininess_front_back_%s" % ff.lower(),
         "Material SHININESS differs per face (front 2, back 8), FrontFace %s, two-sided: the back face uses the back shininess. %s." % (ff, S_LIGHT),
         "light at 60 deg, n (or -n) = +z: n.h = cos30 = 0.8660; front 0.866^2 = 0.75; back 0.866^8 = 0.3164.",
         "shininess front vs back, FrontFace %s" % ff, "material twoside shininess",
         ortho() + dark() + lit() + "LightModel LIGHT_MODEL_TWO_SIDE 1\nFrontFace %s\n" % ff + light(0, spec=(1, 1, 1, 1), pos=(s60, 0, c60, 0)) +
         "Material FRONT_AND_BACK SPECULAR 1 1 1 1\nMaterial FRONT SHININESS 2\nMaterial BACK SHININESS 8\n" + tri_pair(fn, bn))
case("material_shininess_front_and_back", "SHININESS on FRONT_AND_BACK applies to both faces. " + S_LIGHT + ".",
     "both triangles: 0.866^4 = 0.5625.", "shininess on FRONT_AND_BACK", "material twoside shininess",
     ortho() + dark() + lit() + "LightModel LIGHT_MODEL_TWO_SIDE 1\n" + light(0, spec=(1, 1, 1, 1), pos=(s60, 0, c60, 0)) +
     "Material FRONT_AND_BACK SPECULAR 1 1 1 1\nMaterial FRONT_AND_BACK SHININESS 4\n" + tri_pair())

case("two_side_off_back_face", "Two-sided lighting off: a back-facing polygon is lit with the FRONT material and the unflipped n. " + S_LIGHT + " (LIGHT_MODEL_TWO_SIDE false).",
     "T2 (back) has n = -z, L = +z: n.L < 0 -> diffuse 0; colour = front ambient 0.25 * a_cl 1 = 0.25 grey; T1 (front, n = +z): 0.25 + 0.5 = 0.75.",
     "two-sided off uses the front material", "twoside",
     ortho() + dark() + lit() + light(0, amb=(1, 1, 1, 1), dif=(1, 1, 1, 1)) +
     "Material FRONT AMBIENT 0.25 0.25 0.25 1\nMaterial FRONT DIFFUSE 0.5 0.5 0.5 1\nMaterial BACK AMBIENT 1 0 0 1\nMaterial BACK DIFFUSE 1 0 0 1\n" + tri_pair())

# ---------------- point vs directional, attenuation ----------------
def att_case(name, k, exp, what):
    case(name, what + " GL 2.1 §2.14.1 att_i = 1/(k0 + k1 d + k2 d^2) for a positional light.",
         exp, name.replace("_", " "), "attenuation",
         ortho() + dark() + lit() + light(0, dif=(1, 1, 1, 1), pos=(10.5, 10.5, 4, 1)) +
         "Light LIGHT0 CONSTANT_ATTENUATION %s\nLight LIGHT0 LINEAR_ATTENUATION %s\nLight LIGHT0 QUADRATIC_ATTENUATION %s\n" % tuple(f(x) for x in k) +
         "Material FRONT DIFFUSE 1 1 1 1\n" + points([(["Normal 0 0 1"], 10.5, 10.5), (["Normal 0 0 1"], 13.5, 10.5)]))
att_case("attenuation_constant", (2, 0, 0), "light 4 above point 1 (d = 4, n.L = 1): 1/2 = 0.5; point 2 (3 px aside, d = 5, n.L = 0.8): 0.4.", "Constant attenuation k0 = 2.")
att_case("attenuation_linear", (0, 0.25, 0), "point 1: 1/(0.25*4) = 1; point 2: 0.8/(0.25*5) = 0.64.", "Linear attenuation k1 = 0.25, k0 = 0 (legal: only negative values are errors).")
att_case("attenuation_quadratic", (0, 0, 0.0625), "point 1: 1/(16/16) = 1; point 2: 0.8/(25/16) = 0.512.", "Quadratic attenuation k2 = 1/16.")
att_case("attenuation_combined", (1, 0.5, 0.25), "point 1: 1/(1+2+4) = 0.142857; point 2: 0.8/(1+2.5+6.25) = 0.082051.", "All three attenuation constants.")

# Initial materials and light (no dark()), so k = (2, 1, 1) applied would at least halve a visible colour.
write("lighting/attenuation_ignored_directional.case",
      "A directional light (w = 0) is never attenuated, whatever its constants (GL 2.1 §2.14.1: att_i = 1 when\n"
      "P_pli has w = 0). k = (2, 1, 1) would halve the colour or worse if it were applied.\n"
      "Expected (hand calculation): initial state (Tables 2.11, 2.12): 0.2 x 0.2 global ambient + 0.8 diffuse x n.L:\n"
      "point 1 (n.L = 1) 0.84, point 2 (n.L = 0.8) 0.68; alpha 1.",
      "attenuation constants ignored for a directional light", "lighting attenuation directional",
      ortho_box(-1, 1, -1, 1, -10, 10) + "Enable LIGHTING\nEnable LIGHT0\nLight LIGHT0 POSITION 0 0 1 0\n"
      "Light LIGHT0 CONSTANT_ATTENUATION 2\nLight LIGHT0 LINEAR_ATTENUATION 1\nLight LIGHT0 QUADRATIC_ATTENUATION 1\n"
      "Begin POINTS\n  Normal 0 0 1\n  Vertex -0.47 0.03 0\n  Normal 0 0.6 0.8\n  Vertex 0.53 0.03 0\nEnd\n", (32, 32))

case("attenuation_scales_ambient", "Attenuation multiplies the light's ambient term too (it factors the whole bracket). " + S_LIGHT + ".",
     "light ambient 1, a_cm 1, k0 = 4: 0.25 at both points (ambient is independent of distance only through k0).",
     "attenuation scales the ambient term", "attenuation ambient",
     PRE + lit() + light(0, amb=(1, 1, 1, 1), pos=(10.5, 10.5, 4, 1)) + "Light LIGHT0 CONSTANT_ATTENUATION 4\nMaterial FRONT AMBIENT 1 1 1 1\n" +
     points([(["Normal 0 0 1"], 10.5, 10.5), (["Normal 0 0 -1"], 30.5, 10.5)]))

case("point_vs_directional", "A positional light (w = 1) gives a per-vertex direction VP; a directional light (w = 0) the same direction everywhere. " + S_LIGHT + ".",
     "LIGHT0 directional +z (red): 1 at both points. LIGHT1 positional at (10.5,10.5,4) (green): point at 10.5: 1; point at 13.5: n.L = 4/5 = 0.8.",
     "positional versus directional light direction", "positional directional",
     PRE + lit((0, 1)) + light(0, dif=(1, 0, 0, 1), pos=(0, 0, 1, 0)) + light(1, dif=(0, 1, 0, 1), pos=(10.5, 10.5, 4, 1)) +
     "Material FRONT DIFFUSE 1 1 1 1\n" + points([(["Normal 0 0 1"], 10.5, 10.5), (["Normal 0 0 1"], 13.5, 10.5)]))

case("positional_light_w2", "A positional light with w = 2 is at (x/w, y/w, z/w): position is a homogeneous point. GL 2.1 §2.14.1, §2.14.2.",
     "POSITION (21, 21, 8, 2) = (10.5, 10.5, 4): point at 13.5: n.L = 0.8.", "positional light with w = 2", "positional",
     PRE + lit() + light(0, dif=(1, 1, 1, 1), pos=(21, 21, 8, 2)) + "Material FRONT DIFFUSE 1 1 1 1\n" +
     points([(["Normal 0 0 1"], 10.5, 10.5), (["Normal 0 0 1"], 13.5, 10.5)]))

# ---------------- spots ----------------
SPOT = "GL 2.1 §2.14.1 spot_i = (PV.s)^e if PV.s >= cos(cutoff), else 0; 1 if cutoff = 180."
spotpts = [([ "Normal 0 0 1"], 32.5, 32.5), (["Normal 0 0 1"], 37.5, 32.5), (["Normal 0 0 1"], 32.5 + 6.5, 32.5), (["Normal 0 0 1"], 32.5, 32.5 - 12)]
case("spot_cone_inside_outside", "Spot light 10 above the plane pointing down, cutoff 30: points inside the cone are lit, outside are dark. " + SPOT,
     "r = 0 -> lit 1 (ambient 1*1 here, spot 1); r = 5 (26.6 deg) -> 1; r = 6.5 (33 deg) -> 0; r = 12 -> 0. Ambient-only so n.L plays no part.",
     "spot cone inside and outside", "spot",
     PRE + lit() + light(0, amb=(1, 1, 1, 1), pos=(32.5, 32.5, 10, 1)) + "Light LIGHT0 SPOT_DIRECTION 0 0 -1\nLight LIGHT0 SPOT_CUTOFF 30\n" +
     "Material FRONT AMBIENT 1 1 1 1\n" + points(spotpts))
case("spot_exponent", "Spot exponent 4: the factor is (PV.s)^4 inside the cone. " + SPOT,
     "cutoff 60: r = 0: 1; r = 5: (10/sqrt125)^4 = 0.64; r = 6.5: (10/sqrt142.25)^4 = 0.4942; r = 12: (10/sqrt244)^4 = 0.1680.",
     "spot exponent falloff", "spot",
     PRE + lit() + light(0, amb=(1, 1, 1, 1), pos=(32.5, 32.5, 10, 1)) + "Light LIGHT0 SPOT_DIRECTION 0 0 -1\nLight LIGHT0 SPOT_CUTOFF 60\nLight LIGHT0 SPOT_EXPONENT 4\n" +
     "Material FRONT AMBIENT 1 1 1 1\n" + points(spotpts))
case("spot_on_directional_light", "A spot cone on a directional light (w = 0) still applies: PV = -L. " + SPOT + " (piglit infinite-spot-light; refpage).",
     "L = +z so PV = (0,0,-1); s = (sin60, 0, -cos60): PV.s = 0.5 >= cos 89 -> (0.5)^3 = 0.125 on ambient 1.",
     "spot factor on a directional light", "spot directional",
     PRE + lit() + light(0, amb=(1, 1, 1, 1), pos=(0, 0, 1, 0)) + "Light LIGHT0 SPOT_DIRECTION %s\nLight LIGHT0 SPOT_CUTOFF 89\nLight LIGHT0 SPOT_EXPONENT 3\n" % fs(s60, 0, -c60) +
     "Material FRONT AMBIENT 1 1 1 1\n" + points([(["Normal 0 0 1"], 10.5, 10.5)]))
case("spot_directional_outside_cone", "Directional light whose spot direction points away: the whole scene is outside the cone. " + SPOT,
     "PV = (0,0,-1), s = (0,0,1): PV.s = -1 < cos 45 -> 0: colour 0 (ambient masked too).",
     "directional spot light outside its cone", "spot directional",
     PRE + lit() + light(0, amb=(1, 1, 1, 1), dif=(1, 1, 1, 1), pos=(0, 0, 1, 0)) + "Light LIGHT0 SPOT_DIRECTION 0 0 1\nLight LIGHT0 SPOT_CUTOFF 45\n" +
     "Material FRONT AMBIENT 1 1 1 1\nMaterial FRONT DIFFUSE 1 1 1 1\n" + points([(["Normal 0 0 1"], 10.5, 10.5)]))
case("spot_cutoff_180", "Cutoff 180 disables the cone even for a spot direction pointing away and a high exponent. " + SPOT,
     "spot = 1 everywhere: ambient 1 at all four points.", "cutoff 180 is not a spot", "spot",
     PRE + lit() + light(0, amb=(1, 1, 1, 1), pos=(32.5, 32.5, 10, 1)) + "Light LIGHT0 SPOT_DIRECTION 0 0 1\nLight LIGHT0 SPOT_EXPONENT 50\nLight LIGHT0 SPOT_CUTOFF 180\n" +
     "Material FRONT AMBIENT 1 1 1 1\n" + points(spotpts))
case("spot_direction_modelview", "SPOT_DIRECTION is transformed by the upper 3x3 of the modelview current at the Light call (GL 2.1 §2.14.2). " + SPOT,
     "direction (0,0,1) under Rotate 180 about x becomes (0,0,-1): same result as spot_cone_inside_outside (1, 1, 0, 0).",
     "spot direction follows the modelview", "spot transform",
     PRE + lit() + light(0, amb=(1, 1, 1, 1), pos=(32.5, 32.5, 10, 1)) + "PushMatrix\nRotate 180 1 0 0\nLight LIGHT0 SPOT_DIRECTION 0 0 1\nPopMatrix\nLight LIGHT0 SPOT_CUTOFF 30\n" +
     "Material FRONT AMBIENT 1 1 1 1\n" + points(spotpts))
case("spot_with_attenuation", "Spot and distance attenuation multiply. " + SPOT + " att = 1/(k0 + k1 d).",
     "r = 0 (d = 10): 1/(1 + 0.1*10) = 0.5; r = 5 (d = 11.18), exponent 1: 0.8944/(1 + 1.118) = 0.4223.",
     "spot times attenuation", "spot attenuation",
     PRE + lit() + light(0, amb=(1, 1, 1, 1), pos=(32.5, 32.5, 10, 1)) + "Light LIGHT0 SPOT_DIRECTION 0 0 -1\nLight LIGHT0 SPOT_CUTOFF 45\nLight LIGHT0 SPOT_EXPONENT 1\nLight LIGHT0 LINEAR_ATTENUATION 0.1\n" +
     "Material FRONT AMBIENT 1 1 1 1\n" + points(spotpts[:2]))

# ---------------- light positioning ----------------
case("position_headlamp", "Headlamp: POSITION (0,0,0,1) given under an identity modelview stays at the eye while the geometry moves (GL 2.1 §2.14.2: position is transformed when Light is called).",
     "geometry translated to z = -10 after the Light call; point at eye (32.5,32.5,-10), n = +z: n.L = 10/sqrt(32.5^2*2+100) = 0.2126; point at (10.5,10.5,-10): 10/sqrt(2*110.25+100) = 0.5585.",
     "headlamp light at the eye", "position headlamp",
     ortho() + dark() + lit() + "LoadIdentity\n" + light(0, dif=(1, 1, 1, 1), pos=(0, 0, 0, 1)) + "Translate 0 0 -10\nMaterial FRONT DIFFUSE 1 1 1 1\n" +
     points([(["Normal 0 0 1"], 32.5, 32.5), (["Normal 0 0 1"], 10.5, 10.5)]))
case("position_scene_lookat", "Light in the scene: POSITION (1,2,3,0) given after LookAt is fixed in world coordinates (GL 2.1 §2.14.2). LookAt eye 0,0,0 center 1,0,0 up 0,1,0 maps world (x,y,z) to eye (z, y, -x).",
     "eye light direction (3,2,-1)/sqrt14. World normal +z (eye +x): 3/sqrt14 = 0.8018; world +y: 2/sqrt14 = 0.5345; world -x (eye +z): -1/sqrt14 -> 0.",
     "light fixed in the scene with LookAt", "position lookat",
     ortho() + dark() + lit() + "LookAt 0 0 0 1 0 0 0 1 0\n" + light(0, dif=(1, 1, 1, 1), pos=(1, 2, 3, 0)) + "Material FRONT DIFFUSE 1 1 1 1\n" +
     "Begin POINTS\n  Normal 0 0 1\n  Vertex 0 10.5 10.5\n  Normal 0 1 0\n  Vertex 0 10.5 20.5\n  Normal -1 0 0\n  Vertex 0 10.5 30.5\nEnd\n")
case("position_arbitrary_pushpop_positional", "Arbitrary light positioning: PushMatrix; Translate; Light POSITION (0,0,0,1); PopMatrix moves the light only (GL 2.1 §2.14.2, §2.10.2 stacks).",
     "light at eye (32.5,32.5,10). Point (32.5,32.5,0), n = +z: 1. Point (42.5,32.5,0): 10/sqrt(200) = 0.7071. Geometry itself untranslated (positions check PopMatrix).",
     "light placed with push/translate/pop", "position pushpop",
     ortho() + dark() + lit() + "PushMatrix\nTranslate 32.5 32.5 10\n" + light(0, dif=(1, 1, 1, 1), pos=(0, 0, 0, 1)) + "PopMatrix\nMaterial FRONT DIFFUSE 1 1 1 1\n" +
     points([(["Normal 0 0 1"], 32.5, 32.5), (["Normal 0 0 1"], 42.5, 32.5)]))
case("position_arbitrary_pushpop_rotate", "Arbitrary light positioning with a rotation: Push; Rotate 90 about y; POSITION (0,0,1,0); Pop gives a light along +x (GL 2.1 §2.14.2).",
     "R_y(90) maps +z to +x. Normal +x: 1; normal +z: 0; normal (0.6,0,0.8): 0.6.",
     "light rotated with push/rotate/pop", "position pushpop",
     ortho() + dark() + lit() + "PushMatrix\nRotate 90 0 1 0\n" + light(0, dif=(1, 1, 1, 1), pos=(0, 0, 1, 0)) + "PopMatrix\nMaterial FRONT DIFFUSE 1 1 1 1\n" +
     points([(["Normal 1 0 0"], 10.5, 10.5), (["Normal 0 0 1"], 20.5, 10.5), (["Normal 0.6 0 0.8"], 30.5, 10.5)]))

# ---------------- light model ----------------
lv_body = lambda local: (ortho_box(-32, 32, -32, 32, -100, 100) + dark() + lit() + ("LightModel LIGHT_MODEL_LOCAL_VIEWER 1\n" if local else "") +
                         light(0, spec=(1, 1, 1, 1), pos=(0, 0, 1, 0)) + "Material FRONT SPECULAR 1 1 1 1\nMaterial FRONT SHININESS 4\n" +
                         "Begin POINTS\n  Normal 0 0 1\n  Vertex 0.5 0.5 -10\n  Vertex 10.5 0.5 -10\nEnd\n")
case("local_viewer_on", "LIGHT_MODEL_LOCAL_VIEWER: VP_e is the unit vector from the vertex to the eye at (0,0,0). " + S_LIGHT + ".",
     "vertex (10.5,0.5,-10): v = normalize(-10.5,-0.5,10); h = normalize(v + z); n.h ~ cos(23.2 deg) = 0.919 -> ^4 = 0.713. Vertex (0.5,0.5,-10): n.h ~ 0.99938 -> 0.9975.",
     "local viewer changes the half vector", "lightmodel localviewer specular", lv_body(True))
case("local_viewer_off", "Infinite viewer (default): VP_e = (0,0,1) for every vertex. " + S_LIGHT + ".",
     "light +z, n = +z: h = +z, n.h = 1 -> specular 1 at both vertices (twin of local_viewer_on).",
     "infinite viewer half vector", "lightmodel localviewer specular", lv_body(False))

sep = lambda on: (PRE + lit() + ("LightModel LIGHT_MODEL_COLOR_CONTROL SEPARATE_SPECULAR_COLOR\n" if on else "") + light(0, spec=(1, 1, 1, 1)) +
                  "Material FRONT EMISSION -0.5 -0.5 0.25 1\nMaterial FRONT SPECULAR 0.7 0.2 0.5 1\n" + points([(["Normal 0 0 1"], 10.5, 10.5)]))
case("separate_specular_on", "SEPARATE_SPECULAR_COLOR: the specular sum goes to the secondary colour, each colour is clamped separately, then colour sum adds them (GL 2.1 §2.14.1, §2.14.6, §3.10).",
     "primary = clamp(-0.5,-0.5,0.25) = (0,0,0.25); secondary = (0.7,0.2,0.5); sum = (0.7, 0.2, 0.75).",
     "separate specular colour", "lightmodel separatespecular", sep(True))
case("separate_specular_off", "SINGLE_COLOR twin of separate_specular_on: the specular term is summed before the clamp (GL 2.1 §2.14.1, §2.14.6).",
     "clamp(-0.5+0.7, -0.5+0.2, 0.25+0.5) = (0.2, 0, 0.75).", "single colour control", "lightmodel separatespecular", sep(False))

# ---------------- colour material ----------------
CM = "GL 2.1 §2.14.3 (ColorMaterial): while COLOR_MATERIAL is enabled the chosen material parameters track the current colour."
cmpts = [(["Color 0.25 0.5 0.75 0.5"], 10.5, 10.5), (["Color 1 0.5 0 1"], 20.5, 10.5)]
for mode, setup, exp in [
    ("EMISSION", light(0), "rgb = colour: (0.25,0.5,0.75), (1,0.5,0); alpha = diffuse alpha 1 (not tracked)."),
    ("AMBIENT", light(0) + "LightModel LIGHT_MODEL_AMBIENT 1 1 1 1\n", "rgb = colour * a_cs 1; alpha 1."),
    ("DIFFUSE", light(0, dif=(1, 1, 1, 1)), "rgb = colour * n.L 1; alpha = colour alpha: 0.5 and 1."),
    ("SPECULAR", light(0, spec=(1, 1, 1, 1)), "rgb = colour * (n.h = 1); alpha 1."),
    ("AMBIENT_AND_DIFFUSE", light(0, dif=(0.5, 0.5, 0.5, 1)) + "LightModel LIGHT_MODEL_AMBIENT 0.25 0.25 0.25 1\n", "rgb = 0.25 c + 0.5 c = 0.75 c: (0.1875,0.375,0.5625), (0.75,0.375,0); alpha = colour alpha."),
]:
    case("color_material_%s" % mode.lower(), "ColorMaterial FRONT %s with per-vertex colours. %s" % (mode, CM), exp,
         "colour material %s" % mode.lower(), "colormaterial",
         PRE + lit() + setup + "Material FRONT DIFFUSE 0 0 0 1\nColorMaterial FRONT %s\nEnable COLOR_MATERIAL\n" % mode + points([(["Normal 0 0 1"] + cmpts[0][0], 10.5, 10.5), cmpts[1]]))
case("color_material_disabled", "ColorMaterial set but COLOR_MATERIAL disabled: Color does not touch the material. " + CM,
     "diffuse material stays 0.5: rgb 0.5 at both points despite colours.", "colour material disabled", "colormaterial",
     PRE + lit() + light(0, dif=(1, 1, 1, 1)) + "Material FRONT DIFFUSE 0.5 0.5 0.5 1\nColorMaterial FRONT DIFFUSE\n" + points([(["Normal 0 0 1"] + cmpts[0][0], 10.5, 10.5), cmpts[1]]))
case("color_material_retained_after_disable", "After Disable COLOR_MATERIAL the material keeps the last tracked colour. " + CM,
     "first point: diffuse tracks (0.5,0.25,0); after disabling, Color 1 1 1 changes nothing: second point still (0.5,0.25,0).",
     "tracked material retained after disable", "colormaterial",
     PRE + lit() + light(0, dif=(1, 1, 1, 1)) + "ColorMaterial FRONT DIFFUSE\nEnable COLOR_MATERIAL\nNormal 0 0 1\nColor 0.5 0.25 0 1\nBegin POINTS\n  Vertex 10.5 10.5 0\nEnd\nDisable COLOR_MATERIAL\nColor 1 1 1 1\nBegin POINTS\n  Vertex 20.5 10.5 0\nEnd\n")
for face in ("BACK", "FRONT_AND_BACK"):
    case("color_material_%s_per_vertex" % face.lower(), "ColorMaterial %s DIFFUSE with per-vertex colours on a back-facing triangle, two-sided lighting (the back material tracks the colour). %s Mesa 22.x writes only X of the back light product (mesa-internals §1): G and B are the channels to watch." % (face, CM),
         "T2 (back, -n = +z): vertex colours (1,0.5,0.25), (0.25,1,0.5), (0.5,0.25,1) -> lit colours equal them (n.L = 1, d_cl = 1). T1 (front) uses FRONT %s." % ("diffuse 0.5 (not tracked)" if face == "BACK" else "tracked colours too"),
         "colour material on %s per vertex" % face.lower(), "colormaterial twoside",
         ortho() + dark() + lit() + "LightModel LIGHT_MODEL_TWO_SIDE 1\n" + light(0, dif=(1, 1, 1, 1)) + "Material FRONT DIFFUSE 0.5 0.5 0.5 1\nColorMaterial %s DIFFUSE\nEnable COLOR_MATERIAL\n" % face +
         "Begin TRIANGLES\n  Normal 0 0 1\n  Color 0.9 0.1 0.1 1\n  Vertex 4.25 4.25 0\n  Vertex 28.25 4.25 0\n  Vertex 4.25 28.25 0\n  Normal 0 0 -1\n  Color 1 0.5 0.25 1\n  Vertex 36.25 4.25 0\n  Color 0.25 1 0.5 1\n  Vertex 36.25 28.25 0\n  Color 0.5 0.25 1 1\n  Vertex 60.25 4.25 0\nEnd\n")
case("material_back_per_vertex", "Material BACK DIFFUSE inside Begin/End (per-vertex back material), two-sided lighting. GL 2.1 §2.14.2 (Material between Begin/End), " + S_LIGHT + ".",
     "back triangle vertices get back diffuse (1,0.5,0.25), (0.25,1,0.5), (0.5,0.25,1) -> lit colours equal them.",
     "per-vertex back material", "material twoside",
     ortho() + dark() + lit() + "LightModel LIGHT_MODEL_TWO_SIDE 1\n" + light(0, dif=(1, 1, 1, 1)) +
     "Begin TRIANGLES\n  Normal 0 0 -1\n  Material BACK DIFFUSE 1 0.5 0.25 1\n  Vertex 36.25 4.25 0\n  Material BACK DIFFUSE 0.25 1 0.5 1\n  Vertex 36.25 28.25 0\n  Material BACK DIFFUSE 0.5 0.25 1 1\n  Vertex 60.25 4.25 0\nEnd\n")

# ---------------- normals: NORMALIZE / RESCALE_NORMAL ----------------
NS = "GL 2.1 §2.11.3: n_eye = n M^-1; RESCALE_NORMAL multiplies by 1/sqrt(m31^2+m32^2+m33^2) of M^-1; NORMALIZE divides by the length."
def ncase(name, scale, mode, normals, exp, what):
    en = "".join("Enable %s\n" % m for m in mode)
    sx, sy, sz = scale
    pts = [(["Normal %s" % n], (10.5 + 10 * k) / sx, 10.5 / sy) for k, n in enumerate(normals)]
    case(name, what + " " + NS, exp, name.replace("_", " "), "normals", PRE + lit((0, 1)) + light(0, dif=(1, 0, 0, 1), pos=(0, 0, 1, 0)) + light(1, dif=(0, 1, 0, 1), pos=(1, 0, 0, 0)) + en +
         "Scale %s\nMaterial FRONT DIFFUSE 1 1 1 1\n" % fs(*scale) + points(pts))
ncase("scale_uniform_no_normalize", (2, 2, 2), [], ["0 0 1", "0.6 0 0.8"], "M = 2I: n_eye = n/2. R (light +z): 0.5, 0.4; G (light +x): 0, 0.3.", "Uniform scale 2 with neither NORMALIZE nor RESCALE: the normal shrinks.")
ncase("scale_uniform_normalize", (2, 2, 2), ["NORMALIZE"], ["0 0 1", "0.6 0 0.8"], "R: 1, 0.8; G: 0, 0.6.", "Uniform scale 2 with NORMALIZE.")
ncase("scale_uniform_rescale", (2, 2, 2), ["RESCALE_NORMAL"], ["0 0 1", "0.6 0 0.8", "0 0 0.5"], "factor 2 undoes the scale: R 1, 0.8, 0.5 (rescale does not normalise the 0.5 normal); G 0, 0.6, 0.", "Uniform scale 2 with RESCALE_NORMAL.")
ncase("scale_nonuniform_rescale", (1, 1, 4), ["RESCALE_NORMAL"], ["0 0 1", "0.6 0 0.8"], "M^-1 = diag(1,1,1/4), factor 4: n = (0,0,1) -> R 1, G 0; (0.6,0,0.8) -> (2.4,0,0.8): R 0.8, G 2.4 -> clamped 1.", "Non-uniform scale (1,1,4) with RESCALE_NORMAL: only the third row decides the factor, so the normal is not unit.")
ncase("scale_nonuniform_normalize", (1, 1, 4), ["NORMALIZE"], ["0 0 1", "0.6 0 0.8"], "(0.6,0,0.2)/0.63246 = (0.9487,0,0.3162): R 1 and 0.3162; G 0 and 0.9487.", "Non-uniform scale (1,1,4) with NORMALIZE.")
ncase("scale_nonuniform_both", (1, 1, 4), ["NORMALIZE", "RESCALE_NORMAL"], ["0 0 1", "0.6 0 0.8"], "same as scale_nonuniform_normalize: R 1, 0.3162; G 0, 0.9487.", "NORMALIZE and RESCALE_NORMAL both enabled: normalization wins.")
ncase("normalize_long_normal", (1, 1, 1), ["NORMALIZE"], ["0 0 3", "3 0 4"], "(0,0,3) -> R 1; (3,0,4)/5 -> R 0.8, G 0.6.", "NORMALIZE of a non-unit normal under identity.")

# ---------------- meshes ----------------
MESH = ortho_box(-1.25, 1.25, -1.25, 1.25, -10, 10) + dark() + lit(lma=(0.1, 0.1, 0.1, 1)) + light(0, dif=(0.8, 0.8, 0.8, 1), spec=(0.5, 0.5, 0.5, 1), pos=(0.5, 1, 1, 0)) + \
    "Material FRONT AMBIENT 1 1 1 1\nMaterial FRONT DIFFUSE 0.2 0.6 1 1\nMaterial FRONT SPECULAR 1 1 1 1\nMaterial FRONT SHININESS 16\n"
for kind, args in [("sphere", "slices=12 stacks=6 radius=1"), ("torus", "slices=16 stacks=8 R=0.8 r=0.35")]:
    for normals in ("face", "average", "gradient"):
        for shade in ("SMOOTH", "FLAT") if normals == "face" or kind == "sphere" and normals == "gradient" else ("SMOOTH",):
            case("mesh_%s_%s_%s" % (kind, normals, shade.lower()), "A lit %s tessellated by @mesh with %s normals (face: cross product; average: mean of adjacent face normals; gradient: grad f of the surface), %s shading. %s; GL 2.1 §2.14.7 flat shading uses the provoking (last) vertex colour." % (kind, normals, shade, S_LIGHT),
                 "per vertex: 0.1 + 0.8*0.2..1*max(n.L,0) + specular; computed by the reference at every vertex (too many to list).",
                 "%s, %s normals, %s" % (kind, normals, shade.lower()), "mesh " + kind, MESH + "ShadeModel %s\n@mesh %s %s normals=%s\n" % (shade, kind, args, normals))

# ---------------- term-isolation ramps (SGI conform style) ----------------
RAMP_NOTE = ("Term-isolation ramp in the manner of the SGI conformance suite: a row of POINTS each with one parameter stepped in quarter-LSB steps (1/255/4). "
             "The vertex layer checks every value against per-vertex bounds, so monotonicity, step size and saturation at 1 follow from those bounds without a separate test.")
def ramp(name, what, exp, setup, per, extra=""):
    pts = []
    for k in range(1024):
        v = k / 1020
        pts.append((per(v), 0.5 + (k % 64), 0.5 + 4 * (k // 64)))
    case(name, RAMP_NOTE + "\n" + what, exp, name.replace("_", " "), "ramp", PRE + setup + points(pts), extra=extra)
ramp("ramp_emission", "Steps the emission red channel. " + S_LIGHT + ", clamp §2.14.6.", "red = k/1020 for k = 0..1023, clamped to 1 from k = 1020; green, blue 0.", lit() + light(0), lambda v: ["Material FRONT EMISSION %s 0 0 1" % f(v)])
ramp("ramp_ambient", "Steps the material ambient green channel against a_cs = 1. " + S_LIGHT + ".", "green = k/1020, clamped at 1.", lit(lma=(1, 1, 1, 1)) + light(0), lambda v: ["Material FRONT AMBIENT 0 %s 0 1" % f(v)])
ramp("ramp_diffuse", "Steps the material diffuse blue channel with n.L = 1. " + S_LIGHT + ".", "blue = k/1020, clamped at 1; alpha 1.", lit() + light(0, dif=(1, 1, 1, 1)) + "Normal 0 0 1\n", lambda v: ["Material FRONT DIFFUSE 0 0 %s 1" % f(v)])
ramp("ramp_specular", "Steps the material specular (all channels) with n.h = 1, shininess 64. " + S_LIGHT + ".", "grey = k/1020 * 1^64, clamped at 1.", lit() + light(0, spec=(1, 1, 1, 1)) + "Normal 0 0 1\nMaterial FRONT SHININESS 64\n", lambda v: ["Material FRONT SPECULAR %s %s %s 1" % (f(v), f(v), f(v))],
     extra="@tolerance color 0.037 the error model's own bound at n.h = 1, shininess 64: 64 x 53 ops x 1e-5 (docs/error-model.md §2.2, specular)")
ramp("ramp_color_material", "Steps the current colour with ColorMaterial AMBIENT_AND_DIFFUSE; a_cs = 0.5, d_cl = 0.5. GL 2.1 §2.14.3.", "grey = 0.5 c + 0.5 c = c = k/1020, clamped at 1; alpha 1.", lit(lma=(0.5, 0.5, 0.5, 1)) + light(0, dif=(0.5, 0.5, 0.5, 1)) + "Normal 0 0 1\nColorMaterial FRONT AMBIENT_AND_DIFFUSE\nEnable COLOR_MATERIAL\n", lambda v: ["Color %s %s %s 1" % (f(v), f(v), f(v))])
ramp("ramp_diffuse_cosine", "Steps n.L itself: normal (sqrt(1-c^2), 0, c) with c = k/1020 (c > 1 gives a non-unit normal without NORMALIZE, so saturation is tested too). " + S_LIGHT + ", §2.11.3.", "red = c = k/1020, clamped at 1.", lit() + light(0, dif=(1, 0, 0, 1)) + "Material FRONT DIFFUSE 1 1 1 1\n",
     lambda v: ["Normal %s 0 %s" % (f(math.sqrt(max(0, 1 - v * v))), f(v))])
