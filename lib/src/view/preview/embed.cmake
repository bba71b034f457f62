# Writes the preview page's sources (page.html, preview.css, preview.js) into a .cpp as raw
# string literals, for lib/src/view/preview_page.hpp. Run by lib/CMakeLists.txt at build time:
#
#   cmake -DSOURCE_DIR=lib/src/view/preview -DOUTPUT=.../preview_page.cpp -P embed.cmake
set(delimiter "fapgen_page")
set(out "// Generated from lib/src/view/preview/ by embed.cmake: edit those files, not this one.\n")
string(APPEND out "#include \"view/preview_page.hpp\"\n\nnamespace fapgen::synth::preview_page {\n\n")
foreach(part "html;page.html" "css;preview.css" "js;preview.js")
  list(GET part 0 name)
  list(GET part 1 file)
  file(READ "${SOURCE_DIR}/${file}" text)
  string(FIND "${text}" ")${delimiter}\"" clash)
  if(NOT clash EQUAL -1)
    message(FATAL_ERROR "${SOURCE_DIR}/${file} holds )${delimiter}\", which ends the literal")
  endif()
  # The style and the script are inlined into the page: they must not close their element.
  string(TOLOWER "${text}" lower)
  foreach(closing "</script" "</style")
    string(FIND "${lower}" "${closing}" found)
    if(NOT name STREQUAL "html" AND NOT found EQUAL -1)
      message(FATAL_ERROR "${SOURCE_DIR}/${file} holds ${closing}, which would end its element")
    endif()
  endforeach()
  string(APPEND out "extern const std::string_view ${name};\n")
  string(APPEND out "const std::string_view ${name} = R\"${delimiter}(${text})${delimiter}\";\n\n")
endforeach()
string(APPEND out "} // namespace fapgen::synth::preview_page\n")
# Rewritten only when it changes, so that an unchanged page rebuilds nothing.
if(EXISTS "${OUTPUT}")
  file(READ "${OUTPUT}" old)
endif()
if(NOT old STREQUAL out)
  file(WRITE "${OUTPUT}" "${out}")
endif()
