# Removes the `#include <.../Concepts/X.h>` line that Doxygen prints on the page of each
# concept: the files in Concepts/ only document requirements and are not headers.
# (CGAL does the same in its own HTML post-processing.)
# Usage: cmake -DHTML_DIR=<dir> -P strip_concept_includes.cmake
# SPDX-License-Identifier: GPL-3.0-or-later

if(NOT HTML_DIR OR NOT IS_DIRECTORY "${HTML_DIR}")
  message(FATAL_ERROR "strip_concept_includes.cmake: HTML_DIR is not a directory: '${HTML_DIR}'")
endif()

file(GLOB pages "${HTML_DIR}/class*.html" "${HTML_DIR}/struct*.html")
foreach(page IN LISTS pages)
  file(READ "${page}" html)
  string(REGEX REPLACE "<p><code>#include &lt;[^&]*Concepts/[^&]*&gt;</code></p>" "" stripped "${html}")
  if(NOT stripped STREQUAL html)
    file(WRITE "${page}" "${stripped}")
  endif()
endforeach()
