# Compiler cache, -Werror in CI, and the sanitizer build of .ci/run.

# ccache when installed, unless a launcher was chosen (-DCMAKE_CXX_COMPILER_LAUNCHER= turns it
# off). Sources compiled with a precompiled header are cached only with this sloppiness; paths
# below the source folder count relative to it and -g objects do not hash the build folder, so
# another clone of the project hits the cache (debug info may then name the first clone).
if(NOT DEFINED CMAKE_CXX_COMPILER_LAUNCHER)
  find_program(ARDRONE_CCACHE ccache)
  if(ARDRONE_CCACHE)
    set(CMAKE_CXX_COMPILER_LAUNCHER
        ${CMAKE_COMMAND} -E env
        "CCACHE_SLOPPINESS=pch_defines,time_macros,include_file_mtime,include_file_ctime"
        "CCACHE_BASEDIR=${CMAKE_SOURCE_DIR}" CCACHE_NOHASHDIR=true
        ${ARDRONE_CCACHE})
  endif()
endif()

# Warnings are errors in CI (the environment variable CI is "true" there, e.g. .ci/run).
if("$ENV{CI}" STREQUAL "true")
  set(ARDRONE_WERROR_DEFAULT ON)
else()
  set(ARDRONE_WERROR_DEFAULT OFF)
endif()
option(ARDRONE_WERROR "Treat compiler warnings of the project's targets as errors"
       ${ARDRONE_WERROR_DEFAULT})

# AddressSanitizer + UndefinedBehaviorSanitizer for every target (.ci/run: build-asan).
option(ARDRONE_SANITIZE "Build with -fsanitize=address,undefined" OFF)
if(ARDRONE_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
