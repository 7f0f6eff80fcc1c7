#pragma once
/// @file
/// The pieces the bench's SVG plots share (table1.svg, ladder.svg): the systems' colours,
/// text escaping, fixed-point numbers and round axis bounds, so that both plots look alike.

#include <cstddef>
#include <string>

namespace refinery::app::bench_svg {

/// The colour of the system at index `s` in the bench config (eight, then again).
const char* systemColor(std::size_t s);

/// `text` with &, <, > and " escaped for SVG text and attributes.
std::string escape(const std::string& text);

/// `value` with `precision` digits after the point.
std::string num(double value, int precision = 1);

/// The opening of a plot: the <svg> element of `width` x `height`, a white background and
/// `title` centred on top (the caller closes it with </svg>).
std::string svgOpening(double width, double height, const std::string& title);

/// A "nice" upper bound for an axis: 1, 2 or 5 times a power of ten, at least `value`.
double niceCeiling(double value);

}  // namespace refinery::app::bench_svg
