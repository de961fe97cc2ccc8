# Helpers for writing ffconform case files.
import math, os
ROOT = os.environ.get("CASES_ROOT", os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
written = []

def f(x):
    if isinstance(x, str): return x
    if x == int(x) and abs(x) < 1e9: return str(int(x))
    return "%.9g" % x

def fs(*xs): return " ".join(f(x) for x in xs)

def write(rel, comment, title, tags, body, size=(64, 64), extra=""):
    path = os.path.join(ROOT, rel)
    os.makedirs(os.path.dirname(path), exist_ok=True)
    lines = []
    for c in comment.strip().splitlines():
        lines.append("# " + c.strip() if c.strip() else "#")
    lines.append("@title " + title)
    lines.append("@tags " + tags)
    lines.append("@size %d %d" % size)
    if extra: lines += extra.strip().splitlines()
    lines.append(body.strip())
    with open(path, "w") as fp:
        fp.write("\n".join(lines) + "\n")
    written.append(rel)

def ortho(w=64, h=64, near=-100, far=100, l=0, b=0):
    return "MatrixMode PROJECTION\nOrtho %s\nMatrixMode MODELVIEW\n" % fs(l, l + w if l == 0 else w, b, b + h if b == 0 else h, near, far)

def ortho_box(l, r, b, t, n, fa):
    return "MatrixMode PROJECTION\nOrtho %s\nMatrixMode MODELVIEW\n" % fs(l, r, b, t, n, fa)

def dark(face="FRONT_AND_BACK"):
    # every material term zero so only the terms a case sets contribute
    return ("Material %s AMBIENT 0 0 0 1\nMaterial %s DIFFUSE 0 0 0 1\nMaterial %s SPECULAR 0 0 0 1\n"
            "Material %s EMISSION 0 0 0 1\nMaterial %s SHININESS 0\n") % ((face,) * 5)

def lit(lights=(0,), lma=(0, 0, 0, 1)):
    s = "Enable LIGHTING\n" + "".join("Enable LIGHT%d\n" % i for i in lights)
    s += "LightModel LIGHT_MODEL_AMBIENT %s\n" % fs(*lma)
    return s

def light(i, amb=(0, 0, 0, 1), dif=(0, 0, 0, 1), spec=(0, 0, 0, 1), pos=(0, 0, 1, 0)):
    return ("Light LIGHT{i} AMBIENT {a}\nLight LIGHT{i} DIFFUSE {d}\nLight LIGHT{i} SPECULAR {s}\n"
            "Light LIGHT{i} POSITION {p}\n").format(i=i, a=fs(*amb), d=fs(*dif), s=fs(*spec), p=fs(*pos))

def grid(i, cols=16, step=4, x0=1.5, y0=1.5):
    return (x0 + step * (i % cols), y0 + step * (i // cols))

def points(vs, z=0):
    """vs: list of (pre-lines, x, y) -> Begin POINTS block"""
    s = "Begin POINTS\n"
    for pre, x, y in vs:
        for p in pre: s += "  " + p + "\n"
        s += "  Vertex %s\n" % fs(x, y, z)
    return s + "End\n"

def rad(d): return d * math.pi / 180
