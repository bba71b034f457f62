// The preview page's sources (lib/src/view/preview/), embedded at build time by
// lib/src/view/preview/embed.cmake.
#pragma once

#include <string_view>

namespace fapgen::synth::preview_page {

extern const std::string_view html; // page.html, with <!--fapgen:NAME--> where parts go
extern const std::string_view css;  // preview.css
extern const std::string_view js;   // preview.js

} // namespace fapgen::synth::preview_page
