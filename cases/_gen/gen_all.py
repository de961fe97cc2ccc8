# Regenerates the case files under cases/ (each case's comment carries its hand-calculated expectation).
# Usage: python3 cases/_gen/gen_all.py   (writes next to this folder; hand-edited cases are not touched)
import common, lighting, clip, raster, seed, extreme, metamorphic, selftest  # noqa: F401  (each writes its folder)
print("%d case files written" % len(common.written))
