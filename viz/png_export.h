#pragma once
#include <string>

namespace swarmbt::viz {

/// Converts an SVG file to PNG with rsvg-convert (Debian package librsvg2-bin), run as a
/// separate program; `zoom` scales the picture (1 = the SVG's own pixel size). The PNG is
/// written to a temporary file and renamed over `png_path`. Returns false and sets `error`
/// when the program is missing or fails.
bool svgToPng(const std::string& svg_path, const std::string& png_path, double zoom, std::string* error);

}  // namespace swarmbt::viz
