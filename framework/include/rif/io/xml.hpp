#pragma once
/// @file Text for XML files (the SVG the exporters write).

#include <string>

namespace rif::io {

/// `text` with the five XML special characters (& < > " ') written as entities, so that it can
/// stand in element text and in attribute values.
std::string xml_escape(const std::string& text);

}  // namespace rif::io
