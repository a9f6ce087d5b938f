# Each library sees only its own folder and the folders below it (core <- widgets <- app):
# <build>/include/<layer>/ holds one symlink <layer> -> <source>/<layer>, so `#include "app/..."`
# cannot compile in widgets/ and neither "widgets/..." nor "app/..." in core/.
# tests/structure checks the same on the sources (also Qt headers in core/).
function(ardrone_layer_include_dirs target layer)
  set(dir ${CMAKE_BINARY_DIR}/include/${layer})
  if(NOT EXISTS ${dir}/${layer})
    file(MAKE_DIRECTORY ${dir})
    file(CREATE_LINK ${CMAKE_SOURCE_DIR}/${layer} ${dir}/${layer} SYMBOLIC)
  endif()
  target_include_directories(${target} PUBLIC ${dir})
endfunction()
