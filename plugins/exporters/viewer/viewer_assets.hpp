#pragma once
/// @file The viewer's page and script, bundled from tools/viewer (tools/viewer/build.mjs) and
/// compiled in.

#include <string_view>

namespace rif::plugins::exporters {

/// tools/viewer/src/index.html ("{{title}}" stands for the page's title).
std::string_view viewer_html();
/// The bundled script (three.js and tools/viewer/src/*.js), a classic script.
std::string_view viewer_script();

}  // namespace rif::plugins::exporters
