# Fails when a file includes a folder its layer does not declare (cmake/Layers.cmake).
#   cmake -DROOT=<source dir> -DFOLDER=sim/mem -DUSES=sim/engine[,...] -DFILES=<file>[,...]
#         [-DSTAMP=<file touched on success>] -P CheckLayers.cmake
# An include is checked when it names a folder from the source root ("sim/x/y.h",
# "platform/x/y.h", "kernels/x/y.h"): x must be FOLDER itself or one of USES. A quoted include
# without a folder is the file's own folder; one with another path, or with "..", could reach
# around the layers and is refused. Angle-bracket includes (system, fmt, <gap8/regs.h>) are
# not checked: they come from declared link targets.

cmake_minimum_required(VERSION 3.25)

string(REPLACE "," ";" uses "${USES}")
string(REPLACE "," ";" files "${FILES}")
set(violations "")
foreach(file IN LISTS files)
  if(NOT IS_ABSOLUTE "${file}")
    set(file "${ROOT}/${file}")
  endif()
  file(RELATIVE_PATH shown "${ROOT}" "${file}")
  file(STRINGS "${file}" lines REGEX "^[ \t]*#[ \t]*include[ \t]*\"")
  foreach(line IN LISTS lines)
    string(REGEX REPLACE "^[ \t]*#[ \t]*include[ \t]*\"([^\"]*)\".*$" "\\1" included "${line}")
    if(included MATCHES "\\.\\.")
      list(APPEND violations "${shown} includes \"${included}\": name a folder from the source root (sim/x/y.h)")
    elseif(included MATCHES "^((sim|platform|kernels)/[^/]+)/[^/]+$")
      set(layer "${CMAKE_MATCH_1}")
      if(layer STREQUAL FOLDER OR layer IN_LIST uses)
        continue()
      endif()
      list(APPEND violations "${shown} includes \"${included}\": ${layer} is not a declared dependency of ${FOLDER}")
    elseif(included MATCHES "/")
      list(APPEND violations "${shown} includes \"${included}\": name a folder from the source root (sim/x/y.h)")
    endif()
  endforeach()
endforeach()

if(violations)
  if(uses)
    string(REPLACE ";" ", " may_use "${uses}")
  else()
    set(may_use "nothing")
  endif()
  list(JOIN violations "\n  " text)
  message(FATAL_ERROR "Layer violation (sim/README.md):\n  ${text}\n"
                      "${FOLDER} may include itself and: ${may_use}. Declare the dependency in its CMakeLists.txt "
                      "if it belongs below ${FOLDER}; otherwise move the code down a layer.")
endif()
if(STAMP)
  file(TOUCH "${STAMP}")
endif()
