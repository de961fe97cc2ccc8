// `ffconform bench`'s shading section: what Gouraud shading (GL's rule: light the vertices, interpolate
// the colours) costs against per-fragment Phong shading (ref/phong.h, not GL) on one lit sphere, as
// the mesh gets finer and the highlight sharper (docs/bench.md).
#pragma once
#include <string>

#include <nlohmann/json.hpp>

namespace ff {

// For shininess 8, 32, 128 and slices 4..512 (stacks = slices/2): the largest, 99th-percentile and mean
// colour difference (max over RGB, 1/255) between the two images over the sphere's pixels, and the
// slices each shininess needs before each of the three is within 1/255; ns per covered pixel of the
// whole reference draw, per shading, at float and double. `minTime`: seconds per timing.
nlohmann::json phong_section(bool quick, double minTime);
void print_phong_table(const nlohmann::json& section);
// The difference against slices (log-log, one line per shininess), a standalone <svg> of w × h.
std::string phong_svg(const nlohmann::json& section, double w, double h);
// Two standalone SVGs side by side in one (the second placed at x = leftWidth).
std::string svg_side_by_side(const std::string& left, double leftWidth, const std::string& right, double rightWidth,
                             double height);

}  // namespace ff
